// What the view reads of the editor's session (app/session.ts implements it): the view keeps no
// copy of the selection or the view settings, it reads them here when it redraws.
import type { ObjectId } from '../core/model/types.ts';
import type { ShowKeyframes } from './overlays.ts';

export type ToolMode = 'translate' | 'rotate';

/** View ▸ Colour paths by: the paths in one colour, or coloured by the engine's speed or acceleration. */
export type PathColoring = 'none' | 'speed' | 'acceleration';

/** The video export's picture size in pixels (File ▸ Export ▸ Video…, remembered for the page). */
export interface ExportSize {
  readonly width: number;
  readonly height: number;
}

/** What the export dialog starts with before the user chose a size: 720p, 16:9. */
export const DEFAULT_EXPORT_SIZE: ExportSize = Object.freeze({ width: 1280, height: 720 });

/** A key of an object, by the object's id and the key's place in its list. */
export interface KeyRef {
  readonly object: ObjectId;
  readonly key: number;
}

/**
 * What is selected. Shaped for multi-selection: today at most one object, and its current key.
 */
export interface Selection {
  readonly objects: readonly ObjectId[];
  readonly keys: readonly KeyRef[];
}

/** Which parts of the session one notice is about (several at once after a batch). */
export interface SessionChanges {
  /** The selected objects, their index in the document or the current key. */
  readonly selection?: true;
  /** The playhead moved. */
  readonly time?: true;
  /** The player's state or loop changed. */
  readonly player?: true;
  readonly toolMode?: true;
  readonly showKeyframes?: true;
  readonly wireframe?: true;
  readonly frameTicks?: true;
  readonly cameraBelowGround?: true;
  readonly timeDisplay?: true;
  readonly pathColoring?: true;
  /** The video export's size (so the letterbox and the cameras' frustums). */
  readonly exportSize?: true;
}

export interface ViewSession {
  readonly selection: Selection;
  /** Where the first selected object is in the document's list; −1: none. */
  readonly selectedIndex: number;
  readonly currentKey: number;
  readonly playing: boolean;
  /** The playhead, in seconds (a camera's fov is drawn and looked through at it). */
  readonly timeSec: number;
  readonly toolMode: ToolMode;
  readonly showKeyframes: ShowKeyframes;
  readonly wireframe: boolean;
  readonly frameTicks: boolean;
  readonly cameraBelowGround: boolean;
  readonly pathColoring: PathColoring;
  /** The video export's size: a camera is looked through and drawn at its aspect ratio. */
  readonly exportSize: ExportSize;
  /** Called once per change (a batch of changes is one call); returns the unsubscribe. */
  subscribe(listener: (changes: SessionChanges) => void): () => void;
  /** Runs `fn` now, or once when the batch in progress ends (the same `fn` queued twice runs once). */
  whenSettled(fn: () => void): void;
}

const NOTHING: Selection = Object.freeze({ objects: Object.freeze([]), keys: Object.freeze([]) });

/** The session of a view with no editor (the export page): nothing selected, the defaults. */
export const NO_SESSION: ViewSession = Object.freeze({
  selection: NOTHING,
  selectedIndex: -1,
  currentKey: 0,
  playing: false,
  timeSec: 0,
  toolMode: 'translate',
  showKeyframes: 'active',
  wireframe: false,
  frameTicks: false,
  cameraBelowGround: false,
  pathColoring: 'none',
  exportSize: DEFAULT_EXPORT_SIZE,
  subscribe: () => () => undefined,
  whenSettled: (fn: () => void) => fn(),
});
