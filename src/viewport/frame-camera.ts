// Frame selected / frame all (Blender's View Selected and View All): the camera flies in about
// 0.3 s so that the paths' bounds fill the view, looking from the same direction as before.
import { Box3, Vector3, type PerspectiveCamera } from 'three';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { samplePath } from '../core/motion/query.ts';

export const FLY_SEC = 0.3;
/** Room around the bounds, so a path does not touch the view's edge. */
const MARGIN = 1.15;
/** Closest the camera comes to what it frames (a one-key object is a point). */
const MIN_DISTANCE = 6;
const SAMPLES_PER_SEGMENT = 8;

/** Points along the paths of `motions` (xyz, 8 per segment plus the last key). */
export function pathPoints(motions: readonly PreparedMotion[]): Float64Array {
  let total = 0;
  for (const m of motions) total += (m.keyCount - 1) * SAMPLES_PER_SEGMENT + 1;
  const out = new Float64Array(total * 3);
  let o = 0;
  for (const m of motions) o += samplePath(m, SAMPLES_PER_SEGMENT, out, o) * 3;
  return out;
}

/**
 * Where the camera and its target end up to frame `points`, looking the way it looks now: the
 * target at the centre of their box, the camera back along its view direction just far enough
 * that every point lies inside both the vertical and the horizontal field of view (with MARGIN).
 * Undefined when there are no points.
 */
export function framing(camera: PerspectiveCamera, target: Vector3, points: Float64Array): { position: Vector3; target: Vector3 } | undefined {
  if (points.length < 3) return undefined;
  const box = new Box3();
  const p = new Vector3();
  for (let i = 0; i < points.length; i += 3) box.expandByPoint(p.fromArray(points, i));
  const centre = box.getCenter(new Vector3());
  const back = camera.position.clone().sub(target);
  if (back.lengthSq() < 1e-12) back.set(0, 0, 1);
  back.normalize();
  // The camera's right and up axes for that direction (camera.up as lookAt uses it).
  const right = new Vector3().crossVectors(camera.up, back);
  if (right.lengthSq() < 1e-12) right.set(1, 0, 0);
  right.normalize();
  const up = new Vector3().crossVectors(back, right);
  const tanV = Math.tan((camera.fov * Math.PI) / 360) / MARGIN;
  const tanH = tanV * camera.aspect;
  // A point at depth z toward the camera is in view from distance D when |x| ≤ (D − z) tanH and |y| ≤ (D − z) tanV.
  let distance = MIN_DISTANCE;
  for (let i = 0; i < points.length; i += 3) {
    p.set(points[i]! - centre.x, points[i + 1]! - centre.y, points[i + 2]! - centre.z);
    const z = p.dot(back);
    distance = Math.max(distance, z + Math.abs(p.dot(right)) / tanH, z + Math.abs(p.dot(up)) / tanV);
  }
  return { target: centre, position: centre.clone().addScaledVector(back, distance) };
}

/** A camera flight from where the camera is to a framing, stepped by the view's frame loop. */
export class CameraFly {
  private from = { position: new Vector3(), target: new Vector3() };
  private to = { position: new Vector3(), target: new Vector3() };
  private startMs = -1;

  constructor(private readonly camera: PerspectiveCamera, private readonly target: Vector3) {}

  get flying(): boolean {
    return this.startMs >= 0;
  }

  start(to: { position: Vector3; target: Vector3 }, nowMs: number): void {
    this.from.position.copy(this.camera.position);
    this.from.target.copy(this.target);
    this.to.position.copy(to.position);
    this.to.target.copy(to.target);
    this.startMs = nowMs;
  }

  /** The user took the camera (an orbit, a camera key): the flight ends where it is. */
  stop(): void {
    this.startMs = -1;
  }

  /**
   * Moves the camera for the moment nowMs; returns whether it moved. Target and distance are
   * interpolated separately along the fixed direction, so the view direction never changes.
   */
  step(nowMs: number): boolean {
    if (this.startMs < 0) return false;
    const u = Math.min(1, (nowMs - this.startMs) / (FLY_SEC * 1000));
    const s = u * u * (3 - 2 * u); // smoothstep: starts and lands gently
    const d0 = this.from.position.distanceTo(this.from.target);
    const d1 = this.to.position.distanceTo(this.to.target);
    const direction = this.to.position.clone().sub(this.to.target).normalize();
    this.target.lerpVectors(this.from.target, this.to.target, s);
    this.camera.position.copy(this.target).addScaledVector(direction, d0 + (d1 - d0) * s);
    this.camera.lookAt(this.target);
    if (u >= 1) this.startMs = -1;
    return true;
  }
}
