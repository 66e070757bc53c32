// An independent, deliberately slow implementation of SPEC §2, written straight from the formulas,
// for golden tests and the benchmark's accuracy figures. It shares no code with src/core: tangents
// by dense Gaussian elimination, Hermite basis functions instead of power basis, arc length by
// adaptive Simpson, the inverse by plain bisection, Euler angles through rotation matrices.

export type V3 = [number, number, number];
export interface RefKey { position: V3; rotation: V3; speed: number; tangent: number; hold: number }
export interface RefObject {
  path: 'linear' | 'catmull-rom' | 'natural' | 'centripetal'; rotation: 'euler' | 'quaternion'; keys: RefKey[];
  /** The path runs on from the last key back to key 0 (issue 12 §0). */
  closed?: boolean;
}

const isClosedRef = (obj: RefObject): boolean => obj.closed === true && obj.keys.length >= 2;

/** The keys the motion passes: a closed path meets key 0 again at the end, with no hold. */
export function refLapKeys(obj: RefObject): RefKey[] {
  return isClosedRef(obj) ? [...obj.keys, { ...obj.keys[0]!, hold: 0 }] : obj.keys;
}

const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const mul = (a: V3, k: number): V3 => [a[0] * k, a[1] * k, a[2] * k];
const norm = (a: V3): number => Math.hypot(a[0], a[1], a[2]);

export function refTangents(obj: RefObject): V3[] {
  const P = obj.keys.map((k) => k.position);
  const n = P.length;
  if (n < 3 || obj.path === 'linear') return P.map(() => [0, 0, 0]);
  const closed = isClosedRef(obj);
  const at = (i: number): V3 => P[(i + n) % n]!;
  const first = mul(sub(sub(mul(P[1]!, 2), P[2]!), P[0]!), 0.5);
  const last = mul(add(sub(P[n - 1]!, mul(P[n - 2]!, 2)), P[n - 3]!), 0.5);
  let m: V3[];
  if (obj.path === 'catmull-rom' || obj.path === 'centripetal') { // centripetal: per segment, in refSegments
    m = P.map((_, i) => (closed ? mul(sub(at(i + 1), at(i - 1)), 0.5)
      : i === 0 ? first : i === n - 1 ? last : mul(sub(P[i + 1]!, P[i - 1]!), 0.5)));
  } else {
    // Dense system A m = r over all n tangents: eq. 3.14 in every row; open, rows 0 and n−1 fix the ends,
    // closed, the rows wrap around.
    const A = Array.from({ length: n }, () => new Array<number>(n).fill(0));
    const r: V3[] = [];
    for (let i = 0; i < n; i++) {
      if (!closed && (i === 0 || i === n - 1)) {
        A[i]![i] = 1;
        r.push(i === 0 ? first : last);
      } else {
        A[i]![(i - 1 + n) % n]! += 1; A[i]![i]! += 4; A[i]![(i + 1) % n]! += 1;
        r.push(mul(sub(at(i + 1), at(i - 1)), 3));
      }
    }
    m = gaussSolve(A, r);
  }
  return m.map((t, i) => mul(t, obj.keys[i]!.tangent));
}

/**
 * Centripetal Catmull-Rom (Yuksel, Schaefer, Keyser 2011) from P1 to P2: the curve through P0 … P3
 * at knots t_{j+1} = t_j + |P_{j+1} − P_j|^0.5, its derivative at t1 and t2 times (t2 − t1) (the
 * Hermite tangents on u ∈ [0, 1]). Knot intervals under 1e-4 are taken as the middle one (or 1),
 * as three.js' CatmullRomCurve3 does for (nearly) coincident points.
 */
