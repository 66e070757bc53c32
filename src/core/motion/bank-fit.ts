// The bank angle φ = bank · atan(v² κ / g) of `path` mode (docs/motion.md "Bank"), fitted at
// prepare time per knot interval, so that a frame reads a polynomial instead of working out κ and
// calling Math.atan, Math.sin and Math.cos (the bank cost half as much again as the whole frame).
//
// Along a segment, the position u fixes everything φ depends on: κ(u) from the path and its
// rotation-minimizing frame, and v from the arc length s(u), since the segment's speed profile is a
// function of s (the object passes each point of a segment once). So φ is a smooth function of the
// knot interval's σ, like the frame's own twist θ, and both turn the frame about its forward axis:
// so the piece's twist polynomial holds their sum, T = tan((θ + φ) / 4) as a degree-11 polynomial
// per piece [σ0, σ1] of the knot interval in z ∈ [−1, 1] (interpolated at the Chebyshev points, so
// the coefficients are well conditioned), and a banked frame costs what an unbanked one costs.
//
// Each piece is checked against φ worked out directly at points it was not made at; where it misses
// by more than BANK_TOLERANCE it is halved, up to MAX_DEPTH times (φ is steep where the path bends
// hard at a low parameter speed). Where even that misses (the ±80° cap's kink, a segment end at
// rest on a smooth profile, a cusp) the piece keeps the direct per-frame formula (orient.ts
// orientPath), so the frame is always within BANK_TOLERANCE of φ at its own u.
//
// The one difference from the direct formula: v is the speed where the object is (at s(u)), the
// direct formula's the speed at the frame's time; they differ by the arc-length pieces' error
// (≤ 1e-6 of the path's length) times the acceleration, and not at all at constant speed.
import { gaussPanel } from '../timing/arc-length.ts';
import { easedSpeed } from '../timing/ease.ts';
import { SEG_DURATION, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { timeAtDistanceOnSegment } from './query.ts';
import { minimalRotate } from './rmf.ts';

const GRAVITY = 9.81;
const MAX_BANK = (80 * Math.PI) / 180;
/** Largest error (rad) of a fitted φ at the check points; the frame's own twist fit is held to 1e-7. */
const BANK_TOLERANCE = 1e-9;
export const BANK_TERMS = 12;
/** A bank piece: σ0, σ1, 1 when fitted (else 0: the direct formula), then the BANK_TERMS coefficients of T = tan((θ + φ) / 4) in z. */
export const BANK_PIECE = 3 + BANK_TERMS;
export const BP_S0 = 0, BP_S1 = 1, BP_FITTED = 2, BP_C = 3;
/** A knot interval splits into at most 2^MAX_DEPTH bank pieces. */
const MAX_DEPTH = 4;

/** The Chebyshev points in z, and in σ. */
const NODE_Z = Array.from({ length: BANK_TERMS }, (_, j) => Math.cos((Math.PI * (j + 0.5)) / BANK_TERMS));
/** Where a piece's fit is checked, in its own z: both ends, and midway between the Chebyshev points. */
const CHECK_Z = [1, -1, ...NODE_Z.slice(1).map((z, j) => 0.5 * (z + NODE_Z[j]!))];

/** A knot interval's arc length is tabled at this many equal steps of σ (then one 8-point panel from the step before). */
const ARC_STEPS = 32;

/** The engine's speed on segment i at arc length s from its start (its ease's profile, at the time it is there). */
function speedAtLength(m: PreparedMotion, i: number, s: number): number {
  const T = m.seg[i * SEG_STRIDE + SEG_DURATION]!;
  return easedSpeed(m.ease[i]!, timeAtDistanceOnSegment(m, i, s), m.speeds[i]!, m.speeds[i + 1]!, T);
}

/** What fitBank needs of one knot interval [ua, ub] of segment i. */
export interface BankInterval {
  readonly m: PreparedMotion;
  readonly i: number;
  /** The segment's cubic: m.seg offset. */
  readonly c: number;
  readonly ua: number;
  readonly ub: number;
  /** The knot frame's tangent and normal. */
  readonly a: Float64Array;
  readonly r: Float64Array;
  /** θ(σ), the twist from the reference frame to the rotation-minimizing one (orient.ts, fitted). */
  readonly theta: (sigma: number) => number;
  /** Arc length from the segment's start to ua. */
  readonly sAtUa: number;
  readonly bank: number;
}

/** The job's arc length from the segment's start at σ = k / ARC_STEPS, k = 0 … ARC_STEPS (made by fitBank). */
const ARC_TABLE = new Float64Array(ARC_STEPS + 1);

/** Arc length from the segment's start to σ, from ARC_TABLE and one Gauss–Legendre panel over the rest. */
function lengthAt(job: BankInterval, sigma: number): number {
  const k = Math.min(ARC_STEPS - 1, Math.max(0, Math.floor(sigma * ARC_STEPS)));
  const w = job.ub - job.ua;
  return ARC_TABLE[k]! + gaussPanel(job.m.seg, job.c, job.ua + (k / ARC_STEPS) * w, job.ua + sigma * w);
}

const T = new Float64Array(3), P = new Float64Array(3);

/**
 * φ at σ exactly as the frame's direct formula (orient.ts orientPath) defines it: κ = Q″ · side / |Q′|²,
 * side = forward × up of the unbanked frame (the reference turned by θ), v from s(u); NaN where
 * Q′ = 0 or the tangent reverses (the direct formula's own special cases).
 */
function bankAt(job: BankInterval, sigma: number): number {
  const { m, c, ua, ub, a, r } = job, seg = m.seg;
  const u = ua + sigma * (ub - ua);
  const dx = (3 * seg[c]! * u + 2 * seg[c + 1]!) * u + seg[c + 2]!;
  const dy = (3 * seg[c + 4]! * u + 2 * seg[c + 5]!) * u + seg[c + 6]!;
  const dz = (3 * seg[c + 8]! * u + 2 * seg[c + 9]!) * u + seg[c + 10]!;
  const speed2 = dx * dx + dy * dy + dz * dz;
  const px = seg[c + 3]!, py = seg[c + 7]!, pz = seg[c + 11]!;
  if (!(speed2 > 1e-20 * (px * px + py * py + pz * pz + 1))) return NaN;
  const D = Math.sqrt(speed2);
  T[0] = dx / D; T[1] = dy / D; T[2] = dz / D;
  if (a[0]! * T[0] + a[1]! * T[1] + a[2]! * T[2] < -0.99) return NaN;
  minimalRotate(a, 0, r, 0, T[0], T[1], T[2], P, 0);
  const th = job.theta(sigma), ct = Math.cos(th), st = Math.sin(th);
  // The side of the frame turned by θ: t × (p cos θ + (t × p) sin θ) = (t × p) cos θ − p sin θ.
  const qx = T[1] * P[2]! - T[2] * P[1]!, qy = T[2] * P[0]! - T[0] * P[2]!, qz = T[0] * P[1]! - T[1] * P[0]!;
  const sx = qx * ct - P[0]! * st, sy = qy * ct - P[1]! * st, sz = qz * ct - P[2]! * st;
  const ex = 6 * seg[c]! * u + 2 * seg[c + 1]!, ey = 6 * seg[c + 4]! * u + 2 * seg[c + 5]!, ez = 6 * seg[c + 8]! * u + 2 * seg[c + 9]!;
  const kappa = (ex * sx + ey * sy + ez * sz) / speed2;
  const v = speedAtLength(m, job.i, lengthAt(job, sigma));
  const phi = job.bank * Math.atan((v * v * kappa) / GRAVITY);
  return phi > MAX_BANK ? MAX_BANK : phi < -MAX_BANK ? -MAX_BANK : phi;
}

const VALUES = new Float64Array(BANK_TERMS), COEFFS = new Float64Array(BANK_TERMS);

/**
 * Appends the knot interval's pieces (BANK_PIECE numbers each, in order of σ, covering [0, 1]) to
 * out; returns the arc length from the segment's start to ub (the next interval's sAtUa).
 */
export function fitBank(job: BankInterval, out: number[]): number {
  const w = (job.ub - job.ua) / ARC_STEPS;
  ARC_TABLE[0] = job.sAtUa;
  for (let k = 0; k < ARC_STEPS; k++) ARC_TABLE[k + 1] = ARC_TABLE[k]! + gaussPanel(job.m.seg, job.c, job.ua + k * w, job.ua + (k + 1) * w);
  fitPiece(job, 0, 1, 0, out);
  return ARC_TABLE[ARC_STEPS]!;
}

function fitPiece(job: BankInterval, s0: number, s1: number, depth: number, out: number[]): void {
  const mid = 0.5 * (s0 + s1), half = 0.5 * (s1 - s0);
  let ok = true;
  for (let j = 0; j < BANK_TERMS && ok; j++) {
    const sigma = mid + half * NODE_Z[j]!;
    const twist = job.theta(sigma) + bankAt(job, sigma);
    ok = Number.isFinite(twist);
    VALUES[j] = Math.tan(twist / 4);
  }
  const coeffs = COEFFS;
  if (ok) {
    interpolate(VALUES, coeffs);
    for (const z of CHECK_Z) {
      const sigma = mid + half * z;
      const twist = job.theta(sigma) + bankAt(job, sigma);
      if (!(Math.abs(4 * Math.atan(bankQuarter(coeffs, 0, z)) - twist) <= BANK_TOLERANCE)) { ok = false; break; }
    }
  }
  if (!ok && depth < MAX_DEPTH) {
    fitPiece(job, s0, mid, depth + 1, out);
    fitPiece(job, mid, s1, depth + 1, out);
    return;
  }
  out.push(s0, s1, ok ? 1 : 0);
  for (let k = 0; k < BANK_TERMS; k++) out.push(ok ? coeffs[k]! : 0);
}

/** T at z from the coefficients at c[o..] (Estrin's scheme, as the frame evaluates it). */
function bankQuarter(c: ArrayLike<number>, o: number, z: number): number {
  const z2 = z * z, z4 = z2 * z2;
  return (c[o]! + z * c[o + 1]!) + z2 * (c[o + 2]! + z * c[o + 3]!)
    + z4 * (((c[o + 4]! + z * c[o + 5]!) + z2 * (c[o + 6]! + z * c[o + 7]!))
      + z4 * ((c[o + 8]! + z * c[o + 9]!) + z2 * (c[o + 10]! + z * c[o + 11]!)));
}

/**
 * The matrix taking the values at NODE_Z to the interpolant's monomial coefficients in z, row-major:
 * the Chebyshev coefficients (a cosine transform), then Σ c_k T_k(z) in monomials (T_{k+1} = 2z T_k −
 * T_{k−1}); well conditioned at this degree on [−1, 1]. Made once.
 */
const TO_MONOMIALS = (() => {
  const n = BANK_TERMS;
  const T: number[][] = [[1, ...new Array<number>(n - 1).fill(0)], [0, 1, ...new Array<number>(n - 2).fill(0)]];
  for (let k = 2; k < n; k++) T.push(T[k - 1]!.map((_, i) => (i > 0 ? 2 * T[k - 1]![i - 1]! : 0) - T[k - 2]![i]!));
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let sum = 0;
      for (let k = 0; k < n; k++) sum += T[k]![i]! * ((k === 0 ? 1 : 2) / n) * Math.cos((Math.PI * k * (j + 0.5)) / n);
      out[i * n + j] = sum;
    }
  }
  return out;
})();

/** The interpolant's monomial coefficients in z through the values at NODE_Z, into out. */
function interpolate(values: Float64Array, out: Float64Array): void {
  for (let i = 0; i < BANK_TERMS; i++) {
    let sum = 0;
    for (let j = 0; j < BANK_TERMS; j++) sum += TO_MONOMIALS[i * BANK_TERMS + j]! * values[j]!;
    out[i] = sum;
  }
}
