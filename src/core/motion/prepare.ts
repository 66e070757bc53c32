// Records → typed arrays for one object (SPEC §2). Preparing computes the path, the segment
// lengths and the timing; the arc-length table (the expensive part) is built when a segment is
// first entered (pieces.ts). What a built segment keeps is kept per segment when the segment's cubic
// did not change, so moving one key of a catmull-rom path drops only the tables of the segments it touches.
// All numbers of one object live in one buffer, viewed by the fields: a typed array with a buffer of
// its own costs about 200 bytes besides its numbers (a view of a shared one about 100).

import type { Keyframe, SceneObject } from '../model/types.ts';
import { centripetalSegment } from '../path/centripetal.ts';
import { isClosed, motionKeys } from '../path/closed-keys.ts';
import { quatDot, quatFromEulerXYZDeg } from '../math/quat.ts';
import { computeTangents } from '../path/tangents.ts';
import { CUBIC_STRIDE, hermiteCoefficients, linearCoefficients } from '../path/hermite.ts';
import { segmentLength } from '../timing/arc-length.ts';
import { FIT_TOLERANCE, PIECE_STRIDE } from '../timing/inverse-table.ts';
import { halfAcceleration, segmentDurationSec } from '../timing/speed-profile.ts';
import { keySpeeds, segmentEases } from '../timing/key-speeds.ts';
import {
  KEY_STRIDE, SEG_CUBIC, SEG_DURATION, SEG_HALF_ACCEL, SEG_LENGTH, SEG_ROT_CONST, SEG_START, SEG_STRIDE,
  type PreparedMotion,
} from './prepared-motion.ts';

/**
 * The arrays a preparation fills, for n keys and segCount segments, all zero (a key's pose, its
 * tangent and speed, a segment's record: KEY_STRIDE, 3, 1 and SEG_STRIDE numbers each; per segment
 * its piece shape and ease, per key whether its speed was solved). prepareMotion makes them in one
 * buffer of its own unless it is given them (core/motion/transfer.ts: in the buffers a worker hands over).
 */
export interface MotionArrays {
  readonly keyPose: Float64Array;
  readonly tangents: Float64Array;
  readonly seg: Float64Array;
  readonly speeds: Float64Array;
  readonly pieceShape: Int32Array;
  readonly speedSolved: Uint8Array;
  readonly ease: Uint8Array;
}

/** MotionArrays in one buffer: the floats, then pieceShape (segCount int32s), then the byte flags speedSolved (n) and ease (segCount). */
function motionArrays(n: number, segCount: number): MotionArrays {
  const floatCount = (KEY_STRIDE + 3 + 1) * n + SEG_STRIDE * segCount;
  const intAt = 8 * floatCount, flagAt = intAt + 4 * segCount;
  const buffer = new ArrayBuffer(flagAt + n + segCount);
  let f = 0;
  const floatView = (length: number) => {
    const view = new Float64Array(buffer, 8 * f, length);
    f += length;
    return view;
  };
  return {
    keyPose: floatView(KEY_STRIDE * n),
    tangents: floatView(3 * n),
    seg: floatView(SEG_STRIDE * segCount),
    speeds: floatView(n),
    pieceShape: new Int32Array(buffer, intAt, segCount),
    speedSolved: new Uint8Array(buffer, flagAt, n),
    ease: new Uint8Array(buffer, flagAt + n, segCount),
  };
}

/** The stored pieces of a motion with none (never written: storing replaces it). */
const NO_PIECES = new Float64Array(0);

/**
 * Prepares one object for playback: ready to evaluate at any time, its arc-length pieces built per
 * segment on first entry (pieces.ts). `previous`, when given, is the same object's last
 * preparation: segments whose cubic is unchanged keep the pieces it had built.
 * Throws RangeError for a segment that could never end (both speeds 0, keys apart); the scene
 * validator refuses such files first. `into`: the arrays to fill (zero), instead of its own.
 */