function refCentripetal(P0: V3, P1: V3, P2: V3, P3: V3): [V3, V3] {
  let d1 = Math.sqrt(norm(sub(P2, P1)));
  if (d1 < 1e-4) d1 = 1;
  let d0 = Math.sqrt(norm(sub(P1, P0)));
  let d2 = Math.sqrt(norm(sub(P3, P2)));
  if (d0 < 1e-4) d0 = d1;
  if (d2 < 1e-4) d2 = d1;
  // Derivative of the Barry–Goldman pyramid at an end knot: the three chords' slopes combined.
  const m1 = add(sub(mul(sub(P1, P0), 1 / d0), mul(sub(P2, P0), 1 / (d0 + d1))), mul(sub(P2, P1), 1 / d1));
  const m2 = add(sub(mul(sub(P2, P1), 1 / d1), mul(sub(P3, P1), 1 / (d1 + d2))), mul(sub(P3, P2), 1 / d2));
  return [mul(m1, d1), mul(m2, d1)];
}

function gaussSolve(A: number[][], r: V3[]): V3[] {
  const n = A.length;
  const M = A.map((row) => row.slice());
  const R = r.map((v) => [...v] as V3);
  for (let c = 0; c < n; c++) {
    let piv = c;
    for (let i = c + 1; i < n; i++) if (Math.abs(M[i]![c]!) > Math.abs(M[piv]![c]!)) piv = i;
    [M[c], M[piv]] = [M[piv]!, M[c]!];
    [R[c], R[piv]] = [R[piv]!, R[c]!];
    for (let i = 0; i < n; i++) {
      if (i === c) continue;
      const f = M[i]![c]! / M[c]![c]!;
      if (f === 0) continue;
      for (let j = c; j < n; j++) M[i]![j]! -= f * M[c]![j]!;
      R[i] = sub(R[i]!, mul(R[c]!, f));
    }
  }
  return R.map((v, i) => mul(v, 1 / M[i]![i]!));
}

export interface RefSegment { p0: V3; p1: V3; m0: V3; m1: V3; point: boolean }

export function refSegments(obj: RefObject): RefSegment[] {
  const m = refTangents(obj);
  const n = obj.keys.length;
  const closed = isClosedRef(obj);
  const straight = n < 3 || obj.path === 'linear';
  const P = (i: number): V3 => obj.keys[(i + n) % n]!.position;
  const segs: RefSegment[] = [];
  for (let i = 0; i < (closed ? n : n - 1); i++) {
    const j = (i + 1) % n;
    const p0 = P(i), p1 = P(j);
    const point = p0[0] === p1[0] && p0[1] === p1[1] && p0[2] === p1[2];
    const d = sub(p1, p0);
    let m0 = straight ? d : m[i]!, m1 = straight ? d : m[j]!;
    if (!straight && obj.path === 'centripetal') {
      // An open path's ends: the reflected points 2 P0 − P1 and 2 P_{n−1} − P_{n−2}.
      const before = closed || i > 0 ? P(i - 1) : sub(mul(p0, 2), p1);
      const after = closed || i + 2 < n ? P(i + 2) : sub(mul(p1, 2), p0);
      const [t0, t1] = refCentripetal(before, p0, p1, after);
      m0 = mul(t0, obj.keys[i]!.tangent);
      m1 = mul(t1, obj.keys[j]!.tangent);
    }
    segs.push({ p0, p1, m0: point ? [0, 0, 0] : m0, m1: point ? [0, 0, 0] : m1, point });
  }
  return segs;
}

export function refPoint(s: RefSegment, u: number): V3 {
  const h00 = 2 * u ** 3 - 3 * u ** 2 + 1, h01 = -2 * u ** 3 + 3 * u ** 2;
  const h10 = u ** 3 - 2 * u ** 2 + u, h11 = u ** 3 - u ** 2;
  return add(add(mul(s.p0, h00), mul(s.p1, h01)), add(mul(s.m0, h10), mul(s.m1, h11)));
}

function refSpeed(s: RefSegment, u: number): number {
  const d00 = 6 * u ** 2 - 6 * u, d01 = -6 * u ** 2 + 6 * u;
  const d10 = 3 * u ** 2 - 4 * u + 1, d11 = 3 * u ** 2 - 2 * u;
  return norm(add(add(mul(s.p0, d00), mul(s.p1, d01)), add(mul(s.m0, d10), mul(s.m1, d11))));
}

