// Camera objects (version 2) in the view: each a small frustum of lines (apex at the camera,
// the picture's rectangle in front of it down −z, a triangle above that shows which way is up),
// never a mesh. All cameras share one LineSegments buffer, rewritten from the poses; it is on
// layer 0 only, so no export draws it (layers.ts). Picking and the selection outline use a solid
// pyramid of the same shape (frustumPickGeometry).
import { BufferAttribute, BufferGeometry, DynamicDrawUsage, LineBasicMaterial, LineSegments, Vector3 } from 'three';
import type { ListSplice } from '../core/model/list-splice.ts';
import type { SceneObject } from '../core/model/types.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { TYPE_COLOR } from './colors.ts';

/**
 * The picture's width / height a camera is drawn, looked through and exported with by default
 * (1280 × 720). In the editor the video export's chosen size takes its place (Session.exportSize).
 */
export const CAMERA_ASPECT = 16 / 9;
/**
 * How far the frustum's far corners are from the camera, in world units: inside the sphere the
 * view's picking assumes for every object (picker.ts OBJECT_RADIUS, 1.386), whatever the fov.
 */
const FRUSTUM_REACH = 1.35;
const DEG = Math.PI / 180;
/** Points of one frustum: apex, the rectangle (top left, top right, bottom right, bottom left), the up triangle. */
const POINTS = 8;
const SEGMENTS: readonly number[] = [0, 1, 0, 2, 0, 3, 0, 4, 1, 2, 2, 3, 3, 4, 4, 1, 5, 6, 6, 7, 7, 5];
const VERTICES = SEGMENTS.length;

/** One frustum's points in the camera's own frame (x right, y up, looking down −z), into `out` (POINTS · 3). */
export function frustumPoints(fovDeg: number, aspect: number, out: Float64Array): void {
  const t = Math.tan((Math.min(120, Math.max(5, fovDeg)) * DEG) / 2);
  const d = FRUSTUM_REACH / Math.sqrt(1 + t * t * (1 + aspect * aspect));
  const h = d * t, w = h * aspect;
  const p = [0, 0, 0, -w, h, -d, w, h, -d, w, -h, -d, -w, -h, -d, -0.5 * w, 1.15 * h, -d, 0.5 * w, 1.15 * h, -d, 0, 1.15 * h + 0.4 * w, -d];
  for (let i = 0; i < p.length; i++) out[i] = p[i]!;
}

/** The solid pyramid of a frustum at the default fov, faces outward: what a click or the outline hits. */
export function frustumPickGeometry(): BufferGeometry {
  const p = new Float64Array(POINTS * 3);
  frustumPoints(50, CAMERA_ASPECT, p);
  const v = (i: number) => new Vector3(p[i * 3], p[i * 3 + 1], p[i * 3 + 2]);
  const faces = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1], [1, 2, 3], [1, 3, 4]];
  const centre = new Vector3();
  for (let i = 0; i <= 4; i++) centre.add(v(i));
  centre.divideScalar(5);
  const positions: number[] = [];
  for (const [a, b, c] of faces as [number, number, number][]) {
    const [A, B, C] = [v(a), v(b), v(c)];
    const normal = B.clone().sub(A).cross(C.clone().sub(A));
    const out = A.clone().add(B).add(C).divideScalar(3).sub(centre);
    // Counter-clockwise seen from outside, so front faces are hit and BackSide draws the outline.
    const tri = normal.dot(out) >= 0 ? [A, B, C] : [A, C, B];
    for (const q of tri) positions.push(q.x, q.y, q.z);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
  g.computeVertexNormals();
  g.computeBoundingSphere();
  return g;
}

export class CameraFrustums {
  readonly lines: LineSegments;
  /** Object indices of the cameras, in document order. */
  private cameras = new Uint32Array(0);
  private positions = new Float32Array(0);
  private readonly local = new Float64Array(POINTS * 3);
  private readonly v = new Vector3();
  private readonly geometry = new BufferGeometry();

