// Cubic Hermite segments (thesis eq. 3.6) in power basis, one cubic per axis:
// Q(u) = a u³ + b u² + c u + d, stored as [ax, bx, cx, dx, ay, by, cy, dy, az, bz, cz, dz].
// Power basis makes evaluation 3 Horner steps per axis and the derivative trivial.

export const CUBIC_STRIDE = 12;

/**
 * Coefficients of the segment from P0 (p[po..]) to P1 (p[po+3..]) with tangents m0 (m[mo..]) and
 * m1 (m[mo+3..]). Two keys at exactly the same position make a point (SPEC §2): no loop.
 */
export function hermiteCoefficients(
  p: Float64Array, po: number, m: Float64Array, mo: number, out: Float64Array, o: number,
): void {
  const coincident = p[po] === p[po + 3] && p[po + 1] === p[po + 4] && p[po + 2] === p[po + 5];
  for (let a = 0; a < 3; a++) {
    const p0 = p[po + a]!, p1 = p[po + 3 + a]!;
    const m0 = coincident ? 0 : m[mo + a]!, m1 = coincident ? 0 : m[mo + 3 + a]!;
    const k = o + 4 * a;
    out[k] = 2 * p0 - 2 * p1 + m0 + m1;
    out[k + 1] = -3 * p0 + 3 * p1 - 2 * m0 - m1;
    out[k + 2] = m0;
    out[k + 3] = p0;
  }
}

/** Straight segment P0 → P1 (linear paths and two-key objects). */
export function linearCoefficients(p: Float64Array, po: number, out: Float64Array, o: number): void {
  for (let a = 0; a < 3; a++) {
    const k = o + 4 * a;
    out[k] = 0;
    out[k + 1] = 0;
    out[k + 2] = p[po + 3 + a]! - p[po + a]!;
    out[k + 3] = p[po + a]!;
  }
}

/** |Q′(u)|: the speed of the curve parameter, the integrand of the arc length. */
export function cubicSpeed(c: Float64Array, o: number, u: number): number {
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const dz = (3 * c[o + 8]! * u + 2 * c[o + 9]!) * u + c[o + 10]!;
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

/** Q(u) into out[oo..oo+2]. */
export function cubicPoint(c: Float64Array, o: number, u: number, out: Float64Array | Float32Array, oo: number): void {
  out[oo] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
  out[oo + 1] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
  out[oo + 2] = ((c[o + 8]! * u + c[o + 9]!) * u + c[o + 10]!) * u + c[o + 11]!;
}
