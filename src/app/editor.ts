// The editor: owns the document store (undoable), the session (selection, playhead, view
// settings: not undoable, app/session.ts) and the frame loop, and implements what the panels ask
// for. It reaches the screen only through a View (app/view.ts), so it runs without a DOM or WebGL
// (test-support/test-editor.ts); keys and the file, help and export commands are the app's.
import {
  addObject, deleteKeyframe, deleteObject, insertKeyframe, patchKeyframe, renameObject, setInterpolation, setKeyframe,
  unpinKeyframe,
} from '../core/edit/commands.ts';
import { fitToDurationCommand } from '../core/edit/fit-duration.ts';
import { insertCopies, placeCopies } from '../core/edit/copies.ts';
import { setSceneMeta } from '../core/edit/commands.ts';
import { listSplice, type ListSplice } from '../core/model/list-splice.ts';
import { importModel, type ModelFile } from '../io/models/import-model.ts';
import { readModel, type ModelInfo } from '../io/models/read-model.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import { loadTimeDisplay, saveTimeDisplay, type TimeDisplay } from '../ui/time-format.ts';
import { loadFitImports, saveFitImports } from './fit-imports.ts';
import { keyPatch, type FieldName } from '../core/edit/fields.ts';
import { insertOnPath } from '../core/edit/insert-on-path.ts';
import { retimeKeys, scaleKeyTimes } from '../core/edit/retime.ts';
import { setOrientation, type OrientationPatch } from '../core/edit/orientation-commands.ts';
import { DocumentStore, type Gesture } from '../core/edit/store.ts';
import { COLOR_PATTERN } from '../core/model/check-fields.ts';
import { ObjectIds } from '../core/edit/object-ids.ts';
import { playabilityProblem } from '../core/model/playable.ts';
import type { Ease, Interpolation, Keyframe, ObjectId, PrimitiveType, SceneDocument, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { AHEAD_STEP_SEC_ELSEWHERE, SegmentsAhead } from '../core/motion/ahead.ts';
import type { AheadRequests } from '../core/motion/tables-elsewhere.ts';
import { round3 } from '../core/math/round.ts';
import type { Changes, EditorApi, KeyAt, PlayState, SceneSettings } from '../ui/editor-api.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import type { ExportSize, KeyRef, PathColoring, Selection, SessionChanges, ToolMode } from '../viewport/view-session.ts';
import { placeNewKey } from './key-placement.ts';
import { clipText, readClip } from './clipboard.ts';
import type { Player } from './player.ts';
import { newObject } from './records.ts';
import { Session } from './session.ts';
import type { View } from './view.ts';

/** A drag in time in the dope sheet: its gesture, the document before it and its keys' arrivals then. */
interface TimeDrag {
  readonly gesture: Gesture;
  readonly base: SceneDocument;
  /** Per object index, each key's arrival before the drag. */
  readonly arrivals: Map<number, number[]>;
}

// The frame loop's notices, made once (no allocation per frame).
const TIME_ONLY: SessionChanges = Object.freeze({ time: true });
const TIME_AND_PLAYER: SessionChanges = Object.freeze({ time: true, player: true });

/**
 * User-timing names of the frame loop's spans (DevTools' Performance panel; `npm run bench:viewport`).
 * `played`: a played frame evaluated in slices (Editor.playSliceMs), from its first slice to the frame whole.
 */
export const FRAME_SPANS = Object.freeze({ frame: 'frame', evaluate: 'frame evaluate', render: 'frame render', played: 'frame played' });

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
    | (c.toolMode || c.showKeyframes || c.wireframe || c.frameTicks || c.cameraBelowGround || c.timeDisplay || c.pathColoring ? BIT.view : 0);
}

export class Editor<V extends View = View> implements EditorApi {
  readonly store: DocumentStore;
  readonly motion = new SceneMotion();
  readonly session = new Session(() => this.motion.durationSec, loadTimeDisplay());
  readonly view: V;
  private poses: Float32Array = new Float32Array(0);
  /** Poses at t = 0 handed to load(), for the onDocument of that load only. */
  private startPoses: Float32Array | undefined;
  /** The playhead second every pose in `poses` is for (NaN: not all of them are). */
  private posedAt = NaN;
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
  /** A time drag in the dope sheet (retime or scale): the gesture and the arrivals before it. */
  private timeDrag: TimeDrag | undefined;
  /** The other selected objects' keys a gizmo move carries along, with their positions before it. */
  private groupMove: { object: ObjectId; key: number; from: Vec3Tuple }[] = [];
  private groupFrom: Vec3Tuple | undefined;
  private lastFrameMs = -1;
  /** The segments ahead of the playhead whose arc-length pieces are built (core/motion/ahead.ts). */
  private readonly ahead = new SegmentsAhead();
  /**
   * Where the motion's work ahead is done (those segments' tables, and the pieces the playing
   * objects need next): undefined, here (in the frames' and idle time's slices); the page sets a
   * worker's (app/tables-ahead.ts), so the frames only hand it over.
   */
  aheadRequests: AheadRequests | undefined;
  /** The next free id per type, kept up with each edit (no look through every id per Add). */
  private readonly ids = new ObjectIds();
  /** Set while undo or redo replays a step, so the status line says which. */
  private replaying: string | undefined;
  /** Where the editor reports what it just did (the status bar). */
  say: (text: string) => void = () => undefined;

  /** `createView` builds the view on the editor's session (the viewport in the app, a test view in tests). */
  constructor(doc: SceneDocument, createView: (session: Session) => V) {
    this.view = createView(this.session);
    this.store = new DocumentStore(doc, undefined, (next, previous, splice) => playabilityProblem(next.objects, previous.objects, splice));
    this.store.subscribe((d, prev, splice) => this.session.batch(() => this.onDocument(d, prev, splice)));
    // The end of a drag changes what can be undone without changing the document.
    this.store.subscribeHistory(() => this.tell(BIT.history));
    this.session.subscribe((c) => this.tell(sessionBits(c)));
    this.session.batch(() => {
      this.onDocument(doc, undefined, undefined);
      if (doc.objects.length > 0) this.selectObject(0);
    });
    this.view.onEvents({
      pickObject: (i) => this.selectObject(i),
      pickKey: (object, key) => this.pickKey(object, key),
      dragStart: (kind) => {
        this.gesture?.commit();
        this.gesture = this.store.beginGesture(kind === 'move' ? 'Move keyframe' : kind === 'rotate' ? 'Rotate keyframe' : kind === 'roll' ? 'Roll' : 'Tangent length');
        this.startGroupMove(kind === 'move');
      },
      dragMove: (patch) => this.dragKey(patch),
      dragEnd: () => { this.gesture?.commit(); this.gesture = undefined; },
      insertOnPath: (segment, u) => this.insertOnPath(segment, u),
      boxSelect: (indices) => this.selectObjectsIn(indices, true),
      toggleObject: (i) => this.extendObjectSelection(i, 'toggle'),
    });
  }

