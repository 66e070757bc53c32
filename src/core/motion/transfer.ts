// Prepared motions packed into three flat arrays, so a worker can prepare a scene and hand the result
// over by transferring three buffers instead of cloning seven small arrays per object. Unpacking makes
// views into those buffers: no copy, the same numbers bit for bit (the byte flags too: copying them
// back out of ints was a third of the page's unpacking at 100,000 objects).
// Only what the segments built so far keep travels (their shape codes, a few stored pieces: pieces.ts);
// the page builds the others on entry.

import type { Keyframe, RotationInterpolation, SceneObject } from '../model/types.ts';
import { motionKeys } from '../path/closed-keys.ts';
import { prepareMotion } from './prepare.ts';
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

/** What a motion of `keyCount` keys and `stored` stored-piece numbers takes in each packed array. */
function sizes(keyCount: number, stored: number): { ints: number; bytes: number; floats: number } {
  const segs = segCount(keyCount);
  return {
    ints: INT_HEAD + segs,
    bytes: keyCount + segs,
    floats: FLOAT_HEAD + (KEY_STRIDE + 3 + 1) * keyCount + SEG_STRIDE * segs + stored,
  };
}

/** A motion's numbers ahead of its arrays: ints[i..i + INT_HEAD) and floats[f..f + FLOAT_HEAD). */
function writeHead(m: PreparedMotion, ints: Int32Array, i: number, floats: Float64Array, f: number): void {
  ints[i] = m.keyCount;
  ints[i + 1] = m.storedPieces.length;
  ints[i + 2] = m.rotation === 'quaternion' ? 1 : 0;
  ints[i + 3] = m.rebuiltSegments;
  floats[f] = m.pathLength;
  floats[f + 1] = m.fitTolerance;
  floats[f + 2] = m.durationSec;
}

export function packMotions(motions: readonly PreparedMotion[]): PackedMotions {
  let intLength = 0, byteLength = 0, floatLength = 0;
  for (const m of motions) {
    const s = sizes(m.keyCount, m.storedPieces.length);
    intLength += s.ints;
    byteLength += s.bytes;
    floatLength += s.floats;
  }
  const ints = new Int32Array(intLength);
  const bytes = new Uint8Array(byteLength);
  const floats = new Float64Array(floatLength);
  let i = 0, b = 0, f = 0;
  for (const m of motions) {
    writeHead(m, ints, i, floats, f);
    i += INT_HEAD;
    f += FLOAT_HEAD;
    ints.set(m.pieceShape, i);
    i += m.pieceShape.length;
    bytes.set(m.speedSolved, b);
    b += m.keyCount;
    bytes.set(m.ease, b);
    b += m.ease.length;
    for (const a of [m.keyPose, m.tangents, m.seg, m.storedPieces, m.speeds]) {
      floats.set(a, f);
      f += a.length;
    }
  }
  return { count: motions.length, ints, bytes, floats };
}

/**
 * Prepares `objects` straight into the buffers they are handed over in: each motion's arrays are
 * views into them, so `pack()` only writes each motion's few numbers (its arrays are in place, and
 * nothing is copied), where packMotions would copy every array. A loading worker's chunk
 * (io/load-pipeline.ts): the motions may be evaluated and sampled before pack(); a segment's piece
 * shapes are written in place, and a motion that stored pieces meanwhile (storedPieces replaced)
 * is packed by copying, as packMotions does.
 */
export function preparePacked(objects: readonly SceneObject[]): { readonly motions: PreparedMotion[]; readonly pack: () => PackedMotions } {
  // Where each motion starts in the ints and the floats (its head; its arrays follow).
  const intAt = new Int32Array(objects.length + 1), byteAt = new Int32Array(objects.length + 1), floatAt = new Int32Array(objects.length + 1);
  const keyCounts = new Int32Array(objects.length);
  for (let k = 0; k < objects.length; k++) {
    keyCounts[k] = motionKeys(objects[k]!).length;
    const s = sizes(keyCounts[k]!, 0); // a fresh preparation stores no pieces
    intAt[k + 1] = intAt[k]! + s.ints;
    byteAt[k + 1] = byteAt[k]! + s.bytes;
    floatAt[k + 1] = floatAt[k]! + s.floats;
  }
  const ints = new Int32Array(intAt[objects.length]!), bytes = new Uint8Array(byteAt[objects.length]!), floats = new Float64Array(floatAt[objects.length]!);
  const motions = new Array<PreparedMotion>(objects.length);
  for (let k = 0; k < objects.length; k++) {
    const n = keyCounts[k]!, i = intAt[k]! + INT_HEAD, b = byteAt[k]!;
    // The floats as unpackMotions reads them: keyPose, tangents, seg, (no stored pieces,) speeds.
    const pose = floatAt[k]! + FLOAT_HEAD, tangents = pose + KEY_STRIDE * n, seg = tangents + 3 * n, speeds = floatAt[k + 1]! - n;
    motions[k] = prepareMotion(objects[k]!, undefined, {
      pieceShape: ints.subarray(i, intAt[k + 1]),
      speedSolved: bytes.subarray(b, b + n),
      ease: bytes.subarray(b + n, byteAt[k + 1]),
      keyPose: floats.subarray(pose, tangents),
      tangents: floats.subarray(tangents, seg),
      seg: floats.subarray(seg, speeds),
      speeds: floats.subarray(speeds, floatAt[k + 1]),
    });
  }
  return {
    motions,
    pack: () => {
      if (motions.some((m) => m.storedPieces.length > 0)) return packMotions(motions);
      motions.forEach((m, k) => writeHead(m, ints, intAt[k]!, floats, floatAt[k]!));
      return { count: motions.length, ints, bytes, floats };
    },
  };
}

