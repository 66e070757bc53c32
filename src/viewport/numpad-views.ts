// The numpad's views as Blender users know them: 1 front, 3 right, 7 top, and with Ctrl the
// opposite side (back, left, bottom). The camera keeps its distance and orbit target; only its
// direction changes, so it works on the OrbitControls' rig as the thesis' camera keys do.
import { Spherical, Vector3 } from 'three';
import type { CameraRig } from './camera-keys.ts';

export type NumpadView = 'front' | 'back' | 'right' | 'left' | 'top' | 'bottom';

const DEG = Math.PI / 180;
// Front looks from +z (as the thesis' key 1), right from +x; level views, and straight down or up.
// Straight up or down stays a hair off the pole, where the view's up direction is defined.
const VIEWS: Record<NumpadView, { theta: number; phi: number }> = {
  front: { theta: 0, phi: 90 * DEG },
  back: { theta: 180 * DEG, phi: 90 * DEG },
  right: { theta: 90 * DEG, phi: 90 * DEG },
  left: { theta: -90 * DEG, phi: 90 * DEG },
  top: { theta: 0, phi: 0.001 },
  bottom: { theta: 0, phi: Math.PI - 0.001 },
};

const offset = new Vector3();
const spherical = new Spherical();

export function applyNumpadView(rig: CameraRig, view: NumpadView): void {
  offset.copy(rig.camera.position).sub(rig.target);
  spherical.setFromVector3(offset);
  spherical.theta = VIEWS[view].theta;
  spherical.phi = VIEWS[view].phi;
  offset.setFromSpherical(spherical);
  rig.camera.position.copy(rig.target).add(offset);
  rig.camera.lookAt(rig.target);
}
