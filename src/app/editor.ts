// The editor: owns the document store (undoable), the session (selection, playhead, view
// settings: not undoable) and the frame loop, and implements what the panels ask for.
import {
  addObject, deleteKeyframe, deleteObject, insertKeyframe, patchKeyframe, renameObject, setInterpolation, setKeyframe,
} from '../core/edit/commands.ts';
import { insertCopies, placeCopies } from '../core/edit/copies.ts';
import { setSceneMeta } from '../core/edit/commands.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import { showSceneSettings as showSceneSettingsDialog } from '../ui/scene-settings-dialog.ts';
import { loadTimeDisplay, saveTimeDisplay, type TimeDisplay } from '../ui/time-format.ts';
import type { FieldName } from '../core/edit/fields.ts';
import { insertOnPath } from '../core/edit/insert-on-path.ts';
import { DocumentStore, type Gesture } from '../core/edit/store.ts';
import { COLOR_PATTERN } from '../core/model/check-fields.ts';
import { nextObjectId } from '../core/model/factory.ts';
import { playabilityProblem } from '../core/model/playable.ts';
import type { Interpolation, Keyframe, ObjectId, PrimitiveType, SceneDocument, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { round3 } from '../core/math/round.ts';
import type { Changes, EditorApi, PlayState, SceneSettings } from '../ui/editor-api.ts';
import type { ExportKind } from '../io/export-files.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import type { ToolMode, Viewport } from '../viewport/viewport.ts';
import { placeNewKey } from './key-placement.ts';
import { clipText, readClip } from './clipboard.ts';
import { Player } from './player.ts';
import { newObject } from './records.ts';

/** What the app shell does for the editor: the file and help commands of EditorApi (save takes a flag). */
export type EditorHooks = Pick<EditorApi,
  'newScene' | 'open' | 'exportJson' | 'exportFile' | 'showManual' | 'showShortcuts' | 'showAbout' | 'startRename' | 'copy' | 'paste'>
  & { save(saveAs: boolean): void };

// The frame loop's change notices, made once (no allocation per frame).
const TIME_ONLY: Changes = Object.freeze({ time: true });
const TIME_AND_PLAYER: Changes = Object.freeze({ time: true, player: true });

export class Editor implements EditorApi {
  readonly store: DocumentStore;
  readonly motion = new SceneMotion();
  readonly player = new Player(() => this.motion.durationSec);
  private poses = new Float32Array(0);
  /** Scale and colour per object (core/motion/look.ts), evaluated only while some key sets them. */
  private looks = new Float32Array(0);
  private selectedId: ObjectId | undefined;
  private selIndex = -1;
  private key = 0;
  private show: ShowKeyframes = 'active';
  private mode: ToolMode = 'translate';
  private wire = false;
  private display: TimeDisplay = loadTimeDisplay();
  private readonly listeners: ((c: Changes) => void)[] = [];
  private gesture: Gesture | undefined;
  private fieldGesture: Gesture | undefined;
  private lastFrameMs = -1;
  private ticks = false;
  private belowGround = false;
  /** Set while undo or redo replays a step, so the status line says which. */
  private replaying: string | undefined;
  hooks: EditorHooks | undefined;
  /** Where the editor reports what it just did (the status bar). */
  say: (text: string) => void = () => undefined;

  constructor(doc: SceneDocument, readonly viewport: Viewport) {
    this.store = new DocumentStore(doc, undefined, (next, previous) => playabilityProblem(next.objects, previous.objects));
    this.store.subscribe((d, prev) => this.onDocument(d, prev));
    // The end of a drag changes what can be undone without changing the document.
    this.store.subscribeHistory(() => this.emit({ history: true }));
    this.onDocument(doc, undefined);
    if (doc.objects.length > 0) this.selectObject(0);
    viewport.onEvents({
      pickObject: (i) => this.selectObject(i),
      pickKey: (object, key) => this.pickKey(object, key),
      dragStart: (kind) => {
        this.gesture?.commit();
        this.gesture = this.store.beginGesture(kind === 'move' ? 'Move keyframe' : kind === 'rotate' ? 'Rotate keyframe' : 'Tangent length');
      },
      dragMove: (patch) => this.dragKey(patch),
      dragEnd: () => { this.gesture?.commit(); this.gesture = undefined; },
      insertOnPath: (segment, u) => this.insertOnPath(segment, u),
    });
    window.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape' || !(this.gesture || viewport.dragging)) return;
      e.preventDefault();
      this.replaying = 'Drag cancelled';
      this.gesture?.cancel();
      this.replaying = undefined;
      this.gesture = undefined;
      viewport.cancelDrag();
    });
  }

  // --- state the panels read ---
  get doc(): SceneDocument { return this.store.doc; }
  get selectedIndex(): number { return this.selIndex; }
  get currentKey(): number { return this.key; }
  get timeSec(): number { return this.player.timeSec; }
  get durationSec(): number { return this.motion.durationSec; }
  get playState(): PlayState { return this.player.state; }
  get loop(): boolean { return this.player.loop; }
  get showKeyframes(): ShowKeyframes { return this.show; }
  get toolMode(): ToolMode { return this.mode; }
  get wireframe(): boolean { return this.wire; }
  get frameTicks(): boolean { return this.ticks; }
  get cameraBelowGround(): boolean { return this.belowGround; }
  get canUndo(): boolean { return this.store.canUndo; }
  get canRedo(): boolean { return this.store.canRedo; }
  get timeDisplay(): TimeDisplay { return this.display; }

  keyTimes(): readonly number[] {
    if (this.selIndex < 0) return [];
    const m = this.motion.motion(this.selIndex);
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

  private get selected(): SceneObject | undefined {
    return this.store.doc.objects[this.selIndex];
  }

  // --- objects ---
  addObject(type: PrimitiveType): void {
    const { id, name } = nextObjectId(type, this.doc.objects.map((o) => o.id));
    const t = this.viewport.controls.target;
    const at: Vec3Tuple = [Math.round(t.x), 0, Math.round(t.z)];
    addObject(this.store, newObject(type, id, name, at));
    this.selectObject(this.doc.objects.length - 1);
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
    this.selectedId = o?.id;
    this.selIndex = o ? index : -1;
    // The key the object last reached at the playhead, so nothing jumps.
    this.key = 0;
    if (o) {
      const m = this.motion.motion(index);
      for (let k = 0; k < m.keyCount; k++) if (keyArrivalSec(m, k) <= this.player.timeSec) this.key = k;
    }
    this.viewport.setSelection(this.doc.objects, this.selIndex, this.key);
    this.emit({ selection: true });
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
    if (insertCopies(this.store, copies, label)) this.selectObject(this.doc.objects.length - 1);
    else if (this.store.refusal) this.say(this.store.refusal);
  }

  // --- keyframes ---
  /** Choosing a key moves the playhead to the moment its object reaches it. */
  selectKey(key: number): void {
    const o = this.selected;
    if (!o) return;
    this.key = Math.max(0, Math.min(o.keyframes.length - 1, key));
    this.player.seek(keyArrivalSec(this.motion.motion(this.selIndex), this.key));
    this.refreshPoses();
    this.viewport.setSelection(this.doc.objects, this.selIndex, this.key);
    this.emit({ selection: true, time: true, player: true });
  }

  addKeyframe(): void {
    const o = this.selected;
    if (!o) return;
    const key = placeNewKey(o, this.motion.motion(this.selIndex), this.key);
    if (insertKeyframe(this.store, o.id, this.key, key)) this.selectKey(this.key + 1);
    else if (this.store.refusal) this.say(this.store.refusal); // e.g. the motion would pass 24 h
  }

  deleteKeyframe(): void {
    const o = this.selected;
    if (!o || o.keyframes.length <= 1) return;
    const k = this.key;
    if (!deleteKeyframe(this.store, o.id, k)) return;
    this.selectKey(Math.min(k, o.keyframes.length - 2));
    this.say(`Deleted keyframe ${k + 1} of ${o.name}`);
  }

  /** Returns a message when the value was refused (it would make a segment that never ends). */
  setKeyField(field: FieldName, value: number): string | undefined {
    const o = this.selected;
    const k = o?.keyframes[this.key];
    if (!o || !k) return undefined;
    return setKeyframe(this.store, o.id, this.key, keyPatch(k, field, value)) ? undefined : this.store.refusal;
  }

  /** The current key's colour (`#rrggbb`); a message when it was refused. */
  setKeyColor(color: string): string | undefined {
    const o = this.selected;
    if (!o || !o.keyframes[this.key]) return undefined;
    if (!COLOR_PATTERN.test(color)) return 'Must be a colour #rrggbb';
    return setKeyframe(this.store, o.id, this.key, { color: color.toLowerCase() }) ? undefined : this.store.refusal;
  }

  previewKeyField(field: FieldName, value: number): void {
    const o = this.selected;
    const k = o?.keyframes[this.key];
    if (!o || !k) return;
    this.fieldGesture ??= this.store.beginGesture('Edit keyframe');
    const key = this.key;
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
    this.display = display;
    saveTimeDisplay(display);
    this.emit({ view: true, time: true });
  }

  setInterpolation(patch: Partial<Interpolation>): void {
    const o = this.selected;
    if (o) setInterpolation(this.store, o.id, patch);
  }

  /** One move of a drag in the view: replaces the gesture's previous move (one undo step in all). */
  private dragKey(move: { position?: Vec3Tuple; rotation?: Vec3Tuple; tangent?: number }): void {
    const o = this.selected;
    const g = this.gesture;
    if (!o || !g) return;
    const key = this.key;
    const p = move.position, r = move.rotation;
    const patch: Partial<Keyframe> = {
      ...(p && { position: [round3(p[0]), round3(p[1]), round3(p[2])] }),
      ...(r && { rotation: [round3(r[0]), round3(r[1]), round3(r[2])] }),
      ...(move.tangent !== undefined && { tangent: move.tangent }),
    };
    g.update((d) => patchKeyframe(d, o.id, key, patch));
  }

  /** A click on a keyframe marker in the view: its object and that key become current. */
  private pickKey(object: number, key: number): void {
    if (object !== this.selIndex) this.selectObject(object);
    this.selectKey(key);
  }

  /** Double-click on the selected path: a new key there, shaped to change the path least. */
  private insertOnPath(segment: number, u: number): void {
    const o = this.selected;
    if (!o || segment < 0 || segment >= o.keyframes.length - 1) return;
    const { keyframes, key } = insertOnPath(o, this.motion.motion(this.selIndex), segment, u);
    if (this.store.transact('Insert keyframe', (d) => d.update(o.id, (x) => ({ ...x, keyframes })))) this.selectKey(key);
    else if (this.store.refusal) this.say(this.store.refusal);
  }

  // --- player ---
  play(): void { this.player.play(); this.playerChanged(); }
  playBackward(): void { this.player.playBackward(); this.playerChanged(); }
  pause(): void { this.player.pause(); this.playerChanged(); }
  stop(): void { this.player.stop(); this.playerChanged(); }
  rewind(): void { this.player.rewind(); this.playerChanged(); }
  forward(): void { this.player.forward(); this.playerChanged(); }
  togglePlay(): void { if (this.player.playing) this.pause(); else this.play(); }
  setLoop(on: boolean): void { this.player.loop = on; this.emit({ player: true }); }
  seek(tSec: number): void { this.player.seek(tSec); this.playerChanged(); }

  private playerChanged(): void {
    this.lastFrameMs = -1;
    this.viewport.setGizmoEnabled(!this.player.playing);
    this.refreshPoses();
    this.emit({ player: true, time: true });
  }

  // --- history ---
  undo(): void { this.replay('Undo', this.store.undoLabel, () => this.store.undo()); }
  redo(): void { this.replay('Redo', this.store.redoLabel, () => this.store.redo()); }

  private replay(verb: string, label: string | undefined, run: () => void): void {
    this.replaying = label === undefined ? undefined : `${verb} ${label}`;
    try { run(); } finally { this.replaying = undefined; }
  }

  // --- view ---
  setShowKeyframes(show: ShowKeyframes): void { this.show = show; this.viewport.setShowKeyframes(show); this.emit({ view: true }); }
  setToolMode(mode: ToolMode): void { this.mode = mode; this.viewport.setToolMode(mode); this.emit({ view: true }); }
  setWireframe(on: boolean): void { this.wire = on; this.viewport.setWireframe(on); this.emit({ view: true }); }
  cameraKey(key: string): void { this.viewport.cameraKey(key); }
  numpadView(view: NumpadView): void { this.viewport.numpadView(view); }
  toggleProjection(): void { this.viewport.toggleProjection(); }
  focusView(): void { this.viewport.element.focus(); }
  frameSelected(): void {
    const o = this.selected;
    if (o && this.viewport.frameObjects([this.selIndex])) this.say(`Framed ${o.name}`);
  }
  frameAll(): void {
    if (this.viewport.frameObjects('all')) this.say('Framed all objects');
  }
  setFrameTicks(on: boolean): void {
    this.ticks = on;
    this.viewport.setFrameTicks(on ? this.doc.fps : 0);
    this.emit({ view: true });
  }
  setCameraBelowGround(on: boolean): void {
    this.belowGround = on;
    this.viewport.setCameraBelowGround(on);
    this.emit({ view: true });
  }

  // --- files and help (the app provides them) ---
  newScene(): void { this.hooks?.newScene(); }
  open(): void { this.hooks?.open(); }
  save(): void { this.hooks?.save(false); }
  saveAs(): void { this.hooks?.save(true); }
  exportJson(): void { this.hooks?.exportJson(); }
  exportFile(kind: ExportKind): void { this.hooks?.exportFile(kind); }
  showManual(): void { this.hooks?.showManual(); }
  showShortcuts(): void { this.hooks?.showShortcuts(); }
  showAbout(): void { this.hooks?.showAbout(); }
  startRename(): void { this.hooks?.startRename(); }
  copy(): void { this.hooks?.copy(); }
  paste(): void { this.hooks?.paste(); }
  showSceneSettings(): void { showSceneSettingsDialog(this); }

  /** Replaces the document (New, Open): not an edit, so the history starts afresh. */
  load(doc: SceneDocument): void {
    this.player.stop();
    this.store.reset(doc);
    // A new document is not an edit of the current key: whatever onDocument did to the playhead
    // (the same object id in both documents), a loaded scene starts stopped at 0.
    this.player.stop();
    this.selectObject(doc.objects.length > 0 ? 0 : -1);
    this.playerChanged();
  }

  /** One animation frame: advance the playhead in real time, pose every object, render. */
  frame(nowMs: number): void {
    if (this.player.playing) {
      const dt = this.lastFrameMs < 0 ? 0 : Math.min(0.25, (nowMs - this.lastFrameMs) / 1000);
      this.lastFrameMs = nowMs;
      const wasPlaying = this.player.state;
      this.player.tick(dt);
      this.motion.evaluate(this.player.timeSec, this.poses);
      this.viewport.setPoses(this.poses, this.evaluateLooks());
      const ended = this.player.state !== wasPlaying;
      if (ended) this.viewport.setGizmoEnabled(true);
      this.emit(ended ? TIME_AND_PLAYER : TIME_ONLY);
    }
    this.viewport.frame();
  }

  private refreshPoses(): void {
    this.motion.evaluate(this.player.timeSec, this.poses);
    this.viewport.setPoses(this.poses, this.evaluateLooks());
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
    let index = this.selectedId === undefined ? -1 : objects.findIndex((o) => o.id === this.selectedId);
    if (index < 0 && this.selectedId !== undefined && objects.length > 0) index = Math.min(this.selIndex, objects.length - 1);
    const o = objects[index];
    // The selected object as it was (at the same place unless objects were added or removed).
    const was = previous && o ? (previous.objects[index]?.id === o.id ? previous.objects[index] : previous.objects.find((x) => x.id === o.id)) : undefined;
    const before = was?.keyframes[this.key];
    this.selIndex = o ? index : -1;
    this.selectedId = o?.id;
    this.key = o ? Math.min(this.key, o.keyframes.length - 1) : 0;
    if (this.ticks && doc.fps !== previous?.fps) this.viewport.setFrameTicks(doc.fps);
    this.viewport.setScene(objects, this.motion, structural, changed);
    this.viewport.setBackground(doc.background ?? DEFAULTS.background);
    this.viewport.setSelection(objects, this.selIndex, this.key);
    if (this.player.timeSec > this.motion.durationSec) this.player.seek(this.motion.durationSec);
    // An edit of the current key (typed, dragged, undone) while not playing takes the playhead to
    // the key's new arrival, as choosing the key does: the object stays on the key being edited.
    const keyEdited = !!o && !!previous && before !== undefined && o.keyframes[this.key] !== before;
    if (keyEdited && !this.player.playing) this.player.seek(keyArrivalSec(this.motion.motion(this.selIndex), this.key));
    this.refreshPoses();
    if (previous) {
      this.emit({ doc: true, history: true, selection: true, time: true, player: keyEdited });
      const label = this.replaying ?? this.store.latestLabel;
      if (label !== undefined) this.say(label);
    }
  }
}

function isStructural(a: readonly SceneObject[], b: readonly SceneObject[]): boolean {
  if (a.length !== b.length) return true;
  for (let i = 0; i < a.length; i++) {
    const x = a[i] as SceneObject, y = b[i] as SceneObject;
    if (x !== y && (x.id !== y.id || x.type !== y.type)) return true;
  }
  return false;
}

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
  }
}
