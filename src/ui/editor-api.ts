// What the panels need from the app, in two parts: EditorApi, the editing (app/editor.ts), and
// ShellApi, files, export, help and dialogs (app/app.ts). ui never imports app.
import type { FieldName } from '../core/edit/fields.ts';
import type { Ease, Interpolation, PrimitiveType, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import type { ExportKind } from '../io/export-files.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import type { ExportSize, PathColoring, Selection, ToolMode } from '../viewport/view-session.ts';
import type { TimeDisplay } from './time-format.ts';
import type { OrientationPatch } from '../core/edit/orientation-commands.ts';

export type PlayState = 'playing' | 'playing-backward' | 'paused' | 'stopped';

/** The scene-level settings of File ▸ Scene settings… (version 2; fps is version 1's). */
export interface SceneSettings {
  readonly fps: number;
  readonly background: string;
  readonly exportHelpers: boolean;
}

export interface Changes {
  doc?: boolean;
  selection?: boolean;
  time?: boolean;
  player?: boolean;
  view?: boolean;
  history?: boolean;
}

/** A key by its object's place in the document and its own place in the object's keys. */
export interface KeyAt {
  readonly object: number;
  readonly key: number;
}

/** Read access to the prepared motion of every object (core/motion/scene-motion.ts), in document order. */
export interface MotionQuery {
  readonly count: number;
  readonly durationSec: number;
  motion(index: number): PreparedMotion;
}

export interface EditorApi {
  readonly doc: SceneDocument;
  readonly selectedIndex: number;
  /** A model object's size for the object list ("12 triangles, 0.1 MB"); undefined for other objects. */
  modelSize(index: number): string | undefined;
  /** A model object's own scale and pivot (one undo step); a message when refused. */
  setModelFields(patch: { scale?: number; pivot?: Vec3Tuple }): string | undefined;
  /** Changes whenever a model's size became known (the list draws its rows again). */
  readonly modelSizesVersion: number;
  readonly currentKey: number;
  /** Every selected object (the first is selectedIndex's) and every selected key (SPEC §7). */
  readonly selection: Selection;
  readonly timeSec: number;
  readonly durationSec: number;
  readonly playState: PlayState;
  readonly loop: boolean;
  readonly showKeyframes: ShowKeyframes;
  readonly toolMode: ToolMode;
  readonly wireframe: boolean;
  readonly frameTicks: boolean;
  readonly cameraBelowGround: boolean;
  /** View ▸ Colour paths by. */
  readonly pathColoring: PathColoring;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** How the timeline shows times: a preference, not in the file. */
  readonly timeDisplay: TimeDisplay;
  /** Arrival times of the selected object's keys, for the timeline ticks. */
  keyTimes(): readonly number[];
  /** What the dope sheet and the speed graph draw from; the panels only read it. */
  readonly motion: MotionQuery;

  onChange(listener: (changes: Changes) => void): void;

  addObject(type: PrimitiveType): void;
  /** Object ▸ Add camera: a camera (version 2) at the view's target, selected; one undo step. */
  addCamera(): void;
  deleteObject(index: number): void;
  renameObject(index: number, name: string): void;
  selectObject(index: number): void;
  /** Ctrl-click (toggle) or Shift-click (range) in the object list. */
  extendObjectSelection(index: number, how: 'toggle' | 'range'): void;
  /** A box in the view: these objects are selected (added to the selection with `add`). */
  selectObjectsIn(indices: readonly number[], add: boolean): void;
  /** Shift-click on a dope-sheet key: it joins the selected keys or leaves them. */
  toggleKey(object: number, key: number): void;
  /** A box in the dope sheet: these keys are selected (added with `add`). */
  selectKeysIn(keys: readonly KeyAt[], add: boolean): void;
  /** Delete: several selected keys, else several selected objects, else the selected object. */
  deleteSelection(): void;
  /** Ease of every selected key, one undo step; a message when refused. */
  setKeysEase(ease: Ease): string | undefined;
  /** A diamond's drag: the key pinned to timeSec (`later`: the later keys move with it); a refusal's message. */
  previewKeyTime(object: number, key: number, timeSec: number, later: boolean): string | undefined;
  /** A drag with S: the selected keys' times scaled around the first selected key; a refusal's message. */
  previewScaleKeys(factor: number): string | undefined;
  /** Ends a drag in time: one undo step, or cancelled (Escape) the document as before. */
  endTimeDrag(cancelled: boolean): void;
  /** The selected keys' times scaled by a typed factor around the first selected key (pins); a message when refused. */
  scaleSelectedKeys(factor: number): string | undefined;
  /** A copy of the selected object, moved aside, with a new id and name (one undo step). */
  duplicate(): void;

  selectKey(key: number): void;
  addKeyframe(): void;
  deleteKeyframe(): void;
  /** A message when the value is refused (it is then not stored). */
  setKeyField(field: FieldName, value: number): string | undefined;
  /** A slider drag: shows each value at once and becomes one undo step on commitKeyField(). */
  previewKeyField(field: FieldName, value: number): void;
  commitKeyField(): void;
  /** Escape during such a drag: the key as it was, no undo step. */
  cancelKeyField(): void;
  /** The current key's ease (the segment leaving it). */
  setKeyEase(ease: Ease): void;
  /** Pins the current key to arrive at tSec; a message when that cannot be met (then nothing changes). */
  setKeyArrival(tSec: number): string | undefined;
  /** The pin toggle: on pins the key at its arrival now, off takes the pin away; a message when refused. */
  setKeyPinned(on: boolean): string | undefined;
  /** Edit ▸ Fit to duration…: all objects' speeds or the selected ones' scaled to last sec; a message when refused. */
  fitToDuration(sec: number, scope: 'all' | 'selected'): string | undefined;
  /** The current key's colour as `#rrggbb` (version 2); a message when refused. */
  setKeyColor(color: string): string | undefined;
  /** Path, rotation, ease, closed; a message when refused (e.g. closing a path whose ends both stand still). */
  setInterpolation(patch: Partial<Interpolation>): string | undefined;
  /** Version 2: mode, look-at target, axes and bank as one undo step; a message when refused. */
  setOrientation(patch: OrientationPatch): string | undefined;
  /** Scene settings as one undo step (the dialog checks the ranges first). */
  setSceneSettings(settings: SceneSettings): void;
  setTimeDisplay(display: TimeDisplay): void;

  play(): void;
  playBackward(): void;
  pause(): void;
  stop(): void;
  rewind(): void;
  forward(): void;
  togglePlay(): void;
  setLoop(on: boolean): void;
  seek(tSec: number): void;

  undo(): void;
  redo(): void;

  setShowKeyframes(show: ShowKeyframes): void;
  setToolMode(mode: ToolMode): void;
  setWireframe(on: boolean): void;
  cameraKey(key: string): void;
  /** Numpad 1/3/7 (with Ctrl the opposite side): front, right, top views. */
  numpadView(view: NumpadView): void;
  /** Numpad 5: the view between perspective and orthographic. */
  toggleProjection(): void;
  focusView(): void;
  /** The camera flies to fit the selected object's path (or all paths), keeping its direction. */
  frameSelected(): void;
  frameAll(): void;
  /** Dots on the selected path at each frame of the scene's fps. */
  setFrameTicks(on: boolean): void;
  /** File ▸ Fit imported models to 2 units (a preference, on by default): an import sets the model's scale from its size. */
  readonly fitImports: boolean;
  setFitImports(on: boolean): void;
  /** Lets the camera orbit and pan below the ground (y = 0); off by default. */
  setCameraBelowGround(on: boolean): void;
  setPathColoring(by: PathColoring): void;
  /** View ▸ Look through camera (Numpad 0): the selected camera, else the first; again, the free view. */
  lookThroughCamera(): void;
  /** The index of the camera the view looks through, −1 for the free view. */
  readonly lookingThrough: number;
  /** The video export's size, remembered for the page (not in the file); cameras are looked through at its aspect. */
  readonly exportSize: ExportSize;
  setExportSize(width: number, height: number): void;
}

/** The commands the app's shell carries out: files, exports, the clipboard, help and dialogs. */
export interface ShellApi {
  newScene(): void;
  open(): void;
  /** File ▸ Import model…: choose a .glb or .gltf (with its files) and add it as a model object. */
  importModel(): void;
  save(): void;
  saveAs(): void;
  exportJson(): void;
  /** glTF (.glb or .gltf), the view as PNG, or a video (io/export-files.ts). */
  exportFile(kind: ExportKind): void;
  /** Edit ▸ Copy / Paste: the selected object as scene text through the clipboard. */
  copy(): void;
  paste(): void;
  /** The object list's name field for the selected object. */
  startRename(): void;
  showSceneSettings(): void;
  /** Edit ▸ Fit to duration… */
  showFitToDuration(): void;
  /** Object ▸ Scale key times…: the dialog for a typed factor. */
  showScaleKeys(): void;
  showManual(): void;
  showShortcuts(): void;
  showAbout(): void;
}
