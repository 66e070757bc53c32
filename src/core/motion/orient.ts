// Orientation modes `path` and `look-at`, roll and bank (version 2, issue 12 §1; formulas in
// docs/motion.md#orientation-version-2). Prepared per object next to its motion; evaluated in a pass
// of its own after the positions (a look-at target's position at the same t must be known), and
// only for the objects that have a mode other than `keys`, so `keys` objects and scenes without
// orientation stay bit-identical and as fast as before. Per frame: no allocation.
//
// `path`: the rotation-minimizing frame is precomputed at prepare time by double reflection
// (rmf.ts) at samples uniform in the curve parameter of each segment, dense enough that the
// turning of the tangent between two samples stays below MAX_TURN; a frame between samples is
// one more double-reflection step from the sample before it.
import type { Axis, SceneObject } from '../model/types.ts';
import { isClosed, motionKeys } from '../path/closed-keys.ts';
import { H_CUBIC, H_HALF_ACCEL, H_INV_DURATION, H_PHASE, H_S, H_SEGMENT, H_START, H_U, H_V0, PHASE_HOLD } from './evaluate.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { doubleReflect, minimalRotate } from './rmf.ts';

export const MODE_PATH = 1;
export const MODE_LOOK_AT = 2;

/** Per sample: position x, unit tangent t, normal r (the frame's up before twist, roll and bank). */
export const SAMPLE_STRIDE = 9;
/** Largest angle (rad) the tangent turns between two samples: the frame stays within 5e-7 rad of the exact one (orient.test.ts). */
const MAX_TURN = 0.05;
const MAX_SAMPLES_PER_SEGMENT = 8192;
const GRAVITY = 9.81;
const MAX_BANK = (80 * Math.PI) / 180;
const DEG = Math.PI / 180;

// What a frame reads, packed into one array per object (`data`), so an object costs one or two
// cache lines more than in keys mode instead of one per small array: axis columns and signs, bank,
// twist rate, then per motion key (roll, arc length to the key, first sample of its segment), then
// the samples.
const D_AXIS_COLUMN = 0;
const D_AXIS_SIGN = 3;
const D_BANK = 6;
const D_TWIST = 7;
const D_KEYS = 8;
const KEY_FIELDS = 3; // roll, keyLength, sampleStart

export interface PreparedOrientation {
  readonly mode: typeof MODE_PATH | typeof MODE_LOOK_AT;
  /** The packed per-frame data (above); samples is a view into it. */
  readonly data: Float64Array;
  /** Where the samples start in data. */
  readonly samplesAt: number;
  /** Per local axis x, y, z: which frame column it is (0 forward, 1 up, 2 forward × up) and the sign. */
  readonly axisColumn: Int8Array;
  readonly axisSign: Float64Array;
  /** Per motion key: roll in radians. */
  readonly roll: Float64Array;
  readonly bank: number;
  // path
  /** False when the path has no tangent anywhere (one key, or every key at one point): the typed rotation stays. */
  readonly hasFrame: boolean;
  readonly samples: Float64Array;
  /** Segment i's samples are [sampleStart[i], sampleStart[i + 1]), at u = j / (count − 1). */
  readonly sampleStart: Int32Array;
  /** Arc length from the first key to key k. */
  readonly keyLength: Float64Array;
  /** Closed paths: the closing twist spread evenly, radians per unit of arc length. */
  readonly twistPerLength: number;
  // look-at
  /** Index of the target object in the scene, −1 for a fixed point, −2 for an id not in the scene. */
  targetIndex: number;
  readonly targetId: string | undefined;
  readonly targetPoint: Float64Array;
  /** The last valid orientation (quaternion) and, at [4], 1 once there is one. */
  readonly last: Float64Array;
}

const AXIS_VECTORS: Readonly<Record<Axis, readonly [number, number, number]>> = {
  '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1],
};

