// Pinned keys that cannot be met (core/timing/pins.ts), checked where a scene comes in: the file
// validator (located errors) and the editor's edit check (a message beside the field). Objects with
// pins also get their duration from the solved speeds here, since the typed ones no longer say it.
import { CUBIC_STRIDE, hermiteCoefficients, linearCoefficients } from '../path/hermite.ts';
import { computeTangents } from '../path/tangents.ts';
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
  const keys = o.keyframes;
  if (!hasPins(keys)) return undefined;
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

/** Arc length of each segment, by the same tangents, cubics and quadrature as core/motion/prepare.ts. */
export function segmentLengths(o: SceneObject): Float64Array {
  const keys = o.keyframes;
  const n = keys.length;
  const positions = new Float64Array(3 * n), scales = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    positions.set(keys[i]!.position, 3 * i);
    scales[i] = keys[i]!.tangent;
  }
  const tangents = new Float64Array(3 * n);
  computeTangents(o.interpolation.path, positions, scales, n, tangents, new Float64Array(n));
  const straight = n < 3 || o.interpolation.path === 'linear';
  const cubic = new Float64Array(CUBIC_STRIDE);
  const out = new Float64Array(Math.max(0, n - 1));
  for (let i = 0; i < out.length; i++) {
    if (straight) linearCoefficients(positions, 3 * i, cubic, 0);
    else hermiteCoefficients(positions, 3 * i, tangents, 3 * i, cubic, 0);
    out[i] = segmentLength(cubic, 0);
  }
  return out;
}