  /**
   * Escape: a drag in progress (in the view, or a gesture) ends, and the document is back as it
   * was before it. Returns whether there was one to cancel.
   */
  cancelDrag(): boolean {
    if (this.timeDrag) { this.endTimeDrag(true); return true; }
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

  setModelFields(patch: { scale?: number; pivot?: Vec3Tuple }): string | undefined {
    const o = this.selected;
    if (o?.type !== 'model') return 'only a model has a model scale and pivot';
    const next: SceneObject = { ...o };
    if (patch.scale !== undefined) {
      if (patch.scale === 1) delete (next as { scale?: number }).scale;
      else (next as { scale?: number }).scale = patch.scale;
    }
    if (patch.pivot !== undefined) {
      const zero = patch.pivot.every((v) => v === 0);
      if (zero) delete (next as { pivot?: Vec3Tuple }).pivot;
      else (next as { pivot?: Vec3Tuple }).pivot = patch.pivot;
    }
    this.store.transact(patch.scale !== undefined ? 'Model scale' : 'Pivot', (d) => d.update(o.id, () => next));
    return this.store.refusal;
  }

  /** What each model holds, by content hash: from its import, else read once in the background. */
  private readonly modelInfo = new Map<string, ModelInfo | 'reading'>();
  modelSizesVersion = 0;

  modelSize(index: number): string | undefined {
    const o = this.doc.objects[index];
    const asset = o?.type === 'model' ? this.doc.assets?.find((a) => a.id === o.asset) : undefined;
    if (!asset) return undefined;
    const mb = `${(asset.bytes.byteLength / 2 ** 20).toFixed(asset.bytes.byteLength < 2 ** 20 ? 2 : 1)} MB`;
    const info = this.modelInfo.get(asset.hash);
    if (info === undefined) {
      this.modelInfo.set(asset.hash, 'reading');
      void readModel([{ name: asset.name, bytes: asset.bytes }]).then((r) => {
        if (!r.ok) return;
        this.modelInfo.set(asset.hash, r.info);
        this.modelSizesVersion++;
        this.tell(BIT.doc);
      });
    }
    return typeof info === 'object' ? `${info.triangles.toLocaleString('en')} triangle${info.triangles === 1 ? '' : 's'}, ${mb}` : mb;
  }
  get currentKey(): number { return this.session.currentKey; }
  get selection(): Selection { return this.session.selection; }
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
  get pathColoring(): PathColoring { return this.session.pathColoring; }
  get exportSize(): ExportSize { return this.session.exportSize; }
  /** File ▸ Fit imported models to 2 units: a preference (fit-imports.ts), read when a model is imported. */
  get fitImports(): boolean { return this.fit; }
  private fit = loadFitImports();

  setFitImports(on: boolean): void {
    this.fit = on;
    saveFitImports(on);
  }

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
    const { id, name } = this.ids.nextFor(type);
    const t = this.view.orbitTarget;
    const at: Vec3Tuple = [Math.round(t[0]), 0, Math.round(t[2])];
    this.session.batch(() => {
      addObject(this.store, newObject(type, id, name, at));
      this.selectObject(this.doc.objects.length - 1);
    });
  }

  /**
   * Object ▸ Add camera: a camera where a new object goes, one unit up so that it is not in the
   * ground. It keeps its typed rotations (orientation `keys`, looking down −z) until the user sets
   * another orientation; its key has the default field of view.
   */
  addCamera(): void {
    const { id, name } = this.ids.nextFor('camera');
    const t = this.view.orbitTarget;
    const at: Vec3Tuple = [Math.round(t[0]), Math.max(1, Math.round(t[1])), Math.round(t[2])];
    this.session.batch(() => {
      addObject(this.store, newObject('camera', id, name, at));
      this.selectObject(this.doc.objects.length - 1);
    });
  }

  deleteObject(index: number): void {
    const o = this.doc.objects[index];
    // Said, because a key press deleted it: the user sees what went (and that Undo brings it back).
    if (o && deleteObject(this.store, o.id, index)) this.say(`Deleted ${o.name}`);
  }

