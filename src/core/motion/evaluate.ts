// time → pose: the per-frame hot path. As in three.js' Interpolant, the work for the current
// interval is done once when the playhead enters it: the phase (a hold, or travel on one segment)
// and the arc-length piece are copied into a small "hot record", and each frame reads only that
// record. A scene keeps all hot records in one array, so a frame streams through memory instead of
// chasing each object's tables. No allocation, no closures; branches only on prepared data.
//
// What a frame reads comes first in the record and nothing it does not need sits between: a
// travelling object with Euler rotation reads the first 37 of its 44 numbers, and a frame writes
// nothing back (only an oriented object stores u and s for orient.ts).

import { quatFromHalfAnglesIn } from '../math/quat.ts';
import { EASE_SMOOTH } from '../timing/ease.ts';
import { PIECE_STRIDE } from '../timing/inverse-table.ts';
import { hasPieces, writePiece } from './pieces.ts';
import {
  KEY_STRIDE, SEG_CUBIC, SEG_DURATION, SEG_HALF_ACCEL, SEG_LENGTH, SEG_ROT_CONST, SEG_START, SEG_STRIDE, segmentAt,
  type PreparedMotion,
} from './prepared-motion.ts';

export type PoseArray = Float32Array | Float64Array;

const HALF_DEG_TO_RAD = Math.PI / 360;
/** The rotation's numbers of this frame's object: euler half angles, or slerp's fraction (single-threaded, not re-entrant). */
const ROTATION_NUMBERS = new Float64Array(3);

// Hot record layout. The fields orient.ts reads after a frame's evaluation are exported.
const H_T0 = 0; // the record is valid for t0 ≤ t < t1
const H_T1 = 1;
/** PHASE_HOLD, PHASE_HOLD_POSED, PHASE_LINEAR or PHASE_SMOOTH: a hold, or travel with that speed profile. */
export const H_PHASE = 2;
export const H_START = 3; // travel start (s)
export const H_V0 = 4;
/** Linear: (v1 − v0) / 2T, half the acceleration; smooth: (v1 − v0) · T (timing/ease.ts). */
export const H_ACCEL = 5;
export const H_INV_DURATION = 6;
// The piece is valid for sStart ≤ s < S1. The first piece starts at 0 and the last ends at the
// segment's length L (not at ∞), so an s inside the window needs no clamp to [0, L]: the frame
// makes one test for both, and only an s outside takes the slow path that clamps and looks up.
const H_S1 = 7;
const H_PIECE = 8; // sStart, 1/width, c0 … c7 (PIECE_STRIDE numbers)
export const H_CUBIC = H_PIECE + PIECE_STRIDE; // 12 coefficients (the current segment's, copied)
const H_ROT_KIND = H_CUBIC + 12; // ROT_CONST, ROT_EULER or ROT_SLERP
const H_ROT = H_ROT_KIND + 1; // hold: the pose (7); const: q (4); euler: half angles (6); slerp: q0, q1, θ, 1/sin θ
/** Travel: the segment; hold: the key. Read when a piece is looked up, not per frame. */
export const H_SEGMENT = H_ROT + 10;
/**
 * Travel: the curve parameter u and the distance s along the segment of the last evaluation
 * (written for orient.ts in POSE_POSITION mode; s is also where a piece lookup gets its s).
 */
export const H_U = H_SEGMENT + 1;
export const H_S = H_U + 1;
export const HOT_STRIDE = H_S + 1;

/** A hold; PHASE_HOLD_POSED: a hold whose pose the scene loop has written into its output buffer (scene-motion.ts). */
export const PHASE_HOLD = 0;
const PHASE_HOLD_POSED = 1;
const PHASE_LINEAR = 2;
const PHASE_SMOOTH = 3;
const ROT_CONST = 0;
const ROT_EULER = 1;
const ROT_SLERP = 2;

/** What evaluateWithHot writes (its `mode`). */
export const POSE_WRITE = 0; // the pose (any single evaluation)
export const POSE_MARK = 1; // the pose, and a hold marked as standing in this output (the scene loop, a buffer it did not write last)
export const POSE_SKIP_HELD = 2; // as POSE_MARK, but a hold already marked is skipped (the scene loop, the buffer it wrote last frame)
export const POSE_POSITION = 3; // the position only, and u and s into the hot record (an object orient.ts turns)

/** Marks a hot record as empty, so the next evaluation loads it. */
export function clearHotRecord(hot: Float64Array, h: number): void {
  hot[h + H_T0] = Infinity;
  hot[h + H_T1] = -Infinity;
}

