// A new key at a point of the path (double-click on a path, issue 6), placed so that the path and
// the timing change as little as they can:
// - position: the point of the old curve at the clicked parameter u of segment i;
// - speed: the speed the object had there, so both halves keep the old constant acceleration and
//   the object reaches every later key when it did before;
// - rotation: the orientation it had there (the segment's rotation runs on the time fraction, so the
//   two halves reproduce the old turn);
// - tangent lengths of the new key and its two neighbours: the three numbers that bring the new
//   curve closest to the old one, by least squares over the segments they touch. The Hermite curve
//   is linear in each key's tangent length, so this is a 3×3 linear system.
import { eulerXYZDegFromQuat } from '../math/quat.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../model/types.ts';
import { evaluatePose } from '../motion/evaluate.ts';
import { SEG_CUBIC, SEG_DURATION, SEG_START, SEG_STRIDE, type PreparedMotion } from '../motion/prepared-motion.ts';
import { timeAtDistanceOnSegment } from '../motion/query.ts';
import { easedSpeed } from '../timing/ease.ts';
import { computeTangents } from '../path/tangents.ts';
import { arcLength, quadratureTolerance, gaussPanel } from '../timing/arc-length.ts';
import { round3 } from '../math/round.ts';
import { FIELD_RANGES } from './fields.ts';
import { lookBetween } from './key-look.ts';

const SAMPLES = 24;

export interface PathInsertion {
  /** The object's keys with the new one at index `segment + 1`. */
  readonly keyframes: readonly Keyframe[];
  /** Index of the new key. */
  readonly key: number;
}

/** Inserts a key on segment `segment` at curve parameter u (0 < u < 1). */
export function insertOnPath(object: SceneObject, motion: PreparedMotion, segment: number, u: number): PathInsertion {
  const keys = object.keyframes;
  const n = keys.length;
  if (segment < 0 || segment >= n - 1) throw new RangeError(`no segment ${segment} (object has ${n} keys)`);
  const uu = Math.min(1 - 1e-6, Math.max(1e-6, u));
  const a = keys[segment]!, b = keys[segment + 1]!;
  const so = segment * SEG_STRIDE;
  const c = motion.seg;
  const co = so + SEG_CUBIC;

  // Where and when the object is at u.
  const point = cubicAt(c, co, uu);
  const s = arcLength(c, co, 0, uu, quadratureTolerance(gaussPanel(c, co, 0, 1)));
  const duration = c[so + SEG_DURATION]!;
  const v0 = motion.speeds[segment]!, v1 = motion.speeds[segment + 1]!;
  const tau = timeAtDistanceOnSegment(motion, segment, s);
  const used = duration > 0 ? easedSpeed(motion.ease[segment]!, tau, v0, v1, duration) : (v0 + v1) / 2;
  // In a run solved for a pin the new key joins key segment + 1's run: its typed speed is the one
  // that the run's factor turns into the speed used here, so the motion stays as it was.
  const factor = motion.speedSolved[segment + 1] === 1 && b.speed > 0 ? v1 / b.speed : 1;
  const speed = used / factor;
  const f = duration > 0 ? tau / duration : uu;

  let rotation: Vec3Tuple;
  if (motion.rotation === 'euler') {
    rotation = [0, 1, 2].map((k) => a.rotation[k]! + f * (b.rotation[k]! - a.rotation[k]!)) as unknown as Vec3Tuple;
  } else {
    const pose = new Float64Array(7);
    evaluatePose(motion, c[so + SEG_START]! + tau, pose, 0);
    rotation = eulerXYZDegFromQuat(pose, 3);
  }

  const inserted: Keyframe = {
    position: [round3(point[0]!), round3(point[1]!), round3(point[2]!)],
    rotation: [round3(rotation[0]), round3(rotation[1]), round3(rotation[2])],
    speed: clampField('speed', round3(speed)),
    tangent: 1,
    hold: 0,
    ...lookBetween(a, b, f, object.type),
    ...(a.ease === undefined ? {} : { ease: a.ease }), // both halves keep the segment's profile
  };
  const next = keys.slice();
  next.splice(segment + 1, 0, inserted);
  const scales = bestTangentScales(object, motion, next, segment, uu);
  if (scales) {
    next[segment] = { ...a, tangent: scales[0] };
    next[segment + 1] = { ...inserted, tangent: scales[1] };
    next[segment + 2] = { ...b, tangent: scales[2] };
  }
  return { keyframes: next, key: segment + 1 };
}

function clampField(field: 'speed' | 'tangent', v: number): number {
  const r = FIELD_RANGES[field];
  return Math.min(r.max, Math.max(r.min, v));
}

