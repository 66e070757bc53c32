// The inverse of the arc length, u(s), for one segment: the arc-length reparameterisation of
// thesis 3.2, done accurately. The segment is cut into pieces in u; on each piece u is a degree-7
// polynomial in σ = (s − s_start) / width, interpolated at the Chebyshev–Lobatto nodes from the
// arc lengths of Chebyshev–Lobatto nodes in u. A piece whose fit misses the
// true arc length by more than the tolerance anywhere between the nodes is halved, so pieces pile up
// only where the curve needs them (near cusps). Evaluation is then one polynomial: no iteration
// per frame.
//
// Building also records the shape of the halving (which pieces were split, in the order they were
// visited) in one int: with it, `pieceAtDistance` derives any one piece again, the same numbers bit
// for bit, without the fits that decided the split (core/motion/pieces.ts keeps only this code).

import { arcLength, arcLengthIo, gaussPanel, quadratureTolerance } from './arc-length.ts';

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

/** Growable output for the pieces of one object's segments. */
export class PieceList {
  data = new Float64Array(64 * PIECE_STRIDE);
  count = 0;
  /** The shape code of the segment the last buildInverseTable built (SHAPE_* below). */
  shape = 0;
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

// The shape code of a segment's halving: bit k (k = 0, 1, …) tells whether the k-th piece visited
// (depth first, left half first: the order the pieces come out in) was split (1) or kept (0), and
// one more 1 bit above the last marks the end. A kept piece is derived again from its place alone
// when it is a fit (its coefficients depend on its u range and width only) or has zero width; a
// piece kept as a straight line because it is shorter than the tolerance, or kept unfitted at the
// depth limit, depends on more than that, so such a segment has no code (SHAPE_NONE) and its
// caller stores its pieces instead, as does a segment of more than 15 pieces (MAX_CODE_BITS).
/** No code: the segment's pieces cannot be derived from a shape (see above); store them. */
export const SHAPE_NONE = 1;
/** Bits a code may use before its end bit: 2 · pieces − 1 < 30, so at most 15 pieces, and the code stays a positive int32. */
const MAX_CODE_BITS = 30;
let shapeBits = 0;
let shapeLength = 0;
let shapeDerivable = true;

function recordPiece(split: boolean): void {
  if (shapeLength < MAX_CODE_BITS && split) shapeBits |= 1 << shapeLength;
  shapeLength++;
}

/**
 * Appends the pieces of the segment with cubic coefficients c[o..] and length `length` to `list`,
 * fitted to an absolute arc-length error `tolerance`, and sets list.shape to the segment's shape
 * code (≥ 2) or SHAPE_NONE. Returns the number of pieces (at least 1).
 */
export function buildInverseTable(c: Float64Array, o: number, length: number, tolerance: number, list: PieceList): number {
  const before = list.count;
  const coef = new Float64Array(NODES);
  if (!(length > TINY_LENGTH)) {
    // A point, or a segment far below anything visible: u = σ is exact enough and cannot hang.
    linearFit(0, 1, coef);
    list.push(0, length > 0 ? 1 / length : 0, coef);
    list.shape = 0b10; // one piece, kept (pieceAtDistance knows it from the length)
    return 1;
  }
  // Never looser than the segment's own length allows: a fit is always meaningful locally.
  const tolS = Math.min(tolerance, FIT_TOLERANCE * 64 * length);
  const qTol = quadratureTolerance(length);
  shapeBits = 0;
  shapeLength = 0;
  shapeDerivable = true;
  buildPiece(c, o, 0, 1, 0, length, tolS, qTol, 0, coef, list);
  list.shape = shapeDerivable && shapeLength < MAX_CODE_BITS ? shapeBits | (1 << shapeLength) : SHAPE_NONE;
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
    recordPiece(false);
    return;
  }
  // A piece shorter than the tolerance needs no fit: even a straight line is within it.
  const fits = width > tolS;
  const needsSplit = fits ? !fitPiece(c, o, ua, ub, width, tolS, coef) : (linearFit(ua, ub, coef), false);
  if (depth < MAX_SPLIT_DEPTH && needsSplit) {
    recordPiece(true);
    const um = (ua + ub) / 2;
    const wLeft = Math.min(width, arcLength(c, o, ua, um, qTol));
    buildPiece(c, o, ua, um, sA, wLeft, tolS, qTol, depth + 1, coef, list);
    buildPiece(c, o, um, ub, sA + wLeft, width - wLeft, tolS, qTol, depth + 1, coef, list);
    return;
  }
  recordPiece(false);
  if (!fits || needsSplit) shapeDerivable = false;
  list.push(sA, 1 / width, coef);
}

/**
 * Levels of a segment's halving whose left-half lengths a descent memo keeps (pieceAtDistance's
 * `memo`): DESCENT_STRIDE numbers, a (bit, length) pair per level, the bit being where that halving
 * sits in the shape code (so it names the half). Pieces are met in order, and the next piece's
 * descent shares the levels above the two pieces' common halving: with the memo, the lengths of
 * those levels are not worked out again (with the same arithmetic, so the same numbers).
 */
