// The editor without a screen (in the manner of tldraw's TestEditor): the real Editor, on a
// TestView that draws nothing, driven in a fluent style —
//   new TestEditor().addCube().addKey().setField('speed', 4).undo()
// Each action returns the TestEditor; what it did is read from the getters (the document, the
// session, what the status line was told, the panels' notices, the view's calls).
import type { FieldName } from '../src/core/edit/fields.ts';
import type { OrientationPatch } from '../src/core/edit/orientation-commands.ts';
import { createScene } from '../src/core/model/factory.ts';
import type { Ease, Interpolation, Keyframe, PrimitiveType, SceneDocument, SceneObject, Vec3Tuple } from '../src/core/model/types.ts';
import type { SceneMotion } from '../src/core/motion/scene-motion.ts';
import { Editor } from '../src/app/editor.ts';
import type { Session } from '../src/app/session.ts';
import type { View } from '../src/app/view.ts';
import type { Changes, KeyAt, PlayState, SceneSettings } from '../src/ui/editor-api.ts';
import { keyArrivalSec } from '../src/core/motion/query.ts';
import type { TimeDisplay } from '../src/ui/time-format.ts';
import type { NumpadView } from '../src/viewport/numpad-views.ts';
import type { SampledPaths, ShowKeyframes } from '../src/viewport/overlays.ts';
import type { DragKind, ViewEvents } from '../src/viewport/view-gestures.ts';
import type { PathColoring, SessionChanges, ToolMode } from '../src/viewport/view-session.ts';

/**
 * A View that keeps what it was told instead of drawing it. It redraws "the selection" the way the
 * viewport does — once when the session settles after a scene or selection change — and counts
 * those redraws (the viewport's key-marker rebuilds).
 */
export class TestView implements View {
  events: ViewEvents | undefined;
  objects: readonly SceneObject[] = [];
  background = '';
  fps = 0;
  poses: Float32Array = new Float32Array(0);
  looks: Float32Array | undefined;
  /** Calls of setScene, frame and the camera commands, in order (setPoses is left out: it is per frame). */
  readonly calls: string[] = [];
  /** Redraws of the selection (outline, selected path, key markers, gizmo). */
  selectionRedraws = 0;
  /** What the last redraw drew: the selected object and its current key. */
  drawn = { index: -1, key: 0, show: 'active' as ShowKeyframes };
  orbitTarget: Vec3Tuple = [0, 0, 0];
  dragging = false;
  framed: readonly number[] | 'all' | undefined;
  private readonly redraw = () => {
    this.selectionRedraws++;
    this.drawn = { index: this.session.selectedIndex, key: this.session.currentKey, show: this.session.showKeyframes };
  };

  constructor(private readonly session: Session) {
    session.subscribe((c: SessionChanges) => {
      if (c.selection || c.showKeyframes || c.frameTicks) session.whenSettled(this.redraw);
    });
  }

  onEvents(events: ViewEvents): void { this.events = events; }
  setScene(objects: readonly SceneObject[], _motion: SceneMotion, structural: boolean): void {
    this.objects = objects;
    this.calls.push(structural ? 'setScene structural' : 'setScene');
    this.session.whenSettled(this.redraw);
  }
  setBackground(hex: string): void { this.background = hex; }
  setFrameRate(fps: number): void { this.fps = fps; }
  offerPaths(_paths: SampledPaths): void { this.calls.push('offerPaths'); }
  setPoses(poses: Float32Array, looks?: Float32Array): void { this.poses = poses; this.looks = looks; }
  frame(): boolean { this.calls.push('frame'); return true; }
  cancelDrag(): void { this.dragging = false; this.calls.push('cancelDrag'); }
  cameraKey(key: string): boolean { this.calls.push(`cameraKey ${key}`); return true; }
  numpadView(view: NumpadView): void { this.calls.push(`numpadView ${view}`); }
  toggleProjection(): void { this.calls.push('toggleProjection'); }
  focus(): void { this.calls.push('focus'); }
  lookingThrough = -1;
  lookThrough(index: number): void { this.lookingThrough = index; this.calls.push(`lookThrough ${index}`); }
  frameObjects(indices: readonly number[] | 'all'): boolean {
    this.framed = indices;
    return indices === 'all' ? this.objects.length > 0 : indices.length > 0;
  }
}

export class TestEditor {
  readonly editor: Editor<TestView>;
  /** Everything the status line was told, oldest first. */
  readonly said: string[] = [];
  /** Every notice the panels got, oldest first. */
  readonly notices: Changes[] = [];
  /** What the last action that can refuse returned (a message, or undefined when accepted). */
  refusal: string | undefined;
  /** The text the last copy() put on the (pretend) clipboard. */
  clipboard: string | undefined;
  /** The playhead clock of tick(), in milliseconds. */
  private nowMs = 1000;

