// What View ▸ Colour paths by ▸ speed / acceleration colours a path with (issue 13 §4): the
// engine's own speed, or the magnitude of its tangential acceleration, at the points samplePath
// draws (uniform curve parameter u per segment, then the last key). For each point the arc length
// to u gives s, the ease's inverse gives the time τ there (timing/ease.ts), and the profile the value.
import { arcLength, gaussPanel, quadratureTolerance } from '../timing/arc-length.ts';
import { easedAcceleration, easedSpeed } from '../timing/ease.ts';
import { SEG_CUBIC, SEG_DURATION, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { timeAtDistanceOnSegment } from './query.ts';

export type PathValueKind = 'speed' | 'acceleration';

/**
 * Values at the points of samplePath(m, samplesPerSegment, …) into out from offset (room for
 * segmentCount · samplesPerSegment + 1). Speed in units/s, acceleration |a| in units/s². A point
 * segment (no travel) gives the speed at its key and no acceleration. Returns the count.
 */
export function samplePathValues(m: PreparedMotion, samplesPerSegment: number, kind: PathValueKind, out: Float32Array | Float64Array, offset: number): number {
  const segs = m.keyCount - 1;
  let o = offset;
  for (let i = 0; i < segs; i++) {
    const so = i * SEG_STRIDE, c = so + SEG_CUBIC;
    const T = m.seg[so + SEG_DURATION]!;
    const v0 = m.speeds[i]!, v1 = m.speeds[i + 1]!, ease = m.ease[i]!;
    const tol = quadratureTolerance(gaussPanel(m.seg, c, 0, 1));
    const L = m.seg[so + SEG_LENGTH]!;
    for (let k = 0; k < samplesPerSegment; k++, o++) {
      if (!(T > 0)) {
        out[o] = kind === 'speed' ? v0 : 0;
        continue;
      }
      const u = k / samplesPerSegment;
      const s = k === 0 ? 0 : Math.min(L, arcLength(m.seg, c, 0, u, tol));
      const tau = timeAtDistanceOnSegment(m, i, s);
      out[o] = kind === 'speed' ? easedSpeed(ease, tau, v0, v1, T) : Math.abs(easedAcceleration(ease, tau, v0, v1, T));
    }
  }
  const last = m.keyCount - 1;
  if (kind === 'speed') out[o] = m.speeds[last]!;
  else out[o] = segs > 0 && m.seg[(segs - 1) * SEG_STRIDE + SEG_DURATION]! > 0
    ? Math.abs(easedAcceleration(m.ease[segs - 1]!, Infinity, m.speeds[segs - 1]!, m.speeds[last]!, m.seg[(segs - 1) * SEG_STRIDE + SEG_DURATION]!))
    : 0;
  return segs * samplesPerSegment + 1;
}

/** The legend's range: the smallest and largest of `count` values from offset. */
export function valueRange(values: ArrayLike<number>, offset: number, count: number): { min: number; max: number } {
  let min = Infinity, max = -Infinity;
  for (let k = offset; k < offset + count; k++) {
    const v = values[k]!;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return count > 0 ? { min, max } : { min: 0, max: 0 };
}
