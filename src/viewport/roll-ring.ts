// Version 2 (issue 12 §3): while an object's orientation is follow path or look at, its typed
// rotations are unused, so the rotate gizmo edits the current key's Roll instead: one ring about
// the forward axis, set in the engine's final orientation at that key. A drag is one undo step and
// Escape cancels it, as for any gizmo drag (the editor's gesture).
import { Quaternion, type Object3D } from 'three';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { Keyframe } from '../core/model/types.ts';
import { localAxes } from '../core/motion/orient.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';

const RAD = 180 / Math.PI;
const COMPONENT = ['x', 'y', 'z'] as const;

export class RollRing {
  /** Whether the gizmo now edits Roll (rotate mode on an oriented object). */
  active = false;
  private readonly start = new Quaternion();
  private readonly delta = new Quaternion();
  private roll0 = 0;
  private axis = 0;
  private sign = 1;
  private pose = new Float64Array(POSE_STRIDE);

  /**
   * Puts `target` in object `index`'s final orientation at `key` and shows only the ring about its
   * forward axis; in any other case shows every ring and leaves `target` as it is.
   */
  place(gizmo: TransformControls, target: Object3D, motion: SceneMotion | undefined, index: number, keyIndex: number, key: Keyframe): void {
    this.active = gizmo.mode === 'rotate' && !!motion && index >= 0 && index < motion.count && motion.isOriented(index);
    if (!this.active || !motion) {
      gizmo.showX = gizmo.showY = gizmo.showZ = true;
      return;
    }
    const m = motion.motion(index);
    const need = (index + 1) * POSE_STRIDE;
    if (this.pose.length < need) this.pose = new Float64Array(need);
    const o = index * POSE_STRIDE, p = this.pose;
    motion.evaluateObject(index, keyArrivalSec(m, keyIndex), p);
    target.quaternion.set(p[o + 3]!, p[o + 4]!, p[o + 5]!, p[o + 6]!);
    this.start.copy(target.quaternion);
    this.roll0 = key.roll ?? 0;
    const forward = localAxes(m.source).forward;
    this.axis = COMPONENT.indexOf(forward[1] as 'x' | 'y' | 'z');
    // Roll turns about the forward direction; the ring turns about the positive local axis.
    this.sign = forward[0] === '-' ? -1 : 1;
    gizmo.showX = this.axis === 0;
    gizmo.showY = this.axis === 1;
    gizmo.showZ = this.axis === 2;
  }

  /** The Roll in degrees that the ring's turn since `place` gives. */
  rollOf(target: Object3D): number {
    const d = this.delta.copy(this.start).invert().multiply(target.quaternion);
    const angle = 2 * Math.atan2(d[COMPONENT[this.axis]!], d.w);
    return Math.round((this.roll0 + this.sign * angle * RAD) * 1000) / 1000;
  }
}
