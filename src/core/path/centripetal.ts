// Centripetal Catmull-Rom (Yuksel, Schaefer and Keyser, CAD 2011; issue 12 §0): the segment from
// P1 to P2 is the Catmull-Rom curve through P0 … P3 with knot spacing dt_j = |P_{j+1} − P_j|^0.5,
// written as a Hermite cubic on u ∈ [0, 1]. The formulas and the guards for (nearly) coincident
// points are three.js' CatmullRomCurve3 with curveType 'centripetal' (initNonuniformCatmullRom),
// in the same order of operations, so interior segments match it to rounding:
//   t1 = ((P1 − P0)/dt0 − (P2 − P0)/(dt0 + dt1) + (P2 − P1)/dt1) · dt1
//   t2 = ((P2 − P1)/dt1 − (P3 − P1)/(dt1 + dt2) + (P3 − P2)/dt2) · dt1
// An open path's end segments use the reflected point P_{−1} = 2 P0 − P1 (and P_n = 2 P_{n−1} − P_{n−2}),
// as three does; a closed path wraps around. Each key's `tangent` factor scales its two Hermite
// tangents. Two keys at exactly the same position make a point segment (SPEC §2), as for the other types.
import { hermiteCoefficients } from './hermite.ts';

const MIN_KNOT = 1e-4;

/**
 * Segment i (key i to key i + 1, indices modulo n when closed) as power-basis cubic coefficients
 * into out[o..o+11]; its two Hermite tangents into mOut[mo..mo+5] (m0 then m1) when given.
 * positions holds the n keys (n ≥ 2), xyz each.
 */
export function centripetalSegment(
  positions: Float64Array, scales: Float64Array, n: number, closed: boolean, i: number,
  out: Float64Array, o: number, mOut: Float64Array,
): void {
  const i1 = i % n, i2 = (i + 1) % n;
  const i0 = closed ? (i - 1 + n) % n : i - 1;
  const i3 = closed ? (i + 2) % n : i + 2;
  const p = POINTS;
  for (let a = 0; a < 3; a++) {
    const x1 = positions[3 * i1 + a]!, x2 = positions[3 * i2 + a]!;
    p[3 + a] = x1;
    p[6 + a] = x2;
    p[a] = i0 >= 0 ? positions[3 * i0 + a]! : x1 - positions[3 * i2 + a]! + x1;
    p[9 + a] = i3 < n ? positions[3 * i3 + a]! : x2 - x1 + x2;
  }
  let dt0 = Math.pow(dist2(p, 0, 3), 0.25);
  let dt1 = Math.pow(dist2(p, 3, 6), 0.25);
  let dt2 = Math.pow(dist2(p, 6, 9), 0.25);
  if (dt1 < MIN_KNOT) dt1 = 1.0;
  if (dt0 < MIN_KNOT) dt0 = dt1;
  if (dt2 < MIN_KNOT) dt2 = dt1;
  const k1 = scales[i1]!, k2 = scales[i2]!;
  for (let a = 0; a < 3; a++) {
    const x0 = p[a]!, x1 = p[3 + a]!, x2 = p[6 + a]!, x3 = p[9 + a]!;
    let t1 = (x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1;
    let t2 = (x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2;
    t1 *= dt1;
    t2 *= dt1;
    mOut[a] = t1 * k1;
    mOut[3 + a] = t2 * k2;
  }
  SEGMENT_POINTS.set(p.subarray(3, 9));
  hermiteCoefficients(SEGMENT_POINTS, 0, mOut, 0, out, o);
}

// Scratch for the four points and the segment's ends (prepare time only, one object at a time).
const POINTS = new Float64Array(12);
const SEGMENT_POINTS = new Float64Array(6);

function dist2(p: Float64Array, a: number, b: number): number {
  const dx = p[a]! - p[b]!, dy = p[a + 1]! - p[b + 1]!, dz = p[a + 2]! - p[b + 2]!;
  return dx * dx + dy * dy + dz * dz;
}
