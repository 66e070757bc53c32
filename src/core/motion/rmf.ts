// The rotation-minimizing frame's building blocks (issue 12 §1) for orient.ts: double reflection
// (the helix test's and the docs' reference step), the minimal rotation at corners, and the
// twist rate the knot intervals integrate; plain numbers in and out, no allocation.
//
// Double reflection (Wang, Jüttler, Zheng and Liu, ACM TOG 2008): from the frame (x0, t0, r0) to the
// point x1 with unit tangent t1, reflect in the plane bisecting x0 x1 (v1 = x1 − x0), then in the
// plane that takes the reflected tangent to t1 (v2 = t1 − t0ᴸ):
//   r0ᴸ = r0 − (2 / v1·v1) (v1·r0) v1,   t0ᴸ = t0 − (2 / v1·v1) (v1·t0) v1,
//   r1  = r0ᴸ − (2 / v2·v2) (v2·r0ᴸ) v2.
// Fourth order in the step. Where x1 = x0 (a corner of a linear path, a key between two
// segments) the first reflection is undefined and a single reflection would flip the frame, so
// the frame turns by the minimal rotation that takes t0 to t1 (Rodrigues about t0 × t1).

/**
 * out[o..o+2] = the normal carried from the frame f[i0..i0+8] (x0, t0, r0, three numbers each) to
 * (x1, t1) by double reflection, orthonormal to t1.
 */
export function doubleReflect(
  f: Float64Array, i0: number,
  x1x: number, x1y: number, x1z: number, t1x: number, t1y: number, t1z: number,
  out: Float64Array, o: number,
): void {
  const v1x = x1x - f[i0]!, v1y = x1y - f[i0 + 1]!, v1z = x1z - f[i0 + 2]!;
  const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
  const scale = f[i0]! * f[i0]! + f[i0 + 1]! * f[i0 + 1]! + f[i0 + 2]! * f[i0 + 2]! + 1;
  if (!(c1 > 1e-28 * scale)) {
    minimalRotate(f, i0 + 3, f, i0 + 6, t1x, t1y, t1z, out, o);
    return;
  }
  const t = i0 + 3, r = i0 + 6;
  const k1r = (2 / c1) * (v1x * f[r]! + v1y * f[r + 1]! + v1z * f[r + 2]!);
  const k1t = (2 / c1) * (v1x * f[t]! + v1y * f[t + 1]! + v1z * f[t + 2]!);
  const rlx = f[r]! - k1r * v1x, rly = f[r + 1]! - k1r * v1y, rlz = f[r + 2]! - k1r * v1z;
  const v2x = t1x - (f[t]! - k1t * v1x), v2y = t1y - (f[t + 1]! - k1t * v1y), v2z = t1z - (f[t + 2]! - k1t * v1z);
  const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
  let rx = rlx, ry = rly, rz = rlz;
  if (c2 > 1e-30) {
    const k2 = (2 / c2) * (v2x * rlx + v2y * rly + v2z * rlz);
    rx -= k2 * v2x;
    ry -= k2 * v2y;
    rz -= k2 * v2z;
  }
  orthonormalize(rx, ry, rz, t1x, t1y, t1z, out, o);
}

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