/** The motions of `packed`, whose objects are `sources` in the same order (views, not copies). */
export function unpackMotions(packed: PackedMotions, sources: readonly SceneObject[]): PreparedMotion[] {
  if (sources.length !== packed.count) throw new RangeError(`${packed.count} motions for ${sources.length} objects`);
  const { ints, floats } = packed;
  const out = new Array<PreparedMotion>(packed.count);
  let i = 0, b = 0, f = 0;
  for (let k = 0; k < packed.count; k++) {
    const source = sources[k]!;
    const keyCount = ints[i]!, storedLength = ints[i + 1]!;
    const segs = segCount(keyCount);
    const keys = motionKeys(source);
    if (keyCount !== keys.length) throw new RangeError(`motion ${k} has ${keyCount} keys, its object ${keys.length}`);
    out[k] = new UnpackedMotion(packed, source, keys, i, b, f);
    i += INT_HEAD + segs;
    b += keyCount + segs;
    f += FLOAT_HEAD + KEY_STRIDE * keyCount + 3 * keyCount + SEG_STRIDE * segs + storedLength + keyCount;
  }
  if (i !== ints.length || b !== packed.bytes.length || f !== floats.length) throw new RangeError('packed motions have data left over');
  return out;
}

/**
 * A motion unpacked from PackedMotions, its arrays views into the packed buffers, each made when
 * it is first read. An open of 100,000 objects made 800,000 views on the page at once (e2e/scale),
 * all of them kept, so every collection during the open had to copy or mark them; most are first
 * read when the playhead enters a segment, or never.
 */
class UnpackedMotion implements PreparedMotion {
  readonly keyCount: number;
  readonly rotation: RotationInterpolation;
  readonly rebuiltSegments: number;
  readonly pathLength: number;
  readonly fitTolerance: number;
  readonly durationSec: number;
  hot: Float64Array | undefined = undefined;
  private views: Views | undefined = undefined;

  constructor(private readonly packed: PackedMotions, readonly source: SceneObject, readonly keys: readonly Keyframe[],
    private readonly intAt: number, private readonly byteAt: number, private readonly floatAt: number) {
    const { ints, floats } = packed;
    this.keyCount = ints[intAt]!;
    this.rotation = ints[intAt + 2] === 1 ? 'quaternion' : 'euler';
    this.rebuiltSegments = ints[intAt + 3]!;
    this.pathLength = floats[floatAt]!;
    this.fitTolerance = floats[floatAt + 1]!;
    this.durationSec = floats[floatAt + 2]!;
  }

  get keyPose(): Float64Array { return this.unpacked().keyPose; }
  get tangents(): Float64Array { return this.unpacked().tangents; }
  get seg(): Float64Array { return this.unpacked().seg; }
  get pieceShape(): Int32Array { return this.unpacked().pieceShape; }
  get storedPieces(): Float64Array { return this.unpacked().storedPieces; }
  set storedPieces(pieces: Float64Array) { this.unpacked().storedPieces = pieces; }
  get speeds(): Float64Array { return this.unpacked().speeds; }
  get speedSolved(): Uint8Array { return this.unpacked().speedSolved; }
  get ease(): Uint8Array { return this.unpacked().ease; }

  /** All views at once, when the first is read: a motion read at all is mostly read whole. */
  private unpacked(): Views {
    if (this.views !== undefined) return this.views;
    const { ints, bytes, floats } = this.packed;
    const keyCount = this.keyCount, segs = segCount(keyCount);
    const i = this.intAt, b = this.byteAt;
    let f = this.floatAt + FLOAT_HEAD;
    const view = (length: number) => floats.subarray(f, (f += length));
    this.views = {
      pieceShape: ints.subarray(i + INT_HEAD, i + INT_HEAD + segs),
      speedSolved: bytes.subarray(b, b + keyCount),
      ease: bytes.subarray(b + keyCount, b + keyCount + segs),
      keyPose: view(KEY_STRIDE * keyCount),
      tangents: view(3 * keyCount),
      seg: view(SEG_STRIDE * segs),
      storedPieces: view(ints[i + 1]!),
      speeds: view(keyCount),
    };
    return this.views;
  }
}

interface Views {
  readonly keyPose: Float64Array;
  readonly tangents: Float64Array;
  readonly seg: Float64Array;
  readonly pieceShape: Int32Array;
  storedPieces: Float64Array;
  readonly speeds: Float64Array;
  readonly speedSolved: Uint8Array;
  readonly ease: Uint8Array;
}
