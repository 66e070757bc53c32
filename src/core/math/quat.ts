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

/** Scratch for quatFromHalfAnglesXYZ (single-threaded, not re-entrant). */
const HALF_ANGLES = new Float64Array(3);

/** As quatFromEulerXYZDeg, from half angles in radians. */
export function quatFromHalfAnglesXYZ(out: NumArray, o: number, hx: number, hy: number, hz: number): void {
  HALF_ANGLES[0] = hx;
  HALF_ANGLES[1] = hy;
  HALF_ANGLES[2] = hz;
  quatFromHalfAnglesIn(HALF_ANGLES, 0, out, o);
}

/**
 * As quatFromHalfAnglesXYZ, the half angles read from angles[a..a+2]: what the per-frame euler path
 * calls. Its numbers travel in arrays because V8 does not always inline this into the frame (it did
 * not once the frame had also run oriented objects), and a call it does not inline passes each
 * number argument boxed, an allocation per object and frame (engine bench, issue 17).
 * Sine and cosine of each angle come from one Math.tan of its half (t = tan(h/2):
 * sin h = 2t / (1 + t²), cos h = (1 − t²) / (1 + t²)), three library calls instead of six
 * (engine bench: 63–66 instead of 85–92 ns per object). At h/2 = π/2 Math.tan returns 1.6e16, giving
 * sin h ≈ 1e-16 and cos h = −1.
 */
export function quatFromHalfAnglesIn(angles: Float64Array, a: number, out: NumArray, o: number): void {
  const t1 = Math.tan(angles[a]! * 0.5), t2 = Math.tan(angles[a + 1]! * 0.5), t3 = Math.tan(angles[a + 2]! * 0.5);
  // Every component is a product of one sine or cosine per axis, so the three 1 / (1 + t²)
  // factors multiply into one: a single division.
  const k = 1 / ((1 + t1 * t1) * (1 + t2 * t2) * (1 + t3 * t3));
  const s1 = 2 * t1, c1 = 1 - t1 * t1;
  const s2 = 2 * t2, c2 = 1 - t2 * t2;
  const s3 = 2 * t3, c3 = 1 - t3 * t3;
  out[o] = (s1 * c2 * c3 + c1 * s2 * s3) * k;
  out[o + 1] = (c1 * s2 * c3 - s1 * c2 * s3) * k;
  out[o + 2] = (c1 * c2 * s3 + s1 * s2 * c3) * k;
  out[o + 3] = (c1 * c2 * c3 - s1 * s2 * s3) * k;
}

export function quatDot(a: NumArray, ao: number, b: NumArray, bo: number): number {
  return a[ao]! * b[bo]! + a[ao + 1]! * b[bo + 1]! + a[ao + 2]! * b[bo + 2]! + a[ao + 3]! * b[bo + 3]!;
}

export function quatLength(a: NumArray, o: number): number {
  return Math.sqrt(quatDot(a, o, a, o));
}

const RAD_TO_DEG = 180 / Math.PI;

/**
 * The unit quaternion q[o..o+3] as Euler XYZ angles in degrees (the inverse of
 * quatFromEulerXYZDeg; three.js Euler.setFromRotationMatrix with order 'XYZ').
 */
export function eulerXYZDegFromQuat(q: NumArray, o: number): [number, number, number] {
  const x = q[o]!, y = q[o + 1]!, z = q[o + 2]!, w = q[o + 3]!;
  const m11 = 1 - 2 * (y * y + z * z), m12 = 2 * (x * y - w * z), m13 = 2 * (x * z + w * y);
  const m22 = 1 - 2 * (x * x + z * z), m23 = 2 * (y * z - w * x);
  const m32 = 2 * (y * z + w * x), m33 = 1 - 2 * (x * x + y * y);
  const ry = Math.asin(Math.max(-1, Math.min(1, m13)));
  if (Math.abs(m13) < 0.9999999) return [Math.atan2(-m23, m33) * RAD_TO_DEG, ry * RAD_TO_DEG, Math.atan2(-m12, m11) * RAD_TO_DEG];
  return [Math.atan2(m32, m22) * RAD_TO_DEG, ry * RAD_TO_DEG, 0];
}
