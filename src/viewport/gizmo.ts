// The move/rotate gizmo: three's TransformControls, brought up to date before it reads the pointer.
//
// TransformControls finds the handle under the pointer with its picker and follows a drag on its
// plane, and both stand where the last frame drawn left them (they are placed in
// updateMatrixWorld, which the renderer calls). A press that comes before the view has drawn
// the gizmo's latest state (the pointer reached an arrow and pressed within one frame, or the key
// moved since the last frame) then started the drag on the plane of whatever was drawn before:
// on the x arrow in a plane left from the y arrow, a drag of 3 units moved the key 5 (orthographic)
// or 6.7 (perspective). Placing the gizmo before each hover, press and move makes the drag follow
// the pointer whatever the frames do.
import type { OrthographicCamera, PerspectiveCamera } from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';

export class Gizmo extends TransformControls {
  /** `viewCamera` gives the camera the view draws with now (the orthographic one synced to the orbit). */
  constructor(private readonly viewCamera: () => PerspectiveCamera | OrthographicCamera, canvas: HTMLCanvasElement) {
    super(viewCamera(), canvas);
  }

  override pointerHover(pointer: PointerEvent | null): void {
    this.place();
    super.pointerHover(pointer);
  }

  override pointerDown(pointer: PointerEvent | null): void {
    this.place();
    super.pointerDown(pointer);
  }

  override pointerMove(pointer: PointerEvent | null): void {
    this.place();
    super.pointerMove(pointer);
  }

  /** What a render would do first: the camera, the picker and the drag plane where they are now. */
  private place(): void {
    if (!this.object) return;
    this.camera = this.viewCamera();
    this.getHelper().updateMatrixWorld(true);
  }
}
