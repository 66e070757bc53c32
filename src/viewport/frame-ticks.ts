// View ▸ Show frame ticks: a dot on the selected path where the object is at each frame of the
// scene's fps, so the spacing shows the speed (Blender's motion paths). The dots come from the
// motion engine's own evaluate, so they sit exactly where playback puts the object.
import { BufferAttribute, BufferGeometry, Points, PointsMaterial } from 'three';
import { evaluatePose } from '../core/motion/evaluate.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { FRAME_TICK_COLOR } from './colors.ts';

/** More frames than this on one object are not drawn (a dot every frame of hours of holds). */
export const MAX_FRAME_TICKS = 200_000;

export class FrameTicks {
  readonly points: Points;
  private readonly pose = new Float64Array(POSE_STRIDE);

  constructor() {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(3), 3));
    geometry.setDrawRange(0, 0);
    // Transparent like the selected path and ordered after it, so the dots are drawn over the line
    // they sit on (and under the current key's dot).
    this.points = new Points(geometry, new PointsMaterial({ color: FRAME_TICK_COLOR, size: 5, sizeAttenuation: false, depthTest: false, transparent: true }));
    this.points.name = 'frame-ticks';
    this.points.renderOrder = 2.5;
    this.points.frustumCulled = false;
    this.points.visible = false;
  }

  /** Dots for `motion` at every frame of `fps` from 0 to its end; none when motion is undefined. */
  update(motion: PreparedMotion | undefined, fps: number): void {
    const geometry = this.points.geometry;
    if (!motion || !(fps > 0)) {
      geometry.setDrawRange(0, 0);
      this.points.visible = false;
      return;
    }
    const frames = Math.min(MAX_FRAME_TICKS, Math.floor(motion.durationSec * fps + 1e-9) + 1);
    let attr = geometry.getAttribute('position') as BufferAttribute;
    if (attr.count < frames) {
      attr = new BufferAttribute(new Float32Array(Math.max(frames, 64) * 3), 3);
      geometry.setAttribute('position', attr);
    }
    const out = attr.array as Float32Array;
    const pose = this.pose;
    for (let f = 0; f < frames; f++) {
      evaluatePose(motion, f / fps, pose, 0);
      out[3 * f] = pose[0]!;
      out[3 * f + 1] = pose[1]!;
      out[3 * f + 2] = pose[2]!;
    }
    attr.needsUpdate = true;
    geometry.setDrawRange(0, frames);
    this.points.visible = true;
  }

  /** How many dots are drawn (for tests). */
  get count(): number {
    return this.points.visible ? this.points.geometry.drawRange.count : 0;
  }
}