/** Whether the hot record holds a hold (at key hot[h + H_SEGMENT]) rather than travel. */
export function inHold(hot: Float64Array, h: number): boolean {
  return hot[h + H_PHASE]! < PHASE_LINEAR;
}

/**
 * Writes x, y, z, qx, qy, qz, qw of object `m` at playhead tSec into out[o..o+6], using (and
 * refreshing) the hot record at hot[h..h+HOT_STRIDE). `mode` is for the scene loop: a hold writes
 * the same 7 numbers every frame, so once they stand in the loop's output it may skip them; an
 * object in `path` or `look-at` mode needs no typed rotation (orient.ts overwrites it).
 * The frame is one call per object with its arithmetic written out here rather than in helpers:
 * V8 inlines only up to a budget of bytecode per caller, and a call it does not inline passes
 * and returns numbers boxed, an allocation each (quatFromHalfAnglesXYZ, slerp and the piece
 * lookup fit the budget together).
 */
export function evaluateWithHot(m: PreparedMotion, tSec: number, hot: Float64Array, h: number, out: PoseArray, o: number, mode = POSE_WRITE): void {
  if (!(tSec >= hot[h + H_T0]! && tSec < hot[h + H_T1]!)) loadPhase(m, tSec, hot, h);
  const phase = hot[h + H_PHASE]!;
  if (phase < PHASE_LINEAR) {
    if (mode === POSE_POSITION) {
      out[o] = hot[h + H_ROT]!;
      out[o + 1] = hot[h + H_ROT + 1]!;
      out[o + 2] = hot[h + H_ROT + 2]!;
      return;
    }
    if (phase === PHASE_HOLD_POSED && mode === POSE_SKIP_HELD) return;
    writeHold(hot, h, out, o);
    hot[h + H_PHASE] = mode === POSE_WRITE ? PHASE_HOLD : PHASE_HOLD_POSED;
    return;
  }
  const tau = tSec - hot[h + H_START]!;
  let s: number;
  if (phase === PHASE_SMOOTH) {
    // s(τ) = v0 τ + (v1 − v0) T (x³ − x⁴/2), x = τ / T.
    const x = tau * hot[h + H_INV_DURATION]!;
    s = tau * hot[h + H_V0]! + hot[h + H_ACCEL]! * x * x * x * (1 - 0.5 * x);
  } else {
    s = tau * (hot[h + H_V0]! + hot[h + H_ACCEL]! * tau);
  }
  if (!(s >= hot[h + H_PIECE]! && s < hot[h + H_S1]!)) {
    // Through the record, not as an argument: a number passed to a call is boxed (an allocation).
    hot[h + H_S] = s;
    clampAndLoadPiece(m, hot, h);
    s = hot[h + H_S]!;
  }
  const p = h + H_PIECE;
  let sigma = (s - hot[p]!) * hot[p + 1]!;
  if (sigma > 1) sigma = 1;
  else if (sigma < 0) sigma = 0;
  // Horner on the piece's degree-7 polynomial u(σ).
  let u = hot[p + 2]! + sigma * (hot[p + 3]! + sigma * (hot[p + 4]! + sigma * (hot[p + 5]! +
    sigma * (hot[p + 6]! + sigma * (hot[p + 7]! + sigma * (hot[p + 8]! + sigma * hot[p + 9]!))))));
  if (u < 0) u = 0;
  else if (u > 1) u = 1;
  const c = h + H_CUBIC;
  out[o] = ((hot[c]! * u + hot[c + 1]!) * u + hot[c + 2]!) * u + hot[c + 3]!;
  out[o + 1] = ((hot[c + 4]! * u + hot[c + 5]!) * u + hot[c + 6]!) * u + hot[c + 7]!;
  out[o + 2] = ((hot[c + 8]! * u + hot[c + 9]!) * u + hot[c + 10]!) * u + hot[c + 11]!;
  if (mode === POSE_POSITION) {
    hot[h + H_U] = u;
    hot[h + H_S] = s;
    return;
  }
  const r = h + H_ROT;
  const kind = hot[h + H_ROT_KIND];
  if (kind === ROT_CONST) {
    out[o + 3] = hot[r]!;
    out[o + 4] = hot[r + 1]!;
    out[o + 5] = hot[r + 2]!;
    out[o + 6] = hot[r + 3]!;
    return;
  }
  const f = tau * hot[h + H_INV_DURATION]!;
  if (kind === ROT_EULER) {
    // Through an array, not as arguments (quatFromHalfAnglesIn says why).
    ROTATION_NUMBERS[0] = hot[r]! + f * hot[r + 3]!;
    ROTATION_NUMBERS[1] = hot[r + 1]! + f * hot[r + 4]!;
    ROTATION_NUMBERS[2] = hot[r + 2]! + f * hot[r + 5]!;
    quatFromHalfAnglesIn(ROTATION_NUMBERS, 0, out, o + 3);
  } else {
    ROTATION_NUMBERS[0] = f;
    slerp(hot, r, ROTATION_NUMBERS, out, o + 3);
  }
}

