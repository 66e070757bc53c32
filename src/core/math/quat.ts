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

/** As quatFromEulerXYZDeg, from half angles in radians (what the per-frame euler path keeps). */
export function quatFromHalfAnglesXYZ(out: NumArray, o: number, hx: number, hy: number, hz: number): void {
  const c1 = Math.cos(hx), s1 = Math.sin(hx);
  const c2 = Math.cos(hy), s2 = Math.sin(hy);
  const c3 = Math.cos(hz), s3 = Math.sin(hz);
  out[o] = s1 * c2 * c3 + c1 * s2 * s3;
  out[o + 1] = c1 * s2 * c3 - s1 * c2 * s3;
  out[o + 2] = c1 * c2 * s3 + s1 * s2 * c3;
  out[o + 3] = c1 * c2 * c3 - s1 * s2 * s3;
}

export function quatDot(a: NumArray, ao: number, b: NumArray, bo: number): number {
  return a[ao]! * b[bo]! + a[ao + 1]! * b[bo + 1]! + a[ao + 2]! * b[bo + 2]! + a[ao + 3]! * b[bo + 3]!;
}

export function quatLength(a: NumArray, o: number): number {
  return Math.sqrt(quatDot(a, o, a, o));
}
