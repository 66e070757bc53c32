// Prepared motions packed into three flat arrays, so a worker can prepare a scene and hand the result
// over by transferring three buffers instead of cloning seven small arrays per object. Unpacking makes
// views into those buffers: no copy, the same numbers bit for bit (the byte flags too: copying them
// back out of ints was a third of the page's unpacking at 100,000 objects).
// Only what the segments built so far keep travels (their shape codes, a few stored pieces: pieces.ts);
// the page builds the others on entry.

import type { RotationInterpolation, SceneObject } from '../model/types.ts';
import { motionKeys } from '../path/closed-keys.ts';
import { KEY_STRIDE, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';

export interface PackedMotions {
  readonly count: number;
  /** Per object: keyCount, storedLength, rotation (0 euler, 1 quaternion), rebuiltSegments, pieceShape. */
  readonly ints: Int32Array;
  /** Per object: speedSolved, ease. */
  readonly bytes: Uint8Array;
  /** Per object: pathLength, fitTolerance, durationSec, keyPose, tangents, seg, storedPieces, speeds. */
  readonly floats: Float64Array;
}

const INT_HEAD = 4;
const FLOAT_HEAD = 3;

const segCount = (keyCount: number) => Math.max(0, keyCount - 1);

function sizes(m: PreparedMotion): { ints: number; bytes: number; floats: number } {
  const segs = segCount(m.keyCount);
  return {
    ints: INT_HEAD + segs,
    bytes: m.keyCount + segs,
    floats: FLOAT_HEAD + KEY_STRIDE * m.keyCount + 3 * m.keyCount + SEG_STRIDE * segs + m.storedPieces.length + m.keyCount,
  };
}

export function packMotions(motions: readonly PreparedMotion[]): PackedMotions {
  let intLength = 0, byteLength = 0, floatLength = 0;
  for (const m of motions) {
    const s = sizes(m);
    intLength += s.ints;
    byteLength += s.bytes;
    floatLength += s.floats;
  }
  const ints = new Int32Array(intLength);
  const bytes = new Uint8Array(byteLength);
  const floats = new Float64Array(floatLength);
  let i = 0, b = 0, f = 0;
  for (const m of motions) {
    ints[i++] = m.keyCount;
    ints[i++] = m.storedPieces.length;
    ints[i++] = m.rotation === 'quaternion' ? 1 : 0;
    ints[i++] = m.rebuiltSegments;
    ints.set(m.pieceShape, i);
    i += m.pieceShape.length;
    bytes.set(m.speedSolved, b);
    b += m.keyCount;
    bytes.set(m.ease, b);
    b += m.ease.length;
    floats[f++] = m.pathLength;
    floats[f++] = m.fitTolerance;
    floats[f++] = m.durationSec;
    for (const a of [m.keyPose, m.tangents, m.seg, m.storedPieces, m.speeds]) {
      floats.set(a, f);
      f += a.length;
    }
  }
  return { count: motions.length, ints, bytes, floats };
}

/** The motions of `packed`, whose objects are `sources` in the same order (views, not copies). */
export function unpackMotions(packed: PackedMotions, sources: readonly SceneObject[]): PreparedMotion[] {
  if (sources.length !== packed.count) throw new RangeError(`${packed.count} motions for ${sources.length} objects`);
  const { ints, bytes, floats } = packed;
  const out = new Array<PreparedMotion>(packed.count);
  let i = 0, b = 0, f = 0;
  const view = (length: number) => {
    const a = floats.subarray(f, f + length);
    f += length;
    return a;
  };
  for (let k = 0; k < packed.count; k++) {
    const source = sources[k]!;
    const keyCount = ints[i]!, storedLength = ints[i + 1]!;
    const rotation: RotationInterpolation = ints[i + 2] === 1 ? 'quaternion' : 'euler';
    const rebuiltSegments = ints[i + 3]!;
    const segs = segCount(keyCount);
    const keys = motionKeys(source);
    if (keyCount !== keys.length) throw new RangeError(`motion ${k} has ${keyCount} keys, its object ${keys.length}`);
    const pieceShape = ints.subarray(i + INT_HEAD, i + INT_HEAD + segs);
    i += INT_HEAD + segs;
    const speedSolved = bytes.subarray(b, b + keyCount);
    b += keyCount;
    const ease = bytes.subarray(b, b + segs);
    b += segs;
    const pathLength = floats[f]!, fitTolerance = floats[f + 1]!, durationSec = floats[f + 2]!;
    f += FLOAT_HEAD;
    out[k] = {
      source, keys, keyCount, rotation,
      keyPose: view(KEY_STRIDE * keyCount),
      tangents: view(3 * keyCount),
      seg: view(SEG_STRIDE * segs),
      storedPieces: view(storedLength),
      speeds: view(keyCount),
      speedSolved, ease,
      pieceShape, pathLength, fitTolerance, durationSec, rebuiltSegments,
      hot: undefined,
    };
  }
  if (i !== ints.length || b !== bytes.length || f !== floats.length) throw new RangeError('packed motions have data left over');
  return out;
}
