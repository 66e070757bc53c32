// Orientation modes `path` and `look-at`, roll and bank (version 2, issue 12 §1; formulas in
// docs/motion.md#orientation-version-2). Prepared per object next to its motion; evaluated after
// the positions (a look-at target's position at the same t must be known), and only for the
// objects that have a mode other than `keys`, so `keys` objects and scenes without orientation
// stay bit-identical and as fast as before. Per frame: no allocation.
//
// `path`: each segment is cut at knots u_j (as few as keep the fit below TOLERANCE). Between two
// knots the frame is the knot's frame turned by the minimal rotation that takes its tangent a to
// the current tangent t (cheap and exact for a planar turn), then twisted about t by θ(σ), the
// angle between that reference and the rotation-minimizing frame: a smooth function with θ(0) =
// θ′(0) = 0, stored as a degree-7 polynomial in σ = (u − u_j) / (u_{j+1} − u_j) of T = tan(θ / 4),
// from which the half-angle twist is (2T, 1 − T²) / (1 + T²) without a sine or cosine. Its rate has a closed form
// (the holonomy of the great-circle reference, rmf.ts twistRate), integrated at prepare time by
// Gauss–Legendre quadrature. Like the arc-length pieces, the current knot interval is copied into
// a scene-wide per-object record when the playhead enters it, so a frame reads that record and
// the hot record only, and the tables stay small (the dense samples of before took ~20 KB per
// object on the bench's random paths and missed the cache every frame).
import type { Axis, SceneObject } from '../model/types.ts';
import { isClosed, motionKeys } from '../path/closed-keys.ts';
import { H_CUBIC, H_INV_DURATION, H_S, H_SEGMENT, H_START, H_U, evaluateWithHot, inHold, speedWithHot } from './evaluate.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { minimalRotate, twistRate } from './rmf.ts';
import { BANK_PIECE, BANK_TERMS, BP_C, BP_FITTED, BP_S0, BP_S1, fitBank } from './bank-fit.ts';

export const MODE_PATH = 1;
export const MODE_LOOK_AT = 2;

/** Largest error (rad) of a knot interval's θ fit, checked at prepare time at points the fit was not made at. */
const TOLERANCE = 1e-7;
/** Largest angle (rad) the tangent may turn inside one knot interval (keeps 1 + a·t away from 0). */
const MAX_TURN = 1.0;
/** Narrowest knot interval (in u): a cusp (Q′ = 0 inside a segment) stops the splitting here. */
const MIN_WIDTH = 2 ** -24;
const GRAVITY = 9.81;
const MAX_BANK = (80 * Math.PI) / 180;
const DEG = Math.PI / 180;

// A frame piece in the cold table: a knot interval, or with bank a part of one (bank-fit.ts): u0,
// u1, the knot frame's quaternion (through the local axes), its tangent a and normal r, the
// coefficients of its twist polynomial, and whether the twist holds the bank (1) or the frame works
// the bank out itself (0). The twist polynomial without bank is the θ fit, T(σ) = tan(θ / 4) =
// σ² (c2 + … + σ⁵ c7) (FIT_TERMS numbers); with bank > 0 it is T(z) = tan((θ + φ) / 4), or θ's
// alone where φ has no fit, of degree 11 in z = (u − mid) · 2 / (u1 − u0) ∈ [−1, 1] (T_TERMS numbers).
const IV_U0 = 0, IV_U1 = 1, IV_Q = 2, IV_A = 6, IV_R = 9, IV_BANKED = 12, IV_C = 13;
/** The θ fit of a knot interval: T(σ) = tan(θ(σ) / 4) = σ² (c2 + σ (c3 + … + σ c7)): six coefficients. */
const FIT_TERMS = 6;
/** A banked piece's T(z): the fit of θ + φ, or the θ fit re-expressed in z. */
const T_TERMS = BANK_TERMS;
/** Numbers per piece: without bank, and with. */
const IV_STRIDE = IV_C + FIT_TERMS;
const IV_STRIDE_BANKED = IV_C + T_TERMS;

// The per-object record a frame reads (one REC_STRIDE slot per oriented object, side by side in
// the scene's array, like the hot records): constants, then what the playhead's phase and knot
// interval give, in the order a `path` frame reads them. A look-at record has no knot interval and
// keeps its own fields in that place, so neither mode reads past what it uses.
const R_MODE = 0; // MODE_PATH, MODE_LOOK_AT, or 0 for a path with no tangent anywhere (the typed rotation stays)
const R_BANK = 1;
const R_TWIST = 2; // closing twist, rad per unit of arc length
const R_FORWARD = 3; // the local forward axis (3)
const R_LOADED = 6; // the phase the phase fields hold: travel on segment i → i, hold at key k → −1 − k
const R_ROLL0 = 7; // roll at the phase's start (rad)
const R_ROLL_RATE = 8; // roll change over the segment (rad); 0 in a hold
const R_TWIST0 = 9; // the closing twist at the phase's key: twist · arc length to it
// path: the knot interval (hold: R_Q is the final orientation at the key)
const R_LO = 10; // the knot interval holds lo ≤ u < hi
const R_HI = 11;
const R_U0 = 12; // the piece's u0 and 1 / its width (σ); banked: its middle and 2 / its width (z)
const R_INV_WIDTH = 13;
const R_Q = 14; // the knot frame's quaternion with the plain axes, forward +x and up +y (4)
// Q′(u) in the knot frame (its tangent a, normal r and side a × r): per axis the quadratic's
// coefficients k2, k1, k0 (3 × 3). Q″ in that frame is its derivative, 2 k2 u + k1.
const R_D = 18;
const R_C = 27; // the coefficients of T(σ) (FIT_TERMS); banked: the first FIT_TERMS of T(z)
const R_TINY = R_C + FIT_TERMS; // below this |Q′|², Q′ counts as zero (the segment's own scale)
const R_VARIES = R_TINY + 1; // 1 when roll or the closing twist changes along the phase
const R_PLAIN = R_TINY + 2; // 1 when R_G is the identity (no constant twist in the phase, the default axes)
// What the phase applies after the frame's own rotation: the twist by its constant angle
// (closing twist and roll at its start), then the local axes onto the plain ones (4).
const R_G = R_TINY + 3;
const R_AXES = R_TINY + 7; // the quaternion taking the local axes to the plain ones (4)
// look-at, in the knot interval's place
const R_TARGET = 10; // target index (−1 a fixed point, −2 an id not in the scene)
const R_POINT = 11; // the fixed point (3)
const R_LAST = 14; // the last valid quaternion (4), and at +4 1 once there is one
const R_HAS_ROLL = 19; // 1 when a key has a roll (else a look-at frame never reads the hot record)
const R_PLAIN_AXES = 20; // 1 for forward +x, up +y: no axes quaternion to apply
const R_LOOK_AXES = 21; // the quaternion taking the local axes to the plain ones (4)
// path with bank > 0: 1 (T is T(z)), and T(z)'s other coefficients (T_TERMS − FIT_TERMS), at the end
// so that a record without bank reads no more cache lines than before.
const R_WIDE = R_AXES + 4;
const R_CX = R_WIDE + 1;
const R_PIECE = R_CX + T_TERMS - FIT_TERMS; // the piece loaded last (loadInterval tries its neighbours first)
export const REC_STRIDE = R_PIECE + 1;