  constructor() {
    this.geometry.setAttribute('position', new BufferAttribute(this.positions, 3));
    this.lines = new LineSegments(this.geometry, new LineBasicMaterial({ color: TYPE_COLOR.camera }));
    this.lines.name = 'camera-frustums';
    // Rewritten from the poses every frame: a stale bounding sphere would cull it.
    this.lines.frustumCulled = false;
  }

  get count(): number {
    return this.cameras.length;
  }

  /** Which objects are cameras; called when objects are added, removed or retyped. */
  /** `isCamera`, when given, says which objects are cameras without reading 100,000 records (an open). */
  layout(objects: readonly SceneObject[], isCamera?: (i: number) => boolean): void {
    const list: number[] = [];
    if (isCamera) for (let i = 0; i < objects.length; i++) { if (isCamera(i)) list.push(i); }
    else objects.forEach((o, i) => { if (o.type === 'camera') list.push(i); });
    this.setCameras(list);
  }

  /**
   * Objects came or went in one run (list-splice.ts): the cameras before it stay, those after it
   * move by the change in count, and the run's own are looked at; nothing else of the list is read
   * (an add at 100,000 objects costs what it does at 100).
   */
  splice(objects: readonly SceneObject[], splice: ListSplice): void {
    const { head, removed, inserted } = splice;
    const list: number[] = [];
    const cams = this.cameras;
    let c = 0;
    for (; c < cams.length && cams[c]! < head; c++) list.push(cams[c]!);
    for (let i = head; i < head + inserted; i++) if (objects[i]!.type === 'camera') list.push(i);
    for (; c < cams.length; c++) if (cams[c]! >= head + removed) list.push(cams[c]! + inserted - removed);
    this.setCameras(list);
  }

  private setCameras(list: readonly number[]): void {
    this.cameras = Uint32Array.from(list);
    if (this.positions.length !== list.length * VERTICES * 3) {
      this.positions = new Float32Array(list.length * VERTICES * 3);
      const attribute = new BufferAttribute(this.positions, 3);
      attribute.setUsage(DynamicDrawUsage);
      this.geometry.setAttribute('position', attribute);
    }
    this.geometry.setDrawRange(0, list.length * VERTICES);
  }

  /**
   * Places every frustum on its camera's pose, shaped by its fov now (`fovAt(index)`, degrees) and
   * the picture's `aspect` (width / height: the video export's).
   */
  write(poses: Float32Array, fovAt: (index: number) => number, aspect = CAMERA_ASPECT): void {
    const cams = this.cameras, out = this.positions, local = this.local, v = this.v;
    for (let c = 0; c < cams.length; c++) {
      const i = cams[c]!, o = i * POSE_STRIDE;
      if (o + POSE_STRIDE > poses.length) break;
      const fov = fovAt(i);
      frustumPoints(Number.isFinite(fov) ? fov : 50, aspect, local);
      const qx = poses[o + 3]!, qy = poses[o + 4]!, qz = poses[o + 5]!, qw = poses[o + 6]!;
      for (let s = 0; s < VERTICES; s++) {
        const p = SEGMENTS[s]! * 3;
        v.set(local[p]!, local[p + 1]!, local[p + 2]);
        // v' = q v q*, written out so a frame allocates nothing.
        const ix = qw * v.x + qy * v.z - qz * v.y, iy = qw * v.y + qz * v.x - qx * v.z;
        const iz = qw * v.z + qx * v.y - qy * v.x, iw = -qx * v.x - qy * v.y - qz * v.z;
        const w = (c * VERTICES + s) * 3;
        out[w] = poses[o]! + ix * qw + iw * -qx + iy * -qz - iz * -qy;
        out[w + 1] = poses[o + 1]! + iy * qw + iw * -qy + iz * -qx - ix * -qz;
        out[w + 2] = poses[o + 2]! + iz * qw + iw * -qz + ix * -qy - iy * -qx;
      }
    }
    this.geometry.getAttribute('position').needsUpdate = true;
  }
}