/** The local forward and up axes: cameras always look along −z with +y up (glTF's and three's camera). */
export function localAxes(object: SceneObject): { forward: Axis; up: Axis } {
  if (object.type === 'camera') return { forward: '-z', up: '+y' };
  return { forward: object.orientation?.forward ?? '+x', up: object.orientation?.up ?? '+y' };
}

/** The object's orientation table, or undefined in mode `keys` (the typed rotations). */
export function prepareOrientation(object: SceneObject, m: PreparedMotion): PreparedOrientation | undefined {
  const o = object.orientation;
  if (o === undefined || o.mode === 'keys') return undefined;
  const { forward, up } = localAxes(object);
  const F = AXIS_VECTORS[forward], U = AXIS_VECTORS[up];
  const S = [F[1] * U[2] - F[2] * U[1], F[2] * U[0] - F[0] * U[2], F[0] * U[1] - F[1] * U[0]];
  const axisColumn = new Int8Array(3), axisSign = new Float64Array(3);
  for (let b = 0; b < 3; b++) {
    const cols = [F[b]!, U[b]!, S[b]!];
    const c = cols.findIndex((v) => v !== 0);
    axisColumn[b] = c;
    axisSign[b] = cols[c]!;
  }
  const keys = motionKeys(object);
  const roll = Float64Array.from(keys, (k) => (k.roll ?? 0) * DEG);
  const target = o.target;
  const base = {
    axisColumn, axisSign, roll, bank: o.bank,
    targetIndex: typeof target === 'string' ? -2 : -1,
    targetId: typeof target === 'string' ? target : undefined,
    targetPoint: Float64Array.from(Array.isArray(target) ? target : [0, 0, 0]),
    last: new Float64Array(5),
  };
  if (o.mode === 'look-at') {
    const none = { hasFrame: false, samples: new Float64Array(0), sampleStart: new Int32Array(m.keyCount), keyLength: new Float64Array(m.keyCount), twistPerLength: 0 };
    return { mode: MODE_LOOK_AT, ...base, ...none, ...pack(base, none, m.keyCount) };
  }
  const frames = preparePathFrames(m, isClosed(object));
  return { mode: MODE_PATH, ...base, ...frames, ...pack(base, frames, m.keyCount) };
}

function pack(
  base: { axisColumn: Int8Array; axisSign: Float64Array; roll: Float64Array; bank: number },
  frames: PathFrames, keyCount: number,
): { data: Float64Array; samplesAt: number; samples: Float64Array } {
  const samplesAt = D_KEYS + KEY_FIELDS * keyCount;
  const data = new Float64Array(samplesAt + frames.samples.length);
  for (let b = 0; b < 3; b++) {
    data[D_AXIS_COLUMN + b] = base.axisColumn[b]!;
    data[D_AXIS_SIGN + b] = base.axisSign[b]!;
  }
  data[D_BANK] = base.bank;
  data[D_TWIST] = frames.twistPerLength;
  for (let k = 0; k < keyCount; k++) {
    const at = D_KEYS + KEY_FIELDS * k;
    data[at] = base.roll[k]!;
    data[at + 1] = frames.keyLength[k] ?? 0;
    data[at + 2] = frames.sampleStart[k] ?? 0;
  }
  data.set(frames.samples, samplesAt);
  return { data, samplesAt, samples: data.subarray(samplesAt) };
}

interface PathFrames {
  hasFrame: boolean; samples: Float64Array; sampleStart: Int32Array; keyLength: Float64Array; twistPerLength: number;
}

