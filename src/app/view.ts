// What the editor needs from a view of the scene. The 3D viewport (viewport/viewport.ts)
// implements it; test-support/test-editor.ts has one without WebGL. The view reads the session
// (selection, tool mode, view settings) itself; the editor only tells it about the document, the
// poses and the camera commands.
import type { ListSplice } from '../core/model/list-splice.ts';
import type { Asset, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import type { SceneMotion } from '../core/motion/scene-motion.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';
import type { SampledPaths } from '../viewport/overlays.ts';
import type { ViewEvents } from '../viewport/view-gestures.ts';

export interface View {
  /** Where the view reports picks, drags and path insertions. */
  onEvents(events: ViewEvents): void;
  /**
   * The document changed: lay out the objects, re-sample the paths. `changed` lists the objects
   * whose records changed when nothing was added, removed or retyped.
   */
  setScene(objects: readonly SceneObject[], motion: SceneMotion, structural: boolean, changed: readonly number[], splice?: ListSplice): void;
  /** The scene's models (version 2's assets), before setScene names them; a view without models skips it. */
  setAssets?(assets: readonly Asset[]): void;
  /** The scene's background colour (`#rrggbb`). */
  setBackground(hex: string): void;
  /** The scene's frames per second (where the frame ticks go). */
  setFrameRate(fps: number): void;
  /** Paths sampled off the page for the scene about to be set (an opened file). */
  offerPaths(paths: SampledPaths, kinds?: { readonly objects: readonly SceneObject[]; readonly kinds: Uint8Array }): void;
  /**
   * Poses (and scale and colour, while some key sets them) of every object at the playhead.
   * `only`, after an edit: the objects whose poses changed (the others' are as last set).
   */
  setPoses(poses: Float32Array, looks?: Float32Array, only?: readonly number[]): void;
  /** Draws if anything changed since the last frame; returns whether it drew. */
  frame(): boolean;
  /** The point the camera orbits: where a new object appears. */
  readonly orbitTarget: Vec3Tuple;
  /** A drag of the view's own (a marker, a tangent end, the gizmo) is going on. */
  readonly dragging: boolean;
  /** Escape: ends the view's drag (the editor restores the document). */
  cancelDrag(): void;
  /** The thesis' camera keys; false when the key is not one. */
  cameraKey(key: string): boolean;
  numpadView(view: NumpadView): void;
  toggleProjection(): void;
  /** Keyboard focus to the view. */
  focus(): void;
  /** Flies the camera to fit these objects' paths (or all); false when there is nothing to frame. */
  frameObjects(indices: readonly number[] | 'all'): boolean;
  /** Shows the picture of camera object `index` (letterboxed, named); −1: back to the free view. */
  lookThrough(index: number): void;
  /** The camera object the view looks through, −1 for the free view (an orbit or view key leaves it). */
  readonly lookingThrough: number;
}
