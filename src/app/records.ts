// New records for the editor, built on the model's factory defaults.
import { createObject, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, ObjectId, ObjectType, SceneObject, Vec3Tuple } from '../core/model/types.ts';

/** A key at `position` that takes rotation, speed, tangent, scale and colour from `from` (hold starts at 0). */
export function newKeyframe(position: Vec3Tuple, from?: Keyframe): Keyframe {
  const k = defaultKeyframe(position);
  if (!from) return k;
  return {
    ...k, rotation: from.rotation, speed: from.speed, tangent: from.tangent,
    ...(from.scale !== undefined && { scale: from.scale }), ...(from.color !== undefined && { color: from.color }),
    ...(from.fov !== undefined && { fov: from.fov }),
  };
}

export function newObject(type: Exclude<ObjectType, 'model'>, id: ObjectId, name: string, position: Vec3Tuple = [0, 0, 0]): SceneObject {
  return createObject(type, id, name, [defaultKeyframe(position)]);
}