/** The rotation-minimizing frame along the whole path, by double reflection (rmf.ts). */
export function preparePathFrames(m: PreparedMotion, closed: boolean): PathFrames {
  const segCount = Math.max(0, m.keyCount - 1);
  const seg = m.seg;
  const sampleStart = new Int32Array(segCount + 1);
  const keyLength = new Float64Array(m.keyCount);
  const d = new Float64Array(3);
  let total = 0;
  for (let i = 0; i < segCount; i++) {
    sampleStart[i] = total;
    total += samplesFor(seg, i * SEG_STRIDE + SEG_CUBIC, seg[i * SEG_STRIDE + SEG_LENGTH]!, d) + 1;
    keyLength[i + 1] = keyLength[i]! + seg[i * SEG_STRIDE + SEG_LENGTH]!;
  }
  sampleStart[segCount] = total;
  const samples = new Float64Array(total * SAMPLE_STRIDE);
  // The first valid tangent anywhere starts the frame: world +Y made orthogonal to it (−Z near ±Y).
  const t0 = new Float64Array(3);
  let found = false;
  for (let i = 0; i < segCount && !found; i++) {
    const c = i * SEG_STRIDE + SEG_CUBIC, count = sampleStart[i + 1]! - sampleStart[i]!;
    for (let j = 0; j < count && !found; j++) found = unitTangent(seg, c, j / (count - 1), t0);
  }
  if (!found) return { hasFrame: false, samples, sampleStart, keyLength, twistPerLength: 0 };
  const r0 = new Float64Array(3);
  startNormal(t0, r0);
  let prev = -1;
  const t = new Float64Array(3), x = new Float64Array(3);
  for (let i = 0; i < segCount; i++) {
    const c = i * SEG_STRIDE + SEG_CUBIC, first = sampleStart[i]!, count = sampleStart[i + 1]! - first;
    for (let j = 0; j < count; j++) {
      const u = j / (count - 1);
      const so = (first + j) * SAMPLE_STRIDE;
      cubicAt(seg, c, u, x);
      if (!unitTangent(seg, c, u, t)) t.set(prev < 0 ? t0 : samples.subarray(prev + 3, prev + 6)); // prepare time: a view is fine
      samples.set(x, so);
      samples.set(t, so + 3);
      if (prev < 0) samples.set(r0, so + 6);
      else doubleReflect(samples, prev, x[0]!, x[1]!, x[2]!, t[0]!, t[1]!, t[2]!, samples, so + 6);
      prev = so;
    }
  }
  let twistPerLength = 0;
  const length = keyLength[m.keyCount - 1]!;
  if (closed && length > 0 && prev >= 0) {
    // Turn the frame at the end onto the start's tangent, and measure what is left about it.
    const end = new Float64Array(3);
    minimalRotate(samples, prev + 3, samples, prev + 6, t0[0]!, t0[1]!, t0[2]!, end, 0);
    const cx = end[1]! * r0[2]! - end[2]! * r0[1]!, cy = end[2]! * r0[0]! - end[0]! * r0[2]!, cz = end[0]! * r0[1]! - end[1]! * r0[0]!;
    const angle = Math.atan2(cx * t0[0]! + cy * t0[1]! + cz * t0[2]!, end[0]! * r0[0]! + end[1]! * r0[1]! + end[2]! * r0[2]!);
    twistPerLength = angle / length;
  }
  return { hasFrame: true, samples, sampleStart, keyLength, twistPerLength };
}

/** Samples (intervals) for one segment: the tangent turns at most MAX_TURN between two. A point segment has 1. */
function samplesFor(seg: Float64Array, c: number, length: number, d: Float64Array): number {
  if (!(length > 0)) return 1;
  const probes = 64;
  let turn = 0, px = 0, py = 0, pz = 0, have = false;
  for (let k = 0; k <= probes; k++) {
    if (!unitTangent(seg, c, k / probes, d)) continue;
    if (have) turn += Math.acos(Math.max(-1, Math.min(1, px * d[0]! + py * d[1]! + pz * d[2]!)));
    px = d[0]!; py = d[1]!; pz = d[2]!;
    have = true;
  }
  return Math.min(MAX_SAMPLES_PER_SEGMENT, Math.max(4, Math.ceil(turn / MAX_TURN)));
}