export interface PreparedOrientation {
  readonly mode: typeof MODE_PATH | typeof MODE_LOOK_AT;
  /** Per local axis x, y, z: which frame column it is (0 forward, 1 up, 2 forward × up) and the sign. */
  readonly axisColumn: Int8Array;
  readonly axisSign: Float64Array;
  /** The local forward axis as a vector. */
  readonly forward: Float64Array;
  /** The rotation taking the local forward and up axes to +x and +y (the identity for the default axes). */
  readonly axesQuaternion: Float64Array;
  /** Per motion key: roll in radians. */
  readonly roll: Float64Array;
  readonly bank: number;
  // path
  /** False when the path has no tangent anywhere (one key, or every key at one point): the typed rotation stays. */
  readonly hasFrame: boolean;
  /** Arc length from the first key to key k. */
  readonly keyLength: Float64Array;
  /** Per key the quaternion of the frame the path arrives with (the start frame at key 0), before roll and closing twist. */
  readonly keyFrame: Float64Array;
  /** Segment i's pieces are [intervalStart[i], intervalStart[i + 1]), pieceStride numbers each in intervals. */
  readonly intervalStart: Int32Array;
  readonly intervals: Float64Array;
  /** Closed paths: the closing twist spread evenly, radians per unit of arc length. */
  readonly twistPerLength: number;
  // look-at
  /** Index of the target object in the scene, −1 for a fixed point, −2 for an id not in the scene. */
  targetIndex: number;
  readonly targetId: string | undefined;
  readonly targetPoint: Float64Array;
}

const AXIS_VECTORS: Readonly<Record<Axis, readonly [number, number, number]>> = {
  '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1],
};

/** The local forward and up axes: cameras always look along −z with +y up (glTF's and three's camera). */
export function localAxes(object: SceneObject): { forward: Axis; up: Axis } {
  if (object.type === 'camera') return { forward: '-z', up: '+y' };
  return { forward: object.orientation?.forward ?? '+x', up: object.orientation?.up ?? '+y' };
}

/** The object's orientation table, or undefined in mode `keys` (the typed rotations). */
export function prepareOrientation(object: SceneObject, m: PreparedMotion): PreparedOrientation | undefined {
  const o = object.orientation;
  if (o === undefined || o.mode === 'keys') return undefined;
  const { forward, up } = localAxes(object);
  const F = AXIS_VECTORS[forward], U = AXIS_VECTORS[up];
  const S = [F[1] * U[2] - F[2] * U[1], F[2] * U[0] - F[0] * U[2], F[0] * U[1] - F[1] * U[0]];
  const axisColumn = new Int8Array(3), axisSign = new Float64Array(3);
  for (let b = 0; b < 3; b++) {
    const cols = [F[b]!, U[b]!, S[b]!];
    const c = cols.findIndex((v) => v !== 0);
    axisColumn[b] = c;
    axisSign[b] = cols[c]!;
  }
  const keys = motionKeys(object);
  const target = o.target;
  const axesQuaternion = new Float64Array(4);
  frameQuaternion(axisColumn, 0, axisSign, 0, 1, 0, 0, 0, 1, 0, axesQuaternion, 0);
  const base = {
    axisColumn, axisSign, forward: Float64Array.from(F), axesQuaternion, roll: Float64Array.from(keys, (k) => (k.roll ?? 0) * DEG), bank: o.bank,
    targetIndex: typeof target === 'string' ? -2 : -1,
    targetId: typeof target === 'string' ? target : undefined,
    targetPoint: Float64Array.from(Array.isArray(target) ? target : [0, 0, 0]),
  };
  if (o.mode === 'look-at') {
    return {
      mode: MODE_LOOK_AT, ...base, hasFrame: false, keyLength: new Float64Array(m.keyCount), keyFrame: new Float64Array(4 * m.keyCount),
      intervalStart: new Int32Array(m.keyCount), intervals: new Float64Array(0), twistPerLength: 0,
    };
  }
  return { mode: MODE_PATH, ...base, ...preparePathFrames(m, isClosed(object), axisColumn, axisSign, o.bank) };
}

interface PathFrames {
  hasFrame: boolean; keyLength: Float64Array; keyFrame: Float64Array; intervalStart: Int32Array; intervals: Float64Array; twistPerLength: number;
}

// Gauss–Legendre, 5 points on [0, 1] (exact for degree 9).
const GL_A = 0.906179845938664, GL_B = 0.538469310105683;
const GL_X = [0.5 - 0.5 * GL_A, 0.5 - 0.5 * GL_B, 0.5, 0.5 + 0.5 * GL_B, 0.5 + 0.5 * GL_A];
const GL_W = [0.11846344252809454, 0.23931433524968324, 0.28444444444444444, 0.23931433524968324, 0.11846344252809454];
/** θ is integrated over SUB equal parts of a knot interval; the fit is made at the even part ends, checked at the odd ones. */
const SUB = 2 * FIT_TERMS;
const FIT_INVERSE = invert(Array.from({ length: FIT_TERMS }, (_, k) => {
  const s = (2 * (k + 1)) / SUB;
  return Array.from({ length: FIT_TERMS }, (_, p) => s ** (p + 2));
}));

/** The inverse of a square matrix (Gauss–Jordan with partial pivoting), row-major. */
function invert(rows: number[][]): Float64Array {
  const n = rows.length;
  const a = rows.map((r, i) => [...r, ...r.map((_, j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r]![c]!) > Math.abs(a[p]![c]!)) p = r;
    [a[c], a[p]] = [a[p]!, a[c]!];
    const d = a[c]![c]!;
    for (let k = 0; k < 2 * n; k++) a[c]![k]! /= d;
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = a[r]![c]!;
      for (let k = 0; k < 2 * n; k++) a[r]![k]! -= f * a[c]![k]!;
    }
  }
  return Float64Array.from(a.flatMap((r) => r.slice(n)));
}

/** Prepare-time scratch for one knot interval's fit. */
const FIT = { theta: new Float64Array(SUB + 1), quarter: new Float64Array(SUB + 1), c: new Float64Array(FIT_TERMS), end: new Float64Array(3), ok: false };

/**
 * Fits T = tan(θ / 4) on [ua, ub] of the cubic at seg[c..] from the knot tangent a: θ at the part
 * ends by quadrature of rmf.ts twistRate, the polynomial through T at the even ones, checked
 * (as the angle 4 atan T) at the odd ones.
 * FIT.end is the unit tangent at ub; FIT.ok whether the fit and the turn are within bounds.
 */