  constructor(doc: SceneDocument = createScene()) {
    this.editor = new Editor(doc, (session) => new TestView(session));
    this.editor.say = (text) => this.said.push(text);
    this.editor.onChange((c) => this.notices.push(c));
  }

  // --- what there is to read ---
  get view(): TestView { return this.editor.view; }
  get session(): Session { return this.editor.session; }
  get doc(): SceneDocument { return this.editor.doc; }
  get objects(): readonly SceneObject[] { return this.editor.doc.objects; }
  get selectedIndex(): number { return this.editor.selectedIndex; }
  get selected(): SceneObject | undefined { return this.objects[this.selectedIndex]; }
  get currentKey(): number { return this.editor.currentKey; }
  /** The current key's record. */
  get key(): Keyframe | undefined { return this.selected?.keyframes[this.currentKey]; }
  get timeSec(): number { return this.editor.timeSec; }
  get state(): PlayState { return this.editor.playState; }
  get lastSaid(): string | undefined { return this.said.at(-1); }

  /** Forgets the notices, the status messages and the view's calls so far. */
  clearLog(): this {
    this.said.length = 0;
    this.notices.length = 0;
    this.view.calls.length = 0;
    this.view.selectionRedraws = 0;
    return this;
  }

  // --- objects ---
  addObject(type: PrimitiveType): this { this.editor.addObject(type); return this; }
  addCube(): this { return this.addObject('cube'); }
  addSphere(): this { return this.addObject('sphere'); }
  addCone(): this { return this.addObject('cone'); }
  addCamera(): this { this.editor.addCamera(); return this; }
  lookThrough(): this { this.editor.lookThroughCamera(); return this; }
  deleteObject(index = this.selectedIndex): this { this.editor.deleteObject(index); return this; }
  rename(name: string, index = this.selectedIndex): this { this.editor.renameObject(index, name); return this; }
  select(index: number): this { this.editor.selectObject(index); return this; }
  duplicate(): this { this.editor.duplicate(); return this; }
  /** File ▸ Import model… with these files (the model first); the reasons it was refused, or []. */
  /** `fit` left out: the editor's File ▸ Fit imported models to 2 units. */
  async importModel(files: readonly { name: string; bytes: Uint8Array }[], fit?: boolean): Promise<readonly string[]> { return this.editor.importModel(files, fit); }
  copy(): this { this.clipboard = this.editor.copyText(); return this; }
  /** Pastes `text`, or what copy() put on the clipboard; a refusal lands in `refusal`. */
  paste(text = this.clipboard ?? ''): this { this.refusal = this.editor.pasteText(text); return this; }

  // --- keys ---
  selectKey(key: number): this { this.editor.selectKey(key); return this; }
  addKey(): this { this.editor.addKeyframe(); return this; }
  deleteKey(): this { this.editor.deleteKeyframe(); return this; }
  setField(field: FieldName, value: number): this { this.refusal = this.editor.setKeyField(field, value); return this; }
  setColor(color: string): this { this.refusal = this.editor.setKeyColor(color); return this; }
  /** A slider drag through `values`, committed at the end (one undo step). */
  slide(field: FieldName, ...values: number[]): this {
    for (const v of values) this.editor.previewKeyField(field, v);
    this.editor.commitKeyField();
    return this;
  }
  /** A drag of a speed point in the speed graph (or the slider) through `values`, then Escape. */
  slideAndCancel(field: FieldName, ...values: number[]): this {
    for (const v of values) this.editor.previewKeyField(field, v);
    this.editor.cancelKeyField();
    return this;
  }
  // --- multi-selection and keys in time ---
  ctrlSelect(index: number): this { this.editor.extendObjectSelection(index, 'toggle'); return this; }
  shiftSelect(index: number): this { this.editor.extendObjectSelection(index, 'range'); return this; }
  boxObjects(indices: readonly number[], add = false): this { this.editor.selectObjectsIn(indices, add); return this; }
  toggleKey(object: number, key: number): this { this.editor.toggleKey(object, key); return this; }
  boxKeys(keys: readonly KeyAt[], add = false): this { this.editor.selectKeysIn(keys, add); return this; }
  deleteSelection(): this { this.editor.deleteSelection(); return this; }
  setSelectedKeysEase(ease: Ease): this { this.refusal = this.editor.setKeysEase(ease); return this; }
  /** A diamond's drag through `times`; `end: false` leaves it going (for Escape); `refusal` is the last move's. */
  dragKeyTime(object: number, key: number, times: readonly number[], later = false, end = true): this {
    for (const t of times) this.refusal = this.editor.previewKeyTime(object, key, t, later);
    if (end) this.editor.endTimeDrag(false);
    return this;
  }
  /** A drag with S through `factors`. */
  dragScale(factors: readonly number[], end = true): this {
    for (const f of factors) this.refusal = this.editor.previewScaleKeys(f);
    if (end) this.editor.endTimeDrag(false);
    return this;
  }
  scaleKeys(factor: number): this { this.refusal = this.editor.scaleSelectedKeys(factor); return this; }
  /** Arrival of each key of object `index` (seconds). */
  arrivals(index = this.selectedIndex): number[] {
    const m = this.editor.motion.motion(index);
    const out: number[] = [];
    for (let k = 0; k < m.keyCount; k++) out.push(keyArrivalSec(m, k));
    return out;
  }
  /** Path, rotation, ease, closed; a refusal lands in `refusal`. */
  setInterpolation(patch: Partial<Interpolation>): this { this.refusal = this.editor.setInterpolation(patch); return this; }
  setEase(ease: Ease): this { this.editor.setKeyEase(ease); return this; }
  /** The Arrive at field: pins the current key; a refusal lands in `refusal`. */
  arriveAt(tSec: number): this { this.refusal = this.editor.setKeyArrival(tSec); return this; }
  /** The Pin arrival check box. */
  pin(on: boolean): this { this.refusal = this.editor.setKeyPinned(on); return this; }
  /** Edit ▸ Fit to duration…; a refusal lands in `refusal`. */
  fitToDuration(sec: number, scope: 'all' | 'selected' = 'all'): this { this.refusal = this.editor.fitToDuration(sec, scope); return this; }
  setSceneSettings(settings: SceneSettings): this { this.editor.setSceneSettings(settings); return this; }
  /** Version 2: orientation mode, target, axes, bank; a refusal lands in `refusal`. */
  setOrientation(patch: OrientationPatch): this { this.refusal = this.editor.setOrientation(patch); return this; }

