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
  /** A view from below that the user chose (numpad Ctrl+7): kept until their next orbit or pan. */
  private chosenBelow = false;

  constructor(private readonly camera: PerspectiveCamera, private readonly controls: OrbitControls) {
    controls.maxPolarAngle = Math.PI / 2;
    controls.addEventListener('change', () => this.keepAbove());
    controls.addEventListener('start', () => this.endChosenView());
  }

  get below(): boolean {
    return this.allowBelow;
  }

  setAllowBelow(on: boolean): void {
    this.chosenBelow = false;
    this.allowBelow = on;
    this.controls.maxPolarAngle = on ? Math.PI : Math.PI / 2;
    this.controls.update();
    this.keepAbove();
  }

  /**
   * Asking for the bottom view is asking to look from below: the lock lets this one view through,
   * and the next drag in the view locks again (orbiting then comes back up to the ground's level).
   */
  allowChosenView(): void {
    this.chosenBelow = true;
    this.controls.maxPolarAngle = Math.PI;
  }

  /** Ends a chosen view from below (another view, or the user moves the camera). */
  endChosenView(): void {
    if (!this.chosenBelow) return;
    this.chosenBelow = false;
    this.controls.maxPolarAngle = this.allowBelow ? Math.PI : Math.PI / 2;
  }

  private keepAbove(): void {
    if (this.allowBelow || this.chosenBelow) return;
    const lift = MIN_EYE_HEIGHT - this.camera.position.y;
    if (!(lift > 0)) return;
    this.camera.position.y += lift;
    this.controls.target.y += lift;
  }
}