function fitInterval(seg: Float64Array, c: number, ua: number, ub: number, a: Float64Array): void {
  const w = ub - ua, th = FIT.theta;
  let minCos = 1;
  th[0] = 0;
  for (let e = 0; e < SUB; e++) {
    let sum = 0;
    for (let g = 0; g < 5; g++) {
      const u = ua + ((e + GL_X[g]!) / SUB) * w;
      sum += GL_W[g]! * twistRate(seg, c, u, a, TANGENT);
      const cos = a[0]! * TANGENT[0]! + a[1]! * TANGENT[1]! + a[2]! * TANGENT[2]!;
      if (cos < minCos) minCos = cos;
    }
    th[e + 1] = th[e]! + (sum * w) / SUB;
  }
  const tq = FIT.quarter;
  for (let e = 0; e <= SUB; e++) tq[e] = Math.tan(th[e]! / 4);
  const cf = FIT.c;
  for (let r = 0; r < FIT_TERMS; r++) {
    let sum = 0;
    for (let k = 0; k < FIT_TERMS; k++) sum += FIT_INVERSE[FIT_TERMS * r + k]! * tq[2 * (k + 1)]!;
    cf[r] = sum;
  }
  let worst = 0;
  for (let e = 1; e < SUB; e += 2) worst = Math.max(worst, Math.abs(theta(cf, e / SUB) - th[e]!));
  if (!tangentLimit(seg, c, ub, -1, FIT.end)) FIT.end.set(a);
  const endCos = a[0]! * FIT.end[0]! + a[1]! * FIT.end[1]! + a[2]! * FIT.end[2]!;
  FIT.ok = worst <= TOLERANCE && Math.min(minCos, endCos) > Math.cos(MAX_TURN);
}

/** θ at σ from the fitted T = tan(θ / 4). */
function theta(c: ArrayLike<number>, s: number): number {
  let v = 0;
  for (let k = FIT_TERMS - 1; k >= 0; k--) v = c[k]! + s * v;
  return 4 * Math.atan(s * s * v);
}

/**
 * The θ fit T(σ) = σ² (c2 + … + σ⁵ c7) on the part [s0, s1] of its interval as the piece's T(z),
 * σ = mid + half · z: the same polynomial, composed (Horner's scheme on polynomials).
 */
function thetaInZ(c: ArrayLike<number>, s0: number, s1: number): number[] {
  const mid = 0.5 * (s0 + s1), half = 0.5 * (s1 - s0);
  const sigmaCoeffs = [0, 0, ...Array.from({ length: T_TERMS - 2 }, (_, k) => (k < FIT_TERMS ? c[k]! : 0))];
  let out = new Array<number>(T_TERMS).fill(0);
  for (let j = T_TERMS - 1; j >= 0; j--) {
    // out ← out · (mid + half z) + a_j
    const next = new Array<number>(T_TERMS).fill(0);
    for (let k = 0; k < T_TERMS; k++) {
      next[k] = next[k]! + out[k]! * mid;
      if (k + 1 < T_TERMS) next[k + 1] = next[k + 1]! + out[k]! * half;
    }
    next[0] = next[0]! + sigmaCoeffs[j]!;
    out = next;
  }
  return out;
}

const TANGENT = new Float64Array(3);

/**
 * The rotation-minimizing frame along the whole path: knot intervals per segment, their θ fits, the
 * frame at each key, and with bank > 0 each interval's fitted bank.
 */
export function preparePathFrames(m: PreparedMotion, closed: boolean, axisColumn: Int8Array, axisSign: Float64Array, bank = 0): PathFrames {
  const segCount = Math.max(0, m.keyCount - 1);
  const seg = m.seg;
  const keyLength = new Float64Array(m.keyCount);
  const keyFrame = new Float64Array(4 * m.keyCount);
  const intervalStart = new Int32Array(segCount + 1);
  for (let i = 0; i < segCount; i++) keyLength[i + 1] = keyLength[i]! + seg[i * SEG_STRIDE + SEG_LENGTH]!;
  // The first tangent anywhere starts the frame: world +Y made orthogonal to it (−Z near ±Y).
  const t0 = new Float64Array(3);
  let found = false;
  for (let i = 0; i < segCount && !found; i++) {
    if (seg[i * SEG_STRIDE + SEG_LENGTH]! > 0) found = tangentLimit(seg, i * SEG_STRIDE + SEG_CUBIC, 0, 1, t0);
  }
  if (!found) return { hasFrame: false, keyLength, keyFrame, intervalStart, intervals: new Float64Array(0), twistPerLength: 0 };
  const r0 = new Float64Array(3);
  startNormal(t0, r0);
  const a = Float64Array.from(t0), r = Float64Array.from(r0), next = new Float64Array(3);
  const out: number[] = [], bankPieces: number[] = [];
  const stride = bank > 0 ? IV_STRIDE_BANKED : IV_STRIDE;
  const q = new Float64Array(4);
  frameQuaternion(axisColumn, 0, axisSign, 0, a[0]!, a[1]!, a[2]!, r[0]!, r[1]!, r[2]!, keyFrame, 0);
  const stack: number[] = [];
  for (let i = 0; i < segCount; i++) {
    intervalStart[i] = out.length / stride;
    const c = i * SEG_STRIDE + SEG_CUBIC;
    if (seg[i * SEG_STRIDE + SEG_LENGTH]! > 0) {
      // A corner at the key (or the start of a segment after a point): the minimal rotation onto the new tangent.
      if (tangentLimit(seg, c, 0, 1, next)) {
        minimalRotate(a, 0, r, 0, next[0]!, next[1]!, next[2]!, r, 0);
        a.set(next);
      }
      const pieces = Math.max(1, Math.ceil(totalTurn(seg, c) / (0.8 * MAX_TURN)));
      for (let k = pieces; k >= 1; k--) stack.push(k / pieces);
      let ua = 0, sAtUa = 0;
      while (stack.length > 0) {
        const ub = stack[stack.length - 1]!;
        fitInterval(seg, c, ua, ub, a);
        if (!FIT.ok && ub - ua > MIN_WIDTH) {
          stack.push((ua + ub) / 2);
          continue;
        }
        stack.pop();
        const cf = FIT.c;
        if (!cf.every(Number.isFinite)) cf.fill(0);
        frameQuaternion(PLAIN_COLUMN, 0, PLAIN_SIGN, 0, a[0]!, a[1]!, a[2]!, r[0]!, r[1]!, r[2]!, q, 0);
        // The interval's pieces: itself, or with bank the parts bank-fit.ts fitted θ + φ on.
        bankPieces.length = 0;
        if (bank > 0) {
          sAtUa = fitBank({ m, i, c, ua, ub, a, r, theta: (sigma) => theta(cf, sigma), sAtUa, bank }, bankPieces);
        } else {
          out.push(ua, ub, q[0]!, q[1]!, q[2]!, q[3]!, a[0]!, a[1]!, a[2]!, r[0]!, r[1]!, r[2]!, 0, ...cf);
        }
        for (let b = 0; b < bankPieces.length; b += BANK_PIECE) {
          const s0 = bankPieces[b + BP_S0]!, s1 = bankPieces[b + BP_S1]!, banked = bankPieces[b + BP_FITTED]!;
          out.push(ua + s0 * (ub - ua), ub - (1 - s1) * (ub - ua), q[0]!, q[1]!, q[2]!, q[3]!, a[0]!, a[1]!, a[2]!, r[0]!, r[1]!, r[2]!, banked);
          if (banked === 1) for (let k = 0; k < T_TERMS; k++) out.push(bankPieces[b + BP_C + k]!);
          else out.push(...thetaInZ(cf, s0, s1));
        }
        // The frame at ub: the reference (minimal rotation onto the tangent there) twisted by θ(1).
        const e = FIT.end;
        minimalRotate(a, 0, r, 0, e[0]!, e[1]!, e[2]!, r, 0);
        a.set(e);
        turnAbout(a, r, theta(cf, 1));
        ua = ub;
      }
    }
    frameQuaternion(axisColumn, 0, axisSign, 0, a[0]!, a[1]!, a[2]!, r[0]!, r[1]!, r[2]!, keyFrame, 4 * (i + 1));
  }
  intervalStart[segCount] = out.length / stride;
  let twistPerLength = 0;
  const length = keyLength[m.keyCount - 1]!;
  if (closed && length > 0) {
    // Turn the frame at the end onto the start's tangent, and measure what is left about it.
    const end = new Float64Array(3);
    minimalRotate(a, 0, r, 0, t0[0]!, t0[1]!, t0[2]!, end, 0);
    const cx = end[1]! * r0[2]! - end[2]! * r0[1]!, cy = end[2]! * r0[0]! - end[0]! * r0[2]!, cz = end[0]! * r0[1]! - end[1]! * r0[0]!;
    const angle = Math.atan2(cx * t0[0]! + cy * t0[1]! + cz * t0[2]!, end[0]! * r0[0]! + end[1]! * r0[1]! + end[2]! * r0[2]!);
    twistPerLength = angle / length;
  }
  return { hasFrame: true, keyLength, keyFrame, intervalStart, intervals: Float64Array.from(out), twistPerLength };
}