function startNormal(t: Float64Array, r: Float64Array): void {
  const nearY = Math.hypot(t[0]!, t[1]! - 1, t[2]!) < 1e-6 || Math.hypot(t[0]!, t[1]! + 1, t[2]!) < 1e-6;
  // +Y (or −Z) minus its component along t.
  const wx = 0, wy = nearY ? 0 : 1, wz = nearY ? -1 : 0;
  const k = wx * t[0]! + wy * t[1]! + wz * t[2]!;
  const rx = wx - k * t[0]!, ry = wy - k * t[1]!, rz = wz - k * t[2]!;
  const l = Math.hypot(rx, ry, rz);
  r[0] = rx / l;
  r[1] = ry / l;
  r[2] = rz / l;
}

function cubicAt(c: Float64Array, o: number, u: number, out: Float64Array): void {
  out[0] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
  out[1] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
  out[2] = ((c[o + 8]! * u + c[o + 9]!) * u + c[o + 10]!) * u + c[o + 11]!;
}

/** The unit tangent Q′(u) / |Q′(u)| into out; false (out untouched) where Q′ is zero. */
function unitTangent(c: Float64Array, o: number, u: number, out: Float64Array): boolean {
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const dz = (3 * c[o + 8]! * u + 2 * c[o + 9]!) * u + c[o + 10]!;
  const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
  const scale = Math.abs(c[o + 2]!) + Math.abs(c[o + 6]!) + Math.abs(c[o + 10]!) + Math.abs(c[o + 1]!) + Math.abs(c[o + 5]!) + Math.abs(c[o + 9]!) + Math.abs(c[o]!) + Math.abs(c[o + 4]!) + Math.abs(c[o + 8]!);
  if (!(l > 1e-12 * scale) || l === 0) return false;
  out[0] = dx / l;
  out[1] = dy / l;
  out[2] = dz / l;
  return true;
}

// Per-frame scratch: the frame (t, r) and its basis columns.
const T = new Float64Array(3);
const R = new Float64Array(3);
const COLS = new Float64Array(9);
const TARGET = new Float64Array(7);

/**
 * The path frame of object m at its hot record's current phase into T and R (R after the
 * closing twist); returns the bank angle (0 in a hold). Call right after evaluateWithHot at the same t.
 */
function pathFrame(p: PreparedOrientation, tSec: number, hot: Float64Array, h: number): number {
  const d = p.data, base = p.samplesAt;
  const twistRate = d[D_TWIST]!;
  if (hot[h + H_PHASE] === PHASE_HOLD) {
    const k = hot[h + H_SEGMENT]!;
    // At key k the frame the path arrived with (the start frame at key 0).
    const so = base + (k === 0 ? 0 : d[D_KEYS + KEY_FIELDS * k + 2]! - 1) * SAMPLE_STRIDE;
    T[0] = d[so + 3]!; T[1] = d[so + 4]!; T[2] = d[so + 5]!;
    R[0] = d[so + 6]!; R[1] = d[so + 7]!; R[2] = d[so + 8]!;
    if (twistRate !== 0) twist(twistRate * d[D_KEYS + KEY_FIELDS * k + 1]!);
    return 0;
  }
  const i = hot[h + H_SEGMENT]!, u = hot[h + H_U]!;
  const ki = D_KEYS + KEY_FIELDS * i;
  const first = d[ki + 2]!, intervals = d[ki + KEY_FIELDS + 2]! - first - 1;
  let j = Math.floor(u * intervals);
  if (j >= intervals) j = intervals - 1;
  if (j < 0) j = 0;
  const so = base + (first + j) * SAMPLE_STRIDE;
  const c = hot, o = h + H_CUBIC;
  const x = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
  const y = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
  const z = ((c[o + 8]! * u + c[o + 9]!) * u + c[o + 10]!) * u + c[o + 11]!;
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const dz = (3 * c[o + 8]! * u + 2 * c[o + 9]!) * u + c[o + 10]!;
  const speed2 = dx * dx + dy * dy + dz * dz;
  if (speed2 > 1e-24 * (x * x + y * y + z * z + 1)) {
    const l = Math.sqrt(speed2);
    T[0] = dx / l; T[1] = dy / l; T[2] = dz / l;
  } else {
    // Q′ = 0 here: the sample's tangent (the last one the path had).
    T[0] = d[so + 3]!; T[1] = d[so + 4]!; T[2] = d[so + 5]!;
  }
  doubleReflect(d, so, x, y, z, T[0], T[1], T[2], R, 0);
  if (twistRate !== 0) twist(twistRate * (d[ki + 1]! + hot[h + H_S]!));
  const bank = d[D_BANK]!;
  if (bank === 0 || !(speed2 > 0)) return 0;
  // Signed curvature towards the side t × r: κ_lat = Q″·(t × r) / |Q′|².
  const ddx = 6 * c[o]! * u + 2 * c[o + 1]!, ddy = 6 * c[o + 4]! * u + 2 * c[o + 5]!, ddz = 6 * c[o + 8]! * u + 2 * c[o + 9]!;
  const sx = T[1] * R[2]! - T[2] * R[1]!, sy = T[2] * R[0]! - T[0] * R[2]!, sz = T[0] * R[1]! - T[1] * R[0]!;
  const kappa = (ddx * sx + ddy * sy + ddz * sz) / speed2;
  const tau = tSec - hot[h + H_START]!;
  const v = hot[h + H_V0]! + 2 * hot[h + H_HALF_ACCEL]! * tau;
  const phi = bank * Math.atan((v * v * kappa) / GRAVITY);
  return phi > MAX_BANK ? MAX_BANK : phi < -MAX_BANK ? -MAX_BANK : phi;
}


