// What the panels need from the app, in two parts: EditorApi, the editing (app/editor.ts), and
// ShellApi, files, export, help and dialogs (app/app.ts). ui never imports app.
import type { FieldName } from '../core/edit/fields.ts';
import type { Interpolation, PrimitiveType, SceneDocument } from '../core/model/types.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import type { ExportKind } from '../io/export-files.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import type { ToolMode } from '../viewport/view-session.ts';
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

/** Read access to the prepared motion of every object (core/motion/scene-motion.ts), in document order. */
export interface MotionQuery {
  readonly count: number;
  readonly durationSec: number;
  motion(index: number): PreparedMotion;
}

export interface EditorApi {
  readonly doc: SceneDocument;
  readonly selectedIndex: number;
  readonly currentKey: number;
  readonly timeSec: number;
  readonly durationSec: number;
  readonly playState: PlayState;
  readonly loop: boolean;
  readonly showKeyframes: ShowKeyframes;
  readonly toolMode: ToolMode;
  readonly wireframe: boolean;
  readonly frameTicks: boolean;
  readonly cameraBelowGround: boolean;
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
  deleteObject(index: number): void;
  renameObject(index: number, name: string): void;
  selectObject(index: number): void;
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
  /** The current key's colour as `#rrggbb` (version 2); a message when refused. */
  setKeyColor(color: string): string | undefined;
  setInterpolation(patch: Partial<Interpolation>): void;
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
  /** Lets the camera orbit and pan below the ground (y = 0); off by default. */
  setCameraBelowGround(on: boolean): void;
}

/** The commands the app's shell carries out: files, exports, the clipboard, help and dialogs. */
export interface ShellApi {
  newScene(): void;
  open(): void;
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
  showManual(): void;
  showShortcuts(): void;
  showAbout(): void;
}
