// How long an object's motion lasts (holds included), without preparing it for playback: the scene
// validator and the editor's edit check need it for every object, and the arc-length tables that
// prepare builds are the expensive part. A cheap upper bound comes first (the control polygon of
// each Bézier segment is at least as long as the curve); only objects whose bound passes the limit
// get their exact length, by the same quadrature and in the same order as core/motion/prepare.ts,
// so the number is the one playback uses.
import type { PathInterpolation } from '../model/types.ts';
import { CUBIC_STRIDE, hermiteCoefficients, linearCoefficients } from '../path/hermite.ts';
import { computeTangents } from '../path/tangents.ts';
import { segmentLength } from './arc-length.ts';
import { segmentDurationSec } from './speed-profile.ts';

/** One object's timing inputs, flat per key: xyz in `positions` (3 per key), the rest one per key. */
export interface TimingInput {
  readonly path: PathInterpolation;
  readonly count: number;
  readonly positions: Float64Array;
  readonly tangentScales: Float64Array;
  readonly speeds: Float64Array;
  readonly holds: Float64Array;
}

/**
 * Rounding (in the quadrature, and in sums taken in another order than prepare's) may put the
 * exact duration a few ulps above the bound; this covers it with room to spare (1e5 keys make at
 * most ~1e-11 of relative error).
 */
const BOUND_SLACK = 1 + 1e-9;

/**
 * The object's duration when it may pass `limitSec`, else a number ≤ limitSec that is not the
 * duration (a bound). Callers only compare the result with the limit, and report it when over.
 * The segments must all end (speeds adding up to more than 0 where keys lie apart).
 */
export function durationBeyondSec(input: TimingInput, limitSec: number, scratch: DurationScratch = SHARED): number {
  const n = input.count;
  let holds = 0;
  for (let i = 0; i < n; i++) holds += input.holds[i]!;
  if (holds > limitSec) return exactDurationSec(input, scratch);
  const tangents = scratch.tangents(n);
  computeTangents(input.path, input.positions, input.tangentScales, n, tangents, scratch.work(n));
  let bound = holds;
  const p = input.positions;
  for (let i = 0; i + 1 < n; i++) {
    const a = 3 * i, b = a + 3;
    if (p[a] === p[b] && p[a + 1] === p[b + 1] && p[a + 2] === p[b + 2]) continue; // a point: no travel
    // Hermite → Bézier: B1 = P0 + m0 / 3, B2 = P1 − m1 / 3; the polygon P0 B1 B2 P1 is at least as long as the curve.
    const dx = p[b]! - p[a]!, dy = p[b + 1]! - p[a + 1]!, dz = p[b + 2]! - p[a + 2]!;
    const m0x = tangents[a]! / 3, m0y = tangents[a + 1]! / 3, m0z = tangents[a + 2]! / 3;
    const m1x = tangents[b]! / 3, m1y = tangents[b + 1]! / 3, m1z = tangents[b + 2]! / 3;
    const polygon = Math.hypot(m0x, m0y, m0z) + Math.hypot(dx - m0x - m1x, dy - m0y - m1y, dz - m0z - m1z) + Math.hypot(m1x, m1y, m1z);
    bound += (2 * polygon) / (input.speeds[i]! + input.speeds[i + 1]!);
  }
  bound *= BOUND_SLACK;
  return bound > limitSec ? exactDurationSec(input, scratch) : bound;
}

/** The duration as core/motion/prepare.ts lays it out: hold h_0, segment 0, hold h_1, …, hold h_{n−1}. */
export function exactDurationSec(input: TimingInput, scratch: DurationScratch = SHARED): number {
  const n = input.count;
  const p = input.positions;
  const tangents = scratch.tangents(n);
  computeTangents(input.path, p, input.tangentScales, n, tangents, scratch.work(n));
  const straight = n < 3 || input.path === 'linear';
  const cubic = scratch.cubic;
  let t = 0;
  for (let i = 0; i < n; i++) {
    t += input.holds[i]!;
    if (i === n - 1) break;
    if (straight) linearCoefficients(p, 3 * i, cubic, 0);
    else hermiteCoefficients(p, 3 * i, tangents, 3 * i, cubic, 0);
    t += segmentDurationSec(segmentLength(cubic, 0), input.speeds[i]!, input.speeds[i + 1]!);
  }
  return t;
}

/** Buffers reused from object to object (the check runs over up to 100,000 objects). */
export class DurationScratch {
  readonly cubic = new Float64Array(CUBIC_STRIDE);
  private t = new Float64Array(0);
  private w = new Float64Array(0);

  tangents(n: number): Float64Array {
    if (this.t.length < 3 * n) this.t = new Float64Array(3 * n);
    return this.t;
  }

  work(n: number): Float64Array {
    if (this.w.length < n) this.w = new Float64Array(n);
    return this.w;
  }
}

const SHARED = new DurationScratch();

/** Buffers for one object's TimingInput, grown as needed and reused. */
export class TimingBuffers {
  positions = new Float64Array(0);
  tangentScales = new Float64Array(0);
  speeds = new Float64Array(0);
  holds = new Float64Array(0);

  /** Room for n keys. */
  reserve(n: number): void {
    if (this.speeds.length >= n) return;
    this.positions = new Float64Array(3 * n);
    this.tangentScales = new Float64Array(n);
    this.speeds = new Float64Array(n);
    this.holds = new Float64Array(n);
  }

  input(path: PathInterpolation, count: number): TimingInput {
    return { path, count, positions: this.positions, tangentScales: this.tangentScales, speeds: this.speeds, holds: this.holds };
  }
}
