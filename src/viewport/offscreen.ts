// Pictures drawn off the screen (video frames, PNG, `inbetween render`): the view's own scene and
// instanced meshes, drawn by a renderer of their own into a canvas of the picture's size, from any
// camera, at any time of the editor's prepared motion. The live view is left exactly as it is:
// its camera, renderer, poses, selection and helpers are not touched (the meshes get the export's
// pose buffers only while the export draws, InstanceLayer.drawWith).
//
// What a picture shows is chosen by layer (layers.ts): the scene's objects and lights, and the
// grid, axes and axis letters only when the scene asks for them (version 2's `exportHelpers`, off
// by default: a render is the animation, not the editor). Editing helpers (paths, key markers,
// gizmo, handles, selection outline, and any helper added later) are on no export layer.
import { Color, PerspectiveCamera, WebGLRenderer, type Scene } from 'three';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';
import { InstancePoses, type InstanceLayer } from './instances.ts';
import { EXPORT_HELPERS_LAYER, EXPORT_LAYER } from './layers.ts';

/**
 * A camera as an export takes it: the live view's (Viewport.cameraView) or, later, a camera
 * object of the scene.
 */
export interface CameraView {
  readonly position: readonly [number, number, number];
  /** Unit quaternion x, y, z, w: the camera looks down its −z. */
  readonly quaternion: readonly [number, number, number, number];
  /** Vertical field of view in degrees. */
  readonly fov: number;
  readonly near: number;
  readonly far: number;
  /** Width / height of the view; the picture's own when left out. */
  readonly aspect?: number;
}

export interface OffscreenOptions {
  /** The picture's size in pixels (drawn at pixel ratio 1). */
  readonly width: number;
  readonly height: number;
  /** `#rrggbb`, the scene's background. */
  readonly background: string;
  /** Grid, axes and axis letters in the picture (the scene's `exportHelpers`). */
  readonly showGridAndAxes: boolean;
  /** For readers that take the image after the drawing task (toBlob); the encoders read it at once. */
  readonly keepDrawingBuffer: boolean;
}

export class OffscreenRenderer {
  readonly canvas: HTMLCanvasElement;
  private readonly renderer: WebGLRenderer;
  private readonly camera = new PerspectiveCamera();
  private readonly background: Color;
  private readonly own = new InstancePoses();
  private poses = new Float32Array(POSE_STRIDE);
  /** Scale and colour (version 2) only where a key sets them, as in the view. */
  private looks: Float32Array | undefined;
  /** Made once, so a frame allocates nothing. */
  private readonly draw = (): void => this.renderer.render(this.scene, this.camera);

  constructor(
    private readonly scene: Scene, private readonly instances: InstanceLayer, readonly motion: SceneMotion, options: OffscreenOptions,
  ) {
    this.canvas = document.createElement('canvas');
    this.canvas.width = options.width;
    this.canvas.height = options.height;
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: options.keepDrawingBuffer });
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(options.width, options.height, false);
    this.background = new Color(options.background);
    this.renderer.setClearColor(this.background);
    this.camera.layers.set(EXPORT_LAYER);
    if (options.showGridAndAxes) this.camera.layers.enable(EXPORT_HELPERS_LAYER);
  }

  /** Draws the scene as it is at `timeSec` from `view`; allocation-free after the first frame. */
  render(view: CameraView, timeSec: number): void {
    const c = this.camera;
    c.position.set(view.position[0], view.position[1], view.position[2]);
    c.quaternion.set(view.quaternion[0], view.quaternion[1], view.quaternion[2], view.quaternion[3]);
    c.fov = view.fov;
    c.near = view.near;
    c.far = view.far;
    c.aspect = view.aspect ?? this.canvas.width / this.canvas.height;
    c.updateProjectionMatrix();
    const motion = this.motion;
    // Sized to the motion as it is now: the editor's motion follows the document (SceneMotion.sync).
    if (this.poses.length < motion.count * POSE_STRIDE) this.poses = new Float32Array(motion.count * POSE_STRIDE);
    if (!motion.hasLooks) this.looks = undefined;
    else if (!this.looks || this.looks.length < motion.count * LOOK_STRIDE) this.looks = new Float32Array(motion.count * LOOK_STRIDE);
    motion.evaluate(timeSec, this.poses);
    if (this.looks) motion.evaluateLooks(timeSec, this.looks);
    const scene = this.scene;
    const liveBackground = scene.background;
    scene.background = this.background;
    try {
      this.instances.drawWith(this.own, this.poses, this.looks, this.draw);
    } finally {
      scene.background = liveBackground;
    }
  }

  dispose(): void {
    this.own.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
  }
}
