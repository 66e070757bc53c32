// The inverse of the arc length, u(s), for one segment: the arc-length reparameterisation of
// thesis 3.2, done accurately. The segment is cut into pieces in u; on each piece u is a degree-5
// polynomial in σ = (s − s_start) / width, interpolated at the Chebyshev–Lobatto nodes from the
// arc lengths of Chebyshev–Lobatto nodes in u. A piece whose fit misses the
// true arc length by more than the tolerance anywhere between the nodes is halved, so pieces pile up
// only where the curve needs them (near cusps). Evaluation is then one polynomial: no iteration
// per frame.

import { arcLength, gaussPanel, quadratureTolerance } from './arc-length.ts';

/** One piece: [sStart, 1 / width, c0 … c7] with u(σ) = c0 + c1 σ + … + c7 σ⁷. */
export const PIECE_STRIDE = 10;
const DEGREE = 7;
const NODES = DEGREE + 1;
const NODE_SIGMA = Array.from({ length: NODES }, (_, k) => (1 - Math.cos((k * Math.PI) / DEGREE)) / 2);
/** Fit error allowed, as a fraction of the object's path length (SPEC asks 1e-6 of it). */
export const FIT_TOLERANCE = 5e-7;
const MAX_SPLIT_DEPTH = 24;
/** World units; below this a segment gets a single linear piece (its squares would underflow). */
const TINY_LENGTH = 1e-9;
const INITIAL_PIECES = 1;

/** Growable output for the pieces of one object's segments. */
export class PieceList {
  data = new Float64Array(64 * PIECE_STRIDE);
  count = 0;
  push(sStart: number, invWidth: number, coef: Float64Array): void {
    if ((this.count + 1) * PIECE_STRIDE > this.data.length) {
      const grown = new Float64Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    const o = this.count * PIECE_STRIDE;
    this.data[o] = sStart;
    this.data[o + 1] = invWidth;
    for (let k = 0; k < NODES; k++) this.data[o + 2 + k] = coef[k]!;
    this.count++;
  }
}

/**
 * Appends the pieces of the segment with cubic coefficients c[o..] and length `length` to `list`,
 * fitted to an absolute arc-length error `tolerance`. Returns the number of pieces (at least 1).
 */
export function buildInverseTable(c: Float64Array, o: number, length: number, tolerance: number, list: PieceList): number {
  const before = list.count;
  const coef = new Float64Array(NODES);
  if (!(length > TINY_LENGTH)) {
    // A point, or a segment far below anything visible: u = σ is exact enough and cannot hang.
    linearFit(0, 1, coef);
    list.push(0, length > 0 ? 1 / length : 0, coef);
    return 1;
  }
  // Never looser than the segment's own length allows: a fit is always meaningful locally.
  const tolS = Math.min(tolerance, FIT_TOLERANCE * 64 * length);
  const qTol = quadratureTolerance(length);
  let sA = 0;
  for (let p = 0; p < INITIAL_PIECES; p++) {
    const ua = p / INITIAL_PIECES, ub = (p + 1) / INITIAL_PIECES;
    const width = p === INITIAL_PIECES - 1 ? length - sA : arcLength(c, o, ua, ub, qTol);
    buildPiece(c, o, ua, ub, sA, width, tolS, qTol, 0, coef, list);
    sA += width;
  }
  return list.count - before;
}

function buildPiece(
  c: Float64Array, o: number, ua: number, ub: number, sA: number, width: number,
  tolS: number, qTol: number, depth: number, coef: Float64Array, list: PieceList,
): void {
  if (!(width > 0)) {
    coef.fill(0);
    coef[0] = ua;
    list.push(sA, 0, coef);
    return;
  }
  // A piece shorter than the tolerance needs no fit: even a straight line is within it.
  const needsSplit = width > tolS ? !fitPiece(c, o, ua, ub, width, tolS, coef) : (linearFit(ua, ub, coef), false);
  if (depth < MAX_SPLIT_DEPTH && needsSplit) {
    const um = (ua + ub) / 2;
    const wLeft = Math.min(width, arcLength(c, o, ua, um, qTol));
    buildPiece(c, o, ua, um, sA, wLeft, tolS, qTol, depth + 1, coef, list);
    buildPiece(c, o, um, ub, sA + wLeft, width - wLeft, tolS, qTol, depth + 1, coef, list);
    return;
  }
  list.push(sA, 1 / width, coef);
}

// Scratch for fitPiece (prepare is single-threaded and not re-entrant).
const nodeU = new Float64Array(NODES);
const nodeSigma = new Float64Array(NODES);
const dd = new Float64Array(NODES);

/**
 * Fits u(σ) on [ua, ub] (arc length `width`, known accurately) and reports whether the fit is
 * within tolS. Nodes are Chebyshev–Lobatto in u; their arc lengths come from 8-point Gauss–Legendre
 * on each gap. The fit is checked at every gap's midpoint; a disagreement of the summed gaps with
 * `width` also fails, since it means the fixed rule missed a feature (a near-cusp) of |Q′|.
 */
function fitPiece(c: Float64Array, o: number, ua: number, ub: number, width: number, tolS: number, coef: Float64Array): boolean {
  let s = 0;
  for (let k = 0; k < NODES; k++) {
    nodeU[k] = ua + (ub - ua) * NODE_SIGMA[k]!;
    if (k > 0) s += gaussPanel(c, o, nodeU[k - 1]!, nodeU[k]!);
    nodeSigma[k] = s / width;
  }
  if (Math.abs(s - width) > tolS / 4) return false;
  nodeSigma[NODES - 1] = 1;
  interpolate(nodeSigma, nodeU, coef);
  for (let k = 0; k < NODES - 1; k++) {
    const sigma = (nodeSigma[k]! + nodeSigma[k + 1]!) / 2;
    const u = polyValue(coef, sigma);
    if (!(u > nodeU[k]! && u < nodeU[k + 1]!) || !(polySlope(coef, sigma) > 0)) return false;
    const sFit = nodeSigma[k]! * width + gaussPanel(c, o, nodeU[k]!, u);
    if (Math.abs(sFit - sigma * width) > tolS) return false;
  }
  return true;
}

function linearFit(ua: number, ub: number, coef: Float64Array): void {
  coef.fill(0);
  coef[0] = ua;
  coef[1] = ub - ua;
}

/** Power-basis coefficients of the polynomial through (x_k, y_k): Newton divided differences, then Horner. */
function interpolate(x: Float64Array, y: Float64Array, coef: Float64Array): void {
  dd.set(y);
  for (let j = 1; j < NODES; j++) {
    for (let k = NODES - 1; k >= j; k--) dd[k] = (dd[k]! - dd[k - 1]!) / (x[k]! - x[k - j]!);
  }
  coef.fill(0);
  coef[0] = dd[NODES - 1]!;
  for (let k = NODES - 2; k >= 0; k--) {
    const xk = x[k]!;
    for (let j = NODES - 1; j >= 1; j--) coef[j] = coef[j - 1]! - xk * coef[j]!;
    coef[0] = dd[k]! - xk * coef[0];
  }
}

function polyValue(coef: Float64Array, s: number): number {
  let v = coef[DEGREE]!;
  for (let k = DEGREE - 1; k >= 0; k--) v = v * s + coef[k]!;
  return v;
}

function polySlope(coef: Float64Array, s: number): number {
  let v = DEGREE * coef[DEGREE]!;
  for (let k = DEGREE - 1; k >= 1; k--) v = v * s + k * coef[k]!;
  return v;
}
