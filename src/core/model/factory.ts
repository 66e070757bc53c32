// Building new records for the editor ("Add cube", "Add keyframe"), with the defaults of schema.ts.
import { DEFAULTS, SCENE_FORMAT } from './schema.ts';
import {
  CURRENT_VERSION, type Keyframe, type ObjectId, type ObjectType, type SceneDocument, type SceneObject,
  type Vec3Tuple,
} from './types.ts';

export const asObjectId = (id: string): ObjectId => id as ObjectId;

export function defaultKeyframe(position: Vec3Tuple = [0, 0, 0]): Keyframe {
  return {
    position: [position[0], position[1], position[2]],
    rotation: [...DEFAULTS.rotation],
    speed: DEFAULTS.speed,
    tangent: DEFAULTS.tangent,
    hold: DEFAULTS.hold,
  };
}

export function createObject(
  type: ObjectType,
  id: string,
  name: string = id,
  keyframes: readonly Keyframe[] = [defaultKeyframe()],
): SceneObject {
  return {
    id: asObjectId(id),
    name,
    type,
    interpolation: { path: DEFAULTS.path, rotation: DEFAULTS.rotationInterpolation },
    keyframes,
  };
}

export function createScene(objects: readonly SceneObject[] = [], fps: number = DEFAULTS.fps): SceneDocument {
  return { format: SCENE_FORMAT, version: CURRENT_VERSION, fps, objects };
}

const TITLES: Readonly<Record<ObjectType, string>> = { cube: 'Cube', sphere: 'Sphere', cone: 'Cone', camera: 'Camera', model: 'Model' };

/**
 * The next free id and name for a new object of `type`: `cube-1` / `Cube 1`, then `cube-2`, …
 * One past the highest number in use. Numbers past 2^53 are left out (a file may hold
 * `cube-` and 190 digits: Number() would give 1e190, and `cube-1e+190` twice), and a taken id is
 * skipped, so the id never collides with an existing one and stays far below LIMITS.maxIdLength.
 */
export function nextObjectId(type: ObjectType, existing: Iterable<string>): { id: ObjectId; name: string } {
  const prefix = `${type}-`;
  const pattern = new RegExp(`^${type}-(\\d{1,15})$`);
  let highest = 0;
  for (const id of existing) {
    // Most ids of a big scene are not this type's: the prefix test spares them the pattern.
    if (!id.startsWith(prefix)) continue;
    const m = pattern.exec(id);
    if (m?.[1] !== undefined) highest = Math.max(highest, Number(m[1]));
  }
  let n = highest + 1;
  // An id `type-n` above every number the pattern found cannot be taken, unless n has more digits
  // than the pattern reads; only then are the ids looked up.
  if (String(n).length > 15) {
    const taken = new Set(existing);
    while (taken.has(`${type}-${n}`)) n++;
  }
  return { id: asObjectId(`${type}-${n}`), name: `${TITLES[type]} ${n}` };
}
