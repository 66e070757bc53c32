// An independent, deliberately slow reference for the `path` and `look-at` orientations (issue 12
// §1), for golden tests. It shares no code with src/core/motion/orient.ts or rmf.ts: the
// rotation-minimizing frame is the solution of its ODE, dr/du = −(r · dt/du) t, integrated with
// classic Runge-Kutta in fine steps of the curve parameter (renormalised after each step), with
// dt/du = (Q″ − (Q″·t) t) / |Q′| from the cubic's derivatives; corners turn r by the rotation
// matrix about t_old × t_new; the closing twist of a closed path is spread evenly over the arc
// length. It reads the path's cubics (power basis, 12 numbers per segment) that the engine
// prepared: the path itself is checked by reference-motion.ts.

export type V3 = [number, number, number];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const scale = (a: V3, k: number): V3 => [a[0] * k, a[1] * k, a[2] * k];
const plus = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const unit = (a: V3): V3 => scale(a, 1 / Math.hypot(...a));
const reject = (r: V3, t: V3): V3 => unit(plus(r, scale(t, -dot(r, t))));

export interface Cubic { c: number[] }
const d1 = (q: number[], u: number): V3 => [0, 1, 2].map((a) => 3 * q[4 * a]! * u * u + 2 * q[4 * a + 1]! * u + q[4 * a + 2]!) as V3;
const d2 = (q: number[], u: number): V3 => [0, 1, 2].map((a) => 6 * q[4 * a]! * u + 2 * q[4 * a + 1]!) as V3;
const speedOf = (q: number[], u: number) => Math.hypot(...d1(q, u));

/** Rotation matrix about unit axis n by angle θ applied to v (Rodrigues as a matrix product). */
function rotate(v: V3, n: V3, theta: number): V3 {
  const c = Math.cos(theta), s = Math.sin(theta), C = 1 - c;
  const [x, y, z] = n;
  const M = [
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ];
  return M.map((row) => row[0]! * v[0] + row[1]! * v[1] + row[2]! * v[2]) as V3;
}

/** The minimal rotation taking unit a to unit b, applied to v. */
function turn(v: V3, a: V3, b: V3): V3 {
  const axis = cross(a, b);
  const s = Math.hypot(...axis);
  if (s < 1e-15) return v;
  return rotate(v, scale(axis, 1 / s), Math.atan2(s, dot(a, b)));
}

function derivative(q: number[], u: number, r: V3): V3 {
  const p = d1(q, u), l = Math.hypot(...p);
  const t = scale(p, 1 / l);
  const pp = d2(q, u);
  const dt = scale(plus(pp, scale(t, -dot(pp, t))), 1 / l);
  return scale(t, -dot(r, dt));
}

export interface RefFrames {
  /** Unit tangent and normal at segment i, parameter u (the closing twist applied). */
  at(i: number, u: number): { t: V3; r: V3 };
}

/**
 * The reference frames of a path given as segment cubics and their arc lengths; `steps` RK4 steps
 * per segment for the table, and as many again (scaled) from the table to any u.
 */
export function referenceFrames(cubics: number[][], lengths: number[], closed: boolean, steps = 4000): RefFrames {
  const tangentAt = (i: number, u: number): V3 | undefined => {
    const p = d1(cubics[i]!, u);
    const l = Math.hypot(...p);
    return l > 1e-9 ? scale(p, 1 / l) : undefined;
  };
  let t0: V3 | undefined;
  for (let i = 0; i < cubics.length && !t0; i++) for (let k = 0; k <= 16 && !t0; k++) t0 = tangentAt(i, k / 16);
  if (!t0) throw new Error('no tangent');
  const nearY = Math.hypot(t0[0], t0[1] - 1, t0[2]) < 1e-6 || Math.hypot(t0[0], t0[1] + 1, t0[2]) < 1e-6;
  const r0 = reject(nearY ? [0, 0, -1] : [0, 1, 0], t0);
  const table: { r: V3; t: V3 }[][] = [];
  let r = r0, t = t0;
  const step = (q: number[], u: number, h: number, rr: V3): V3 => {
    const k1 = derivative(q, u, rr);
    const k2 = derivative(q, u + h / 2, plus(rr, scale(k1, h / 2)));
    const k3 = derivative(q, u + h / 2, plus(rr, scale(k2, h / 2)));
    const k4 = derivative(q, u + h, plus(rr, scale(k3, h)));
    return plus(rr, scale(plus(plus(k1, scale(k2, 2)), plus(scale(k3, 2), k4)), h / 6));
  };
  for (let i = 0; i < cubics.length; i++) {
    const q = cubics[i]!;
    const row: { r: V3; t: V3 }[] = [];
    if (!(lengths[i]! > 0)) {
      table.push([{ r, t }]);
      continue;
    }
    const start = tangentAt(i, 0) ?? t;
    r = reject(turn(r, t, start), start);
    t = start;
    row.push({ r, t });
    for (let k = 0; k < steps; k++) {
      const u = k / steps, h = 1 / steps;
      r = step(q, u, h, r);
      t = tangentAt(i, u + h) ?? t;
      r = reject(r, t);
      row.push({ r, t });
    }
    table.push(row);
  }
  const total = lengths.reduce((a, b) => a + b, 0);
  let twistPerLength = 0;
  if (closed && total > 0) {
    const end = reject(turn(r, t, t0), t0);
    twistPerLength = Math.atan2(dot(cross(end, r0), t0), dot(end, r0)) / total;
  }
  const before = lengths.map((_, i) => lengths.slice(0, i).reduce((a, b) => a + b, 0));
  const arcTo = (i: number, u: number) => {
    // Simpson's rule on |Q′|, fine enough for the twist (which is small anyway).
    const n = 400;
    let s = 0;
    for (let k = 0; k < n; k++) {
      const a = (k / n) * u, b = ((k + 1) / n) * u;
      s += ((b - a) / 6) * (speedOf(cubics[i]!, a) + 4 * speedOf(cubics[i]!, (a + b) / 2) + speedOf(cubics[i]!, b));
    }
    return before[i]! + s;
  };
  return {
    at(i: number, u: number) {
      const row = table[i]!;
      if (row.length === 1) return row[0]!;
      const k = Math.min(steps - 1, Math.floor(u * steps));
      let { r: rr, t: tt } = row[k]!;
      const sub = 20, h = (u - k / steps) / sub;
      for (let j = 0; j < sub; j++) rr = step(cubics[i]!, k / steps + j * h, h, rr);
      tt = tangentAt(i, u) ?? tt;
      rr = reject(rr, tt);
      const a = twistPerLength * arcTo(i, u);
      return { t: tt, r: reject(rotate(rr, tt, a), tt) };
    },
  };
}

/** Look-at reference: forward towards the target, up world +Y made orthogonal (Gram–Schmidt), then roll (rad) about forward. */
export function referenceLookAt(from: V3, to: V3, roll = 0): { t: V3; r: V3 } | undefined {
  const f = plus(to, scale(from, -1));
  const l = Math.hypot(...f);
  if (l < 1e-9) return undefined;
  const t = scale(f, 1 / l);
  if (Math.abs(t[1]) > 1 - 1e-12) return undefined;
  return { t, r: rotate(reject([0, 1, 0], t), t, roll) };
}