export function prepareMotion(object: SceneObject, previous?: PreparedMotion, into?: MotionArrays): PreparedMotion {
  // A closed path runs through key 0 again at the end (path/closed-keys.ts): n = record keys + 1.
  const keys = motionKeys(object);
  const closed = isClosed(object);
  const n = keys.length;
  const segCount = Math.max(0, n - 1);
  const { positions, scales, work } = scratchFor(n);
  const { keyPose, tangents, seg, speeds, pieceShape, speedSolved, ease } = into ?? motionArrays(n, segCount);
  for (let i = 0; i < n; i++) {
    const k = keys[i]!;
    positions.set(k.position, 3 * i);
    scales[i] = k.tangent;
    keyPose.set(k.position, KEY_STRIDE * i);
    quatFromEulerXYZDeg(keyPose, KEY_STRIDE * i + 3, k.rotation[0], k.rotation[1], k.rotation[2]);
  }
  const kind = object.interpolation.path;
  const own = closed ? n - 1 : n; // the record's keys
  if (kind !== 'centripetal') computeTangents(kind, positions, scales, own, tangents, work, closed);
  if (closed) tangents.copyWithin(3 * own, 0, 3);

  const straight = own < 3 || kind === 'linear';
  const reuseFrom = new Int32Array(segCount).fill(-1);
  let pathLength = 0;
  for (let i = 0; i < segCount; i++) {
    const so = i * SEG_STRIDE;
    if (straight) linearCoefficients(positions, 3 * i, seg, so + SEG_CUBIC);
    else if (kind === 'centripetal') {
      centripetalSegment(positions, scales, own, closed, i, seg, so + SEG_CUBIC, centripetalM);
      // The handles show each key's outgoing tangent; the last key of an open path its incoming one.
      tangents.set(centripetalM.subarray(0, 3), 3 * i);
      if (i === segCount - 1) tangents.set(centripetalM.subarray(3, 6), 3 * (i + 1));
    } else hermiteCoefficients(positions, 3 * i, tangents, 3 * i, seg, so + SEG_CUBIC);
    const j = previous === undefined ? -1 : findSameCubic(previous, i, seg, so);
    reuseFrom[i] = j;
    seg[so + SEG_LENGTH] = j >= 0 ? previous!.seg[j * SEG_STRIDE + SEG_LENGTH]! : segmentLength(seg, so + SEG_CUBIC);
    pathLength += seg[so + SEG_LENGTH]!;
  }
  // The contract is 1e-6 of the object's path length; fit to half of it. An old table is kept
  // while it still meets the contract for the new length.
  const fitTolerance = FIT_TOLERANCE * pathLength;
  const reusable = previous !== undefined && previous.fitTolerance <= 2 * fitTolerance;
  let rebuiltSegments = 0;
  for (let i = 0; i < segCount; i++) {
    if (!reusable) reuseFrom[i] = -1;
    if (reuseFrom[i]! < 0) rebuiltSegments++;
  }
  const storedPieces = keptPieces(previous, reuseFrom, pieceShape);

  keySpeeds(keys, seg, SEG_STRIDE, SEG_LENGTH, speeds, speedSolved);
  ease.set(segmentEases(object, keys));
  const durationSec = layOutTiming(keys, seg, speeds);
  for (let i = 0; i < segCount; i++) markConstantRotation(object, keys, keyPose, i, seg, i * SEG_STRIDE);

  return {
    source: object,
    keys,
    keyCount: n,
    rotation: object.interpolation.rotation,
    keyPose,
    tangents,
    seg,
    pieceShape,
    storedPieces,
    pathLength,
    fitTolerance,
    durationSec,
    speeds,
    speedSolved,
    ease,
    rebuiltSegments,
    hot: undefined,
  };
}

// Scratch for one preparation (preparing is single-threaded and not re-entrant): the keys'
// positions and tangent scales, the natural spline's sweep, a centripetal segment's tangents.
// Allocating them per object was about a tenth of preparing an object of a few keys.
let scratch = { positions: new Float64Array(3 * 16), scales: new Float64Array(16), work: new Float64Array(16) };
const centripetalM = new Float64Array(6);

