// The rotation-minimizing frame's building blocks (issue 12 §1) for orient.ts' prepare step: the
// minimal rotation at corners and knots, and the twist rate the knot intervals integrate; plain
// numbers in and out, no allocation. (Double reflection, the fourth-order sampling step the engine
// used before its knot intervals, is gone: only its own test called it.)

/** out = r0[ri..] turned by the minimal rotation taking the unit t0[ti..] to the unit t1, about t0 × t1. */
export function minimalRotate(
  t0: Float64Array, ti: number, r0: Float64Array, ri: number, t1x: number, t1y: number, t1z: number, out: Float64Array, o: number,
): void {
  const ax = t0[ti + 1]! * t1z - t0[ti + 2]! * t1y;
  const ay = t0[ti + 2]! * t1x - t0[ti]! * t1z;
  const az = t0[ti]! * t1y - t0[ti + 1]! * t1x;
  const c = t0[ti]! * t1x + t0[ti + 1]! * t1y + t0[ti + 2]! * t1z; // cos of the angle
  const rx = r0[ri]!, ry = r0[ri + 1]!, rz = r0[ri + 2]!;
  // Rodrigues with the unnormalised axis a = sin θ · n: r' = c r + a × r + (a·r) a / (1 + c).
  // A reversal (c = −1) has no unique minimal rotation: the normal is kept (made orthogonal).
  const k = c > -1 + 1e-12 ? (ax * rx + ay * ry + az * rz) / (1 + c) : 0;
  orthonormalize(
    c * rx + (ay * rz - az * ry) + k * ax,
    c * ry + (az * rx - ax * rz) + k * ay,
    c * rz + (ax * ry - ay * rx) + k * az,
    t1x, t1y, t1z, out, o,
  );
}

/** out = r made orthogonal to the unit t and normalised (Gram–Schmidt): keeps rounding from drifting. */
function orthonormalize(rx: number, ry: number, rz: number, tx: number, ty: number, tz: number, out: Float64Array, o: number): void {
  const d = rx * tx + ry * ty + rz * tz;
  rx -= d * tx;
  ry -= d * ty;
  rz -= d * tz;
  const l = Math.sqrt(rx * rx + ry * ry + rz * rz);
  out[o] = rx / l;
  out[o + 1] = ry / l;
  out[o + 2] = rz / l;
}

/**
 * The rate dθ/du at u of the twist θ that takes the reference frame (the knot frame at tangent a
 * turned by the minimal rotation onto t(u)) to the rotation-minimizing frame, about t, for the
 * cubic at c[o..o+11] (power basis). The reference is parallel transport along the great circle
 * from a to t, the RMF along the tangent's own path on the sphere; the angle between them is the
 * area enclosed (holonomy), which grows at a · (t × dt/du) / (1 + a·t) = a · (Q′ × Q″) / (|Q′|² (1 + a·t)).
 * The unit tangent goes to tOut (a where Q′ = 0, where the rate is 0).
 */
export function twistRate(c: Float64Array, o: number, u: number, a: Float64Array, tOut: Float64Array): number {
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const dz = (3 * c[o + 8]! * u + 2 * c[o + 9]!) * u + c[o + 10]!;
  const l2 = dx * dx + dy * dy + dz * dz;
  if (!(l2 > 0)) {
    tOut[0] = a[0]!; tOut[1] = a[1]!; tOut[2] = a[2]!;
    return 0;
  }
  const l = Math.sqrt(l2);
  tOut[0] = dx / l; tOut[1] = dy / l; tOut[2] = dz / l;
  const n = 1 + a[0]! * tOut[0] + a[1]! * tOut[1] + a[2]! * tOut[2];
  if (!(n > 1e-9)) return 0;
  const ddx = 6 * c[o]! * u + 2 * c[o + 1]!, ddy = 6 * c[o + 4]! * u + 2 * c[o + 5]!, ddz = 6 * c[o + 8]! * u + 2 * c[o + 9]!;
  const triple = a[0]! * (dy * ddz - dz * ddy) + a[1]! * (dz * ddx - dx * ddz) + a[2]! * (dx * ddy - dy * ddx);
  return triple / (l2 * n);
}
