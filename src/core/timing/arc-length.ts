// Arc length of one cubic segment, L = ∫ |Q′(u)| du (thesis 3.2), by adaptive Gauss–Legendre
// quadrature: 8 nodes per panel, a panel split in two until both halves agree with the whole.
// |Q′| is the square root of a quartic: smooth, except where Q′ vanishes (a cusp), where the
// adaptive split concentrates panels.

// 8-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun, table 25.4).
const GL_X = Float64Array.of(
  -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
  0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363,
);
const GL_W = Float64Array.of(
  0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763,
);

const MAX_DEPTH = 30;

/**
 * Fixed 8-point rule on [ua, ub]: exact to rounding for smooth |Q′| on a short interval. |Q′| is
 * cubicSpeed's, with the derivative's coefficients (3a, 2b, c per axis) read once per panel rather
 * than once per node: the same operations in the same order, so the same numbers bit for bit
 * (arc-length.test.ts), at about two thirds of the cost (this is most of preparing a segment).
 */
export function gaussPanel(c: Float64Array, o: number, ua: number, ub: number): number {
  const half = (ub - ua) / 2, mid = (ua + ub) / 2;
  const ax = 3 * c[o]!, bx = 2 * c[o + 1]!, cx = c[o + 2]!;
  const ay = 3 * c[o + 4]!, by = 2 * c[o + 5]!, cy = c[o + 6]!;
  const az = 3 * c[o + 8]!, bz = 2 * c[o + 9]!, cz = c[o + 10]!;
  let sum = 0;
  for (let k = 0; k < 8; k++) {
    const u = mid + half * GL_X[k]!;
    const dx = (ax * u + bx) * u + cx;
    const dy = (ay * u + by) * u + cy;
    const dz = (az * u + bz) * u + cz;
    sum += GL_W[k]! * Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  return sum * half;
}

// The adaptive rule's pending panels, as a stack (ua, ub, whole, tol, depth, state, right per
// panel) rather than recursion: a recursive call passes and returns its numbers boxed (an
// allocation each), and arcLength also runs inside playback (pieceAtDistance in inverse-table.ts).
// The sums are formed in the order the recursion formed them (left half + right half), bit for bit.
const FRAME = 7;
const panels = new Float64Array(FRAME * (MAX_DEPTH + 2));
const sums = new Float64Array(MAX_DEPTH + 3);

/** ∫_{ua}^{ub} |Q′(u)| du with absolute error about tol (segment coefficients at c[o..]). */
export function arcLength(c: Float64Array, o: number, ua: number, ub: number, tol: number): number {
  const io = callIo;
  io[0] = ua;
  io[1] = ub;
  io[2] = tol;
  arcLengthIo(c, o, io, 0);
  return io[3]!;
}

const callIo = new Float64Array(4);

/**
 * arcLength with its numbers in io: ua, ub, tol at io[at..at+2], the length written to io[at + 3].
 * For playback (pieceAtDistance): no number passes through a call (the panel rule reads its ends
 * from the stack and writes its sum there), so it allocates nothing.
 */
export function arcLengthIo(c: Float64Array, o: number, io: Float64Array, at: number): void {
  const st = panels;
  if (io[at + 1]! <= io[at]!) {
    io[at + 3] = 0;
    return;
  }
  // The root panel: its ends, then its 8-point value as `whole`.
  st[0] = io[at]!;
  st[1] = io[at + 1]!;
  panelAt(c, o, st, 0, 1, 2);
  st[3] = io[at + 2]!;
  st[4] = 0;
  st[5] = 0;
  let top = 0, sp = 0; // top: the panel on top of the stack; sp: the sums pending
  while (top >= 0) {
    const f = top * FRAME, g = f + FRAME;
    const state = st[f + 5]!;
    if (state === 0) {
      // A panel split in two halves until both agree with the whole (as before, 30 levels at
      // most). The next slot gets the left half (its ends and value); the right half's value goes to f + 6.
      st[g] = st[f]!;
      st[g + 1] = (st[f]! + st[f + 1]!) / 2;
      panelAt(c, o, st, g, g + 1, g + 2);
      panelAt(c, o, st, g + 1, f + 1, f + 6);
      const both = st[g + 2]! + st[f + 6]!;
      // "Not above the tolerance", not "at most": a NaN (a cubic that is not a number, from a
      // record no check passed) ends the split at once, where it would halve 2^30 panels.
      if (st[f + 4]! >= MAX_DEPTH || !(Math.abs(both - st[f + 2]!) > st[f + 3]!)) {
        sums[sp++] = both;
        top--;
        continue;
      }
      st[f + 5] = 1;
      // The left half next, as the recursion went (its ends and whole are in place already).
      st[g + 3] = st[f + 3]! / 2;
      st[g + 4] = st[f + 4]! + 1;
      st[g + 5] = 0;
      top++;
    } else if (state === 1) {
      st[f + 5] = 2;
      st[g] = (st[f]! + st[f + 1]!) / 2;
      st[g + 1] = st[f + 1]!;
      st[g + 2] = st[f + 6]!;
      st[g + 3] = st[f + 3]! / 2;
      st[g + 4] = st[f + 4]! + 1;
      st[g + 5] = 0;
      top++;
    } else {
      const right = sums[--sp]!, left = sums[--sp]!;
      sums[sp++] = left + right;
      top--;
    }
  }
  io[at + 3] = sums[0]!;
}

/** gaussPanel over [b[ua], b[ub]] into b[out], its numbers in the array (see arcLengthIo). */
function panelAt(c: Float64Array, o: number, b: Float64Array, ua: number, ub: number, out: number): void {
  b[out] = gaussPanel(c, o, b[ua]!, b[ub]!);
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