export const DESCENT_LEVELS = 3;
export const DESCENT_STRIDE = 2 * DESCENT_LEVELS;

// Scratch for pieceAtDistance (playback is single-threaded and not re-entrant): the fit, and the
// numbers handed to arcLengthIo and fitNodes (ua, ub, tol or width, result).
const refit = new Float64Array(NODES);
const numbers = new Float64Array(4);

/**
 * The piece of the segment (cubic c[o..], length c[lengthAt], shape code `shape` ≥ 2 from
 * buildInverseTable) that holds distance io[sAt]: the last piece whose start is ≤ s, as a search
 * of the built table finds it. Writes its PIECE_STRIDE numbers to io[pieceAt..] and where its window
 * ends (the next piece's start, or the length for the last) to io[endAt]: the same numbers bit for
 * bit as buildInverseTable's, from one arc length per halving on the way down and one fit's nodes
 * (no checks), instead of the fits of every piece. Numbers travel through arrays, not as arguments
 * or results (a call's numbers are boxed: an allocation each), so playback allocates nothing.
 * `memo` (DESCENT_STRIDE numbers at memoAt, bits set to −1 for a segment not descended yet) keeps
 * the descent's left-half lengths for the next piece of the same segment: the caller owns it per
 * segment and clears it when the segment changes.
 */
export function pieceAtDistance(
  c: Float64Array, o: number, lengthAt: number, shape: number, io: Float64Array, sAt: number, pieceAt: number, endAt: number,
  memo?: Float64Array, memoAt = 0,
): void {
  const length = c[lengthAt]!;
  if (!(length > TINY_LENGTH)) {
    io[pieceAt] = 0;
    io[pieceAt + 1] = length > 0 ? 1 / length : 0;
    refit.fill(0);
    refit[1] = 1;
    for (let k = 0; k < NODES; k++) io[pieceAt + 2 + k] = refit[k]!;
    io[endAt] = length;
    return;
  }
  const s = io[sAt]!;
  const n = numbers;
  n[2] = quadratureTolerance(length);
  // The halving replayed down to the piece that holds s, with buildPiece's arithmetic.
  let ua = 0, ub = 1, sA = 0, width = length, end = length, bit = 0, depth = 0;
  while (width > 0 && ((shape >> bit) & 1) === 1) {
    const um = (ua + ub) / 2;
    const m = memoAt + 2 * depth;
    if (memo !== undefined && depth < DESCENT_LEVELS && memo[m] === bit) {
      n[3] = memo[m + 1]!;
    } else {
      n[0] = ua;
      n[1] = um;
      arcLengthIo(c, o, n, 0);
      if (memo !== undefined && depth < DESCENT_LEVELS) {
        memo[m] = bit;
        memo[m + 1] = n[3]!;
      }
    }
    depth++;
    const wLeft = Math.min(width, n[3]!);
    bit++;
    if (s >= sA + wLeft) {
      // The right half: its pieces start at sA + wLeft and later; skip the left half's bits.
      for (let open = 1; open > 0; bit++) open += ((shape >> bit) & 1) === 1 ? 1 : -1;
      ua = um;
      sA += wLeft;
      width -= wLeft;
    } else {
      ub = um;
      end = sA + wLeft;
      width = wLeft;
    }
  }
  io[pieceAt] = sA;
  if (width > 0) {
    io[pieceAt + 1] = 1 / width;
    n[0] = ua;
    n[1] = ub;
    n[2] = width;
    fitNodes(c, o, n);
    interpolate(nodeSigma, nodeU, refit);
  } else {
    io[pieceAt + 1] = 0;
    refit.fill(0);
    refit[0] = ua;
  }
  for (let k = 0; k < NODES; k++) io[pieceAt + 2 + k] = refit[k]!;
  io[endAt] = end;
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
  const n = fitNumbers;
  n[0] = ua;
  n[1] = ub;
  n[2] = width;
  fitNodes(c, o, n);
  const s = n[3]!;
  if (Math.abs(s - width) > tolS / 4) return false;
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

const fitNumbers = new Float64Array(4);

/**
 * The nodes of a fit on [ua, ub] of arc length `width` (n[0], n[1], n[2]) into nodeU and nodeSigma
 * (the last σ set to 1), from 8-point Gauss–Legendre on each gap; the summed gaps, which fitPiece
 * checks, into n[3]. Numbers in an array: pieceAtDistance calls this during playback.
 */
function fitNodes(c: Float64Array, o: number, n: Float64Array): void {
  const ua = n[0]!, ub = n[1]!, width = n[2]!;
  let s = 0;
  for (let k = 0; k < NODES; k++) {
    nodeU[k] = ua + (ub - ua) * NODE_SIGMA[k]!;
    if (k > 0) s += gaussPanel(c, o, nodeU[k - 1]!, nodeU[k]!);
    nodeSigma[k] = s / width;
  }
  nodeSigma[NODES - 1] = 1;
  n[3] = s;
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