/** As evaluateWithHot without the typed rotation (POSE_POSITION), for an object whose orientation orient.ts writes. */
export function evaluatePositionWithHot(m: PreparedMotion, tSec: number, hot: Float64Array, h: number, out: PoseArray, o: number): void {
  evaluateWithHot(m, tSec, hot, h, out, o, POSE_POSITION);
}

/**
 * Travel: the engine's speed ds/dt at tSec on the loaded segment, of its own profile (the
 * derivative of arcLengthAt's s(τ)): linear v0 + 2·(half acceleration)·τ, smooth v0 + (v1 − v0)(3x² − 2x³).
 */
export function speedWithHot(hot: Float64Array, h: number, tSec: number): number {
  const tau = tSec - hot[h + H_START]!;
  if (hot[h + H_PHASE] === PHASE_SMOOTH) {
    const invT = hot[h + H_INV_DURATION]!, x = tau * invT;
    return hot[h + H_V0]! + hot[h + H_ACCEL]! * invT * x * x * (3 - 2 * x);
  }
  return hot[h + H_V0]! + 2 * hot[h + H_ACCEL]! * tau;
}

function writeHold(hot: Float64Array, h: number, out: PoseArray, o: number): void {
  const r = h + H_ROT;
  out[o] = hot[r]!;
  out[o + 1] = hot[r + 1]!;
  out[o + 2] = hot[r + 2]!;
  out[o + 3] = hot[r + 3]!;
  out[o + 4] = hot[r + 4]!;
  out[o + 5] = hot[r + 5]!;
  out[o + 6] = hot[r + 6]!;
}

/**
 * hot[h + H_S], an s outside the piece's window: clamped to [0, L] there, and the piece that holds it
 * written in with its window (pieces.ts derives it from the segment's shape).
 */
function clampAndLoadPiece(m: PreparedMotion, hot: Float64Array, h: number): void {
  const i = hot[h + H_SEGMENT]!;
  const length = m.seg[i * SEG_STRIDE + SEG_LENGTH]!;
  let s = hot[h + H_S]!;
  if (s > length) s = length;
  else if (s < 0) s = 0;
  hot[h + H_S] = s;
  if (s >= hot[h + H_PIECE]! && s < hot[h + H_S1]!) return;
  if (s === 0 && !hasPieces(m, i)) writeStartPiece(hot, h + H_PIECE, h + H_S1);
  else writePiece(m, i, hot, h + H_S, h + H_PIECE, h + H_S1);
}

/**
 * At the very start of a segment u is 0, and that needs no arc-length table: a segment's first
 * piece starts at s = 0 with c0 = u(0) = 0 exactly (timing/inverse-table.ts interpolates at σ = 0),
 * so this piece (σ = 0, every coefficient 0) gives the same u, bit for bit. Its window [0, 0) holds
 * no s, so the next s loads the real piece. An open poses every object at t = 0, most of them at a
 * segment's start: their tables are built when the playhead moves on (or ahead of it), not in the open.
 */
function writeStartPiece(hot: Float64Array, pieceAt: number, endAt: number): void {
  for (let k = 0; k < PIECE_STRIDE; k++) hot[pieceAt + k] = 0;
  hot[endAt] = 0;
}

/** Slerp at the fraction at[0] (an array, not an argument: see quatFromHalfAnglesIn). */
function slerp(hot: Float64Array, r: number, at: Float64Array, out: PoseArray, q: number): void {
  const f = at[0]!;
  const theta = hot[r + 8]!, invSin = hot[r + 9]!;
  let w0 = 1 - f, w1 = f;
  if (invSin > 0) {
    w0 = Math.sin(w0 * theta) * invSin;
    w1 = Math.sin(w1 * theta) * invSin;
  }
  out[q] = w0 * hot[r]! + w1 * hot[r + 4]!;
  out[q + 1] = w0 * hot[r + 1]! + w1 * hot[r + 5]!;
  out[q + 2] = w0 * hot[r + 2]! + w1 * hot[r + 6]!;
  out[q + 3] = w0 * hot[r + 3]! + w1 * hot[r + 7]!;
}

