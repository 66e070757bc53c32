// The per-key speeds and per-segment eases that playback uses (version 2): what prepare needs from
// timing/pins.ts and timing/ease.ts, in one place.
import type { Keyframe, SceneObject } from '../model/types.ts';
import { easeCode, easeOfKey } from './ease.ts';
import { hasPins, solvePins } from './pins.ts';

/**
 * The speed used at each key into `speeds` (`solved[i]` 1 where it was solved for a pin). Segment
 * i's length is lengths[i * stride + lengthAt]. Throws RangeError for a pin that cannot be met;
 * the scene validator and the editor's edit check refuse such scenes first.
 */
export function keySpeeds(
  keys: readonly Keyframe[], lengths: Float64Array, stride: number, lengthAt: number,
  speeds: Float64Array, solved: Uint8Array,
): void {
  if (!hasPins(keys)) {
    for (let i = 0; i < keys.length; i++) speeds[i] = keys[i]!.speed;
    return;
  }
  const segLengths = new Float64Array(Math.max(0, keys.length - 1));
  for (let i = 0; i < segLengths.length; i++) segLengths[i] = lengths[i * stride + lengthAt]!;
  const problem = solvePins(keys, segLengths, speeds, solved);
  if (problem !== undefined) throw new RangeError(`keyframes[${problem.key}].time: ${problem.message}`);
}

/** Per segment of `keys` (the motion's keys: a closed path's end in key 0 again), the ease code of the key it leaves. */
export function segmentEases(object: SceneObject, keys: readonly Keyframe[] = object.keyframes): Uint8Array {
  const out = new Uint8Array(Math.max(0, keys.length - 1));
  for (let i = 0; i < out.length; i++) out[i] = easeCode(easeOfKey(object, keys[i]!));
  return out;
}