/** Adaptive Simpson on |Q′|, tolerance absolute. */
export function refArcLength(s: RefSegment, a: number, b: number, tol = 1e-12): number {
  const f = (u: number) => refSpeed(s, u);
  const simpson = (x: number, y: number, fx: number, fm: number, fy: number) => ((y - x) / 6) * (fx + 4 * fm + fy);
  const rec = (x: number, y: number, fx: number, fm: number, fy: number, whole: number, t: number, depth: number): number => {
    const m = (x + y) / 2, lm = (x + m) / 2, rm = (m + y) / 2;
    const flm = f(lm), frm = f(rm);
    const left = simpson(x, m, fx, flm, fm), right = simpson(m, y, fm, frm, fy);
    if (depth > 50 || Math.abs(left + right - whole) <= 15 * t) return left + right + (left + right - whole) / 15;
    return rec(x, m, fx, flm, fm, left, t / 2, depth + 1) + rec(m, y, fm, frm, fy, right, t / 2, depth + 1);
  };
  if (b <= a) return 0;
  // Start from 16 panels so that a narrow feature cannot hide between the first samples.
  let sum = 0;
  for (let k = 0; k < 16; k++) {
    const x = a + ((b - a) * k) / 16, y = a + ((b - a) * (k + 1)) / 16;
    const fx = f(x), fm = f((x + y) / 2), fy = f(y);
    sum += rec(x, y, fx, fm, fy, simpson(x, y, fx, fm, fy), tol / 16, 0);
  }
  return sum;
}

