// Arc length of one cubic segment, L = ∫ |Q′(u)| du (thesis 3.2), by adaptive Gauss–Legendre
// quadrature: 8 nodes per panel, a panel split in two until both halves agree with the whole.
// |Q′| is the square root of a quartic: smooth, except where Q′ vanishes (a cusp), where the
// adaptive split concentrates panels.

import { cubicSpeed } from '../path/hermite.ts';

// 8-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun, table 25.4).
const GL_X = [
  -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
  0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363,
];
const GL_W = [
  0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763,
];

const MAX_DEPTH = 30;

/** Fixed 8-point rule on [ua, ub]: exact to rounding for smooth |Q′| on a short interval. */
export function gaussPanel(c: Float64Array, o: number, ua: number, ub: number): number {
  const half = (ub - ua) / 2, mid = (ua + ub) / 2;
  let sum = 0;
  for (let k = 0; k < 8; k++) sum += GL_W[k]! * cubicSpeed(c, o, mid + half * GL_X[k]!);
  return sum * half;
}

function adaptive(c: Float64Array, o: number, ua: number, ub: number, whole: number, tol: number, depth: number): number {
  const mid = (ua + ub) / 2;
  const left = gaussPanel(c, o, ua, mid), right = gaussPanel(c, o, mid, ub);
  const both = left + right;
  if (depth >= MAX_DEPTH || Math.abs(both - whole) <= tol) return both;
  return adaptive(c, o, ua, mid, left, tol / 2, depth + 1) + adaptive(c, o, mid, ub, right, tol / 2, depth + 1);
}

/** ∫_{ua}^{ub} |Q′(u)| du with absolute error about tol (segment coefficients at c[o..]). */
export function arcLength(c: Float64Array, o: number, ua: number, ub: number, tol: number): number {
  if (ub <= ua) return 0;
  return adaptive(c, o, ua, ub, gaussPanel(c, o, ua, ub), tol, 0);
}

/** A tolerance that is tiny against the segment's own size (and never zero). */
export function quadratureTolerance(roughLength: number): number {
  // The absolute floor (far below anything visible) keeps underflowing, microscopic segments from
  // recursing forever.
  return 1e-13 * roughLength + 1e-18;
}

/** Whole-segment length, accurate to about 1e-13 of itself. */
export function segmentLength(c: Float64Array, o: number): number {
  const rough = gaussPanel(c, o, 0, 1);
  return arcLength(c, o, 0, 1, quadratureTolerance(rough));
}