  // --- what the view reports (pointer gestures in the 3D view) ---
  private get events(): ViewEvents {
    const e = this.view.events;
    if (!e) throw new Error('the editor did not subscribe to the view');
    return e;
  }
  pickObject(index: number): this { this.events.pickObject(index); return this; }
  pickKey(object: number, key: number): this { this.events.pickKey(object, key); return this; }
  insertOnPath(segment: number, u: number): this { this.events.insertOnPath(segment, u); return this; }
  /** A drag in the view: each move replaces the last; `end: false` leaves it going (for Escape). */
  drag(kind: DragKind, moves: readonly { position?: Vec3Tuple; rotation?: Vec3Tuple; tangent?: number; roll?: number }[], end = true): this {
    this.view.dragging = true;
    this.events.dragStart(kind);
    for (const m of moves) this.events.dragMove(m);
    if (end) {
      this.view.dragging = false;
      this.events.dragEnd();
    }
    return this;
  }
  /** Escape, as the app wires it. */
  escape(): this { this.editor.cancelDrag(); return this; }

  // --- history ---
  undo(): this { this.editor.undo(); return this; }
  redo(): this { this.editor.redo(); return this; }

  // --- player ---
  play(): this { this.editor.play(); return this; }
  playBackward(): this { this.editor.playBackward(); return this; }
  pause(): this { this.editor.pause(); return this; }
  stop(): this { this.editor.stop(); return this; }
  rewind(): this { this.editor.rewind(); return this; }
  forward(): this { this.editor.forward(); return this; }
  togglePlay(): this { this.editor.togglePlay(); return this; }
  setLoop(on: boolean): this { this.editor.setLoop(on); return this; }
  seek(tSec: number): this { this.editor.seek(tSec); return this; }
  /** Animation frames `ms` apart (the first one of a playback only starts the clock). */
  tick(ms: number, frames = 1): this {
    for (let i = 0; i < frames; i++) {
      this.nowMs += ms;
      this.editor.frame(this.nowMs);
    }
    return this;
  }

  // --- view settings and camera ---
  setToolMode(mode: ToolMode): this { this.editor.setToolMode(mode); return this; }
  setShowKeyframes(show: ShowKeyframes): this { this.editor.setShowKeyframes(show); return this; }
  setWireframe(on: boolean): this { this.editor.setWireframe(on); return this; }
  setFrameTicks(on: boolean): this { this.editor.setFrameTicks(on); return this; }
  setCameraBelowGround(on: boolean): this { this.editor.setCameraBelowGround(on); return this; }
  setTimeDisplay(display: TimeDisplay): this { this.editor.setTimeDisplay(display); return this; }
  setPathColoring(by: PathColoring): this { this.editor.setPathColoring(by); return this; }
  frameSelected(): this { this.editor.frameSelected(); return this; }
  frameAll(): this { this.editor.frameAll(); return this; }

  /** New or Open: the document replaced, the history afresh. */
  load(doc: SceneDocument): this { this.editor.load(doc); return this; }
}