/** How far (rad) the tangent turns along a segment, from 64 probes (it sets the first cut into knot intervals). */
function totalTurn(seg: Float64Array, c: number): number {
  const probes = 64, d = TANGENT;
  let turn = 0, px = 0, py = 0, pz = 0, have = false;
  for (let k = 0; k <= probes; k++) {
    if (!unitTangent(seg, c, k / probes, d)) continue;
    if (have) turn += Math.acos(Math.max(-1, Math.min(1, px * d[0]! + py * d[1]! + pz * d[2]!)));
    px = d[0]!; py = d[1]!; pz = d[2]!;
    have = true;
  }
  return turn;
}

/** r (⊥ the unit t) turned about t by angle θ: r cos θ + (t × r) sin θ. */
function turnAbout(t: Float64Array, r: Float64Array, angle: number): void {
  const c = Math.cos(angle), s = Math.sin(angle);
  const sx = t[1]! * r[2]! - t[2]! * r[1]!, sy = t[2]! * r[0]! - t[0]! * r[2]!, sz = t[0]! * r[1]! - t[1]! * r[0]!;
  const x = c * r[0]! + s * sx, y = c * r[1]! + s * sy, z = c * r[2]! + s * sz;
  const l = Math.sqrt(x * x + y * y + z * z);
  r[0] = x / l; r[1] = y / l; r[2] = z / l;
}

function startNormal(t: Float64Array, r: Float64Array): void {
  const nearY = Math.hypot(t[0]!, t[1]! - 1, t[2]!) < 1e-6 || Math.hypot(t[0]!, t[1]! + 1, t[2]!) < 1e-6;
  // +Y (or −Z) minus its component along t.
  const wx = 0, wy = nearY ? 0 : 1, wz = nearY ? -1 : 0;
  const k = wx * t[0]! + wy * t[1]! + wz * t[2]!;
  const rx = wx - k * t[0]!, ry = wy - k * t[1]!, rz = wz - k * t[2]!;
  const l = Math.hypot(rx, ry, rz);
  r[0] = rx / l;
  r[1] = ry / l;
  r[2] = rz / l;
}

/** The unit tangent Q′(u) / |Q′(u)| into out; false (out untouched) where Q′ is zero. */
function unitTangent(c: Float64Array, o: number, u: number, out: Float64Array): boolean {
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const dz = (3 * c[o + 8]! * u + 2 * c[o + 9]!) * u + c[o + 10]!;
  const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
  const scale = Math.abs(c[o + 2]!) + Math.abs(c[o + 6]!) + Math.abs(c[o + 10]!) + Math.abs(c[o + 1]!) + Math.abs(c[o + 5]!) + Math.abs(c[o + 9]!) + Math.abs(c[o]!) + Math.abs(c[o + 4]!) + Math.abs(c[o + 8]!);
  if (!(l > 1e-12 * scale) || l === 0) return false;
  out[0] = dx / l;
  out[1] = dy / l;
  out[2] = dz / l;
  return true;
}

/**
 * The tangent at u, or where Q′(u) = 0 its limit from the side `dir` (+1 after u, −1 before):
 * the direction of ±Q″(u), else of Q‴ (a key with tangent 0 starts and ends its segments at rest).
 */
function tangentLimit(c: Float64Array, o: number, u: number, dir: number, out: Float64Array): boolean {
  if (unitTangent(c, o, u, out)) return true;
  let x = dir * (6 * c[o]! * u + 2 * c[o + 1]!), y = dir * (6 * c[o + 4]! * u + 2 * c[o + 5]!), z = dir * (6 * c[o + 8]! * u + 2 * c[o + 9]!);
  let l = Math.sqrt(x * x + y * y + z * z);
  if (!(l > 1e-12 * (Math.abs(c[o]!) + Math.abs(c[o + 4]!) + Math.abs(c[o + 8]!) + Math.abs(c[o + 1]!) + Math.abs(c[o + 5]!) + Math.abs(c[o + 9]!)))) {
    x = c[o]!; y = c[o + 4]!; z = c[o + 8]!;
    l = Math.sqrt(x * x + y * y + z * z);
    if (!(l > 0)) return false;
  }
  out[0] = x / l;
  out[1] = y / l;
  out[2] = z / l;
  return true;
}

/**
 * The rotation taking the local forward axis to t and the local up axis to r, as a quaternion into
 * out[q..q+3]; which frame column each local axis is, and its sign, from axisColumn[ac..] and axisSign[as..].
 */
function frameQuaternion(
  axisColumn: ArrayLike<number>, ac: number, axisSign: ArrayLike<number>, as: number,
  tx: number, ty: number, tz: number, rx: number, ry: number, rz: number, out: Float32Array | Float64Array, q: number,
): void {
  // Frame columns: forward t, up r, side t × r.
  COLS[0] = tx; COLS[1] = ty; COLS[2] = tz;
  COLS[3] = rx; COLS[4] = ry; COLS[5] = rz;
  COLS[6] = ty * rz - tz * ry; COLS[7] = tz * rx - tx * rz; COLS[8] = tx * ry - ty * rx;
  // Rotation matrix column b = sign · frame column (local axis b is ± forward, up or side).
  const ax = 3 * axisColumn[ac]!, ay = 3 * axisColumn[ac + 1]!, az = 3 * axisColumn[ac + 2]!;
  const sx = axisSign[as]!, sy = axisSign[as + 1]!, sz = axisSign[as + 2]!;
  shepperd(
    sx * COLS[ax]!, sx * COLS[ax + 1]!, sx * COLS[ax + 2]!,
    sy * COLS[ay]!, sy * COLS[ay + 1]!, sy * COLS[ay + 2]!,
    sz * COLS[az]!, sz * COLS[az + 1]!, sz * COLS[az + 2]!, out, q,
  );
}

