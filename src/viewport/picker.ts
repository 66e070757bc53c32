// What is under the pointer in the 3D view: an object, a keyframe marker, a tangent handle's end,
// a point of the selected path. Objects and markers go through a PickIndex (a BVH), so a pointer
// move over 10,000 objects tests a handful of candidates, not every instance; the exact test of
// a candidate object uses its real geometry.
import {
  Matrix4, Mesh, Quaternion, Sphere, Vector3, type Camera, type Intersection, type Raycaster,
} from 'three';
import type { ListSplice } from '../core/model/list-splice.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { KEY_STRIDE } from '../core/motion/prepared-motion.ts';
import { keyTangent, samplePath, segmentCount } from '../core/motion/query.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import type { InstanceLayer } from './instances.ts';
import { MODEL_TYPE, primitiveGeometry, TYPES } from './instances.ts';
import { frustumPickGeometry } from './camera-frustum.ts';
import type { OverlayLayer } from './overlays.ts';
import { PickIndex, type RayCandidate } from './pick-index.ts';

/** Half the diagonal of the largest primitive (the 1.6 cube): every object fits in this sphere. */
export const OBJECT_RADIUS = 0.8 * Math.sqrt(3);
/** How near the pointer must come to a marker or a handle, in CSS pixels. */
export const PICK_PIXELS = 8;
/** Samples per segment for finding the clicked point of a path. */
const PATH_SAMPLES = 64;

export interface PathPoint {
  segment: number;
  u: number;
}

export class Picker {
  private readonly objects = new PickIndex();
  private readonly markers = new PickIndex();
  private objectsBuiltFor = -1; // object count the tree was built for
  private posesSeen = -1;
  private refits = 0;
  private markersSeen = -1;
  private readonly candidates: RayCandidate[] = [];
  private readonly probes: Mesh[];
  private readonly hits: Intersection[] = [];
  private readonly matrix = new Matrix4();
  private readonly q = new Quaternion();
  private readonly v = new Vector3();
  private readonly one = new Vector3(1, 1, 1);
  private readonly sphere = new Sphere();
  private readonly hit = new Vector3();
  private radius = OBJECT_RADIUS;
  private readonly tangent = new Float64Array(3);
  private pathPoints = new Float64Array(0);

  constructor(private readonly instances: InstanceLayer, private readonly overlays: OverlayLayer) {
    // One unattached mesh per type, and a camera's pyramid last (CAMERA_TYPE_INDEX): placed on a
    // candidate's pose for the exact ray test.
    this.probes = [...TYPES.map((t) => new Mesh(primitiveGeometry(t))), new Mesh(frustumPickGeometry())];
  }

  /**
   * The nearest object the ray hits, or −1. `poses` are the drawn poses; `posesVersion` changes
   * whenever they do, so the tree is refitted (or rebuilt) only when something moved.
   */
  objectAt(raycaster: Raycaster, poses: Float32Array, count: number, posesVersion: number): number {
    // Models can be larger than any primitive: the tree's spheres take the largest of them.
    const radius = Math.max(OBJECT_RADIUS, this.instances.models.largestRadius);
    if (count !== this.objectsBuiltFor || this.refits > 120 || radius !== this.radius || this.objects.worn) {
      this.radius = radius;
      this.objects.build(poses, POSE_STRIDE, count, radius);
      this.objectsBuiltFor = count;
      this.refits = 0;
    } else if (posesVersion !== this.posesSeen) {
      this.objects.refit(poses, POSE_STRIDE);
      this.refits++;
    }
    this.posesSeen = posesVersion;
    const ray = raycaster.ray;
    const found = this.objects.queryRay(ray.origin.toArray(), ray.direction.toArray(), 0, this.candidates);
    // Nearest possible surface first; stop once no candidate can beat the best hit.
    const order = this.candidates.slice(0, found).sort((a, b) => a.t - b.t);
    let best = -1;
    let bestDistance = Infinity;
    for (const c of order) {
      if (c.t - radius > bestDistance) break;
      const o = c.item * POSE_STRIDE;
      if (this.instances.typeIndexOf(c.item) === MODEL_TYPE) {
        const d = this.modelHit(raycaster, poses, c.item);
        if (d < bestDistance) {
          bestDistance = d;
          best = c.item;
        }
        continue;
      }
      const probe = this.probes[this.instances.typeIndexOf(c.item)] as Mesh;
      this.q.fromArray(poses, o + 3);
      this.v.fromArray(poses, o);
      probe.matrixWorld.copy(this.matrix.compose(this.v, this.q, this.one));
      this.hits.length = 0;
      probe.raycast(raycaster, this.hits);
      for (const hit of this.hits) {
        if (hit.distance < bestDistance) {
          bestDistance = hit.distance;
          best = c.item;
        }
      }
    }
    return best;
  }

