// How long an object's motion lasts (holds included), without preparing it for playback: the scene
// validator and the editor's edit check need it for every object, and the arc-length tables that
// prepare builds are the expensive part. A cheap upper bound comes first (the control polygon of
// each Bézier segment is at least as long as the curve); only objects whose bound passes the limit
// get their exact length, by the same quadrature and in the same order as core/motion/prepare.ts,
// so the number is the one playback uses. A closed path's segment from the last key back to key 0
// counts like any other (path/motion-segments.ts).
import type { PathInterpolation } from '../model/types.ts';
import { CUBIC_STRIDE } from '../path/hermite.ts';
import { MotionSegments } from '../path/motion-segments.ts';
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
  /** Whether the path runs on from the last key back to key 0 (path/closed-keys.ts isClosed). */
  readonly closed: boolean;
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
  const { segments, cubic: c } = scratch;
  const count = segments.reset(input.path, input.positions, input.tangentScales, n, input.closed);
  let bound = holds;
  const p = input.positions;
  for (let i = 0; i < count; i++) {
    const a = 3 * i, b = i + 1 === n ? 0 : a + 3;
    if (p[a] === p[b] && p[a + 1] === p[b + 1] && p[a + 2] === p[b + 2]) continue; // a point: no travel
    // Power basis → Bézier (per axis Q = a u³ + b u² + c u + d): B0 = d, B1 = d + c/3,
    // B2 = d + (2c + b)/3, B3 = a + b + c + d; the polygon B0 B1 B2 B3 is at least as long as the curve.
    segments.cubic(i, c, 0);
    const polygon = Math.hypot(c[2]! / 3, c[6]! / 3, c[10]! / 3)
      + Math.hypot((c[2]! + c[1]!) / 3, (c[6]! + c[5]!) / 3, (c[10]! + c[9]!) / 3)
      + Math.hypot(c[0]! + (2 * c[1]! + c[2]!) / 3, c[4]! + (2 * c[5]! + c[6]!) / 3, c[8]! + (2 * c[9]! + c[10]!) / 3);
    bound += (2 * polygon) / (input.speeds[i]! + input.speeds[i + 1 === n ? 0 : i + 1]!);
  }
  bound *= BOUND_SLACK;
  return bound > limitSec ? exactDurationSec(input, scratch) : bound;
}

/**
 * The duration as core/motion/prepare.ts lays it out: hold h_0, segment 0, hold h_1, …, hold h_{n−1},
 * and for a closed path the segment back to key 0 (whose hold is the one at the start).
 */
export function exactDurationSec(input: TimingInput, scratch: DurationScratch = SHARED): number {
  const n = input.count;
  const { segments, cubic } = scratch;
  const count = segments.reset(input.path, input.positions, input.tangentScales, n, input.closed);
  let t = 0;
  for (let i = 0; i < n; i++) {
    t += input.holds[i]!;
    if (i >= count) break;
    segments.cubic(i, cubic, 0);
    t += segmentDurationSec(segmentLength(cubic, 0), input.speeds[i]!, input.speeds[i + 1 === n ? 0 : i + 1]!);
  }
  return t;
}

/** Buffers reused from object to object (the check runs over up to 100,000 objects). */
export class DurationScratch {
  readonly cubic = new Float64Array(CUBIC_STRIDE);
  readonly segments = new MotionSegments();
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

  input(path: PathInterpolation, count: number, closed: boolean): TimingInput {
    return { path, count, positions: this.positions, tangentScales: this.tangentScales, speeds: this.speeds, holds: this.holds, closed };
  }
}