function scratchFor(n: number): typeof scratch {
  if (scratch.scales.length < n) {
    const size = Math.max(n, 2 * scratch.scales.length);
    scratch = { positions: new Float64Array(3 * size), scales: new Float64Array(size), work: new Float64Array(size) };
  }
  return scratch;
}

/**
 * What `previous` had built for the segments kept from it (reuseFrom[i] ≥ 0: its segment): their
 * shape codes into pieceShape (segments not kept get 0: built on entry), and the pieces of the
 * stored ones, which it returns.
 */
function keptPieces(previous: PreparedMotion | undefined, reuseFrom: Int32Array, pieceShape: Int32Array): Float64Array {
  const segCount = reuseFrom.length;
  let stored = 0;
  for (let i = 0; i < segCount; i++) {
    const j = reuseFrom[i]!;
    const shape = j >= 0 ? previous!.pieceShape[j]! : 0;
    pieceShape[i] = shape;
    if (shape < 0) stored += 1 + previous!.storedPieces[-shape - 1]! * PIECE_STRIDE;
  }
  if (stored === 0) return NO_PIECES;
  const pieces = new Float64Array(stored);
  let at = 0;
  for (let i = 0; i < segCount; i++) {
    const shape = pieceShape[i]!;
    if (shape >= 0) continue;
    const from = -shape - 1, length = 1 + previous!.storedPieces[from]! * PIECE_STRIDE;
    pieces.set(previous!.storedPieces.subarray(from, from + length), at);
    pieceShape[i] = -(at + 1);
    at += length;
  }
  return pieces;
}

/** Index of a segment of `previous` near i (same index, or one off after an insert or delete) with the same cubic, or −1. */
function findSameCubic(previous: PreparedMotion, i: number, seg: Float64Array, so: number): number {
  for (let j = i - 1; j <= i + 1; j++) {
    if (j >= 0 && j < previous.keyCount - 1 && sameCubic(previous.seg, j * SEG_STRIDE, seg, so)) return j;
  }
  return -1;
}

function sameCubic(a: Float64Array, ao: number, b: Float64Array, bo: number): boolean {
  for (let k = 0; k < CUBIC_STRIDE; k++) if (a[ao + SEG_CUBIC + k] !== b[bo + SEG_CUBIC + k]) return false;
  return true;
}

/**
 * Hold h_0, segment 0, hold h_1, …, hold h_{n−1}: start times, durations, speeds. Returns the
 * duration. The clock is set to a pinned key's time on arrival, so rounding never carries past a pin.
 */
function layOutTiming(keys: readonly Keyframe[], seg: Float64Array, speeds: Float64Array): number {
  let t = 0;
  for (let i = 0; i < keys.length; i++) {
    const pin = keys[i]!.time;
    if (pin !== undefined) t = pin;
    t += keys[i]!.hold;
    if (i === keys.length - 1) break;
    const so = i * SEG_STRIDE;
    const v0 = speeds[i]!, v1 = speeds[i + 1]!;
    const duration = segmentDurationSec(seg[so + SEG_LENGTH]!, v0, v1);
    seg[so + SEG_START] = t;
    seg[so + SEG_DURATION] = duration;
    seg[so + SEG_HALF_ACCEL] = halfAcceleration(duration, v0, v1);
    t += duration;
  }
  return t;
}

/** Flags segments along which the orientation does not change, so playback copies it. */
function markConstantRotation(object: SceneObject, keys: readonly Keyframe[], keyPose: Float64Array, i: number, seg: Float64Array, so: number): void {
  const r0 = keys[i]!.rotation, r1 = keys[i + 1]!.rotation;
  const same = object.interpolation.rotation === 'euler'
    ? r0[0] === r1[0] && r0[1] === r1[1] && r0[2] === r1[2]
    : Math.abs(quatDot(keyPose, KEY_STRIDE * i + 3, keyPose, KEY_STRIDE * (i + 1) + 3)) === 1;
  seg[so + SEG_ROT_CONST] = same ? 1 : 0;
}