  renameObject(index: number, name: string): void {
    const o = this.doc.objects[index];
    if (o) renameObject(this.store, o.id, name, index);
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

  /**
   * File ▸ Import model…, Ctrl+I and a dropped model: `files` (the model first, then any files a
   * .gltf names) become a model object with one key at the view's target, selected; one undo step,
   * which also takes the asset away when the import added it. Resolves to the reasons it was
   * refused (the scene untouched) or to an empty list.
   */
  async importModel(files: readonly ModelFile[], fit = this.fit): Promise<readonly string[]> {
    const t = this.view.orbitTarget;
    const position: Vec3Tuple = [round3(t[0]), round3(t[1]), round3(t[2])];
    const r = await importModel(this.doc, files, { position, fit });
    if (!r.ok) return r.errors;
    this.modelInfo.set(r.asset.hash, r.info);
    // Built on the document as it was when the read began; an edit meanwhile may have taken the id.
    const taken = new Set(this.doc.objects.map((o) => o.id as string));
    let object = r.object;
    for (let n = 2; taken.has(object.id); n++) object = { ...r.object, id: `${r.object.id}-${n}` as SceneObject['id'] };
    const asset = r.asset;
    let done = false;
    this.session.batch(() => {
      done = this.store.transact(`Import ${object.name}`, (d) => {
        const assets = d.doc.assets ?? [];
        if (!assets.some((a) => a.id === asset.id)) d.setMeta((m) => ({ ...m, assets: [...assets, asset] }));
        d.insert(this.doc.objects.length, object);
      });
      if (done) this.selectObject(this.doc.objects.length - 1);
    });
    return done ? [] : [this.store.refusal ?? 'the scene refused the model'];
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
    // A typed value goes to every selected key (the keyframe window showed "—" where they differ).
    if (this.session.selection.keys.length > 1) return this.patchSelectedKeys((x) => keyPatch(x, field, value), 'Edit keyframe');
    return setKeyframe(this.store, o.id, at, keyPatch(k, field, value), this.selectedIndex) ? undefined : this.store.refusal;
  }

  /** The current key's colour (`#rrggbb`); a message when it was refused. */
  setKeyColor(color: string): string | undefined {
    const o = this.selected;
    const at = this.currentKey;
    if (!o || !o.keyframes[at]) return undefined;
    if (!COLOR_PATTERN.test(color)) return 'Must be a colour #rrggbb';
    return setKeyframe(this.store, o.id, at, { color: color.toLowerCase() }, this.selectedIndex) ? undefined : this.store.refusal;
  }

  previewKeyField(field: FieldName, value: number): void {
    const o = this.selected;
    const key = this.currentKey;
    const k = o?.keyframes[key];
    if (!o || !k) return;
    this.fieldGesture ??= this.store.beginGesture('Edit keyframe');
    if (this.session.selection.keys.length > 1) {
      const byObject = this.selectedKeysByObject();
      const objects = this.doc.objects;
      this.fieldGesture.update((d) => {
        for (const [i, keys] of byObject) for (const x of keys) patchKeyframe(d, objects[i]!.id, x, keyPatch(objects[i]!.keyframes[x]!, field, value));
      });
      return;
    }
    const patch = keyPatch(k, field, value), index = this.selectedIndex;
    this.fieldGesture.update((d) => patchKeyframe(d, o.id, key, patch, index));
  }

  commitKeyField(): void {
    this.fieldGesture?.commit();
    this.fieldGesture = undefined;
  }

  /** Escape during a slider or graph drag: the key is back as it was, and no undo step is left. */
  cancelKeyField(): void {
    if (!this.fieldGesture) return;
    this.replaying = 'Drag cancelled';
    this.fieldGesture.cancel();
    this.replaying = undefined;
    this.fieldGesture = undefined;
  }

  /** The current key's ease: the speed profile of the segment that leaves it (one undo step). */
  setKeyEase(ease: Ease): void {
    const o = this.selected;
    const at = this.currentKey;
    if (o?.keyframes[at]) setKeyframe(this.store, o.id, at, { ease }, this.selectedIndex);
  }

  /**
   * Pins the current key to arrive at `tSec` (the first key always starts at 0, so it is not
   * pinned). A message when the pin cannot be met; nothing changes then.
   */
  setKeyArrival(tSec: number): string | undefined {
    const o = this.selected;
    const at = this.currentKey;
    if (!o?.keyframes[at] || at === 0) return undefined;
    return setKeyframe(this.store, o.id, at, { time: tSec }, this.selectedIndex) ? undefined : this.store.refusal;
  }

  /**
   * The pin toggle: on pins the current key where it arrives now (nothing moves until its time is
   * changed); off takes the pin away, and the typed speeds time the motion again.
   */
  setKeyPinned(on: boolean): string | undefined {
    const o = this.selected;
    const at = this.currentKey;
    if (!o?.keyframes[at] || at === 0) return undefined;
    if (!on) return unpinKeyframe(this.store, o.id, at) || !this.store.refusal ? undefined : this.store.refusal;
    if (o.keyframes[at].time !== undefined) return undefined;
    return this.setKeyArrival(keyArrivalSec(this.motion.motion(this.selectedIndex), at));
  }

  /**
   * Edit ▸ Fit to duration…: every speed, or those of the selected objects, scaled by one factor so
   * that the animation lasts `sec` (one undo step). A message when it cannot be done.
   */
  fitToDuration(sec: number, scope: 'all' | 'selected'): string | undefined {
    const ids: ReadonlySet<ObjectId> | undefined = scope === 'all' ? undefined : new Set(this.session.selection.objects);
    if (ids?.size === 0) return 'No object is selected.';
    return fitToDurationCommand(this.store, sec, ids);
  }

  setSceneSettings(settings: SceneSettings): void {
    setSceneMeta(this.store, settings);
  }

  setTimeDisplay(display: TimeDisplay): void {
    saveTimeDisplay(display);
    // Every time on screen is written anew.
    this.session.batch(() => { this.session.setTimeDisplay(display); this.tell(BIT.time); });
  }

  setInterpolation(patch: Partial<Interpolation>): string | undefined {
    const o = this.selected;
    // Refused when it would make the motion unplayable (closing a path whose ends both stand still).
    if (!o || setInterpolation(this.store, o.id, patch) || !this.store.refusal) return undefined;
    this.say(this.store.refusal);
    return this.store.refusal;
  }

  // --- multi-selection ---
  /**
   * Ctrl-click (`toggle`): the object joins the selection or leaves it. Shift-click (`range`):
   * every object from the first selected one to this one, in list order.
   */
  extendObjectSelection(index: number, how: 'toggle' | 'range'): void {
    const o = this.doc.objects[index];
    const sel = this.session.selection;
    if (!o) return;
    if (sel.objects.length === 0) { this.selectObject(index); return; }
    let ids: ObjectId[];
    if (how === 'range') {
      const from = Math.max(0, this.selectedIndex);
      ids = [sel.objects[0]!];
      const step = index >= from ? 1 : -1;
      for (let i = from; i !== index + step; i += step) ids.push(this.doc.objects[i]!.id);
    } else if (sel.objects.includes(o.id)) {
      ids = sel.objects.filter((x) => x !== o.id);
    } else {
      ids = [...sel.objects, o.id];
    }
    const kept = new Set(ids);
    this.selectObjectIds(ids, sel.keys.filter((r) => kept.has(r.object)));
  }

  /** A box in the view: the objects inside it (added to the selection with `add`). */
  selectObjectsIn(indices: readonly number[], add: boolean): void {
    const objects = this.doc.objects;
    // A Set: a box may take 100,000 objects.
    const ids = new Set<ObjectId>(add ? this.session.selection.objects : []);
    for (const i of indices) { const o = objects[i]; if (o) ids.add(o.id); }
    if (ids.size === 0 && !add) { this.session.select(undefined, -1, 0); return; }
    this.selectObjectIds([...ids], add ? this.session.selection.keys : []);
  }

  /** Shift-click on a key in the dope sheet: it joins the selected keys (and becomes current) or leaves them. */
  toggleKey(object: number, key: number): void {
    const o = this.doc.objects[object];
    if (!o || !o.keyframes[key]) return;
    const sel = this.session.selection;
    const isIn = sel.keys.some((r) => r.object === o.id && r.key === key);
    if (isIn && sel.keys.length > 1) {
      const keys = sel.keys.filter((r) => !(r.object === o.id && r.key === key));
      const first = keys[0]!;
      this.selectKeyRefs(keys, first);
      return;
    }
    if (isIn) return;
    const ref: KeyRef = { object: o.id, key };
    const keys = sel.objects.length === 0 ? [ref] : [ref, ...sel.keys];
    this.selectKeyRefs(keys, ref);
  }

  /** A box in the dope sheet: the keys inside it, across objects (added to the selection with `add`). */
  selectKeysIn(keys: readonly KeyAt[], add: boolean): void {
    const objects = this.doc.objects;
    const refs: KeyRef[] = add ? [...this.session.selection.keys] : [];
    for (const k of keys) {
      const o = objects[k.object];
      if (o && o.keyframes[k.key]) refs.push({ object: o.id, key: k.key });
    }
    const first = add ? this.session.selection.keys[0] ?? refs[0] : refs[0];
    if (!first) return;
    this.selectKeyRefs(refs, first);
  }

  /** The selected keys become `refs`; `current` (one of them) is the current key, its object the first. */
  private selectKeyRefs(refs: readonly KeyRef[], current: KeyRef): void {
    const index = this.indexOfId(current.object);
    if (index < 0) return;
    const ids = new Set([current.object]);
    for (const r of refs) ids.add(r.object);
    this.session.batch(() => {
      this.session.selectMany([...ids], refs, index, current.key);
      this.player.seek(keyArrivalSec(this.motion.motion(index), current.key));
      this.refreshPoses();
      this.session.playerChanged();
    });
  }

  /** Objects `ids` selected (the first one first), with those of `keys` that belong to them. */
  private selectObjectIds(ids: readonly ObjectId[], keys: readonly KeyRef[]): void {
    const first = ids[0];
    if (first === undefined) { this.session.select(undefined, -1, 0); return; }
    const index = this.indexOfId(first);
    if (index < 0) return;
    const key = first === this.session.selectedId ? this.currentKey : this.keyAtPlayhead(index);
    this.session.selectMany(ids, keys.filter((r) => r.object !== first || r.key === key), index, key);
  }

  private indexOfId(id: ObjectId): number {
    const objects = this.doc.objects;
    const i = this.selectedIndex;
    if (objects[i]?.id === id) return i;
    return objects.findIndex((o) => o.id === id);
  }

  /** The key object `index` last reached at the playhead. */
  private keyAtPlayhead(index: number): number {
    const m = this.motion.motion(index);
    let key = 0;
    for (let k = 0; k < m.keyCount; k++) if (keyArrivalSec(m, k) <= this.player.timeSec) key = k;
    return key;
  }

  /** The selected keys grouped by object index (document order of the keys kept as selected). */
  private selectedKeysByObject(): Map<number, number[]> {
    const out = new Map<number, number[]>();
    const objects = this.doc.objects;
    const wanted = new Set(this.session.selection.keys.map((r) => r.object));
    const at = new Map<ObjectId, number>();
    if (wanted.size === 1) { const id = [...wanted][0]!; at.set(id, this.indexOfId(id)); }
    else for (let i = 0; i < objects.length && at.size < wanted.size; i++) if (wanted.has(objects[i]!.id)) at.set(objects[i]!.id, i);
    for (const r of this.session.selection.keys) {
      const i = at.get(r.object);
      if (i === undefined || i < 0 || !objects[i]!.keyframes[r.key]) continue;
      const list = out.get(i) ?? [];
      if (!list.includes(r.key)) list.push(r.key);
      out.set(i, list);
    }
    for (const list of out.values()) list.sort((a, b) => a - b);
    return out;
  }

  /**
   * Delete: several selected keys are deleted (each object keeps at least one key: its first of
   * the selected ones stays when all would go); else several selected objects; else the selected
   * object, as before multi-selection. One undo step.
   */
  deleteSelection(): void {
    const sel = this.session.selection;
    if (sel.keys.length > 1) this.deleteSelectedKeys();
    else if (sel.objects.length > 1) this.deleteSelectedObjects();
    else this.deleteObject(this.selectedIndex);
  }

  private deleteSelectedKeys(): void {
    const byObject = this.selectedKeysByObject();
    const objects = this.doc.objects;
    let count = 0;
    const plan: { id: ObjectId; keyframes: Keyframe[] }[] = [];
    for (const [i, keys] of byObject) {
      const o = objects[i]!;
      const drop = new Set(keys.length >= o.keyframes.length ? keys.slice(1) : keys);
      if (drop.size === 0) continue;
      count += drop.size;
      plan.push({ id: o.id, keyframes: o.keyframes.filter((_, k) => !drop.has(k)) });
    }
    if (count === 0) { this.say('Nothing deleted: an object keeps at least one keyframe'); return; }
    const label = count === 1 ? 'Delete keyframe' : `Delete ${count} keyframes`;
    this.session.batch(() => {
      const done = this.store.transact(label, (d) => { for (const p of plan) d.update(p.id, (o) => ({ ...o, keyframes: p.keyframes })); });
      if (!done) { if (this.store.refusal) this.say(this.store.refusal); return; }
      const o = this.selected;
      if (o) this.session.select(o.id, this.selectedIndex, Math.min(this.currentKey, o.keyframes.length - 1));
    });
  }

  private deleteSelectedObjects(): void {
    const ids = this.session.selection.objects;
    const label = `Delete ${ids.length} objects`;
    if (!this.store.transact(label, (d) => { for (const id of ids) d.remove(id); }) && this.store.refusal) this.say(this.store.refusal);
  }

  /** Ease for every selected key (the current key when only it is selected): one undo step. */
  setKeysEase(ease: Ease): string | undefined {
    return this.patchSelectedKeys(() => ({ ease }), 'Set ease');
  }

  /** `patch(key)` written to every selected key as one transaction; a refusal's message. */
  private patchSelectedKeys(patch: (k: Keyframe) => Partial<Keyframe>, label: string): string | undefined {
    const byObject = this.selectedKeysByObject();
    const objects = this.doc.objects;
    const n = [...byObject.values()].reduce((a, l) => a + l.length, 0);
    if (n === 0) return undefined;
    const done = this.store.transact(n === 1 ? label : `${label} of ${n} keyframes`, (d) => {
      for (const [i, keys] of byObject) for (const k of keys) patchKeyframe(d, objects[i]!.id, k, patch(objects[i]!.keyframes[k]!));
    });
    return done ? undefined : this.store.refusal;
  }

  // --- keys in time (the dope sheet's drags) ---
  /**
   * One move of a diamond's drag: key `key` of object `object` pinned to `timeSec` (with `later`,
   * every later key moves with it). Shown at once; endTimeDrag makes it one undo step. A time the
   * pins cannot meet is not stored: its message is returned and said.
   */
  previewKeyTime(object: number, key: number, timeSec: number, later: boolean): string | undefined {
    const o = this.doc.objects[object];
    if (!o) return undefined;
    const drag = this.startTimeDrag(later ? 'Move keyframes in time' : 'Retime keyframe', [object]);
    const arrivals = drag.arrivals.get(object)!;
    const base = this.timeDragBase(object);
    const next = retimeKeys(base, arrivals, key, timeSec, later);
    if (typeof next === 'string') { this.say(next); return next; }
    drag.gesture.update((d) => d.update(o.id, (x) => ({ ...x, keyframes: next })));
    return this.refused();
  }

  /** A drag with S: the selected keys' times scaled by `factor` around the first selected key (pins). */
  previewScaleKeys(factor: number): string | undefined {
    const byObject = this.selectedKeysByObject();
    const drag = this.startTimeDrag('Scale key times', [...byObject.keys()]);
    const problem = this.scaledKeys(byObject, drag.arrivals, factor);
    if (typeof problem === 'string') { this.say(problem); return problem; }
    drag.gesture.update((d) => { for (const p of problem) d.update(p.id, (x) => ({ ...x, keyframes: p.keyframes })); });
    return this.refused();
  }

  /** The drag in time ends: one undo step, or (cancelled: Escape) the document as before it. */
  endTimeDrag(cancelled: boolean): void {
    const drag = this.timeDrag;
    if (!drag) return;
    this.timeDrag = undefined;
    if (cancelled) {
      this.replaying = 'Drag cancelled';
      drag.gesture.cancel();
      this.replaying = undefined;
    } else drag.gesture.commit();
  }

  /** A typed factor: the selected keys' times scaled around the first selected key, one undo step. */
  scaleSelectedKeys(factor: number): string | undefined {
    const byObject = this.selectedKeysByObject();
    const arrivals = new Map<number, number[]>();
    for (const i of byObject.keys()) arrivals.set(i, this.arrivalsOf(i));
    const plan = this.scaledKeys(byObject, arrivals, factor);
    if (typeof plan === 'string') return plan;
    if (plan.length === 0) return 'Select two or more keys to scale in time (Shift-click or a box in the dope sheet)';
    const done = this.store.transact('Scale key times', (d) => { for (const p of plan) d.update(p.id, (x) => ({ ...x, keyframes: p.keyframes })); });
    return done || !this.store.refusal ? undefined : this.store.refusal;
  }

  private scaledKeys(byObject: Map<number, number[]>, arrivals: Map<number, number[]>, factor: number): { id: ObjectId; keyframes: Keyframe[] }[] | string {
    if (!(Number.isFinite(factor) && factor > 0)) return `The time scale must be a number above 0 (got ${formatFactor(factor)})`;
    let anchor = Infinity, n = 0;
    for (const [i, keys] of byObject) for (const k of keys) { anchor = Math.min(anchor, arrivals.get(i)![k]!); n++; }
    if (n < 2) return [];
    const objects = this.timeDragDoc.objects;
    const out: { id: ObjectId; keyframes: Keyframe[] }[] = [];
    for (const [i, keys] of byObject) {
      const o = objects[i]!;
      out.push({ id: o.id, keyframes: scaleKeyTimes(o.keyframes, arrivals.get(i)!, keys, anchor, factor) });
    }
    return out;
  }

  /** The document before the drag in time (its keys are what each move starts from). */
  private get timeDragDoc(): SceneDocument { return this.timeDrag?.base ?? this.doc; }
  private timeDragBase(object: number): readonly Keyframe[] { return this.timeDragDoc.objects[object]!.keyframes; }

  private startTimeDrag(label: string, objects: readonly number[]): TimeDrag {
    if (this.timeDrag) return this.timeDrag;
    const arrivals = new Map<number, number[]>();
    for (const i of objects) arrivals.set(i, this.arrivalsOf(i));
    this.timeDrag = { gesture: this.store.beginGesture(label), arrivals, base: this.doc };
    return this.timeDrag;
  }

  private arrivalsOf(index: number): number[] {
    const m = this.motion.motion(index);
    const out: number[] = [];
    for (let k = 0; k < m.keyCount; k++) out.push(keyArrivalSec(m, k));
    return out;
  }

  private refused(): string | undefined {
    const r = this.store.refusal;
    if (r !== undefined) this.say(r);
    return r;
  }

  /** At the start of a gizmo move: the other selected objects' keys that move along with it. */
  private startGroupMove(move: boolean): void {
    this.groupMove = [];
    this.groupFrom = undefined;
    const sel = this.session.selection;
    const o = this.selected;
    if (!move || !o || sel.objects.length < 2) return;
    this.groupFrom = o.keyframes[this.currentKey]?.position;
    for (const id of sel.objects.slice(1)) {
      const i = this.indexOfId(id);
      const other = this.doc.objects[i];
      if (!other) continue;
      const keys = sel.keys.filter((r) => r.object === id).map((r) => r.key);
      for (const k of keys.length > 0 ? keys : [this.keyAtPlayhead(i)]) {
        const p = other.keyframes[k]?.position;
        if (p) this.groupMove.push({ object: id, key: k, from: p });
      }
    }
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
    const from = this.groupFrom, index = this.selectedIndex;
    g.update((d) => {
      patchKeyframe(d, o.id, key, patch, index);
      // Selected objects move together: each by the same offset as the gizmo's key.
      if (!p || !from) return;
      const dx = p[0] - from[0], dy = p[1] - from[1], dz = p[2] - from[2];
      for (const m of this.groupMove) {
        patchKeyframe(d, m.object, m.key, { position: [round3(m.from[0] + dx), round3(m.from[1] + dy), round3(m.from[2] + dz)] });
      }
    });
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
  setPathColoring(by: PathColoring): void { this.session.setPathColoring(by); }
  setExportSize(width: number, height: number): void { this.session.setExportSize(width, height); }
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

  get lookingThrough(): number { return this.view.lookingThrough; }

  lookThroughCamera(): void {
    if (this.view.lookingThrough >= 0) {
      this.view.lookThrough(-1);
      this.say('Free view');
      return;
    }
    const objects = this.doc.objects;
    const selected = this.selected?.type === 'camera' ? this.selectedIndex : -1;
    const index = selected >= 0 ? selected : objects.findIndex((o) => o.type === 'camera');
    if (index < 0) {
      this.say('No camera to look through: add one with Object ▸ Add camera');
      return;
    }
    this.view.lookThrough(index);
    this.say(`Looking through ${objects[index]!.name}`);
  }

  /**
   * Replaces the document (New, Open): not an edit, so the history starts afresh. `start`: every
   * object's pose at t = 0 before orientation, computed where the motion was prepared (the loading
   * worker), so an open of 100,000 objects does not evaluate them all again in the swap; the
   * editor keeps the buffer (room beyond the objects is room for added ones).
   */
  load(doc: SceneDocument, start?: Float32Array): void {
    this.session.batch(() => {
      this.player.stop();
      // Nothing of the old document is kept selected: onDocument would otherwise look for the old
      // selection's id through the whole new list (100,000 string compares) to select object 0.
      this.session.select(undefined, -1, 0);
      this.startPoses = start;
      try {
        this.store.reset(doc);
      } finally {
        this.startPoses = undefined;
      }
      // A new document is not an edit of the current key: whatever onDocument did to the playhead
      // (the same object id in both documents), a loaded scene starts stopped at 0.
      this.player.stop();
      this.selectObject(doc.objects.length > 0 ? 0 : -1);
      // onDocument posed every object at the playhead already, unless it moved it (evaluating
      // 100,000 objects twice was ~20 ms of an open's swap).
      this.lastFrameMs = -1;
      if (this.posedAt !== this.player.timeSec) this.refreshPoses(false);
      this.session.playerChanged();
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

  /**
   * The frame without drawing: while playing, the playhead moves in real time and every object is
   * posed. Above posesPerTask objects a played frame is evaluated over as many animation frames as
   * it needs, playSliceMs of work in each (playFrameInSlices): the view shows the last whole frame
   * meanwhile, and the playhead moves on when the frame is whole.
   */
  advance(nowMs: number): void {
    if (!this.player.playing) return;
    if (this.playedFrame !== undefined) {
      this.continuePlayedFrame(performance.now() + Editor.playSliceMs);
      return;
    }
    const dt = this.lastFrameMs < 0 ? 0 : Math.min(0.25, (nowMs - this.lastFrameMs) / 1000);
    this.lastFrameMs = nowMs;
    const wasPlaying = this.player.state;
    this.player.tick(dt);
    const changes = this.player.state !== wasPlaying ? TIME_AND_PLAYER : TIME_ONLY;
    // A frame in slices tells the session, and builds ahead, once it is whole.
    if (this.refreshPoses(true, changes)) return;
    if (this.player.playing) this.buildAhead(Editor.aheadMsPerFrame);
    this.session.playerChanged(changes);
  }

  /**
   * Per animation frame while a played frame is evaluated in slices, this long (ms) goes to it
   * (then the rest of the frame's work ahead, buildAhead). A frame of 100,000 objects whose objects
   * enter new segments and pieces took 50–230 ms as one task on the 2-core machine (issue 17: no
   * task over 50 ms while playing); in slices, the page answers input between them.
   */
  static playSliceMs = 12;
  /** The played frame being evaluated in slices: its time, the buffer it fills, the next object. */
  private playedFrame: { t: number; buffer: Float32Array; next: number; holds: number; changes: SessionChanges; startMs: number } | undefined;

  private playFrameInSlices(changes: SessionChanges): void {
    const buffer = this.sliceTarget();
    this.posedAt = NaN; // until the frame is whole, the poses shown are of the frame before
    this.playedFrame = { t: this.player.timeSec, buffer, next: 0, holds: this.motion.beginEvaluate(buffer), changes, startMs: performance.now() };
    this.continuePlayedFrame(performance.now() + Editor.playSliceMs);
  }

  /** Evaluates the played frame on until `deadline`; once every object is posed, the view takes the frame. */
  private continuePlayedFrame(deadline: number): void {
    const job = this.playedFrame!;
    const motion = this.motion, n = motion.count;
    const t0 = performance.now();
    // The clock is read every 512 objects: an object that enters a new segment costs microseconds.
    while (job.next < n) {
      const end = Math.min(n, job.next + 512);
      motion.evaluateRange(job.t, job.buffer, job.next, end, job.holds);
      job.next = end;
      if (performance.now() >= deadline) break;
    }
    if (job.next < n) {
      span(FRAME_SPANS.evaluate, t0, performance.now());
      return;
    }
    motion.evaluateLookAts(job.t, job.buffer);
    this.playedFrame = undefined;
    const looks = this.evaluateLooks();
    const t1 = performance.now();
    span(FRAME_SPANS.evaluate, t0, t1);
    span(FRAME_SPANS.played, job.startMs, t1);
    this.showSliced(job.buffer, job.t, looks);
    this.buildAhead(Math.max(4, deadline - performance.now()));
    this.session.playerChanged(job.changes);
  }

  /**
   * Per played frame, this long (ms) goes to building the arc-length pieces of the segments the
   * playhead enters in the next second (core/motion/ahead.ts). Without it the frame where many
   * objects reach a key built all their next segments at once: 0.2–0.9 s frames at 100,000 objects
   * on the 2-core machine (issue 17's 50 ms). Measured there (e2e/scale): 8 ms fell behind (frames
   * of 0.1–0.2 s again), 20 ms while behind made most frames 50–70 ms; 16 ms did best. What is not
   * built ahead in time is built on entry.
   */
  static aheadMsPerFrame = 16;
  /** With a worker (aheadRequests): the most pieces one call of buildAhead hands over. */
  static piecesSentPerCall = 50_000;

  /**
   * Builds, for up to `ms`, the pieces of the segments the playhead enters within `reachSec`, in the
   * play direction (forward when it stands), nearest first. Returns how many it built. The page
   * also calls it in idle time, with a longer reach.
   */
  buildAhead(ms: number, reachSec = 1): number {
    const deadline = performance.now() + ms;
    const direction = this.player.state === 'playing-backward' ? -1 : 1;
    // The pieces derived ahead (here in idle time, or in the worker) are those of this direction.
    this.motion.setAheadDirection(direction);
    // The worker builds the tables ahead while playing. Standing, it takes only the segments at the
    // playhead (the scan's first step): after an open none of them is built (the open poses t = 0
    // without tables, evaluate.ts), and Play would build them all in its first frames (e2e/scale:
    // 1.1 s to the first whole frame). Further ahead, idle time builds here in its slices as before,
    // so an edit's tasks do not share the cores with a worker building 3 s ahead on a busy machine
    // (e2e/scale: the edits right after play took 75–141 ms beside one, at load 9).
    const requests = this.player.playing ? this.aheadRequests : undefined;
    let until = deadline;
    const more = () => performance.now() < until;
    let built = 0;
    if (requests === undefined && this.aheadRequests !== undefined) {
      built = this.ahead.run(this.motion, this.player.timeSec, direction, Math.min(reachSec, AHEAD_STEP_SEC_ELSEWHERE), more, this.aheadRequests);
    }
    if (requests !== undefined) {
      // The pieces first: the records wait for them since this frame. As many as the time allows
      // (up to the workers' limit): handing one over costs the page about a third of deriving it
      // when it is reached, but thousands at once were a long task of their own (~1 µs each); what
      // is left is handed over by the next call or idle time, or derived by the frame that reaches it.
      this.motion.sendPiecesAhead(requests, Editor.piecesSentPerCall, more);
      // The scan for the tables ahead: a third of the time (it mostly hands them over).
      until = performance.now() + ms / 3;
    }
    return built + this.ahead.run(this.motion, this.player.timeSec, direction, reachSec, more, requests);
  }

  /**
   * Above this many objects, every pose evaluated again while the player stands (a seek, an edit
   * that moves the playhead to its key, a pause) is done in tasks of this many objects, so no
   * task evaluates 100,000 objects at once (60–300 ms on a loaded 2-core machine; the 50 ms of
   * issue 17). Playing, a frame is evaluated in the animation frames' slices instead
   * (playFrameInSlices). Tests lower it.
   */
  static posesPerTask = 10_000;
  /** The evaluation in slices under way: its timer and the buffer it fills. */
  private slicing: { timer: ReturnType<typeof setTimeout> } | undefined;
  private sliceBuffer: Float32Array = new Float32Array(0);

  /**
   * `inSlices`: false for a new document (New, Open), which is shown whole in its first frame.
   * Returns true when it started a played frame in slices (playFrameInSlices), which tells the
   * session `changes` once it is whole.
   */
  private refreshPoses(inSlices = true, changes: SessionChanges = TIME_ONLY): boolean {
    this.stopSlices();
    const n = this.motion.count;
    if (inSlices && n > Editor.posesPerTask) {
      // Playing (a frame, Play pressed, a seek while playing): the frame is done in the animation frames' slices.
      if (this.player.playing) {
        this.playFrameInSlices(changes);
        return true;
      }
      if (!this.motion.hasLooks) {
        this.refreshPosesInSlices(n);
        return false;
      }
    }
    const t0 = performance.now();
    this.motion.evaluate(this.player.timeSec, this.poses);
    this.posedAt = this.player.timeSec;
    const looks = this.evaluateLooks();
    span(FRAME_SPANS.evaluate, t0, performance.now());
    this.view.setPoses(this.poses, looks);
    return false;
  }

  /** The second buffer that evaluations in slices fill, as large as the poses. */
  private sliceTarget(): Float32Array {
    if (this.sliceBuffer.length < this.poses.length) this.sliceBuffer = new Float32Array(this.poses.length);
    return this.sliceBuffer;
  }

  /** A buffer filled in slices, now whole for time t: it becomes the poses, the view takes it. */
  private showSliced(buffer: Float32Array, t: number, looks: Float32Array | undefined): void {
    this.sliceBuffer = this.poses;
    this.poses = buffer;
    this.posedAt = t;
    this.view.setPoses(this.poses, looks);
  }

  /**
   * The selected object is posed at once (the gizmo and the outline follow it); every object is
   * evaluated into a second buffer, posesPerTask per task, and the view takes that buffer whole
   * when it is complete. Until then it shows the poses it had. A new refresh, a frame or an edit
   * starts again from the start (stopSlices).
   */
  private refreshPosesInSlices(n: number): void {
    const t = this.player.timeSec;
    this.posedAt = NaN; // the poses are of two times until the slices are done
    const sel = this.selectedIndex;
    if (sel >= 0 && sel < n) {
      this.motion.evaluateObject(sel, t, this.poses);
      this.view.setPoses(this.poses, undefined, [sel]);
    }
    const buffer = this.sliceTarget();
    let next = 0;
    const step = () => {
      const end = Math.min(n, next + Editor.posesPerTask);
      for (let i = next; i < end; i++) this.motion.evaluateObject(i, t, buffer);
      next = end;
      if (next < n) {
        this.slicing = { timer: setTimeout(step, 0) };
        return;
      }
      this.slicing = undefined;
      this.showSliced(buffer, t, undefined);
    };
    this.slicing = { timer: setTimeout(step, 0) };
  }

  private stopSlices(): void {
    this.playedFrame = undefined;
    if (!this.slicing) return;
    clearTimeout(this.slicing.timer);
    this.slicing = undefined;
  }

  /** Whether every pose is evaluated for the playhead (no evaluation in slices under way). */
  get posesSettled(): boolean {
    return this.slicing === undefined && this.playedFrame === undefined;
  }

  /**
   * After an edit at a playhead that stands still, only the changed objects get new poses: the
   * others' poses move with them (one memmove) instead of every object being evaluated again (a
   * few milliseconds at 100,000 objects, for an edit of one). Returns false when every pose must
   * be evaluated: the playhead moved, many objects changed, or keys set scale or colour.
   */
  private refreshChangedPoses(before: readonly SceneObject[], splice: ListSplice, structural: boolean, changed: readonly number[], poseCount: number): boolean {
    if (this.posedAt !== this.player.timeSec || this.player.playing || this.motion.hasLooks || poseCount !== before.length) return false;
    const t = this.player.timeSec, poses = this.poses;
    const t0 = performance.now();
    let posed: readonly number[] = changed;
    if (structural) {
      const { head, removed, inserted } = splice;
      if (inserted > 64) return false;
      poses.copyWithin((head + inserted) * POSE_STRIDE, (head + removed) * POSE_STRIDE, before.length * POSE_STRIDE);
      posed = Array.from({ length: inserted }, (_, j) => head + j);
    } else if (changed.length > 64) return false;
    for (const i of posed) this.motion.evaluateObject(i, t, poses);
    span(FRAME_SPANS.evaluate, t0, performance.now());
    this.view.setPoses(poses, undefined, posed);
    return true;
  }

  /** The poses at t = 0 from load(): only the oriented objects (path, look-at) are evaluated here. */
  private takeStartPoses(): void {
    const t0 = performance.now();
    const motion = this.motion, poses = this.poses;
    for (let i = 0; i < motion.count; i++) if (motion.isOriented(i)) motion.evaluateObject(i, 0, poses);
    this.posedAt = 0;
    const looks = this.evaluateLooks();
    span(FRAME_SPANS.evaluate, t0, performance.now());
    this.view.setPoses(poses, looks);
  }

  private evaluateLooks(): Float32Array | undefined {
    if (!this.motion.hasLooks) return undefined;
    const need = this.motion.count * LOOK_STRIDE;
    if (this.looks.length < need) this.looks = new Float32Array(need * 2);
    this.motion.evaluateLooks(this.player.timeSec, this.looks);
    return this.looks;
  }

  /** After an edit: the multi-selection without the objects and keys that are gone. */
  private keepSelection(objects: readonly SceneObject[], index: number, key: number): void {
    const sel = this.session.selection;
    const byId = new Map<ObjectId, SceneObject>();
    const wanted = new Set(sel.objects);
    for (let i = 0; i < objects.length && byId.size < wanted.size; i++) if (wanted.has(objects[i]!.id)) byId.set(objects[i]!.id, objects[i]!);
    const ids = sel.objects.filter((x) => byId.has(x));
    const keys = sel.keys.filter((r) => (byId.get(r.object)?.keyframes.length ?? 0) > r.key);
    this.session.selectMany(ids, keys, index, key);
  }

  private onDocument(doc: SceneDocument, previous: SceneDocument | undefined, known?: ListSplice): void {
    this.stopSlices(); // an evaluation in slices is of the document before
    const objects = doc.objects;
    // Where the lists differ, from the store's changes (or found once by pointer comparisons), and
    // handed to everything that follows.
    const splice = previous ? known ?? listSplice(previous.objects, objects) : undefined;
    const structural = !previous || !splice || isStructural(previous.objects, objects, splice);
    const changed: number[] = [];
    if (previous && splice && !structural) {
      for (let i = splice.head; i < splice.head + splice.inserted; i++) if (objects[i] !== previous.objects[i]) changed.push(i);
    }
    const poseCount = this.motion.count;
    this.ids.follow(previous?.objects ?? [], objects, splice);
    this.motion.sync(objects, splice);
    // An edit (the store's splice, `known`): the objects it changed are prepared afresh, without
    // pieces, so those of their segments ahead are built again (the others keep theirs). A new
    // document (a reset: no splice) comes with motions of its own (an open takes the loader's).
    if (previous && known) this.ahead.spliced(this.motion, known.head, known.removed, known.inserted);
    else this.ahead.forget();
    const start = this.startPoses !== undefined && this.startPoses.length >= objects.length * POSE_STRIDE && this.player.timeSec === 0 ? this.startPoses : undefined;
    if (start) this.poses = start;
    else if (this.poses.length < objects.length * POSE_STRIDE) {
      const grown = new Float32Array(Math.max(64, objects.length * 2) * POSE_STRIDE);
      grown.set(this.poses.subarray(0, poseCount * POSE_STRIDE));
      this.poses = grown;
    }
    if (this.slicing && splice && structural && poseCount === (previous?.objects.length ?? -1)) {
      // Slices under way: the poses shown move with their objects until the new ones are complete.
      const { head, removed, inserted } = splice;
      this.poses.copyWithin((head + inserted) * POSE_STRIDE, (head + removed) * POSE_STRIDE, poseCount * POSE_STRIDE);
    }
    // Keep the selection on the same object; if it went away, on its neighbour in the list.
    const session = this.session;
    const id = session.selectedId;
    let index = id === undefined ? -1 : likelyIndex(objects, id, session.selectedIndex, splice);
    if (index < 0 && id !== undefined && objects.length > 0) index = Math.min(session.selectedIndex, objects.length - 1);
    const o = objects[index];
    // The selected object as it was (at the same place unless objects were added or removed).
    const was = previous && o ? recordBefore(previous.objects, o.id, index, splice) : undefined;
    const before = was?.keyframes[session.currentKey];
    const key = o ? Math.min(session.currentKey, o.keyframes.length - 1) : 0;
    // Called inside a session batch (the store's subscriber): the view redraws the selection once,
    // for the new document and the selection on it together.
    if (session.many && o && o.id === id) this.keepSelection(objects, index, key);
    else session.select(o?.id, index, key);
    this.view.setAssets?.(doc.assets ?? []);
    this.view.setScene(objects, this.motion, structural, changed, splice);
    this.view.setBackground(doc.background ?? DEFAULTS.background);
    this.view.setFrameRate(doc.fps);
    if (this.player.timeSec > this.motion.durationSec) this.player.seek(this.motion.durationSec);
    // An edit of the current key (typed, dragged, undone) while not playing takes the playhead to
    // the key's new arrival, as choosing the key does: the object stays on the key being edited.
    const keyEdited = !!o && !!previous && before !== undefined && o.keyframes[key] !== before;
    if (keyEdited && !this.player.playing) this.player.seek(keyArrivalSec(this.motion.motion(index), key));
    if (start) this.takeStartPoses();
    else if (!previous || !splice) this.refreshPoses(false);
    else if (!this.refreshChangedPoses(previous.objects, splice, structural, changed, poseCount)) this.refreshPoses();
    if (previous) {
      this.tell(BIT.doc | BIT.history | BIT.selection | BIT.time | (keyEdited ? BIT.player : 0));
      const label = this.replaying ?? this.store.latestLabel;
      if (label !== undefined) this.say(label);
    }
  }
}

function formatFactor(f: number): string {
  return Number.isNaN(f) ? 'not a number' : String(f);
}

/** One user-timing entry per name: the latest span, not a list that grows every frame. */
function span(name: string, start: number, end: number): void {
  performance.clearMeasures(name);
  performance.measure(name, { start, end });
}

/** Whether objects were added, removed or retyped; only the run where the lists differ can say. */
function isStructural(a: readonly SceneObject[], b: readonly SceneObject[], splice: ListSplice): boolean {
  if (a.length !== b.length) return true;
  for (let i = splice.head; i < splice.head + splice.inserted; i++) {
    const x = a[i] as SceneObject, y = b[i] as SceneObject;
    if (x !== y && (x.id !== y.id || x.type !== y.type)) return true;
  }
  return false;
}

/**
 * Where object `id` is now: at `was` (its place before) or moved by the splice, checked first, so
 * an edit at 100,000 objects does not search the list; else the list is searched (-1: gone).
 */
function likelyIndex(objects: readonly SceneObject[], id: string, was: number, splice: ListSplice | undefined): number {
  if (objects[was]?.id === id) return was;
  if (splice && was >= splice.head + splice.removed) {
    const moved = was + splice.inserted - splice.removed;
    if (objects[moved]?.id === id) return moved;
  }
  if (splice && was >= splice.head && was < splice.head + splice.removed) {
    // It was in the run that changed: it is in the new run or gone (ids are unique).
    for (let i = splice.head; i < splice.head + splice.inserted; i++) if (objects[i]!.id === id) return i;
    return -1;
  }
  return objects.findIndex((o) => o.id === id);
}

/**
 * Object `id`'s record in the list before the edit, from its place `at` now: outside the run it
 * was at the place the splice maps it to; inside, it is looked for in the old run only (ids are
 * unique, so it cannot be elsewhere). Undefined for an object the edit added.
 */
function recordBefore(before: readonly SceneObject[], id: string, at: number, splice: ListSplice | undefined): SceneObject | undefined {
  if (!splice) return before.find((x) => x.id === id);
  const { head, removed, inserted } = splice;
  if (at < head) return before[at];
  if (at >= head + inserted) return before[at - inserted + removed];
  for (let i = head; i < head + removed; i++) if (before[i]!.id === id) return before[i];
  return undefined;
}

/** Follow path and look at set the orientation: the typed rotations are kept in the file but unused. */
export function rotationUnused(o: SceneObject): boolean {
  return o.orientation !== undefined && o.orientation.mode !== 'keys';
}
const ROTATION_UNUSED = 'Rotation is not used while Orientation is follow path or look at (edit Roll instead)';

