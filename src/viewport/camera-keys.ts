// The thesis' camera keys (section 2.2.1): arrows left/right move along x, up/down zoom, 1–4 turn
// the view direction, 5–0 tilt. Home resets. Works on the OrbitControls' camera and target.
import { Spherical, Vector3, type PerspectiveCamera } from 'three';

// The thesis' direction (30, 24, 40), 1.35 times as far: at 1280×800 the demo's paths fill the
// view without running off it (NDC extent x −0.60…0.33, y −0.88…0.48).
export const HOME_POSITION: readonly [number, number, number] = [40.5, 32.4, 54];
export const HOME_TARGET: readonly [number, number, number] = [0, 0, 0];

const offset = new Vector3();
const spherical = new Spherical();
const DEG = Math.PI / 180;

export interface CameraRig {
  readonly camera: PerspectiveCamera;
  readonly target: Vector3;
}

/** Applies one key; returns false when the key is not a camera key. */
export function applyCameraKey(rig: CameraRig, key: string): boolean {
  offset.copy(rig.camera.position).sub(rig.target);
  spherical.setFromVector3(offset);
  const step = Math.max(0.5, spherical.radius * 0.05);
  switch (key) {
    case 'ArrowLeft': return moveX(rig, -step);
    case 'ArrowRight': return moveX(rig, step);
    case 'ArrowUp': spherical.radius = Math.max(2, spherical.radius * 0.88); break;
    case 'ArrowDown': spherical.radius = Math.min(600, spherical.radius / 0.88); break;
    // 1–4: look from the front (+z), the right (+x), the back (−z), the left (−x).
    case '1': spherical.theta = 0; break;
    case '2': spherical.theta = 90 * DEG; break;
    case '3': spherical.theta = 180 * DEG; break;
    case '4': spherical.theta = -90 * DEG; break;
    // 5–0: tilt. 5/6 step the elevation up/down, 7 level, 8 from 30°, 9 from 60°, 0 from above.
    case '5': spherical.phi -= 15 * DEG; break;
    case '6': spherical.phi += 15 * DEG; break;
    case '7': spherical.phi = 90 * DEG; break;
    case '8': spherical.phi = 60 * DEG; break;
    case '9': spherical.phi = 30 * DEG; break;
    case '0': spherical.phi = 0.001; break;
    case 'Home':
      rig.camera.position.set(HOME_POSITION[0], HOME_POSITION[1], HOME_POSITION[2]);
      rig.target.set(HOME_TARGET[0], HOME_TARGET[1], HOME_TARGET[2]);
      rig.camera.lookAt(rig.target);
      return true;
    default: return false;
  }
  spherical.phi = Math.min(Math.PI - 0.001, Math.max(0.001, spherical.phi));
  offset.setFromSpherical(spherical);
  rig.camera.position.copy(rig.target).add(offset);
  rig.camera.lookAt(rig.target);
  return true;
}

function moveX(rig: CameraRig, dx: number): boolean {
  rig.camera.position.x += dx;
  rig.target.x += dx;
  rig.camera.lookAt(rig.target);
  return true;
}
