// Keeps the camera above the ground (the grid's plane, y = 0) unless View ▸ Allow camera below
// ground is on, and fixes the orbit rate. Orbiting stops at the level of the point looked at
// (OrbitControls' maxPolarAngle); a pan or a framing that would take the camera under the ground
// lifts camera and target together, so the view direction stays.
import type { PerspectiveCamera } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/**
 * Orbit rate: Blender's default turntable sensitivity (0.4° per pixel of drag). three's editor
 * turns 0.29°/px; OrbitControls' own default turns 360° per view height (103° for 120 px here).
 */
export const ORBIT_DEG_PER_PX = 0.4;
/** The lowest the camera's eye goes while locked, in world units. */
const MIN_EYE_HEIGHT = 0.05;

export class GroundLock {
  private allowBelow = false;

  constructor(private readonly camera: PerspectiveCamera, private readonly controls: OrbitControls) {
    controls.maxPolarAngle = Math.PI / 2;
    controls.addEventListener('change', () => this.keepAbove());
  }

  get below(): boolean {
    return this.allowBelow;
  }

  setAllowBelow(on: boolean): void {
    this.allowBelow = on;
    this.controls.maxPolarAngle = on ? Math.PI : Math.PI / 2;
    this.controls.update();
    this.keepAbove();
  }

  private keepAbove(): void {
    if (this.allowBelow) return;
    const lift = MIN_EYE_HEIGHT - this.camera.position.y;
    if (!(lift > 0)) return;
    this.camera.position.y += lift;
    this.controls.target.y += lift;
  }
}
