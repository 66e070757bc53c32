// Quaternions as 4 consecutive numbers (x, y, z, w) in a caller-owned array: out-first, no allocation.

export type NumArray = Float64Array | Float32Array | number[];

const HALF_DEG_TO_RAD = Math.PI / 360;

/**
 * Euler XYZ angles in degrees to a unit quaternion, R = Rx · Ry · Rz (three.js order 'XYZ'),
 * written to out[o..o+3]. Same formula as three.js Quaternion.setFromEuler.
 */
export function quatFromEulerXYZDeg(out: NumArray, o: number, xDeg: number, yDeg: number, zDeg: number): void {
  quatFromHalfAnglesXYZ(out, o, xDeg * HALF_DEG_TO_RAD, yDeg * HALF_DEG_TO_RAD, zDeg * HALF_DEG_TO_RAD);
}

/**
 * As quatFromEulerXYZDeg, from half angles in radians (what the per-frame euler path keeps).
 * The sines and cosines come from sinCos below: Math.sin and Math.cos are calls out of the JIT,
 * and six of them per object were most of a frame.
 */
export function quatFromHalfAnglesXYZ(out: NumArray, o: number, hx: number, hy: number, hz: number): void {
  sinCos(hx);
  const s1 = sinOut, c1 = cosOut;
  sinCos(hy);
  const s2 = sinOut, c2 = cosOut;
  sinCos(hz);
  const s3 = sinOut, c3 = cosOut;
  out[o] = s1 * c2 * c3 + c1 * s2 * s3;
  out[o + 1] = c1 * s2 * c3 - s1 * c2 * s3;
  out[o + 2] = c1 * c2 * s3 + s1 * s2 * c3;
  out[o + 3] = c1 * c2 * c3 - s1 * s2 * s3;
}

let sinOut = 0;
let cosOut = 1;

// π/2 split in two (Cody–Waite) so that x − k·π/2 keeps its digits for the angles people type.
const PIO2_HI = 1.5707963267341256;
const PIO2_LO = 6.077100506506192e-11;
const TWO_OVER_PI = 0.6366197723675814;
/** Beyond this the reduction loses digits; such angles go to Math.sin/Math.cos. */
const REDUCE_LIMIT = 1e5;

/**
 * sin x and cos x into sinOut/cosOut: reduce to r in [−π/4, π/4] and a quadrant, then Taylor
 * polynomials to r¹⁵ and r¹⁶ (truncation below 5e-17 there).
 */
function sinCos(x: number): void {
  if (!(Math.abs(x) < REDUCE_LIMIT)) {
    sinOut = Math.sin(x);
    cosOut = Math.cos(x);
    return;
  }
  const k = Math.round(x * TWO_OVER_PI);
  const r = x - k * PIO2_HI - k * PIO2_LO;
  const r2 = r * r;
  const s = r * (1 + r2 * (-1 / 6 + r2 * (1 / 120 + r2 * (-1 / 5040 + r2 * (1 / 362880 +
    r2 * (-1 / 39916800 + r2 * (1 / 6227020800 + r2 * (-1 / 1307674368000))))))));
  const c = 1 + r2 * (-1 / 2 + r2 * (1 / 24 + r2 * (-1 / 720 + r2 * (1 / 40320 + r2 * (-1 / 3628800 +
    r2 * (1 / 479001600 + r2 * (-1 / 87178291200 + r2 * (1 / 20922789888000))))))));
  switch (k & 3) {
    case 0: sinOut = s; cosOut = c; break;
    case 1: sinOut = c; cosOut = -s; break;
    case 2: sinOut = -s; cosOut = -c; break;
    default: sinOut = -c; cosOut = s;
  }
}

export function quatDot(a: NumArray, ao: number, b: NumArray, bo: number): number {
  return a[ao]! * b[bo]! + a[ao + 1]! * b[bo + 1]! + a[ao + 2]! * b[bo + 2]! + a[ao + 3]! * b[bo + 3]!;
}

export function quatLength(a: NumArray, o: number): number {
  return Math.sqrt(quatDot(a, o, a, o));
}
