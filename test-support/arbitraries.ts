// fast-check generators for scene objects, shared by the motion and model property tests.

import fc from 'fast-check';
import type { Keyframe, PathInterpolation, RotationInterpolation, SceneObject } from '../src/core/model/types.ts';
import { makeObject } from './records.ts';

// The records themselves come from the one factory (records.ts); re-exported for the motion tests.
export { key, makeObject } from './records.ts';

const coord = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
const angle = fc.double({ min: -720, max: 720, noNaN: true, noDefaultInfinity: true });

export const keyframeArb: fc.Arbitrary<Keyframe> = fc.record({
  position: fc.tuple(coord, coord, coord),
  rotation: fc.tuple(angle, angle, angle),
  speed: fc.double({ min: 0.05, max: 20, noNaN: true }),
  tangent: fc.double({ min: 0, max: 3, noNaN: true }),
  hold: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 2, noNaN: true })),
});

/**
 * Objects of every path kind (centripetal too), open or closed (a closed path runs on from the last
 * key back to key 0, path/closed-keys.ts).
 */
export function objectArb(minKeys = 1, maxKeys = 8): fc.Arbitrary<SceneObject> {
  return fc.record({
    path: fc.constantFrom<PathInterpolation>('linear', 'catmull-rom', 'natural', 'centripetal'),
    rotation: fc.constantFrom<RotationInterpolation>('euler', 'quaternion'),
    closed: fc.boolean(),
    keyframes: fc.array(keyframeArb, { minLength: minKeys, maxLength: maxKeys }),
  }).map(({ path, rotation, closed, keyframes }) => {
    const o = makeObject(keyframes, path, rotation);
    return closed ? { ...o, interpolation: { ...o.interpolation, closed } } : o;
  });
}
