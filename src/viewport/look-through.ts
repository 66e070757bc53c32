// View ▸ Look through camera (Numpad 0): the view shows a camera object's picture instead of the
// free (orbit) camera's, letterboxed at the export's aspect ratio, with the camera's name in a
// corner. It draws what an export draws (EXPORT_LAYER: no paths, markers, gizmo or frustums) from
// the camera's pose and fov at the playhead. The free camera is not moved, so leaving (any orbit,
// view key or click) puts the view back exactly where it was.
import { Color, PerspectiveCamera, Vector2, type Scene, type WebGLRenderer } from 'three';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { CAMERA_ASPECT } from './camera-frustum.ts';
import { EXPORT_LAYER } from './layers.ts';

const LETTERBOX = 0x000000;

export class LookThrough {
  readonly camera = new PerspectiveCamera(50, CAMERA_ASPECT, 0.1, 2000);
  /** The camera object's index, −1 while the view is free. */
  index = -1;
  readonly label: HTMLElement;
  private readonly size = new Vector2();
  private readonly clear = new Color();

  constructor(element: HTMLElement) {
    this.camera.layers.set(EXPORT_LAYER);
    this.label = document.createElement('div');
    this.label.className = 'look-through-name';
    this.label.hidden = true;
    element.append(this.label);
  }

  start(index: number, name: string): void {
    this.index = index;
    this.label.textContent = name;
    this.label.hidden = false;
  }

  stop(): void {
    this.index = -1;
    this.label.hidden = true;
  }

  /** The camera object's pose (POSE_STRIDE per object), its fov in degrees now and the picture's aspect (width / height). */
  place(poses: Float32Array, fovDeg: number, aspect = CAMERA_ASPECT): void {
    const o = this.index * POSE_STRIDE;
    if (this.index < 0 || o + POSE_STRIDE > poses.length) return;
    this.camera.position.fromArray(poses, o);
    this.camera.quaternion.fromArray(poses, o + 3);
    this.camera.fov = Number.isFinite(fovDeg) ? fovDeg : 50;
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
  }

  /** Black bars, then the picture in the largest rectangle of the camera's aspect (place's) centred in the canvas. */
  render(renderer: WebGLRenderer, scene: Scene): void {
    const { x: w, y: h } = renderer.getSize(this.size);
    const r = letterbox(w, h, this.camera.aspect);
    renderer.getClearColor(this.clear);
    const alpha = renderer.getClearAlpha();
    renderer.setScissorTest(false);
    renderer.setClearColor(LETTERBOX, 1);
    renderer.clear();
    renderer.setClearColor(this.clear, alpha);
    renderer.setViewport(r.x, r.y, r.width, r.height);
    renderer.setScissor(r.x, r.y, r.width, r.height);
    renderer.setScissorTest(true);
    try {
      renderer.render(scene, this.camera);
    } finally {
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, w, h);
    }
  }
}

/** The largest rectangle of `aspect` (width / height) centred in w × h, in the same units. */
export function letterbox(w: number, h: number, aspect: number): { x: number; y: number; width: number; height: number } {
  if (w / h > aspect) {
    const width = h * aspect;
    return { x: (w - width) / 2, y: 0, width, height: h };
  }
  const height = w / aspect;
  return { x: 0, y: (h - height) / 2, width: w, height };
}
