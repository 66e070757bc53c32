// Key tangents m_i for the Hermite segments (SPEC §2; thesis eqs. 3.14, 3.15, 3.18).
// Positions and tangents are flat xyz triples: key i at [3i, 3i+1, 3i+2].

import type { PathInterpolation } from '../model/types.ts';

/**
 * Writes the scaled tangent of every key into out (length 3n). `scales` holds each key's tangent
 * length k_i. `work` is scratch of at least n numbers for the natural spline's Thomas sweep.
 * Linear paths (and n = 2) have no tangents: the segments are straight, out is all zero.
 */
export function computeTangents(
  kind: PathInterpolation,
  positions: Float64Array,
  scales: Float64Array,
  n: number,
  out: Float64Array,
  work: Float64Array,
  closed = false,
): void {
  out.fill(0, 0, 3 * n);
  if (n < 3 || kind === 'linear') return;
  for (let axis = 0; axis < 3; axis++) {
    if (closed) {
      if (kind === 'natural') naturalCyclic(positions, n, axis, out);
      else catmullRomCyclic(positions, n, axis, out);
      continue;
    }
    endTangents(positions, n, axis, out);
    if (kind === 'natural') naturalInterior(positions, n, axis, out, work);
    else catmullRomInterior(positions, n, axis, out);
  }
  for (let i = 0; i < n; i++) {
    const k = scales[i]!;
    out[3 * i] = out[3 * i]! * k;
    out[3 * i + 1] = out[3 * i + 1]! * k;
    out[3 * i + 2] = out[3 * i + 2]! * k;
  }
}

/** m_0 = (2 P_1 − P_2 − P_0) / 2 (eq. 3.18) and, by symmetry, m_{n−1} = (P_{n−1} − 2 P_{n−2} + P_{n−3}) / 2. */
function endTangents(p: Float64Array, n: number, a: number, out: Float64Array): void {
  out[a] = (2 * p[3 + a]! - p[6 + a]! - p[a]!) / 2;
  const l = 3 * (n - 1) + a;
  out[l] = (p[l]! - 2 * p[l - 3]! + p[l - 6]!) / 2;
}

/** m_i = (P_{i+1} − P_{i−1}) / 2 (eq. 3.15). */
function catmullRomInterior(p: Float64Array, n: number, a: number, out: Float64Array): void {
  for (let i = 1; i < n - 1; i++) out[3 * i + a] = (p[3 * (i + 1) + a]! - p[3 * (i - 1) + a]!) / 2;
}

/**
 * C2 tangents: m_{i−1} + 4 m_i + m_{i+1} = 3 (P_{i+1} − P_{i−1}) for 1 ≤ i ≤ n−2 (eq. 3.14), with the
 * end tangents already in out. Thomas algorithm on the unknowns m_1 … m_{n−2}: O(n), one pass down
 * (storing the modified super-diagonal in work) and one back.
 */
function naturalInterior(p: Float64Array, n: number, a: number, out: Float64Array, work: Float64Array): void {
  const last = n - 2;
  let prevC = 0; // modified super-diagonal c'_{i-1}
  for (let i = 1; i <= last; i++) {
    let d = 3 * (p[3 * (i + 1) + a]! - p[3 * (i - 1) + a]!);
    if (i === 1) d -= out[a]!;
    if (i === last) d -= out[3 * (n - 1) + a]!;
    const denom = 4 - prevC;
    const c = i < last ? 1 / denom : 0;
    const dPrev = i === 1 ? 0 : out[3 * (i - 1) + a]!;
    out[3 * i + a] = (d - dPrev) / denom;
    work[i] = c;
    prevC = c;
  }
  for (let i = last - 1; i >= 1; i--) out[3 * i + a] = out[3 * i + a]! - work[i]! * out[3 * (i + 1) + a]!;
}

/** Closed catmull-rom: m_i = (P_{i+1} − P_{i−1}) / 2 with indices modulo n (issue 12 §0). */
function catmullRomCyclic(p: Float64Array, n: number, a: number, out: Float64Array): void {
  for (let i = 0; i < n; i++) out[3 * i + a] = (p[3 * ((i + 1) % n) + a]! - p[3 * ((i - 1 + n) % n) + a]!) / 2;
}

/**
 * Closed natural spline: m_{i−1} + 4 m_i + m_{i+1} = 3 (P_{i+1} − P_{i−1}) for every i, indices
 * modulo n: a cyclic tridiagonal system. Sherman–Morrison on top of the Thomas algorithm: with
 * γ = −4, B = A − u vᵀ is tridiagonal (b_0 = 4 − γ, b_{n−1} = 4 − 1/γ), u = (γ, 0, …, 0, 1),
 * v = (1, 0, …, 0, 1/γ); solve B y = d and B z = u, then m = y − (v·y / (1 + v·z)) z. O(n).
 */
function naturalCyclic(p: Float64Array, n: number, a: number, out: Float64Array): void {
  const gamma = -4;
  const d = new Float64Array(n), u = new Float64Array(n);
  for (let i = 0; i < n; i++) d[i] = 3 * (p[3 * ((i + 1) % n) + a]! - p[3 * ((i - 1 + n) % n) + a]!);
  u[0] = gamma;
  u[n - 1] = 1;
  const y = thomas(n, 4 - gamma, 4 - 1 / gamma, d);
  const z = thomas(n, 4 - gamma, 4 - 1 / gamma, u);
  const factor = (y[0]! + y[n - 1]! / gamma) / (1 + z[0]! + z[n - 1]! / gamma);
  for (let i = 0; i < n; i++) out[3 * i + a] = y[i]! - factor * z[i]!;
}

/** Thomas algorithm for tridiag(1, b_i, 1) x = r, with b_i = 4 except b_0 = first, b_{n−1} = last. */
function thomas(n: number, first: number, last: number, r: Float64Array): Float64Array {
  const c = new Float64Array(n), x = new Float64Array(n);
  let denom = first;
  c[0] = 1 / denom;
  x[0] = r[0]! / denom;
  for (let i = 1; i < n; i++) {
    denom = (i === n - 1 ? last : 4) - c[i - 1]!;
    c[i] = 1 / denom;
    x[i] = (r[i]! - x[i - 1]!) / denom;
  }
  for (let i = n - 2; i >= 0; i--) x[i] = x[i]! - c[i]! * x[i + 1]!;
  return x;
}