function cubicAt(c: Float64Array, o: number, u: number): number[] {
  return [0, 1, 2].map((a) => ((c[o + 4 * a]! * u + c[o + 4 * a + 1]!) * u + c[o + 4 * a + 2]!) * u + c[o + 4 * a + 3]!);
}

/**
 * Tangent lengths for new keys segment, segment + 1 (the new one) and segment + 2 that bring the
 * new path closest to the old one; undefined when the path has no tangents (straight) or nothing
 * better than the defaults is found.
 *
 * Two least-squares fits are tried: one pairs each sample of a new segment with the old curve at
 * the matching parameter (the two halves of the split segment cover [0, u] and [u, 1]); the other
 * pairs it with the nearest point of the old path and redoes the pairing four times (iterated
 * closest points). The candidate (or the defaults) with the smallest shape change wins: the
 * largest distance between the two paths, both ways, plus half the change in length (which catches
 * a path that doubles back along itself).
 */
function bestTangentScales(
  object: SceneObject, motion: PreparedMotion, next: readonly Keyframe[], segment: number, u: number,
): [number, number, number] | undefined {
  const kind = object.interpolation.path;
  const n = next.length;
  if (kind === 'linear' || n < 3) return undefined;
  const p = new Float64Array(3 * n);
  next.forEach((kf, i) => p.set(kf.position, 3 * i));
  const base = new Float64Array(3 * n);
  computeTangents(kind, p, new Float64Array(n).fill(1), n, base, new Float64Array(n));
  const unknown = [segment, segment + 1, segment + 2];
  const prior = [next[segment]!.tangent, 1, next[segment + 2]!.tangent];
  const old = motion.seg;
  const oldAt = (os: number, ou: number) => cubicAt(old, os * SEG_STRIDE + SEG_CUBIC, ou);

  // New segments touching an unknown key, with the old segment and parameter range each replaces.
  const spans: [number, number, number, number][] = [];
  if (segment >= 1) spans.push([segment - 1, segment - 1, 0, 1]);
  spans.push([segment, segment, 0, u], [segment + 1, segment, u, 1]);
  if (segment + 2 <= n - 2) spans.push([segment + 2, segment + 1, 0, 1]);

  // The stretch of the old path they replace, densely sampled.
  const oldPoints: number[] = [];
  for (let os = Math.max(0, segment - 1); os <= Math.min(motion.keyCount - 2, segment + 1); os++) {
    for (let j = 0; j <= 64; j++) oldPoints.push(...oldAt(os, j / 64));
  }
  const nearest = (points: readonly number[], x: number, y: number, z: number): number => {
    let bestD = Infinity;
    for (let j = 0; j < points.length; j += 3) {
      const d = (points[j]! - x) ** 2 + (points[j + 1]! - y) ** 2 + (points[j + 2]! - z) ** 2;
      if (d < bestD) bestD = d;
    }
    return Math.sqrt(bestD);
  };
  const nearestIndex = (x: number, y: number, z: number): number => {
    let best = 0, bestD = Infinity;
    for (let j = 0; j < oldPoints.length; j += 3) {
      const d = (oldPoints[j]! - x) ** 2 + (oldPoints[j + 1]! - y) ** 2 + (oldPoints[j + 2]! - z) ** 2;
      if (d < bestD) { bestD = d; best = j; }
    }
    return best;
  };

  const scaleOf = (key: number, k: readonly number[]): number => {
    const x = unknown.indexOf(key);
    return x >= 0 ? k[x]! : next[key]!.tangent;
  };
  const curvePoint = (ns: number, v: number, k: readonly number[]): number[] => {
    const h00 = 2 * v * v * v - 3 * v * v + 1, h10 = v * v * v - 2 * v * v + v;
    const h01 = -2 * v * v * v + 3 * v * v, h11 = v * v * v - v * v;
    const ka = scaleOf(ns, k), kb = scaleOf(ns + 1, k);
    return [0, 1, 2].map((axis) =>
      h00 * p[3 * ns + axis]! + h01 * p[3 * ns + 3 + axis]! + h10 * ka * base[3 * ns + axis]! + h11 * kb * base[3 * ns + 3 + axis]!);
  };

  /** One least-squares solve with each sample paired to target(ns, v, current point). */
  const fit = (k: readonly number[], target: (ns: number, v: number, at: number[], span: readonly number[]) => number[]): number[] | undefined => {
    const A = new Float64Array(9);
    const r = new Float64Array(3);
    let scale = 0;
    for (const span of spans) {
      const ns = span[0], ka = ns, kb = ns + 1;
      for (let j = 1; j < SAMPLES; j++) {
        const v = j / SAMPLES;
        const h00 = 2 * v * v * v - 3 * v * v + 1, h10 = v * v * v - 2 * v * v + v;
        const h01 = -2 * v * v * v + 3 * v * v, h11 = v * v * v - v * v;
        const goal = target(ns, v, curvePoint(ns, v, k), span);
        for (let axis = 0; axis < 3; axis++) {
          // Residual = known part + Σ coefficient_x · k_x over the unknown keys.
          const col = [0, 0, 0];
          let known = h00 * p[3 * ka + axis]! + h01 * p[3 * kb + axis]! - goal[axis]!;
          const ia = unknown.indexOf(ka), ib = unknown.indexOf(kb);
          const ta = base[3 * ka + axis]! * h10, tb = base[3 * kb + axis]! * h11;
          if (ia >= 0) col[ia] = col[ia]! + ta; else known += ta * next[ka]!.tangent;
          if (ib >= 0) col[ib] = col[ib]! + tb; else known += tb * next[kb]!.tangent;
          for (let x = 0; x < 3; x++) {
            r[x] = r[x]! - col[x]! * known;
            for (let y = 0; y < 3; y++) A[3 * x + y] = A[3 * x + y]! + col[x]! * col[y]!;
          }
          scale = Math.max(scale, Math.abs(col[0]!), Math.abs(col[1]!), Math.abs(col[2]!));
        }
      }
    }
    if (!(scale > 0)) return undefined;
    // A light pull towards the old values keeps the system solvable when a key's tangent hardly
    // shapes the curve (e.g. the keys are in a line).
    const lambda = 1e-6 * scale * scale * SAMPLES;
    for (let x = 0; x < 3; x++) {
      A[4 * x] = A[4 * x]! + lambda;
      r[x] = r[x]! + lambda * prior[x]!;
    }
    return solve3(A, r)?.map((v) => clampField('tangent', round3(v)));
  };

  const oldLength = polylineLength(oldPoints);
  /** How much the shape changes with lengths k (smaller is better). */
  const shapeChange = (k: readonly number[]): number => {
    const newPoints: number[] = [];
    for (const [ns] of spans) for (let j = 0; j <= 64; j++) newPoints.push(...curvePoint(ns, j / 64, k));
    let worst = 0;
    for (let j = 0; j < newPoints.length; j += 3) worst = Math.max(worst, nearest(oldPoints, newPoints[j]!, newPoints[j + 1]!, newPoints[j + 2]!));
    for (let j = 0; j < oldPoints.length; j += 3) worst = Math.max(worst, nearest(newPoints, oldPoints[j]!, oldPoints[j + 1]!, oldPoints[j + 2]!));
    return worst + Math.abs(polylineLength(newPoints) - oldLength) / 2;
  };

  const candidates: number[][] = [];
  const byParameter = fit(prior, (_ns, v, _at, span) => oldAt(span[1]!, span[2]! + v * (span[3]! - span[2]!)));
  if (byParameter) candidates.push(byParameter);
  let closest: number[] | undefined = byParameter ?? prior;
  for (let round = 0; round < 4 && closest; round++) {
    closest = fit(closest, (_ns, _v, at) => {
      const o = nearestIndex(at[0]!, at[1]!, at[2]!);
      return [oldPoints[o]!, oldPoints[o + 1]!, oldPoints[o + 2]!];
    });
    if (closest) candidates.push(closest);
  }
  let best: number[] | undefined;
  let bestScore = shapeChange(prior);
  for (const k of candidates) {
    const score = shapeChange(k);
    if (score < bestScore) { bestScore = score; best = k; }
  }
  return best ? [best[0]!, best[1]!, best[2]!] : undefined;
}

function polylineLength(points: readonly number[]): number {
  let sum = 0;
  for (let j = 3; j < points.length; j += 3) {
    sum += Math.hypot(points[j]! - points[j - 3]!, points[j + 1]! - points[j - 2]!, points[j + 2]! - points[j - 1]!);
  }
  return sum;
}

/** Cramer's rule for the 3×3 system A x = r; undefined when A is (nearly) singular. */
function solve3(A: Float64Array, r: Float64Array): number[] | undefined {
  const det = (m: ArrayLike<number>) =>
    m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) - m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) + m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!);
  const d = det(A);
  if (!(Math.abs(d) > 1e-300) || !Number.isFinite(d)) return undefined;
  const out: number[] = [];
  for (let col = 0; col < 3; col++) {
    const m = Array.from(A);
    for (let row = 0; row < 3; row++) m[3 * row + col] = r[row]!;
    out.push(det(m) / d);
  }
  return out.every(Number.isFinite) ? out : undefined;
}
