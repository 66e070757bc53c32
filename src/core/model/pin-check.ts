// Pinned keys that cannot be met (core/timing/pins.ts), checked where a scene comes in: the file
// validator (located errors) and the editor's edit check (a message beside the field). Objects with
// pins also get their duration from the solved speeds here, since the typed ones no longer say it.
import { isClosed, motionKeys } from '../path/closed-keys.ts';
import { CUBIC_STRIDE } from '../path/hermite.ts';
import { MotionSegments } from '../path/motion-segments.ts';
import { segmentLength } from '../timing/arc-length.ts';
import { hasPins, solvePins, type PinProblem } from '../timing/pins.ts';
import { segmentDurationSec } from '../timing/speed-profile.ts';
import type { SceneObject } from './types.ts';

export interface PinnedTiming {
  /** The first pin that cannot be met; then durationSec is NaN. */
  readonly problem: PinProblem | undefined;
  readonly durationSec: number;
}

/** Solves the object's pins as prepare does (same lengths, same speeds); undefined when it has none. */
export function pinnedTiming(o: SceneObject): PinnedTiming | undefined {
  if (!hasPins(o.keyframes)) return undefined;
  // A closed path ends in key 0 again, unpinned (path/closed-keys.ts): the lap's last segment counts.
  const keys = motionKeys(o);
  const n = keys.length;
  const lengths = segmentLengths(o);
  const speeds = new Float64Array(n);
  const problem = solvePins(keys, lengths, speeds, new Uint8Array(n));
  if (problem !== undefined) return { problem, durationSec: NaN };
  let t = 0;
  for (let i = 0; i < n; i++) {
    const pin = keys[i]!.time;
    if (pin !== undefined) t = pin;
    t += keys[i]!.hold;
    if (i < n - 1) t += segmentDurationSec(lengths[i]!, speeds[i]!, speeds[i + 1]!);
  }
  return { problem: undefined, durationSec: t };
}

const segments = new MotionSegments();

/**
 * Arc length of each segment, by the same tangents, cubics and quadrature as core/motion/prepare.ts:
 * keys.length − 1 of them, and for a closed path one more, from the last key back to key 0.
 */
export function segmentLengths(o: SceneObject): Float64Array {
  const keys = o.keyframes;
  const n = keys.length;
  const positions = new Float64Array(3 * n), scales = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    positions.set(keys[i]!.position, 3 * i);
    scales[i] = keys[i]!.tangent;
  }
  const cubic = new Float64Array(CUBIC_STRIDE);
  const out = new Float64Array(segments.reset(o.interpolation.path, positions, scales, n, isClosed(o)));
  for (let i = 0; i < out.length; i++) {
    segments.cubic(i, cubic, 0);
    out[i] = segmentLength(cubic, 0);
  }
  return out;
}