/** The plain axes (forward +x, up +y) for frameQuaternion: the knot frames are stored with these. */
const PLAIN_COLUMN = Int8Array.of(0, 1, 2);
const PLAIN_SIGN = Float64Array.of(1, 1, 1);

// Per-frame scratch.
const COLS = new Float64Array(9);
const TARGET = new Float64Array(7);

/**
 * The share of a `path` preparation's curve parameter (summed over its segments) where the bank
 * is fitted into the twist (bank-fit.ts), so frames there skip the direct formula; 0 without bank.
 */
export function bankFittedShare(p: PreparedOrientation): number {
  if (p.mode !== MODE_PATH || !(p.bank > 0)) return 0;
  const iv = p.intervals;
  let all = 0, fitted = 0;
  for (let b = 0; b < iv.length; b += IV_STRIDE_BANKED) {
    const w = iv[b + IV_U1]! - iv[b + IV_U0]!;
    all += w;
    if (iv[b + IV_BANKED] === 1) fitted += w;
  }
  return all > 0 ? fitted / all : 0;
}

/** Writes object p's constants into its record rec[ro..ro+REC_STRIDE) and marks its phase and interval cache empty. */
export function initRecord(p: PreparedOrientation, rec: Float64Array, ro: number): void {
  rec.fill(0, ro, ro + REC_STRIDE);
  rec[ro + R_MODE] = p.mode === MODE_PATH && !p.hasFrame ? 0 : p.mode;
  rec[ro + R_BANK] = p.bank;
  rec[ro + R_WIDE] = p.mode === MODE_PATH && p.bank > 0 ? 1 : 0;
  rec[ro + R_TWIST] = p.twistPerLength;
  for (let b = 0; b < 3; b++) rec[ro + R_FORWARD + b] = p.forward[b]!;
  rec[ro + R_LOADED] = NaN; // matches no phase
  if (p.mode === MODE_PATH) {
    rec[ro + R_LO] = Infinity;
    rec[ro + R_HI] = -Infinity;
    for (let n = 0; n < 4; n++) rec[ro + R_AXES + n] = p.axesQuaternion[n]!;
    return;
  }
  for (let b = 0; b < 3; b++) rec[ro + R_POINT + b] = p.targetPoint[b]!;
  for (let n = 0; n < 4; n++) rec[ro + R_LOOK_AXES + n] = p.axesQuaternion[n]!;
  rec[ro + R_TARGET] = p.targetIndex;
  rec[ro + R_HAS_ROLL] = p.roll.some((r) => r !== 0) ? 1 : 0;
  const c = p.axisColumn, sg = p.axisSign;
  rec[ro + R_PLAIN_AXES] = c[0] === 0 && c[1] === 1 && c[2] === 2 && sg[0] === 1 && sg[1] === 1 && sg[2] === 1 ? 1 : 0;
}

/** Keeps a record (its last look-at orientation and interval cache) for the same preparation, with a new target index. */
export function relinkRecord(p: PreparedOrientation, rec: Float64Array, ro: number): void {
  if (p.mode === MODE_LOOK_AT) rec[ro + R_TARGET] = p.targetIndex;
}

/** Whether a record's object is oriented per frame (false: a path with no tangent anywhere keeps its typed rotations). */
export function recordOrients(rec: Float64Array, ro: number): boolean {
  return rec[ro + R_MODE] !== 0;
}

/**
 * Copies the phase's roll and closing twist into the record, once when the playhead enters it.
 * The interval cache is emptied; in a `path` hold the final orientation at the key is worked out
 * here, since it stands for the whole hold.
 */
function loadPhase(p: PreparedOrientation, rec: Float64Array, ro: number, code: number): void {
  rec[ro + R_LOADED] = code;
  const k = code < 0 ? -1 - code : code;
  rec[ro + R_ROLL0] = p.roll[k]!;
  rec[ro + R_ROLL_RATE] = code < 0 ? 0 : p.roll[k + 1]! - p.roll[k]!;
  rec[ro + R_TWIST0] = p.twistPerLength * p.keyLength[k]!;
  if (p.mode !== MODE_PATH) return;
  rec[ro + R_LO] = Infinity;
  rec[ro + R_HI] = -Infinity;
  const constant = rec[ro + R_TWIST0]! + rec[ro + R_ROLL0]!;
  // G = (the twist by the constant angle) ⊗ (the axes quaternion).
  const c = Math.cos(0.5 * constant), sn = Math.sin(0.5 * constant), g = ro + R_AXES;
  const gx = rec[g]!, gy = rec[g + 1]!, gz = rec[g + 2]!, gw = rec[g + 3]!;
  rec[ro + R_G] = c * gx + sn * gw;
  rec[ro + R_G + 1] = c * gy - sn * gz;
  rec[ro + R_G + 2] = c * gz + sn * gy;
  rec[ro + R_G + 3] = c * gw - sn * gx;
  rec[ro + R_PLAIN] = constant === 0 && gx === 0 && gy === 0 && gz === 0 && gw === 1 ? 1 : 0;
  rec[ro + R_VARIES] = rec[ro + R_ROLL_RATE] !== 0 || rec[ro + R_TWIST] !== 0 ? 1 : 0;
  if (code < 0) {
    // At key k the frame the path arrived with, turned by the closing twist and the key's roll.
    const f = p.keyFrame, q = 4 * k;
    writeTwisted(rec, ro, f[q]!, f[q + 1]!, f[q + 2]!, f[q + 3]!, rec[ro + R_TWIST0]! + rec[ro + R_ROLL0]!, rec, ro + R_Q);
  }
}

/**
 * Finds segment i's knot interval that holds u (binary search) and copies it into the record,
 * with Q′ of the segment's cubic (hot[h + H_CUBIC..]) in the knot frame.
 */
