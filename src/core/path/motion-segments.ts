// The cubic segments a motion runs through, built as core/motion/prepare.ts builds them, for the
// checks that need their lengths without preparing playback: the duration limit (timing/duration.ts)
// and the pins (model/pin-check.ts). A closed path has one segment more, from the last key back to
// key 0 (path/closed-keys.ts); centripetal segments come from path/centripetal.ts. Same tangents,
// same cubics, same order of operations as prepare, so the lengths are the ones playback uses.
import type { PathInterpolation } from '../model/types.ts';
import { centripetalSegment } from './centripetal.ts';
import { hermiteCoefficients, linearCoefficients } from './hermite.ts';
import { computeTangents } from './tangents.ts';

/** Segments through n keys: n − 1, and for a closed path (n ≥ 2) one more, key n − 1 back to key 0. */
export const motionSegmentCount = (n: number, closed: boolean): number => (n < 2 ? 0 : closed ? n : n - 1);

/** One object's segments at a time; the buffers are reused from object to object. */
export class MotionSegments {
  private kind: PathInterpolation = 'linear';
  private closed = false;
  private n = 0;
  private positions: Float64Array = new Float64Array(0);
  private scales: Float64Array = new Float64Array(0);
  private tangents = new Float64Array(0);
  private work = new Float64Array(0);
  // The closing segment's two ends (key n − 1, key 0) side by side, as prepare lays them out.
  private readonly endPoints = new Float64Array(6);
  private readonly endTangents = new Float64Array(6);
  private readonly m = new Float64Array(6);

  /**
   * Readies the segments through n keys (`positions` xyz each, `scales` their `tangent` factors);
   * `closed` as path/closed-keys.ts isClosed says. Returns the segment count. The arrays are read,
   * not copied: keep them unchanged until the last cubic() call.
   */
  reset(kind: PathInterpolation, positions: Float64Array, scales: Float64Array, n: number, closed: boolean): number {
    this.kind = kind;
    this.closed = closed && n >= 2;
    this.n = n;
    this.positions = positions;
    this.scales = scales;
    if (this.tangents.length < 3 * n) this.tangents = new Float64Array(3 * n);
    if (this.work.length < n) this.work = new Float64Array(n);
    if (kind !== 'centripetal') computeTangents(kind, positions, scales, n, this.tangents, this.work, this.closed);
    return motionSegmentCount(n, this.closed);
  }

  /** Segment i's power-basis cubic into out[o..o+11] (hermite.ts layout). */
  cubic(i: number, out: Float64Array, o: number): void {
    const { n, positions: p } = this;
    const closing = i === n - 1; // only a closed path has it
    let points = p, at = 3 * i;
    if (closing) {
      this.endPoints.set(p.subarray(3 * i, 3 * i + 3), 0);
      this.endPoints.set(p.subarray(0, 3), 3);
      points = this.endPoints;
      at = 0;
    }
    if (n < 3 || this.kind === 'linear') linearCoefficients(points, at, out, o);
    else if (this.kind === 'centripetal') centripetalSegment(p, this.scales, n, this.closed, i, out, o, this.m);
    else if (!closing) hermiteCoefficients(p, at, this.tangents, at, out, o);
    else {
      this.endTangents.set(this.tangents.subarray(3 * i, 3 * i + 3), 0);
      this.endTangents.set(this.tangents.subarray(0, 3), 3);
      hermiteCoefficients(points, 0, this.endTangents, 0, out, o);
    }
  }
}
