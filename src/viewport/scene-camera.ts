// A camera object of the scene (version 2) as an export takes it: at each frame's time, its pose
// (after path or look-at orientation, roll and bank: it looks down its −z) and its fov, from the
// SceneMotion the view draws. The picture's aspect is the export's own (the fov is vertical).
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';
import type { CameraView } from './offscreen.ts';

/** Where an export's frames are seen from: one fixed view, or one for each frame's time. */
export type ExportCamera = CameraView | ((tSec: number) => CameraView);

export const CAMERA_NEAR = 0.1;
export const CAMERA_FAR = 2000;

/** Camera object `index`'s view at any time of `motion`; throws when the object is not a camera. */
export function sceneCameraAt(motion: SceneMotion, index: number): (tSec: number) => CameraView {
  if (index < 0 || index >= motion.count || !motion.isCamera(index)) throw new Error(`object ${index} is not a camera`);
  // evaluateObject writes at the object's own place (and reads its look-at target's there too).
  let poses = new Float64Array(0);
  return (tSec) => {
    if (poses.length < motion.count * POSE_STRIDE) poses = new Float64Array(motion.count * POSE_STRIDE);
    motion.evaluateObject(index, tSec, poses);
    const o = index * POSE_STRIDE;
    return {
      position: [poses[o]!, poses[o + 1]!, poses[o + 2]!],
      quaternion: [poses[o + 3]!, poses[o + 4]!, poses[o + 5]!, poses[o + 6]!],
      fov: motion.fovAt(index, tSec), near: CAMERA_NEAR, far: CAMERA_FAR,
    };
  };
}

/** The view an export draws frame time `tSec` from. */
export function cameraViewAt(camera: ExportCamera, tSec: number): CameraView {
  return typeof camera === 'function' ? camera(tSec) : camera;
}
