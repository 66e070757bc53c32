// The playback shape of one object: flat typed arrays prepared from its record once per edit,
// read by evaluate every frame. Layout constants are shared by prepare, evaluate and query.

import type { Keyframe, RotationInterpolation, SceneObject } from '../model/types.ts';

/** Per key: x, y, z, qx, qy, qz, qw: the pose while holding at the key. */
export const KEY_STRIDE = 7;

// One segment record (segment i runs from key i to key i + 1).
export const SEG_START = 0; // playhead second at which travel on the segment begins
export const SEG_DURATION = 1; // T_i
export const SEG_HALF_ACCEL = 2; // (v_{i+1} − v_i) / (2 T_i)
export const SEG_LENGTH = 3; // L_i
export const SEG_ROT_CONST = 4; // 1 when the orientation does not change along the segment
export const SEG_CUBIC = 5; // 12 power-basis coefficients (path/hermite.ts)
export const SEG_STRIDE = 17;
// The speed v_i and 1 / T_i are read from the record / derived when the playhead enters the segment.
// Rotation data (half angles, slerp angle) is derived when the playhead enters the segment
// (evaluate.ts), not stored: it costs a few trig calls once per segment and saves 80 bytes each.

export interface PreparedMotion {
  readonly source: SceneObject;
  /** The keys the motion runs through: source.keyframes, and key 0 again at the end of a closed path. */
  readonly keys: readonly Keyframe[];
  /** keys.length. */
  readonly keyCount: number;
  readonly rotation: RotationInterpolation;
  readonly keyPose: Float64Array;
  /** Scaled tangents m_i, xyz per key (zero for straight paths). */
  readonly tangents: Float64Array;
  readonly seg: Float64Array;
  /**
   * Per segment how to get its arc-length pieces (motion/pieces.ts): 0 until the segment is first
   * entered, then its shape code (≥ 2; each piece derived from it on entry) or, for a segment a
   * shape cannot give, −(where its pieces start in storedPieces).
   */
  readonly pieceShape: Int32Array;
  /** The pieces of the few segments kept as pieces (pieces.ts); replaced, one segment longer, as they are built. */
  storedPieces: Float64Array;
  readonly pathLength: number;
  /** Absolute arc-length error the pieces were fitted to (a fraction of pathLength). */
  readonly fitTolerance: number;
  readonly durationSec: number;
  /** Version 2: the speed used at each key: typed, or solved for a pin (timing/pins.ts). */
  readonly speeds: Float64Array;
  /** Per key: 1 where speeds[i] was solved for a pin, 0 where it is the typed speed. */
  readonly speedSolved: Uint8Array;
  /** Per segment: its speed profile, EASE_LINEAR or EASE_SMOOTH (timing/ease.ts). */
  readonly ease: Uint8Array;
  /**
   * How many segments' arc-length tables this preparation could not keep from the previous one (a
   * changed cubic, or a tolerance the old fit no longer meets): they are built afresh on entry.
   */
  readonly rebuiltSegments: number;
  /** This object's own hot record (motion/evaluate.ts) for single-object evaluation; made on first use. */
  hot: Float64Array | undefined;
}

/**
 * The last of `segCount` (> 0) segments whose travel starts at or before tSec: a binary search over
 * SEG_START, which never decreases along the keys. 0 when tSec is before the first start; the
 * caller decides what that means (a hold before the first travel).
 */
export function segmentAt(seg: Float64Array, segCount: number, tSec: number): number {
  let lo = 0, hi = segCount - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (seg[mid * SEG_STRIDE + SEG_START]! <= tSec) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