/** Turns R about T by angle a. */
function twist(a: number): void {
  if (a === 0) return;
  const c = Math.cos(a), s = Math.sin(a);
  const sx = T[1]! * R[2]! - T[2]! * R[1]!, sy = T[2]! * R[0]! - T[0]! * R[2]!, sz = T[0]! * R[1]! - T[1]! * R[0]!;
  R[0] = c * R[0]! + s * sx;
  R[1] = c * R[1]! + s * sy;
  R[2] = c * R[2]! + s * sz;
}

/** The roll at the hot record's phase: the key's during a hold, linear in the time fraction while travelling. */
function rollAt(p: PreparedOrientation, hot: Float64Array, h: number, tSec: number): number {
  const d = p.data, at = D_KEYS + KEY_FIELDS * hot[h + H_SEGMENT]!;
  const r0 = d[at]!;
  if (hot[h + H_PHASE] === PHASE_HOLD) return r0;
  const f = (tSec - hot[h + H_START]!) * hot[h + H_INV_DURATION]!;
  return r0 + f * (d[at + KEY_FIELDS]! - r0);
}

/**
 * Overwrites the quaternion out[o+3..o+6] of object m (whose position is out[o..o+2], evaluated
 * with hot[h..] at tSec) with its `path` or `look-at` orientation. `targetPose` is the look-at
 * target's pose (x, y, z first) and its offset, or undefined for a fixed point.
 */
