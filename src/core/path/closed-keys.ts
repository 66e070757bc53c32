// Version 2 closed paths (issue 12 §0): the path runs on from the last key back to the first. The
// engine plays a closed object as an open one through its keys and then key 0 once more (with no
// hold: key 0's hold is the one at the start), so timing, holds, evaluation and queries need no
// second code path; only the tangents wrap around (tangents.ts, centripetal.ts).
import type { Keyframe, SceneObject } from '../model/types.ts';

/** Whether the object's path is closed; a one-key object has no path to close. */
export const isClosed = (object: SceneObject): boolean =>
  object.interpolation.closed === true && object.keyframes.length >= 2;

/** The keys the motion runs through: the record's, and for a closed path key 0 again at the end. */
export function motionKeys(object: SceneObject): readonly Keyframe[] {
  if (!isClosed(object)) return object.keyframes;
  // Key 0 once more: no hold (its hold is the one at the start) and no pin (its pin is 0, the
  // start; the lap ends when the speeds say, or at the last pin's solved run).
  const { time: _pin, ...first } = object.keyframes[0]!;
  return [...object.keyframes, { ...first, hold: 0 }];
}