function loadInterval(p: PreparedOrientation, rec: Float64Array, ro: number, i: number, u: number, hot: Float64Array, h: number): void {
  const wide = rec[ro + R_WIDE] === 1, iv = p.intervals, stride = wide ? IV_STRIDE_BANKED : IV_STRIDE;
  const first = p.intervalStart[i]!, end = p.intervalStart[i + 1]!;
  // Playing, the piece wanted is mostly the one after (or before) the last: one cold line to
  // check, where the binary search would read several.
  const next = rec[ro + R_PIECE]! + 1, before = next - 2;
  let lo: number;
  if (next >= first && next < end && (next === first || iv[next * stride + IV_U0]! <= u) && (next === end - 1 || u < iv[next * stride + IV_U1]!)) lo = next;
  else if (before >= first && before < end && (before === first || iv[before * stride + IV_U0]! <= u) && (before === end - 1 || u < iv[before * stride + IV_U1]!)) lo = before;
  else {
    lo = first;
    let hi = end - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (iv[mid * stride + IV_U0]! <= u) lo = mid;
      else hi = mid - 1;
    }
  }
  rec[ro + R_PIECE] = lo;
  const b = lo * stride;
  const u0 = iv[b + IV_U0]!, u1 = iv[b + IV_U1]!;
  rec[ro + R_LO] = lo === first ? -Infinity : u0;
  rec[ro + R_HI] = lo + 1 < end ? u1 : Infinity;
  rec[ro + R_U0] = wide ? 0.5 * (u0 + u1) : u0;
  rec[ro + R_INV_WIDTH] = (wide ? 2 : 1) / (u1 - u0);
  for (let n = 0; n < 4; n++) rec[ro + R_Q + n] = iv[b + IV_Q + n]!;
  for (let n = 0; n < FIT_TERMS; n++) rec[ro + R_C + n] = iv[b + IV_C + n]!;
  if (wide) for (let n = FIT_TERMS; n < T_TERMS; n++) rec[ro + R_CX + n - FIT_TERMS] = iv[b + IV_C + n]!;
  // The bank is in T where it was fitted; elsewhere the frame works it out.
  rec[ro + R_BANK] = iv[b + IV_BANKED] === 1 ? 0 : p.bank;
  const ax = iv[b + IV_A]!, ay = iv[b + IV_A + 1]!, az = iv[b + IV_A + 2]!;
  const rx = iv[b + IV_R]!, ry = iv[b + IV_R + 1]!, rz = iv[b + IV_R + 2]!;
  const c = h + H_CUBIC;
  // Per knot-frame axis w (a, r, a × r): w · Q′(u) = 3 (w · C3) u² + 2 (w · C2) u + w · C1, Cn the cubic's coefficient vectors.
  for (let n = 0; n < 3; n++) {
    const wx = n === 0 ? ax : n === 1 ? rx : ay * rz - az * ry;
    const wy = n === 0 ? ay : n === 1 ? ry : az * rx - ax * rz;
    const wz = n === 0 ? az : n === 1 ? rz : ax * ry - ay * rx;
    for (let k = 0; k < 3; k++) rec[ro + R_D + 3 * n + k] = (3 - k) * (wx * hot[c + k]! + wy * hot[c + 4 + k]! + wz * hot[c + 8 + k]!);
  }
  const px = hot[c + 3]!, py = hot[c + 7]!, pz = hot[c + 11]!;
  rec[ro + R_TINY] = 1e-24 * (px * px + py * py + pz * pz + 1);
}

/** out[o..o+3] = q ⊗ (the rotation by `angle` about the local forward axis), normalised. */
function writeTwisted(
  rec: Float64Array, ro: number,
  qx: number, qy: number, qz: number, qw: number, angle: number, out: Float32Array | Float64Array, o: number,
): void {
  const s = Math.sin(0.5 * angle), c = Math.cos(0.5 * angle);
  const bx = s * rec[ro + R_FORWARD]!, by = s * rec[ro + R_FORWARD + 1]!, bz = s * rec[ro + R_FORWARD + 2]!;
  const x = qw * bx + qx * c + qy * bz - qz * by;
  const y = qw * by - qx * bz + qy * c + qz * bx;
  const z = qw * bz + qx * by - qy * bx + qz * c;
  const w = qw * c - qx * bx - qy * by - qz * bz;
  const l = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[o] = x * l; out[o + 1] = y * l; out[o + 2] = z * l; out[o + 3] = w * l;
}

// Taylor coefficients of sin x / x and cos x in z = x², to x¹⁵ and x¹⁶: below |x| = 0.8 the
// first term left out is under 7e-17 (sin) and 3e-18 (cos), so these agree with Math.sin and
// Math.cos to rounding (orient.test.ts checks it on a dense sweep) at a few multiplies. Evaluated
// by Estrin's scheme (pairs, then z², z⁴) rather than Horner's: a frame's time is mostly the
// latency of its longest chain of dependent multiplies, and this halves the chain.
const S1 = -1 / 6, S2 = 1 / 120, S3 = -1 / 5040, S4 = 1 / 362880, S5 = -1 / 39916800, S6 = 1 / 6227020800, S7 = -1 / 1307674368000;
const C1 = -1 / 2, C2 = 1 / 24, C3 = -1 / 720, C4 = 1 / 40320, C5 = -1 / 3628800, C6 = 1 / 479001600, C7 = -1 / 87178291200, C8 = 1 / 20922789888000;
const MAX_HALF_BANK = MAX_BANK / 2;

/** sin x for |x| ≤ 0.8 (exported for its accuracy test). */
export function sinSmall(x: number): number {
  const z = x * x, z2 = z * z;
  return x + x * z * ((S1 + z * S2) + z2 * (S3 + z * S4) + z2 * z2 * (S5 + z * S6 + z2 * S7));
}

/** cos x for |x| ≤ 0.8 (exported for its accuracy test). */
export function cosSmall(x: number): number {
  const z = x * x, z2 = z * z;
  return 1 + z * ((C1 + z * C2) + z2 * (C3 + z * C4) + z2 * z2 * ((C5 + z * C6) + z2 * (C7 + z * C8)));
}

/**
 * `path`: the object's quaternion into out[q..q+3], reading its record rec[ro..] and the hot
 * record hot[h..] that evaluatePositionWithHot has just refreshed at the same tSec.
 *
 * Worked in the knot frame (a, r, a × r), where the record holds Q′ (loadInterval): with
 * d = Q′(u) there (components da, dr, ds, |d| = D), the minimal rotation taking a to the tangent
 * is the quaternion (0, −ds, dr, D + da) up to its length, and the twist about the tangent by
 * β is (2T, 0, 0, 1 − T²) up to its length 1 + T², T = tan(β / 4) the fitted polynomial. The
 * result is knot ⊗ minimal ⊗ twist (⊗ bank ⊗ the phase's G), scaled once by both lengths. No
 * world tangent, no rotated normal, no sine or cosine call, and short chains of dependent
 * multiplies (a frame's time is mostly their latency).
 */
