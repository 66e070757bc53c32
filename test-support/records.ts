// The records tests build (scene objects, keys, documents) come from the model's own factory,
// src/core/model/factory.ts, so a test scene has the defaults of a scene the editor makes, and a
// new default needs changing in one place. `key` and `makeObject` are the short spellings the
// tests use most: a key at a point, an object with a given interpolation.
import { createObject, defaultKeyframe } from '../src/core/model/factory.ts';
import type { Keyframe, PathInterpolation, RotationInterpolation, SceneObject, Vec3Tuple } from '../src/core/model/types.ts';

export { asObjectId, createObject, createScene, defaultKeyframe } from '../src/core/model/factory.ts';

/** A key at `position` with the default rotation, speed, tangent and hold, then `extra` on top. */
export function key(position: Vec3Tuple, extra: Partial<Keyframe> = {}): Keyframe {
  return { ...defaultKeyframe(position), ...extra };
}

/** A cube named after its id, interpolated as given. */
export function makeObject(
  keyframes: readonly Keyframe[], path: PathInterpolation = 'catmull-rom', rotation: RotationInterpolation = 'euler', id = 'obj',
): SceneObject {
  return { ...createObject('cube', id, id, keyframes), interpolation: { path, rotation } };
}