/** u with arc length s from the segment start, by bisection. */
export function refInvert(seg: RefSegment, s: number, length: number): number {
  if (s <= 0 || length === 0) return 0;
  if (s >= length) return 1;
  let lo = 0, hi = 1;
  for (let k = 0; k < 60; k++) {
    const mid = (lo + hi) / 2;
    if (refArcLength(seg, 0, mid) < s) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

type Mat = number[][];
const matMul = (A: Mat, B: Mat): Mat => A.map((row) => B[0]!.map((_, j) => row.reduce((acc, v, k) => acc + v * B[k]![j]!, 0)));

/** Unit quaternion [x, y, z, w] of R = Rx · Ry · Rz (degrees), via the rotation matrix. */
export function refQuatFromEulerDeg(r: V3): [number, number, number, number] {
  const [a, b, c] = r.map((d) => (d * Math.PI) / 180) as V3;
  const Rx = [[1, 0, 0], [0, Math.cos(a), -Math.sin(a)], [0, Math.sin(a), Math.cos(a)]];
  const Ry = [[Math.cos(b), 0, Math.sin(b)], [0, 1, 0], [-Math.sin(b), 0, Math.cos(b)]];
  const Rz = [[Math.cos(c), -Math.sin(c), 0], [Math.sin(c), Math.cos(c), 0], [0, 0, 1]];
  const m = matMul(matMul(Rx, Ry), Rz);
  // Shepperd's method: pick the largest diagonal combination for stability.
  const tr = m[0]![0]! + m[1]![1]! + m[2]![2]!;
  let q: [number, number, number, number];
  if (tr > 0) {
    const s = Math.sqrt(tr + 1) * 2;
    q = [(m[2]![1]! - m[1]![2]!) / s, (m[0]![2]! - m[2]![0]!) / s, (m[1]![0]! - m[0]![1]!) / s, s / 4];
  } else if (m[0]![0]! > m[1]![1]! && m[0]![0]! > m[2]![2]!) {
    const s = Math.sqrt(1 + m[0]![0]! - m[1]![1]! - m[2]![2]!) * 2;
    q = [s / 4, (m[0]![1]! + m[1]![0]!) / s, (m[0]![2]! + m[2]![0]!) / s, (m[2]![1]! - m[1]![2]!) / s];
  } else if (m[1]![1]! > m[2]![2]!) {
    const s = Math.sqrt(1 + m[1]![1]! - m[0]![0]! - m[2]![2]!) * 2;
    q = [(m[0]![1]! + m[1]![0]!) / s, s / 4, (m[1]![2]! + m[2]![1]!) / s, (m[0]![2]! - m[2]![0]!) / s];
  } else {
    const s = Math.sqrt(1 + m[2]![2]! - m[0]![0]! - m[1]![1]!) * 2;
    q = [(m[0]![2]! + m[2]![0]!) / s, (m[1]![2]! + m[2]![1]!) / s, s / 4, (m[1]![0]! - m[0]![1]!) / s];
  }
  return q;
}

function refSlerp(a: number[], b: number[], f: number): [number, number, number, number] {
  let dot = a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
  let bb = b;
  if (dot < 0) { bb = b.map((v) => -v); dot = -dot; }
  const th = Math.acos(Math.min(1, dot));
  if (th < 1e-9) return [0, 1, 2, 3].map((k) => a[k]! + f * (bb[k]! - a[k]!)) as [number, number, number, number];
  const w0 = Math.sin((1 - f) * th) / Math.sin(th), w1 = Math.sin(f * th) / Math.sin(th);
  return [0, 1, 2, 3].map((k) => w0 * a[k]! + w1 * bb[k]!) as [number, number, number, number];
}

export interface RefTimeline { lengths: number[]; durations: number[]; starts: number[]; duration: number; pathLength: number }

export function refTimeline(obj: RefObject): RefTimeline {
  const segs = refSegments(obj);
  const lengths = segs.map((s) => (s.point ? 0 : refArcLength(s, 0, 1)));
  const durations: number[] = [], starts: number[] = [];
  const keys = refLapKeys(obj);
  let t = 0;
  keys.forEach((k, i) => {
    t += k.hold;
    if (i < segs.length) {
      const v0 = k.speed, v1 = keys[i + 1]!.speed;
      const T = lengths[i]! > 0 ? (2 * lengths[i]!) / (v0 + v1) : 0;
      starts.push(t); durations.push(T); t += T;
    }
  });
  return { lengths, durations, starts, duration: t, pathLength: lengths.reduce((a, b) => a + b, 0) };
}

export interface RefPose { position: V3; quaternion: [number, number, number, number]; distance: number }

/** Pose at time t, and the distance along the whole path travelled by then. */
export function refPose(obj: RefObject, t: number, tl = refTimeline(obj)): RefPose {
  const segs = refSegments(obj);
  const keys = refLapKeys(obj);
  const keyPose = (i: number, distance: number): RefPose => ({
    position: [...keys[i]!.position] as V3, quaternion: refQuatFromEulerDeg(keys[i]!.rotation), distance,
  });
  let before = 0;
  for (let i = 0; i < segs.length; i++) {
    if (t <= tl.starts[i]!) return keyPose(i, before);
    const tau = t - tl.starts[i]!, T = tl.durations[i]!;
    if (tau < T) {
      const v0 = keys[i]!.speed, v1 = keys[i + 1]!.speed;
      const s = v0 * tau + ((v1 - v0) * tau * tau) / (2 * T);
      const u = refInvert(segs[i]!, s, tl.lengths[i]!);
      const f = tau / T;
      const r0 = keys[i]!.rotation, r1 = keys[i + 1]!.rotation;
      const q = obj.rotation === 'euler'
        ? refQuatFromEulerDeg([0, 1, 2].map((a) => r0[a]! + f * (r1[a]! - r0[a]!)) as V3)
        : refSlerp(refQuatFromEulerDeg(r0), refQuatFromEulerDeg(r1), f);
      return { position: refPoint(segs[i]!, u), quaternion: q, distance: before + s };
    }
    before += tl.lengths[i]!;
  }
  return keyPose(keys.length - 1, before);
}
