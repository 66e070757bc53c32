// time → pose for one object: the per-frame hot path. No allocation, no closures; the branches are
// on data prepared once (point segment, constant rotation, rotation mode), not on record kinds.

import { quatFromHalfAnglesXYZ } from '../math/quat.ts';
import { PIECE_STRIDE } from '../timing/inverse-table.ts';
import {
  KEY_STRIDE, SEG_CUBIC, SEG_DURATION, SEG_HALF_ACCEL, SEG_INV_DURATION, SEG_LENGTH, SEG_ROT, SEG_ROT_CONST,
  SEG_START, SEG_STRIDE, SEG_V0, type PreparedMotion,
} from './prepared-motion.ts';

export type PoseArray = Float32Array | Float64Array;

/** Writes x, y, z, qx, qy, qz, qw of object `m` at playhead tSec into out[o..o+6]. */
export function evaluatePose(m: PreparedMotion, tSec: number, out: PoseArray, o: number): void {
  const seg = m.seg;
  // Before the first travel (t ≤ 0, the first hold, a one-key object, or NaN): at key 0.
  if (m.keyCount < 2 || !(tSec > seg[SEG_START]!)) {
    writeKeyPose(m, 0, out, o);
    return;
  }
  const i = findSegment(m, tSec);
  const so = i * SEG_STRIDE;
  const tau = tSec - seg[so + SEG_START]!;
  if (!(tau < seg[so + SEG_DURATION]!)) {
    writeKeyPose(m, i + 1, out, o); // arrived: holding at key i + 1 (or a point segment)
    return;
  }
  let s = tau * (seg[so + SEG_V0]! + seg[so + SEG_HALF_ACCEL]! * tau);
  const length = seg[so + SEG_LENGTH]!;
  if (s > length) s = length;
  else if (s < 0) s = 0;
  const u = parameterAt(m, i, s);
  const c = so + SEG_CUBIC;
  out[o] = ((seg[c]! * u + seg[c + 1]!) * u + seg[c + 2]!) * u + seg[c + 3]!;
  out[o + 1] = ((seg[c + 4]! * u + seg[c + 5]!) * u + seg[c + 6]!) * u + seg[c + 7]!;
  out[o + 2] = ((seg[c + 8]! * u + seg[c + 9]!) * u + seg[c + 10]!) * u + seg[c + 11]!;
  writeRotation(m, i, tau * seg[so + SEG_INV_DURATION]!, out, o + 3);
}

function writeKeyPose(m: PreparedMotion, key: number, out: PoseArray, o: number): void {
  const p = m.keyPose, k = key * KEY_STRIDE;
  out[o] = p[k]!;
  out[o + 1] = p[k + 1]!;
  out[o + 2] = p[k + 2]!;
  out[o + 3] = p[k + 3]!;
  out[o + 4] = p[k + 4]!;
  out[o + 5] = p[k + 5]!;
  out[o + 6] = p[k + 6]!;
}

/** Largest segment whose travel starts at or before t (t is past the first start). Cached, then binary search. */
function findSegment(m: PreparedMotion, t: number): number {
  const seg = m.seg;
  const last = m.keyCount - 2;
  let i = m.cachedSegment;
  if (t >= seg[i * SEG_STRIDE + SEG_START]! && (i === last || t < seg[(i + 1) * SEG_STRIDE + SEG_START]!)) return i;
  let lo = 0, hi = last;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (seg[mid * SEG_STRIDE + SEG_START]! <= t) lo = mid;
    else hi = mid - 1;
  }
  i = lo;
  m.cachedSegment = i;
  return i;
}

/** u(s) on segment i: find the piece (cached, then binary search), evaluate its polynomial. */
function parameterAt(m: PreparedMotion, i: number, s: number): number {
  const pieces = m.pieces;
  const first = m.pieceStart[i]!, end = m.pieceStart[i + 1]!;
  let j = m.cachedPiece;
  if (!(j >= first && j < end && pieces[j * PIECE_STRIDE]! <= s && (j + 1 === end || s < pieces[(j + 1) * PIECE_STRIDE]!))) {
    let lo = first, hi = end - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (pieces[mid * PIECE_STRIDE]! <= s) lo = mid;
      else hi = mid - 1;
    }
    j = lo;
    m.cachedPiece = j;
  }
  const p = j * PIECE_STRIDE;
  let sigma = (s - pieces[p]!) * pieces[p + 1]!;
  if (sigma > 1) sigma = 1;
  else if (sigma < 0) sigma = 0;
  // Horner on the piece's degree-7 polynomial (PIECE_STRIDE = 10: sStart, 1/width, c0 … c7).
  const u = pieces[p + 2]! + sigma * (pieces[p + 3]! + sigma * (pieces[p + 4]! + sigma * (pieces[p + 5]! +
    sigma * (pieces[p + 6]! + sigma * (pieces[p + 7]! + sigma * (pieces[p + 8]! + sigma * pieces[p + 9]!))))));
  return u < 0 ? 0 : u > 1 ? 1 : u;
}

/** Orientation at fraction f of segment i into out[o..o+3]. */
function writeRotation(m: PreparedMotion, i: number, f: number, out: PoseArray, o: number): void {
  const seg = m.seg, so = i * SEG_STRIDE, r = so + SEG_ROT;
  if (seg[so + SEG_ROT_CONST] === 1) {
    const k = i * KEY_STRIDE + 3;
    out[o] = m.keyPose[k]!;
    out[o + 1] = m.keyPose[k + 1]!;
    out[o + 2] = m.keyPose[k + 2]!;
    out[o + 3] = m.keyPose[k + 3]!;
    return;
  }
  if (m.rotation === 'euler') {
    quatFromHalfAnglesXYZ(out, o, seg[r]! + f * seg[r + 3]!, seg[r + 1]! + f * seg[r + 4]!, seg[r + 2]! + f * seg[r + 5]!);
    return;
  }
  const theta = seg[r + 8]!, invSin = seg[r + 9]!;
  let w0 = 1 - f, w1 = f;
  if (invSin > 0) {
    w0 = Math.sin(w0 * theta) * invSin;
    w1 = Math.sin(w1 * theta) * invSin;
  }
  out[o] = w0 * seg[r]! + w1 * seg[r + 4]!;
  out[o + 1] = w0 * seg[r + 1]! + w1 * seg[r + 5]!;
  out[o + 2] = w0 * seg[r + 2]! + w1 * seg[r + 6]!;
  out[o + 3] = w0 * seg[r + 3]! + w1 * seg[r + 7]!;
}
