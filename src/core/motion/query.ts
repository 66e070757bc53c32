// Read-only questions the editor asks of a prepared motion: when keys are reached, the path's
// shape for drawing, the tangents for the handles.

import { cubicPoint } from '../path/hermite.ts';
import { PIECE_STRIDE } from '../timing/inverse-table.ts';
import { writePiece } from './pieces.ts';
import { distanceAt } from '../timing/speed-profile.ts';
import { EASE_SMOOTH, easedAcceleration, easedDistance, easedSpeed, timeAtDistance } from '../timing/ease.ts';
import {
  KEY_STRIDE, SEG_CUBIC, SEG_DURATION, SEG_HALF_ACCEL, SEG_LENGTH, SEG_START, SEG_STRIDE, type PreparedMotion,
} from './prepared-motion.ts';

/** The moment the object reaches key `key` (before its hold). */
export function keyArrivalSec(m: PreparedMotion, key: number): number {
  if (key < 0 || key >= m.keyCount) throw new RangeError(`no key ${key} (object has ${m.keyCount})`);
  if (key === 0) return 0;
  const so = (key - 1) * SEG_STRIDE;
  return m.seg[so + SEG_START]! + m.seg[so + SEG_DURATION]!;
}

export function objectDurationSec(m: PreparedMotion): number {
  return m.durationSec;
}

export function segmentCount(m: PreparedMotion): number {
  return m.keyCount - 1;
}

/**
 * Points of the path at uniform curve parameter: samplesPerSegment per segment, then the last key;
 * xyz into out from offset (room for segmentCount · samplesPerSegment + 1 points). Returns the count.
 * A one-key object gives its single point.
 */
export function samplePath(m: PreparedMotion, samplesPerSegment: number, out: Float32Array | Float64Array, offset: number): number {
  const segs = m.keyCount - 1;
  let o = offset;
  for (let i = 0; i < segs; i++) {
    const c = i * SEG_STRIDE + SEG_CUBIC;
    for (let k = 0; k < samplesPerSegment; k++, o += 3) cubicPoint(m.seg, c, k / samplesPerSegment, out, o);
  }
  const last = (m.keyCount - 1) * KEY_STRIDE;
  out[o] = m.keyPose[last]!;
  out[o + 1] = m.keyPose[last + 1]!;
  out[o + 2] = m.keyPose[last + 2]!;
  return segs * samplesPerSegment + 1;
}

/** The scaled Hermite tangent m_i at key `key` into out[0..2] (zero on straight paths). */
export function keyTangent(m: PreparedMotion, key: number, out: Float64Array): void {
  out[0] = m.tangents[3 * key]!;
  out[1] = m.tangents[3 * key + 1]!;
  out[2] = m.tangents[3 * key + 2]!;
}

/** Distance travelled along the path by time tSec (what the speed graph plots). */
export function distanceAtSec(m: PreparedMotion, tSec: number): number {
  let before = 0;
  for (let i = 0; i < m.keyCount - 1; i++) {
    const so = i * SEG_STRIDE;
    const tau = tSec - m.seg[so + SEG_START]!;
    if (!(tau > 0)) return before;
    const length = m.seg[so + SEG_LENGTH]!;
    const duration = m.seg[so + SEG_DURATION]!;
    if (tau < duration) {
      const s = m.ease[i] === EASE_SMOOTH
        ? easedDistance(EASE_SMOOTH, tau, m.speeds[i]!, m.speeds[i + 1]!, duration)
        : distanceAt(tau, m.speeds[i]!, m.seg[so + SEG_HALF_ACCEL]!);
      return before + Math.min(length, s);
    }
    before += length;
  }
  return before;
}

/**
 * Speed along the path at time tSec (units/s): on segment i it changes from v_i to v_{i+1} as the
 * segment's ease says (linearly in time by default, SPEC §2); 0 while holding, before the start and after the end. At an arrival with a
 * hold it is already 0 (the left limit there is the key's speed).
 */
export function speedAtSec(m: PreparedMotion, tSec: number): number {
  for (let i = 0; i < m.keyCount - 1; i++) {
    const so = i * SEG_STRIDE;
    const tau = tSec - m.seg[so + SEG_START]!;
    if (tau < 0) return 0;
    const duration = m.seg[so + SEG_DURATION]!;
    if (tau < duration) {
      return m.ease[i] === EASE_SMOOTH
        ? easedSpeed(EASE_SMOOTH, tau, m.speeds[i]!, m.speeds[i + 1]!, duration)
        : m.speeds[i]! + 2 * m.seg[so + SEG_HALF_ACCEL]! * tau;
    }
  }
  return 0;
}

