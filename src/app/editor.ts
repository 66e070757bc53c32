// The editor: owns the document store (undoable), the session (selection, playhead, view
// settings: not undoable, app/session.ts) and the frame loop, and implements what the panels ask
// for. It reaches the screen only through a View (app/view.ts), so it runs without a DOM or WebGL
// (test-support/test-editor.ts); keys and the file, help and export commands are the app's.
import {
  addObject, deleteKeyframe, deleteObject, insertKeyframe, patchKeyframe, renameObject, setInterpolation, setKeyframe,
} from '../core/edit/commands.ts';
import { insertCopies, placeCopies } from '../core/edit/copies.ts';
import { setSceneMeta } from '../core/edit/commands.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import { loadTimeDisplay, saveTimeDisplay, type TimeDisplay } from '../ui/time-format.ts';
import type { FieldName } from '../core/edit/fields.ts';
import { insertOnPath } from '../core/edit/insert-on-path.ts';
import { setOrientation, type OrientationPatch } from '../core/edit/orientation-commands.ts';
import { DocumentStore, type Gesture } from '../core/edit/store.ts';
import { COLOR_PATTERN } from '../core/model/check-fields.ts';
import { nextObjectId } from '../core/model/factory.ts';
import { playabilityProblem } from '../core/model/playable.ts';
import type { Interpolation, Keyframe, PrimitiveType, SceneDocument, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { round3 } from '../core/math/round.ts';
import type { Changes, EditorApi, PlayState, SceneSettings } from '../ui/editor-api.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import type { SessionChanges, ToolMode } from '../viewport/view-session.ts';
import { placeNewKey } from './key-placement.ts';
import { clipText, readClip } from './clipboard.ts';
import type { Player } from './player.ts';
import { newObject } from './records.ts';
import { Session } from './session.ts';
import type { View } from './view.ts';

// The frame loop's notices, made once (no allocation per frame).
const TIME_ONLY: SessionChanges = Object.freeze({ time: true });
const TIME_AND_PLAYER: SessionChanges = Object.freeze({ time: true, player: true });

/** User-timing names of the frame loop's spans (DevTools' Performance panel; `npm run bench:viewport`). */
export const FRAME_SPANS = Object.freeze({ frame: 'frame', evaluate: 'frame evaluate', render: 'frame render' });

// The panels' notices as bits, so a notice is one of a few frozen objects (none made per frame).
const BIT = { doc: 1, history: 2, selection: 4, time: 8, player: 16, view: 32 } as const;
const NOTICES: Changes[] = [];
function notice(bits: number): Changes {
  let c = NOTICES[bits];
  if (!c) {
    const out: Changes = {};
    for (const [k, b] of Object.entries(BIT)) if (bits & b) out[k as keyof Changes] = true;
    c = NOTICES[bits] = Object.freeze(out);
  }
  return c;
}
function sessionBits(c: SessionChanges): number {
  return (c.selection ? BIT.selection : 0) | (c.time ? BIT.time : 0) | (c.player ? BIT.player : 0)
    | (c.toolMode || c.showKeyframes || c.wireframe || c.frameTicks || c.cameraBelowGround || c.timeDisplay ? BIT.view : 0);
}

export class Editor<V extends View = View> implements EditorApi {
  readonly store: DocumentStore;
  readonly motion = new SceneMotion();
  readonly session = new Session(() => this.motion.durationSec, loadTimeDisplay());
  readonly view: V;
  private poses = new Float32Array(0);
  /** Scale and colour per object (core/motion/look.ts), evaluated only while some key sets them. */
  private looks = new Float32Array(0);
  private readonly listeners: ((c: Changes) => void)[] = [];
  /** What the panels are yet to hear, as BIT flags: told once, when the session settles. */
  private pendingBits = 0;
  private readonly flushNotice = () => {
    const bits = this.pendingBits;
    this.pendingBits = 0;
    if (bits !== 0) this.emit(notice(bits));
  };
  private gesture: Gesture | undefined;
  private fieldGesture: Gesture | undefined;
  private lastFrameMs = -1;
  /** Set while undo or redo replays a step, so the status line says which. */
  private replaying: string | undefined;
  /** Where the editor reports what it just did (the status bar). */
  say: (text: string) => void = () => undefined;

  /** `createView` builds the view on the editor's session (the viewport in the app, a test view in tests). */
  constructor(doc: SceneDocument, createView: (session: Session) => V) {
    this.view = createView(this.session);
    this.store = new DocumentStore(doc, undefined, (next, previous) => playabilityProblem(next.objects, previous.objects));
    this.store.subscribe((d, prev) => this.session.batch(() => this.onDocument(d, prev)));
    // The end of a drag changes what can be undone without changing the document.
    this.store.subscribeHistory(() => this.tell(BIT.history));
    this.session.subscribe((c) => this.tell(sessionBits(c)));
    this.session.batch(() => {
      this.onDocument(doc, undefined);
      if (doc.objects.length > 0) this.selectObject(0);
    });
    this.view.onEvents({
      pickObject: (i) => this.selectObject(i),
      pickKey: (object, key) => this.pickKey(object, key),
      dragStart: (kind) => {
        this.gesture?.commit();
        this.gesture = this.store.beginGesture(kind === 'move' ? 'Move keyframe' : kind === 'rotate' ? 'Rotate keyframe' : kind === 'roll' ? 'Roll' : 'Tangent length');
      },
      dragMove: (patch) => this.dragKey(patch),
      dragEnd: () => { this.gesture?.commit(); this.gesture = undefined; },
      insertOnPath: (segment, u) => this.insertOnPath(segment, u),
    });
  }

  /**
   * Escape: a drag in progress (in the view, or a gesture) ends, and the document is back as it
   * was before it. Returns whether there was one to cancel.
   */
  cancelDrag(): boolean {
    if (!(this.gesture || this.view.dragging)) return false;
    this.replaying = 'Drag cancelled';
    this.gesture?.cancel();
    this.replaying = undefined;
    this.gesture = undefined;
    this.view.cancelDrag();
    return true;
  }

  // --- state the panels read ---
  get player(): Player { return this.session.player; }
  get doc(): SceneDocument { return this.store.doc; }
  get selectedIndex(): number { return this.session.selectedIndex; }
  get currentKey(): number { return this.session.currentKey; }
  get timeSec(): number { return this.player.timeSec; }
  get durationSec(): number { return this.motion.durationSec; }
  get playState(): PlayState { return this.player.state; }
  get loop(): boolean { return this.player.loop; }
  get showKeyframes(): ShowKeyframes { return this.session.showKeyframes; }
  get toolMode(): ToolMode { return this.session.toolMode; }
  get wireframe(): boolean { return this.session.wireframe; }
  get frameTicks(): boolean { return this.session.frameTicks; }
  get cameraBelowGround(): boolean { return this.session.cameraBelowGround; }
  get canUndo(): boolean { return this.store.canUndo; }
  get canRedo(): boolean { return this.store.canRedo; }
  get timeDisplay(): TimeDisplay { return this.session.timeDisplay; }

  keyTimes(): readonly number[] {
    const i = this.selectedIndex;
    if (i < 0) return [];
    const m = this.motion.motion(i);
    const out: number[] = [];
    for (let k = 0; k < m.keyCount; k++) out.push(keyArrivalSec(m, k));
    return out;
  }

  onChange(listener: (c: Changes) => void): void {
    this.listeners.push(listener);
  }

  private emit(c: Changes): void {
    for (const l of this.listeners) l(c);
  }

  /** A notice for the panels: now, or with the rest when the session's batch ends. */
  private tell(bits: number): void {
    this.pendingBits |= bits;
    this.session.whenSettled(this.flushNotice);
  }

  private get selected(): SceneObject | undefined {
    return this.store.doc.objects[this.selectedIndex];
  }

  // --- objects ---
  addObject(type: PrimitiveType): void {
    const { id, name } = nextObjectId(type, this.doc.objects.map((o) => o.id));
    const t = this.view.orbitTarget;
    const at: Vec3Tuple = [Math.round(t[0]), 0, Math.round(t[2])];
    this.session.batch(() => {
      addObject(this.store, newObject(type, id, name, at));
      this.selectObject(this.doc.objects.length - 1);
    });
  }

  deleteObject(index: number): void {
    const o = this.doc.objects[index];
    // Said, because a key press deleted it: the user sees what went (and that Undo brings it back).
    if (o && deleteObject(this.store, o.id)) this.say(`Deleted ${o.name}`);
  }

  renameObject(index: number, name: string): void {
    const o = this.doc.objects[index];
    if (o) renameObject(this.store, o.id, name);
  }

  selectObject(index: number): void {
    const o = this.doc.objects[index];
    // The key the object last reached at the playhead, so nothing jumps.
    let key = 0;
    if (o) {
      const m = this.motion.motion(index);
      for (let k = 0; k < m.keyCount; k++) if (keyArrivalSec(m, k) <= this.player.timeSec) key = k;
    }
    this.session.select(o?.id, index, key);
  }

  /** Edit ▸ Duplicate: a copy of the selected object beside it, selected; one undo step. */
  duplicate(): void {
    const o = this.selected;
    if (!o) return;
    this.addCopies([o], `Duplicate ${o.name}`);
  }

  /** The selected object as scene text (what Copy puts on the clipboard); undefined without one. */
  copyText(): string | undefined {
    const o = this.selected;
    if (!o) return undefined;
    this.say(`Copied ${o.name}`);
    return clipText(this.doc, [o]);
  }

  /**
   * Adds the objects of pasted scene text (checked like a file) as one undo step. Returns the
   * message when the text is refused; the scene is then unchanged.
   */
  pasteText(text: string): string | undefined {
    const clip = readClip(text);
    if (!clip.ok) return clip.message;
    const n = clip.objects.length;
    if (n === 0) return 'Nothing pasted: the scene on the clipboard has no objects.';
    this.addCopies(clip.objects, n === 1 ? `Paste ${clip.objects[0]?.name ?? ''}` : `Paste ${n} objects`);
    return undefined;
  }

  private addCopies(objects: readonly SceneObject[], label: string): void {
    const copies = placeCopies(this.doc.objects, objects);
    this.session.batch(() => {
      if (insertCopies(this.store, copies, label)) this.selectObject(this.doc.objects.length - 1);
      else if (this.store.refusal) this.say(this.store.refusal);
    });
  }

  // --- keyframes ---
  /** Choosing a key moves the playhead to the moment its object reaches it. */
  selectKey(key: number): void {
    const o = this.selected;
    if (!o) return;
    const k = Math.max(0, Math.min(o.keyframes.length - 1, key));
    this.session.batch(() => {
      this.session.setKey(k);
      this.player.seek(keyArrivalSec(this.motion.motion(this.selectedIndex), k));
      this.refreshPoses();
      this.session.playerChanged();
    });
  }

  addKeyframe(): void {
    const o = this.selected;
    if (!o) return;
    const at = this.currentKey;
    const key = placeNewKey(o, this.motion.motion(this.selectedIndex), at);
    this.session.batch(() => {
      if (insertKeyframe(this.store, o.id, at, key)) this.selectKey(at + 1);
      else if (this.store.refusal) this.say(this.store.refusal); // e.g. the motion would pass 24 h
    });
  }

  deleteKeyframe(): void {
    const o = this.selected;
    if (!o || o.keyframes.length <= 1) return;
    const k = this.currentKey;
    this.session.batch(() => {
      if (!deleteKeyframe(this.store, o.id, k)) return;
      this.selectKey(Math.min(k, o.keyframes.length - 2));
      this.say(`Deleted keyframe ${k + 1} of ${o.name}`);
    });
  }

  /** Returns a message when the value was refused (it would make a segment that never ends). */
  setKeyField(field: FieldName, value: number): string | undefined {
    const o = this.selected;
    const at = this.currentKey;
    const k = o?.keyframes[at];
    if (!o || !k) return undefined;
    if (field.startsWith('rotation') && rotationUnused(o)) return ROTATION_UNUSED;
    return setKeyframe(this.store, o.id, at, keyPatch(k, field, value)) ? undefined : this.store.refusal;
  }

  /** The current key's colour (`#rrggbb`); a message when it was refused. */
  setKeyColor(color: string): string | undefined {
    const o = this.selected;
    const at = this.currentKey;
    if (!o || !o.keyframes[at]) return undefined;
    if (!COLOR_PATTERN.test(color)) return 'Must be a colour #rrggbb';
    return setKeyframe(this.store, o.id, at, { color: color.toLowerCase() }) ? undefined : this.store.refusal;
  }

  previewKeyField(field: FieldName, value: number): void {
    const o = this.selected;
    const key = this.currentKey;
    const k = o?.keyframes[key];
    if (!o || !k) return;
    this.fieldGesture ??= this.store.beginGesture('Edit keyframe');
    const patch = keyPatch(k, field, value);
    this.fieldGesture.update((d) => patchKeyframe(d, o.id, key, patch));
  }

  commitKeyField(): void {
    this.fieldGesture?.commit();
    this.fieldGesture = undefined;
  }

  setSceneSettings(settings: SceneSettings): void {
    setSceneMeta(this.store, settings);
  }

  setTimeDisplay(display: TimeDisplay): void {
    saveTimeDisplay(display);
    // Every time on screen is written anew.
    this.session.batch(() => { this.session.setTimeDisplay(display); this.tell(BIT.time); });
  }

  setInterpolation(patch: Partial<Interpolation>): void {
    const o = this.selected;
    if (o) setInterpolation(this.store, o.id, patch);
  }

  /** Version 2: the selected object's orientation as one undo step; a message when refused. */
  setOrientation(patch: OrientationPatch): string | undefined {
    const o = this.selected;
    return o ? setOrientation(this.store, o.id, patch) : undefined;
  }

  /** One move of a drag in the view: replaces the gesture's previous move (one undo step in all). */
  private dragKey(move: { position?: Vec3Tuple; rotation?: Vec3Tuple; tangent?: number; roll?: number }): void {
    const o = this.selected;
    const g = this.gesture;
    if (!o || !g) return;
    const key = this.currentKey;
    const p = move.position, r = move.rotation;
    const patch: Partial<Keyframe> = {
      ...(p && { position: [round3(p[0]), round3(p[1]), round3(p[2])] }),
      ...(r && { rotation: [round3(r[0]), round3(r[1]), round3(r[2])] }),
      ...(move.tangent !== undefined && { tangent: move.tangent }),
      ...(move.roll !== undefined && { roll: round3(move.roll) }),
    };
    g.update((d) => patchKeyframe(d, o.id, key, patch));
  }

  /** A click on a keyframe marker in the view: its object and that key become current. */
  private pickKey(object: number, key: number): void {
    this.session.batch(() => {
      if (object !== this.selectedIndex) this.selectObject(object);
      this.selectKey(key);
    });
  }

  /** Double-click on the selected path: a new key there, shaped to change the path least. */
  private insertOnPath(segment: number, u: number): void {
    const o = this.selected;
    if (!o || segment < 0 || segment >= o.keyframes.length - 1) return;
    const { keyframes, key } = insertOnPath(o, this.motion.motion(this.selectedIndex), segment, u);
    this.session.batch(() => {
      if (this.store.transact('Insert keyframe', (d) => d.update(o.id, (x) => ({ ...x, keyframes })))) this.selectKey(key);
      else if (this.store.refusal) this.say(this.store.refusal);
    });
  }

  // --- player ---
  play(): void { this.player.play(); this.playerChanged(); }
  playBackward(): void { this.player.playBackward(); this.playerChanged(); }
  pause(): void { this.player.pause(); this.playerChanged(); }
  stop(): void { this.player.stop(); this.playerChanged(); }
  rewind(): void { this.player.rewind(); this.playerChanged(); }
  forward(): void { this.player.forward(); this.playerChanged(); }
  togglePlay(): void { if (this.player.playing) this.pause(); else this.play(); }
  setLoop(on: boolean): void { this.player.loop = on; this.session.playerChanged(); }
  seek(tSec: number): void { this.player.seek(tSec); this.playerChanged(); }

  private playerChanged(): void {
    this.lastFrameMs = -1;
    this.refreshPoses();
    this.session.playerChanged();
  }

  // --- history ---
  undo(): void { this.replay('Undo', this.store.undoLabel, () => this.store.undo()); }
  redo(): void { this.replay('Redo', this.store.redoLabel, () => this.store.redo()); }

  private replay(verb: string, label: string | undefined, run: () => void): void {
    this.replaying = label === undefined ? undefined : `${verb} ${label}`;
    try { run(); } finally { this.replaying = undefined; }
  }

  // --- view ---
  setShowKeyframes(show: ShowKeyframes): void { this.session.setShowKeyframes(show); }
  setToolMode(mode: ToolMode): void { this.session.setToolMode(mode); }
  setWireframe(on: boolean): void { this.session.setWireframe(on); }
  setFrameTicks(on: boolean): void { this.session.setFrameTicks(on); }
  setCameraBelowGround(on: boolean): void { this.session.setCameraBelowGround(on); }
  cameraKey(key: string): void { this.view.cameraKey(key); }
  numpadView(view: NumpadView): void { this.view.numpadView(view); }
  toggleProjection(): void { this.view.toggleProjection(); }
  focusView(): void { this.view.focus(); }
  frameSelected(): void {
    const o = this.selected;
    if (o && this.view.frameObjects([this.selectedIndex])) this.say(`Framed ${o.name}`);
  }
  frameAll(): void {
    if (this.view.frameObjects('all')) this.say('Framed all objects');
  }

  /** Replaces the document (New, Open): not an edit, so the history starts afresh. */
  load(doc: SceneDocument): void {
    this.session.batch(() => {
      this.player.stop();
      this.store.reset(doc);
      // A new document is not an edit of the current key: whatever onDocument did to the playhead
      // (the same object id in both documents), a loaded scene starts stopped at 0.
      this.player.stop();
      this.selectObject(doc.objects.length > 0 ? 0 : -1);
      this.playerChanged();
    });
  }

  /**
   * One animation frame: advance (below), then draw. Each part is a user-timing span
   * (FRAME_SPANS), one entry per name at a time.
   */
  frame(nowMs: number): void {
    const t0 = performance.now();
    this.advance(nowMs);
    const t1 = performance.now();
    this.view.frame();
    const t2 = performance.now();
    span(FRAME_SPANS.render, t1, t2);
    span(FRAME_SPANS.frame, t0, t2);
  }

  /** The frame without drawing: while playing, the playhead moves in real time and every object is posed. */
  advance(nowMs: number): void {
    if (!this.player.playing) return;
    const dt = this.lastFrameMs < 0 ? 0 : Math.min(0.25, (nowMs - this.lastFrameMs) / 1000);
    this.lastFrameMs = nowMs;
    const wasPlaying = this.player.state;
    this.player.tick(dt);
    this.refreshPoses();
    this.session.playerChanged(this.player.state !== wasPlaying ? TIME_AND_PLAYER : TIME_ONLY);
  }

  private refreshPoses(): void {
    const t0 = performance.now();
    this.motion.evaluate(this.player.timeSec, this.poses);
    const looks = this.evaluateLooks();
    span(FRAME_SPANS.evaluate, t0, performance.now());
    this.view.setPoses(this.poses, looks);
  }

  private evaluateLooks(): Float32Array | undefined {
    if (!this.motion.hasLooks) return undefined;
    const need = this.motion.count * LOOK_STRIDE;
    if (this.looks.length < need) this.looks = new Float32Array(need * 2);
    this.motion.evaluateLooks(this.player.timeSec, this.looks);
    return this.looks;
  }

  private onDocument(doc: SceneDocument, previous: SceneDocument | undefined): void {
    const objects = doc.objects;
    const structural = !previous || isStructural(previous.objects, objects);
    const changed: number[] = [];
    if (previous && !structural) for (let i = 0; i < objects.length; i++) if (objects[i] !== previous.objects[i]) changed.push(i);
    this.motion.sync(objects);
    if (this.poses.length < objects.length * POSE_STRIDE) this.poses = new Float32Array(Math.max(64, objects.length * 2) * POSE_STRIDE);
    // Keep the selection on the same object; if it went away, on its neighbour in the list.
    const session = this.session;
    const id = session.selectedId;
    let index = id === undefined ? -1 : objects.findIndex((o) => o.id === id);
    if (index < 0 && id !== undefined && objects.length > 0) index = Math.min(session.selectedIndex, objects.length - 1);
    const o = objects[index];
    // The selected object as it was (at the same place unless objects were added or removed).
    const was = previous && o ? (previous.objects[index]?.id === o.id ? previous.objects[index] : previous.objects.find((x) => x.id === o.id)) : undefined;
    const before = was?.keyframes[session.currentKey];
    const key = o ? Math.min(session.currentKey, o.keyframes.length - 1) : 0;
    // Called inside a session batch (the store's subscriber): the view redraws the selection once,
    // for the new document and the selection on it together.
    session.select(o?.id, index, key);
    this.view.setScene(objects, this.motion, structural, changed);
    this.view.setBackground(doc.background ?? DEFAULTS.background);
    this.view.setFrameRate(doc.fps);
    if (this.player.timeSec > this.motion.durationSec) this.player.seek(this.motion.durationSec);
    // An edit of the current key (typed, dragged, undone) while not playing takes the playhead to
    // the key's new arrival, as choosing the key does: the object stays on the key being edited.
    const keyEdited = !!o && !!previous && before !== undefined && o.keyframes[key] !== before;
    if (keyEdited && !this.player.playing) this.player.seek(keyArrivalSec(this.motion.motion(index), key));
    this.refreshPoses();
    if (previous) {
      this.tell(BIT.doc | BIT.history | BIT.selection | BIT.time | (keyEdited ? BIT.player : 0));
      const label = this.replaying ?? this.store.latestLabel;
      if (label !== undefined) this.say(label);
    }
  }
}

/** One user-timing entry per name: the latest span, not a list that grows every frame. */
function span(name: string, start: number, end: number): void {
  performance.clearMeasures(name);
  performance.measure(name, { start, end });
}

function isStructural(a: readonly SceneObject[], b: readonly SceneObject[]): boolean {
  if (a.length !== b.length) return true;
  for (let i = 0; i < a.length; i++) {
    const x = a[i] as SceneObject, y = b[i] as SceneObject;
    if (x !== y && (x.id !== y.id || x.type !== y.type)) return true;
  }
  return false;
}

/** Follow path and look at set the orientation: the typed rotations are kept in the file but unused. */
export function rotationUnused(o: SceneObject): boolean {
  return o.orientation !== undefined && o.orientation.mode !== 'keys';
}
const ROTATION_UNUSED = 'Rotation is not used while Orientation is follow path or look at (edit Roll instead)';

function keyPatch(k: Keyframe, field: FieldName, v: number): Partial<Keyframe> {
  const p = k.position;
  const r = k.rotation;
  switch (field) {
    case 'positionX': return { position: [v, p[1], p[2]] };
    case 'positionY': return { position: [p[0], v, p[2]] };
    case 'positionZ': return { position: [p[0], p[1], v] };
    case 'rotationX': return { rotation: [v, r[1], r[2]] };
    case 'rotationY': return { rotation: [r[0], v, r[2]] };
    case 'rotationZ': return { rotation: [r[0], r[1], v] };
    case 'speed': return { speed: v };
    case 'tangent': return { tangent: v };
    case 'hold': return { hold: v };
    case 'scale': return { scale: v };
    case 'roll': return { roll: v };
    case 'fov': return { fov: v };
  }
}