export function orient(
  m: PreparedMotion, p: PreparedOrientation, tSec: number, hot: Float64Array, h: number,
  out: Float32Array | Float64Array, o: number, targetPose: Float32Array | Float64Array | undefined, to: number,
): void {
  let angle: number;
  if (p.mode === MODE_PATH) {
    if (!p.hasFrame) return; // no tangent anywhere: the typed rotation stays
    angle = pathFrame(p, tSec, hot, h) + rollAt(p, hot, h, tSec);
  } else {
    if (p.targetIndex === -2) {
      // The target id is not in the scene (its object was deleted): keep the last orientation.
      if (p.last[4] === 1) for (let k = 0; k < 4; k++) out[o + 3 + k] = p.last[k]!;
      return;
    }
    const tx = targetPose === undefined ? p.targetPoint[0]! : targetPose[to]!;
    const ty = targetPose === undefined ? p.targetPoint[1]! : targetPose[to + 1]!;
    const tz = targetPose === undefined ? p.targetPoint[2]! : targetPose[to + 2]!;
    const fx = tx - out[o]!, fy = ty - out[o + 1]!, fz = tz - out[o + 2]!;
    const l = Math.sqrt(fx * fx + fy * fy + fz * fz);
    const scale = Math.abs(tx) + Math.abs(ty) + Math.abs(tz) + 1;
    // The target on the object, or straight above or below it: the last valid orientation stays.
    if (!(l > 1e-9 * scale) || Math.abs(fy / l) > 1 - 1e-12) {
      if (p.last[4] === 1) for (let k = 0; k < 4; k++) out[o + 3 + k] = p.last[k]!;
      return;
    }
    T[0] = fx / l; T[1] = fy / l; T[2] = fz / l;
    // World +Y made orthogonal to the forward direction.
    const ry = 1 - T[1] * T[1], rl = Math.sqrt(ry);
    R[0] = (-T[1] * T[0]) / rl; R[1] = ry / rl; R[2] = (-T[1] * T[2]) / rl;
    angle = rollAt(p, hot, h, tSec);
  }
  twist(angle);
  writeQuaternion(p, out, o + 3);
  if (p.mode === MODE_LOOK_AT) {
    for (let k = 0; k < 4; k++) p.last[k] = out[o + 3 + k]!;
    p.last[4] = 1;
  }
}

/** The rotation taking the local forward axis to T and the local up axis to R, as a quaternion. */
function writeQuaternion(p: PreparedOrientation, out: Float32Array | Float64Array, q: number): void {
  // Frame columns: forward T, up R, side T × R.
  COLS[0] = T[0]!; COLS[1] = T[1]!; COLS[2] = T[2]!;
  COLS[3] = R[0]!; COLS[4] = R[1]!; COLS[5] = R[2]!;
  COLS[6] = T[1]! * R[2]! - T[2]! * R[1]!; COLS[7] = T[2]! * R[0]! - T[0]! * R[2]!; COLS[8] = T[0]! * R[1]! - T[1]! * R[0]!;
  // Rotation matrix column b = sign · frame column (local axis b is ± forward, up or side).
  const d = p.data;
  const ax = 3 * d[D_AXIS_COLUMN]!, ay = 3 * d[D_AXIS_COLUMN + 1]!, az = 3 * d[D_AXIS_COLUMN + 2]!;
  const sx = d[D_AXIS_SIGN]!, sy = d[D_AXIS_SIGN + 1]!, sz = d[D_AXIS_SIGN + 2]!;
  const m00 = sx * COLS[ax]!, m10 = sx * COLS[ax + 1]!, m20 = sx * COLS[ax + 2]!;
  const m01 = sy * COLS[ay]!, m11 = sy * COLS[ay + 1]!, m21 = sy * COLS[ay + 2]!;
  const m02 = sz * COLS[az]!, m12 = sz * COLS[az + 1]!, m22 = sz * COLS[az + 2]!;
  // Shepperd: divide by the largest of the four candidates, never by a small number.
  const tr = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  out[q] = x; out[q + 1] = y; out[q + 2] = z; out[q + 3] = w;
}

/** Scratch for a look-at target's pose when only one object is evaluated (SceneMotion.evaluateObject). */
export const TARGET_SCRATCH = TARGET;

/** Per motion key: the camera's vertical field of view in degrees (DEFAULTS.fovDeg where not set). */
export function prepareFov(object: SceneObject, fallback: number): Float64Array | undefined {
  if (object.type !== 'camera') return undefined;
  return Float64Array.from(motionKeys(object), (k) => k.fov ?? fallback);
}

/** The camera's fov at the hot record's phase (call after evaluateWithHot at tSec), in the segment's time fraction. */
export function fovAt(fov: Float64Array, hot: Float64Array, h: number, tSec: number): number {
  const k = hot[h + H_SEGMENT]!;
  if (hot[h + H_PHASE] === PHASE_HOLD) return fov[k]!;
  const f = (tSec - hot[h + H_START]!) * hot[h + H_INV_DURATION]!;
  return fov[k]! + f * (fov[k + 1]! - fov[k]!);
}