/** Tangential acceleration along the path at time tSec (units/s²); 0 while holding, before the start and after the end. */
export function accelerationAtSec(m: PreparedMotion, tSec: number): number {
  for (let i = 0; i < m.keyCount - 1; i++) {
    const so = i * SEG_STRIDE;
    const tau = tSec - m.seg[so + SEG_START]!;
    if (tau < 0) return 0;
    const duration = m.seg[so + SEG_DURATION]!;
    if (tau < duration) return easedAcceleration(m.ease[i]!, tau, m.speeds[i]!, m.speeds[i + 1]!, duration);
  }
  return 0;
}

/** The speed used at key `key`: the typed one, or the one solved for a pin (see keySpeedFrom). */
export function keySpeed(m: PreparedMotion, key: number): number {
  if (key < 0 || key >= m.keyCount) throw new RangeError(`no key ${key} (object has ${m.keyCount})`);
  return m.speeds[key]!;
}

/** Whether key `key`'s speed is the typed one or was solved so that a pinned key arrives on time. */
export function keySpeedFrom(m: PreparedMotion, key: number): 'typed' | 'solved' {
  if (key < 0 || key >= m.keyCount) throw new RangeError(`no key ${key} (object has ${m.keyCount})`);
  return m.speedSolved[key] === 1 ? 'solved' : 'typed';
}

/** The moment the object leaves key `key`: its arrival plus its hold. */
export function keyDepartureSec(m: PreparedMotion, key: number): number {
  return keyArrivalSec(m, key) + m.keys[key]!.hold;
}

/** Seconds into segment `segment` at which the object has travelled s along it (the inverse of the ease, timing/ease.ts). */
export function timeAtDistanceOnSegment(m: PreparedMotion, segment: number, s: number): number {
  const so = segment * SEG_STRIDE;
  const duration = m.seg[so + SEG_DURATION]!;
  if (!(duration > 0)) return 0;
  return timeAtDistance(m.ease[segment]!, s, m.speeds[segment]!, m.speeds[segment + 1]!, duration, m.seg[so + SEG_LENGTH]!);
}

/** Numbers per sample of sampleTiming: time (s), speed (units/s), distance (units). */
export const TIMING_STRIDE = 3;

/**
 * The speed and distance curves over the object's whole duration, for the speed graph: per travelled
 * segment perSegment + 1 samples (speed is linear there, distance quadratic; smooth segments are curves, sampled the same), and the corners where
 * a hold starts and ends, so a jump of speed to 0 is two samples at one time. At least one sample.
 */
export function sampleTiming(m: PreparedMotion, perSegment: number): Float64Array {
  const n = Math.max(1, Math.floor(perSegment));
  const keys = m.keys;
  const out: number[] = [0, 0, 0];
  const h0 = keys[0]!.hold;
  if (h0 > 0) out.push(h0, 0, 0);
  let before = 0;
  for (let i = 0; i < m.keyCount - 1; i++) {
    const so = i * SEG_STRIDE;
    const start = m.seg[so + SEG_START]!, duration = m.seg[so + SEG_DURATION]!;
    const length = m.seg[so + SEG_LENGTH]!, halfAccel = m.seg[so + SEG_HALF_ACCEL]!;
    const v0 = m.speeds[i]!, v1 = m.speeds[i + 1]!;
    const smooth = m.ease[i] === EASE_SMOOTH;
    if (duration > 0) {
      for (let j = 0; j < n; j++) {
        const tau = (j / n) * duration;
        if (smooth) {
          out.push(start + tau, easedSpeed(EASE_SMOOTH, tau, v0, v1, duration),
            before + Math.min(length, easedDistance(EASE_SMOOTH, tau, v0, v1, duration)));
        } else {
          out.push(start + tau, v0 + 2 * halfAccel * tau, before + Math.min(length, distanceAt(tau, v0, halfAccel)));
        }
      }
      out.push(start + duration, v1, before + length);
    }
    before += length;
    const arrival = start + duration, hold = keys[i + 1]!.hold;
    if (hold > 0 || i === m.keyCount - 2) out.push(arrival, 0, before);
    if (hold > 0) out.push(arrival + hold, 0, before);
  }
  return Float64Array.from(out);
}

/** The curve parameter u on segment `segment` at distance s from its start (the prepared inverse). */
export function parameterAtDistance(m: PreparedMotion, segment: number, s: number): number {
  const io = pieceScratch;
  io[0] = s;
  writePiece(m, segment, io, 0, 2, 1);
  const sigma = Math.min(1, Math.max(0, (s - io[2]!) * io[3]!));
  let u = 0;
  for (let k = PIECE_STRIDE - 1; k >= 2; k--) u = u * sigma + io[2 + k]!;
  return Math.min(1, Math.max(0, u));
}

/** s, the window's end, then the piece (parameterAtDistance; single-threaded). */
const pieceScratch = new Float64Array(2 + PIECE_STRIDE);
