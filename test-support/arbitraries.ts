// fast-check generators for scene objects, shared by the motion and model property tests.

import fc from 'fast-check';
import type { Keyframe, ObjectId, PathInterpolation, RotationInterpolation, SceneObject } from '../src/core/model/types.ts';

const coord = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
const angle = fc.double({ min: -720, max: 720, noNaN: true, noDefaultInfinity: true });

export const keyframeArb: fc.Arbitrary<Keyframe> = fc.record({
  position: fc.tuple(coord, coord, coord),
  rotation: fc.tuple(angle, angle, angle),
  speed: fc.double({ min: 0.05, max: 20, noNaN: true }),
  tangent: fc.double({ min: 0, max: 3, noNaN: true }),
  hold: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 2, noNaN: true })),
});

export function objectArb(minKeys = 1, maxKeys = 8): fc.Arbitrary<SceneObject> {
  return fc.record({
    path: fc.constantFrom<PathInterpolation>('linear', 'catmull-rom', 'natural'),
    rotation: fc.constantFrom<RotationInterpolation>('euler', 'quaternion'),
    keyframes: fc.array(keyframeArb, { minLength: minKeys, maxLength: maxKeys }),
  }).map(({ path, rotation, keyframes }) => makeObject(keyframes, path, rotation));
}

export function makeObject(
  keyframes: readonly Keyframe[], path: PathInterpolation = 'catmull-rom', rotation: RotationInterpolation = 'euler', id = 'obj',
): SceneObject {
  return { id: id as ObjectId, name: id, type: 'cube', interpolation: { path, rotation }, keyframes };
}

export function key(position: [number, number, number], extra: Partial<Keyframe> = {}): Keyframe {
  return { position, rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0, ...extra };
}
