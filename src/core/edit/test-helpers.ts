// Small record builders for the edit tests (the model's factory covers the app).
import type { Keyframe, ObjectId, PrimitiveType, SceneDocument, SceneObject } from '../model/types.ts';

export function key(x: number, y = 0, z = 0): Keyframe {
  return { position: [x, y, z], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 };
}

export function obj(id: string, type: PrimitiveType = 'cube', keys: Keyframe[] = [key(0)]): SceneObject {
  return {
    id: id as ObjectId, name: id, type,
    interpolation: { path: 'catmull-rom', rotation: 'euler' }, keyframes: keys,
  };
}

export function doc(objects: SceneObject[] = []): SceneDocument {
  return { format: 'inbetween.scene', version: 1, fps: 25, objects };
}
