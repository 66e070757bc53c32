// The scene a first start opens with: three objects on different kinds of path, so Play shows
// motion at once.
import type { Keyframe, ObjectId, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import { CURRENT_VERSION } from '../core/model/types.ts';

const k = (position: Vec3Tuple, speed: number, rotation: Vec3Tuple = [0, 0, 0], hold = 0, tangent = 1): Keyframe =>
  ({ position, rotation, speed, tangent, hold });

export function demoScene(): SceneDocument {
  return {
    format: 'inbetween.scene',
    version: CURRENT_VERSION,
    fps: 25,
    objects: [
      {
        id: 'cube-1' as ObjectId, name: 'Cube 1', type: 'cube',
        interpolation: { path: 'catmull-rom', rotation: 'euler' },
        keyframes: [
          k([-24, 1, 10], 4), k([-12, 8, -8], 9, [0, 180, 0]), k([4, 2, -14], 6, [0, 360, 0]),
          k([18, 6, 0], 9, [0, 540, 90]), k([8, 1, 16], 4, [0, 720, 0]),
        ],
      },
      {
        id: 'sphere-1' as ObjectId, name: 'Sphere 1', type: 'sphere',
        interpolation: { path: 'natural', rotation: 'quaternion' },
        keyframes: [
          k([-26, 2, -18], 6), k([-13, 10, -12], 6), k([0, 2, -6], 10), k([13, 10, 0], 6), k([26, 2, 6], 3),
        ],
      },
      {
        id: 'cone-1' as ObjectId, name: 'Cone 1', type: 'cone',
        interpolation: { path: 'linear', rotation: 'quaternion' },
        keyframes: [
          k([-16, 1, 24], 8, [0, 0, 0], 0.5), k([16, 1, 24], 8, [0, 90, 0], 0.5),
          k([16, 1, 34], 8, [0, 180, 0], 0.5), k([-16, 1, 34], 8, [0, 270, 0], 0.5), k([-16, 1, 24], 8, [0, 360, 0]),
        ],
      },
    ],
  };
}