  /** Distance along the ray to the model's bounding sphere at its pose, or Infinity (not loaded, missed). */
  private modelHit(raycaster: Raycaster, poses: Float32Array, index: number): number {
    const bounds = this.instances.models.boundsOf(index);
    if (!bounds) return Infinity;
    const o = index * POSE_STRIDE;
    this.q.fromArray(poses, o + 3);
    this.sphere.center.copy(bounds.center).applyQuaternion(this.q).add(this.v.fromArray(poses, o));
    this.sphere.radius = bounds.radius;
    const at = raycaster.ray.intersectSphere(this.sphere, this.hit);
    return at ? at.distanceTo(raycaster.ray.origin) : Infinity;
  }

  /**
   * Objects came or went in one run (list-splice.ts): the tree follows (PickIndex.splice) instead
   * of being built again over 100,000 objects on the next pointer move; the new objects' centres
   * come with the next refit, as the poses changed.
   */
  splice(splice: ListSplice): void {
    const { head, removed, inserted, tail } = splice;
    if (this.objectsBuiltFor !== head + removed + tail || !this.objects.splice(head, removed, inserted)) {
      this.objectsBuiltFor = -1;
      return;
    }
    this.objectsBuiltFor = head + inserted + tail;
  }

  /** The keyframe marker nearest the ray within PICK_PIXELS, front-most on a tie. */
  markerAt(raycaster: Raycaster, tanPerPixel: number): { object: number; key: number } | undefined {
    const o = this.overlays;
    if (!o.markers.visible || o.markerCount === 0) return undefined;
    if (o.markerVersion !== this.markersSeen) {
      this.markers.build(o.markerPositions, 3, o.markerCount, 0);
      this.markersSeen = o.markerVersion;
    }
    const ray = raycaster.ray;
    const found = this.markers.queryRay(ray.origin.toArray(), ray.direction.toArray(), PICK_PIXELS * tanPerPixel, this.candidates);
    let best: RayCandidate | undefined;
    for (let i = 0; i < found; i++) {
      const c = this.candidates[i] as RayCandidate;
      // Angular distance from the ray, i.e. pixels on screen; then nearer the camera.
      if (!best || c.off / c.t < best.off / best.t - 1e-9 || (Math.abs(c.off / c.t - best.off / best.t) <= 1e-9 && c.t < best.t)) best = c;
    }
    return best ? o.markerOwner(best.item) : undefined;
  }

  /**
   * The ends of the current key's tangent handle (P ± m/3, as drawn) in world space, or undefined
   * when the key has no tangent (straight paths, tangent length 0).
   */
  tangentEnds(m: PreparedMotion, key: number): { p: Vector3; plus: Vector3; minus: Vector3 } | undefined {
    if (segmentCount(m) === 0 || key < 0 || key >= m.keyCount) return undefined;
    keyTangent(m, key, this.tangent);
    const t = this.tangent;
    if (t[0] === 0 && t[1] === 0 && t[2] === 0) return undefined;
    const k = key * KEY_STRIDE;
    const p = new Vector3(m.keyPose[k], m.keyPose[k + 1], m.keyPose[k + 2]);
    const d = new Vector3(t[0], t[1], t[2]).divideScalar(3);
    return { p, plus: p.clone().add(d), minus: p.clone().sub(d) };
  }

  /**
   * The point of the path nearest the pointer on screen, within PICK_PIXELS: which segment and
   * where on it (curve parameter u). `toScreen` maps a world point to CSS pixels.
   */
  pathPointAt(m: PreparedMotion, camera: Camera, width: number, height: number, px: number, py: number): PathPoint | undefined {
    const segs = segmentCount(m);
    if (segs === 0) return undefined;
    const points = segs * PATH_SAMPLES + 1;
    if (this.pathPoints.length < points * 3) this.pathPoints = new Float64Array(points * 3);
    samplePath(m, PATH_SAMPLES, this.pathPoints, 0);
    const screen = new Float64Array(points * 3); // x, y in pixels, and whether in front
    for (let i = 0; i < points; i++) {
      this.v.fromArray(this.pathPoints, i * 3).project(camera);
      screen[i * 3] = (this.v.x + 1) / 2 * width;
      screen[i * 3 + 1] = (1 - this.v.y) / 2 * height;
      screen[i * 3 + 2] = this.v.z < 1 ? 1 : 0;
    }
    let best: PathPoint | undefined;
    let bestD = PICK_PIXELS;
    for (let i = 0; i + 1 < points; i++) {
      if (!screen[i * 3 + 2] || !screen[i * 3 + 5]) continue;
      const ax = screen[i * 3]!, ay = screen[i * 3 + 1]!;
      const bx = screen[i * 3 + 3]!, by = screen[i * 3 + 4]!;
      const lx = bx - ax, ly = by - ay;
      const l2 = lx * lx + ly * ly;
      const f = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * lx + (py - ay) * ly) / l2)) : 0;
      const d = Math.hypot(ax + f * lx - px, ay + f * ly - py);
      if (d < bestD) {
        bestD = d;
        const segment = Math.min(segs - 1, Math.floor(i / PATH_SAMPLES));
        best = { segment, u: (i - segment * PATH_SAMPLES + f) / PATH_SAMPLES };
      }
    }
    return best;
  }

  dispose(): void {
    for (const p of this.probes) p.geometry.dispose();
  }
}