export function orientPath(
  p: PreparedOrientation, rec: Float64Array, ro: number, tSec: number, hot: Float64Array, h: number, out: Float32Array | Float64Array, q: number,
): void {
  const hold = inHold(hot, h);
  const i = hot[h + H_SEGMENT]!;
  const code = hold ? -1 - i : i;
  if (rec[ro + R_LOADED] !== code) loadPhase(p, rec, ro, code);
  if (hold) {
    out[q] = rec[ro + R_Q]!; out[q + 1] = rec[ro + R_Q + 1]!; out[q + 2] = rec[ro + R_Q + 2]!; out[q + 3] = rec[ro + R_Q + 3]!;
    return;
  }
  const u = hot[h + H_U]!;
  if (!(u >= rec[ro + R_LO]! && u < rec[ro + R_HI]!)) loadInterval(p, rec, ro, i, u, hot, h);
  const d = ro + R_D;
  const da = (rec[d]! * u + rec[d + 1]!) * u + rec[d + 2]!;
  let dr = (rec[d + 3]! * u + rec[d + 4]!) * u + rec[d + 5]!;
  let ds = (rec[d + 6]! * u + rec[d + 7]!) * u + rec[d + 8]!;
  const speed2 = da * da + dr * dr + ds * ds;
  const D = Math.sqrt(speed2);
  let W = D + da;
  // Q′ = 0 here (a segment's end at rest): the knot's tangent. The tangent reversed (a cusp): no minimal rotation.
  if (!(speed2 > rec[ro + R_TINY]!) || !(W > 5e-25 * D)) { dr = 0; ds = 0; W = 1; }
  const cc = ro + R_C;
  let T: number;
  if (rec[ro + R_WIDE] === 1) {
    // Banked: θ + φ (bank-fit.ts) in z.
    const z = (u - rec[ro + R_U0]!) * rec[ro + R_INV_WIDTH]!, z2 = z * z, z4 = z2 * z2, cx = ro + R_CX;
    T = (rec[cc]! + z * rec[cc + 1]!) + z2 * (rec[cc + 2]! + z * rec[cc + 3]!)
      + z4 * (((rec[cc + 4]! + z * rec[cc + 5]!) + z2 * (rec[cx]! + z * rec[cx + 1]!))
        + z4 * ((rec[cx + 2]! + z * rec[cx + 3]!) + z2 * (rec[cx + 4]! + z * rec[cx + 5]!)));
  } else {
    const sigma = (u - rec[ro + R_U0]!) * rec[ro + R_INV_WIDTH]!, s2 = sigma * sigma;
    T = s2 * ((rec[cc]! + sigma * rec[cc + 1]!) + s2 * (rec[cc + 2]! + sigma * rec[cc + 3]!) + s2 * s2 * (rec[cc + 4]! + sigma * rec[cc + 5]!));
  }
  const T2 = T * T;
  const S0 = 2 * T, C0 = 1 - T2;
  let S = S0, C = C0;
  if (rec[ro + R_VARIES] === 1) {
    // Roll is linear in the segment's time fraction, the closing twist in the arc length.
    const f = (tSec - hot[h + H_START]!) * hot[h + H_INV_DURATION]!;
    const hv = 0.5 * (rec[ro + R_TWIST]! * hot[h + H_S]! + f * rec[ro + R_ROLL_RATE]!);
    const cv = Math.cos(hv), sv = Math.sin(hv);
    S = S0 * cv + C0 * sv;
    C = C0 * cv - S0 * sv;
  }
  // 1 / both lengths (the knot frame, G and the other twists are unit).
  const scale = 1 / (Math.sqrt(W * W + dr * dr + ds * ds) * (1 + T2));
  // minimal ⊗ twist = (W S, S dr − C ds, C dr + S ds, W C); then knot ⊗ that.
  const lx = W * S, ly = S * dr - C * ds, lz = C * dr + S * ds, lw = W * C;
  const kx = rec[ro + R_Q]!, ky = rec[ro + R_Q + 1]!, kz = rec[ro + R_Q + 2]!, kw = rec[ro + R_Q + 3]!;
  let x = kw * lx + kx * lw + ky * lz - kz * ly;
  let y = kw * ly - kx * lz + ky * lw + kz * lx;
  let z = kw * lz + kx * ly - ky * lx + kz * lw;
  let w = kw * lw - kx * lx - ky * ly - kz * lz;
  const bank = rec[ro + R_BANK]!;
  if (bank !== 0 && speed2 > 0) {
    // Bank where no fit holds (bank-fit.ts), φ = bank · atan(v² κ / g), written out here rather than in a helper: a call V8 does not
    // inline passes and returns its numbers boxed. v is the engine's speed at tSec (evaluate.ts
    // speedWithHot: the segment's own profile, linear or smooth); κ the signed curvature towards
    // the side axis of the frame turned by β: with e = Q″ in the knot frame, the reference frame's
    // normal p and side σ (the knot's r and a × r turned by the minimal rotation),
    //   κ = (cos β e·σ − sin β e·p) / D²,  e·σ = es − ds K / D,  e·p = er − dr K / D,
    //   K = ea + (er dr + es ds) / (D + da),
    // here with numerator and denominator times D (D + da) (1 + T²)², since cos β and sin β are
    // (C0² − S0², 2 S0 C0) / (1 + T²)². The one division, by g D³ (D + da) (1 + T²)², is
    // ready before the numerator is, so it is a reciprocal beside it rather than a division after it.
    const ea = 2 * rec[d]! * u + rec[d + 1]!, er = 2 * rec[d + 3]! * u + rec[d + 4]!, es = 2 * rec[d + 6]! * u + rec[d + 7]!;
    const k = ea * W + er * dr + es * ds, dw = D * W, n2 = (1 + T2) * (1 + T2);
    const v = speedWithHot(hot, h, tSec);
    const per = (v * v) / (GRAVITY * speed2 * dw * n2);
    const turn = ((C0 * C0 - S0 * S0) * (es * dw - ds * k) - 2 * S0 * C0 * (er * dw - dr * k)) * per;
    let hp = 0.5 * bank * Math.atan(turn);
    hp = hp > MAX_HALF_BANK ? MAX_HALF_BANK : hp < -MAX_HALF_BANK ? -MAX_HALF_BANK : hp;
    // Then the twist by φ about forward: ⊗ (sin φ/2, 0, 0, cos φ/2).
    const cp = cosSmall(hp), sp = sinSmall(hp);
    const x2 = w * sp + x * cp, y2 = y * cp + z * sp, z2 = z * cp - y * sp;
    w = w * cp - x * sp;
    x = x2; y = y2; z = z2;
  }
  if (rec[ro + R_PLAIN] !== 1) {
    const g = ro + R_G, gx = rec[g]!, gy = rec[g + 1]!, gz = rec[g + 2]!, gw = rec[g + 3]!;
    const x2 = w * gx + x * gw + y * gz - z * gy;
    const y2 = w * gy - x * gz + y * gw + z * gx;
    const z2 = w * gz + x * gy - y * gx + z * gw;
    w = w * gw - x * gx - y * gy - z * gz;
    x = x2; y = y2; z = z2;
  }
  out[q] = x * scale; out[q + 1] = y * scale; out[q + 2] = z * scale; out[q + 3] = w * scale;
}

/** The quaternion of the rotation matrix with columns (m00, m10, m20), (m01, m11, m21), (m02, m12, m22), into out[q..q+3]. */
function shepperd(
  m00: number, m10: number, m20: number, m01: number, m11: number, m21: number, m02: number, m12: number, m22: number,
  out: Float32Array | Float64Array, q: number,
): void {
  // Shepperd: divide by the largest of the four candidates, never by a small number.
  const tr = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  out[q] = x; out[q + 1] = y; out[q + 2] = z; out[q + 3] = w;
}

/**
 * The last valid look-at orientation into out[o+3..], or, before there is one, the typed rotation
 * (the pose again from the hot record, loaded for tSec: the same position, now with the rotation).
 */
function keepLast(
  m: PreparedMotion, rec: Float64Array, ro: number, tSec: number, hot: Float64Array, h: number, out: Float32Array | Float64Array, o: number,
): void {
  const last = ro + R_LAST;
  if (rec[last + 4] === 1) for (let k = 0; k < 4; k++) out[o + 3 + k] = rec[last + k]!;
  else evaluateWithHot(m, tSec, hot, h, out, o);
}