/** Finds the phase that holds tSec (binary search over segment starts) and copies it into the hot record. */
function loadPhase(m: PreparedMotion, tSec: number, hot: Float64Array, h: number): void {
  const seg = m.seg;
  const segCount = m.keyCount - 1;
  if (segCount === 0 || !(tSec >= seg[SEG_START]!)) {
    // One key, before the first travel, or NaN (which matches no window and so always lands here).
    loadHold(m, 0, -Infinity, segCount === 0 ? Infinity : seg[SEG_START]!, hot, h);
    return;
  }
  const lo = segmentAt(seg, segCount, tSec);
  const so = lo * SEG_STRIDE;
  const end = seg[so + SEG_START]! + seg[so + SEG_DURATION]!;
  if (!(tSec < end)) {
    loadHold(m, lo + 1, end, lo + 1 < segCount ? seg[so + SEG_STRIDE + SEG_START]! : Infinity, hot, h);
    return;
  }
  hot[h + H_T0] = seg[so + SEG_START]!;
  hot[h + H_T1] = end;
  const smooth = m.ease[lo] === EASE_SMOOTH;
  hot[h + H_PHASE] = smooth ? PHASE_SMOOTH : PHASE_LINEAR;
  hot[h + H_SEGMENT] = lo;
  hot[h + H_START] = seg[so + SEG_START]!;
  hot[h + H_V0] = m.speeds[lo]!;
  hot[h + H_ACCEL] = smooth ? (m.speeds[lo + 1]! - m.speeds[lo]!) * seg[so + SEG_DURATION]! : seg[so + SEG_HALF_ACCEL]!;
  hot[h + H_INV_DURATION] = 1 / seg[so + SEG_DURATION]!; // > 0: a point segment is never entered
  hot[h + H_PIECE] = Infinity; // no piece yet
  hot[h + H_S1] = -Infinity;
  for (let k = 0; k < 12; k++) hot[h + H_CUBIC + k] = seg[so + SEG_CUBIC + k]!;
  const r = h + H_ROT;
  const q0 = lo * KEY_STRIDE + 3, q1 = q0 + KEY_STRIDE;
  if (seg[so + SEG_ROT_CONST] === 1) {
    hot[h + H_ROT_KIND] = ROT_CONST;
    for (let k = 0; k < 4; k++) hot[r + k] = m.keyPose[q0 + k]!;
  } else if (m.rotation === 'euler') {
    // Half angles in radians, linear in the fraction f of the segment.
    hot[h + H_ROT_KIND] = ROT_EULER;
    const r0 = m.keys[lo]!.rotation, r1 = m.keys[lo + 1]!.rotation;
    for (let a = 0; a < 3; a++) {
      hot[r + a] = r0[a]! * HALF_DEG_TO_RAD;
      hot[r + 3 + a] = (r1[a]! - r0[a]!) * HALF_DEG_TO_RAD;
    }
  } else {
    // Slerp along the shorter arc: q1 on q0's side of the sphere.
    hot[h + H_ROT_KIND] = ROT_SLERP;
    const p = m.keyPose;
    const dot = p[q0]! * p[q1]! + p[q0 + 1]! * p[q1 + 1]! + p[q0 + 2]! * p[q1 + 2]! + p[q0 + 3]! * p[q1 + 3]!;
    const sign = dot < 0 ? -1 : 1;
    for (let k = 0; k < 4; k++) {
      hot[r + k] = p[q0 + k]!;
      hot[r + 4 + k] = sign * p[q1 + k]!;
    }
    const theta = Math.acos(Math.min(1, Math.abs(dot)));
    hot[r + 8] = theta;
    // Below ~1e-6 rad sin θ loses its digits; the plain lerp is exact to double precision there.
    hot[r + 9] = theta > 1e-6 ? 1 / Math.sin(theta) : 0;
  }
}

function loadHold(m: PreparedMotion, key: number, t0: number, t1: number, hot: Float64Array, h: number): void {
  hot[h + H_T0] = t0;
  hot[h + H_T1] = t1;
  hot[h + H_PHASE] = PHASE_HOLD;
  hot[h + H_SEGMENT] = key;
  for (let k = 0; k < KEY_STRIDE; k++) hot[h + H_ROT + k] = m.keyPose[key * KEY_STRIDE + k]!;
}

/** One object on its own (bake, tests, single refresh): its private hot record. */
export function evaluatePose(m: PreparedMotion, tSec: number, out: PoseArray, o: number): void {
  if (m.hot === undefined) {
    m.hot = new Float64Array(HOT_STRIDE);
    clearHotRecord(m.hot, 0);
  }
  evaluateWithHot(m, tSec, m.hot, 0, out, o);
}