/**
 * `look-at` into out[o+3..o+6] (position at out[o..o+2], evaluated with hot[h..] at tSec);
 * `targetPose` holds the target's position at `to`, or is undefined for a fixed point.
 */
export function orientLookAt(
  p: PreparedOrientation, m: PreparedMotion, rec: Float64Array, ro: number, tSec: number, hot: Float64Array, h: number,
  out: Float32Array | Float64Array, o: number, targetPose: Float32Array | Float64Array | undefined, to: number,
): void {
  if (rec[ro + R_TARGET] === -2) {
    // The target id is not in the scene (its object was deleted): keep the last orientation.
    keepLast(m, rec, ro, tSec, hot, h, out, o);
    return;
  }
  const tx = targetPose === undefined ? rec[ro + R_POINT]! : targetPose[to]!;
  const ty = targetPose === undefined ? rec[ro + R_POINT + 1]! : targetPose[to + 1]!;
  const tz = targetPose === undefined ? rec[ro + R_POINT + 2]! : targetPose[to + 2]!;
  const fx = tx - out[o]!, fy = ty - out[o + 1]!, fz = tz - out[o + 2]!;
  const h2 = fx * fx + fz * fz;
  const l = Math.sqrt(h2 + fy * fy), hz = Math.sqrt(h2);
  const scale = Math.abs(tx) + Math.abs(ty) + Math.abs(tz) + 1;
  // The target on the object, or straight above or below it: the last valid orientation stays.
  if (!(l > 1e-9 * scale) || Math.abs(fy) > (1 - 1e-12) * l) {
    keepLast(m, rec, ro, tSec, hot, h, out, o);
    return;
  }
  // Forward along f, up world +Y made orthogonal to it: the turn by the heading ψ about +Y, then
  // by the pitch θ about the turned +z, cos ψ = fx / hz, sin ψ = −fz / hz, cos θ = hz / l, sin θ = fy / l.
  // Its quaternion is (0, sin ψ/2, 0, cos ψ/2) ⊗ (0, 0, sin θ/2, cos θ/2) = (a c, a b′, b c, b b′)
  // with (b, a) ∝ (cos ψ/2, sin ψ/2) and (b′, c) ∝ (cos θ/2, sin θ/2), each from the half-angle
  // identity (1 + cos, sin) ∝ (cos/2, sin/2) (for ψ near ±π its twin (sin, 1 − cos)), so no
  // matrix, no branch on its diagonal and two square roots side by side.
  let b: number, a: number;
  if (fx >= 0) {
    b = hz + fx; a = -fz;
  } else {
    b = Math.abs(fz); a = fz > 0 ? fx - hz : hz - fx;
  }
  const bp = l + hz, c = fy;
  const n = 1 / Math.sqrt((b * b + a * a) * (bp * bp + c * c));
  let x = a * c * n, y = a * bp * n, z = b * c * n, w = b * bp * n;
  if (rec[ro + R_HAS_ROLL] === 1) {
    const hold = inHold(hot, h);
    const code = hold ? -1 - hot[h + H_SEGMENT]! : hot[h + H_SEGMENT]!;
    if (rec[ro + R_LOADED] !== code) loadPhase(p, rec, ro, code);
    let roll = rec[ro + R_ROLL0]!;
    if (!hold) roll += (tSec - hot[h + H_START]!) * hot[h + H_INV_DURATION]! * rec[ro + R_ROLL_RATE]!;
    // The roll about forward (+x before the axes): ⊗ (sin roll/2, 0, 0, cos roll/2).
    const cr = Math.cos(0.5 * roll), sr = Math.sin(0.5 * roll);
    const x2 = w * sr + x * cr, y2 = y * cr + z * sr, z2 = z * cr - y * sr;
    w = w * cr - x * sr;
    x = x2; y = y2; z = z2;
  }
  if (rec[ro + R_PLAIN_AXES] !== 1) {
    const g = ro + R_LOOK_AXES, gx = rec[g]!, gy = rec[g + 1]!, gz = rec[g + 2]!, gw = rec[g + 3]!;
    const x2 = w * gx + x * gw + y * gz - z * gy;
    const y2 = w * gy - x * gz + y * gw + z * gx;
    const z2 = w * gz + x * gy - y * gx + z * gw;
    w = w * gw - x * gx - y * gy - z * gz;
    x = x2; y = y2; z = z2;
  }
  out[o + 3] = x; out[o + 4] = y; out[o + 5] = z; out[o + 6] = w;
  const last = ro + R_LAST;
  rec[last] = x; rec[last + 1] = y; rec[last + 2] = z; rec[last + 3] = w;
  rec[last + 4] = 1;
}

/**
 * Overwrites the quaternion out[o+3..o+6] of object m (whose position is out[o..o+2], evaluated
 * with hot[h..] at tSec by evaluatePositionWithHot) with its `path` or `look-at` orientation,
 * reading and refreshing its record rec[ro..ro+REC_STRIDE) (initRecord). `targetPose` is the
 * look-at target's pose (x, y, z first) and its offset, or undefined for a fixed point. The
 * scene's frame loop calls orientPath and orientLookAt directly.
 */
export function orient(
  p: PreparedOrientation, m: PreparedMotion, rec: Float64Array, ro: number, tSec: number, hot: Float64Array, h: number,
  out: Float32Array | Float64Array, o: number, targetPose: Float32Array | Float64Array | undefined, to: number,
): void {
  const mode = rec[ro + R_MODE];
  if (mode === MODE_PATH) orientPath(p, rec, ro, tSec, hot, h, out, o + 3);
  else if (mode === MODE_LOOK_AT) orientLookAt(p, m, rec, ro, tSec, hot, h, out, o, targetPose, to);
  else evaluateWithHot(m, tSec, hot, h, out, o);
}

/** The look-at target's index in the scene kept in a record (−1 a fixed point, −2 an id not in the scene): the loop reads it without touching the preparation. */
export function recordTarget(rec: Float64Array, ro: number): number {
  return rec[ro + R_TARGET]!;
}

/** Scratch for a look-at target's pose when only one object is evaluated (SceneMotion.evaluateObject). */
export const TARGET_SCRATCH = TARGET;

/** Per motion key: the camera's vertical field of view in degrees (DEFAULTS.fovDeg where not set). */
export function prepareFov(object: SceneObject, fallback: number): Float64Array | undefined {
  if (object.type !== 'camera') return undefined;
  return Float64Array.from(motionKeys(object), (k) => k.fov ?? fallback);
}

/** The camera's fov at the hot record's phase (call after evaluateWithHot at tSec), in the segment's time fraction. */
export function fovAt(fov: Float64Array, hot: Float64Array, h: number, tSec: number): number {
  const k = hot[h + H_SEGMENT]!;
  if (inHold(hot, h)) return fov[k]!;
  const f = (tSec - hot[h + H_START]!) * hot[h + H_INV_DURATION]!;
  return fov[k]! + f * (fov[k + 1]! - fov[k]!);
}
