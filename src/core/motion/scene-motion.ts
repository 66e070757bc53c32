// The prepared motion of a whole scene: one PreparedMotion per object, in document order.
// sync() re-prepares only the objects whose record changed (records are immutable, so identity
// tells), which keeps the cost of an edit independent of the number of objects.

import type { SceneObject } from '../model/types.ts';
import { evaluatePose } from './evaluate.ts';
import { prepareMotion } from './prepare.ts';
import type { PreparedMotion } from './prepared-motion.ts';

/** Numbers per object in an evaluate() buffer: x, y, z, qx, qy, qz, qw. */
export const POSE_STRIDE = 7;

export class SceneMotion {
  private motions: PreparedMotion[] = [];
  private longestSec = 0;

  constructor(objects: readonly SceneObject[] = []) {
    this.sync(objects);
  }

  get count(): number {
    return this.motions.length;
  }

  /** The scene lasts as long as its longest object. */
  get durationSec(): number {
    return this.longestSec;
  }

  motion(index: number): PreparedMotion {
    const m = this.motions[index];
    if (m === undefined) throw new RangeError(`no object at index ${index}`);
    return m;
  }

  /** Brings the prepared motion in line with `objects`; unchanged records keep their preparation. */
  sync(objects: readonly SceneObject[]): void {
    const old = this.motions;
    let byId: Map<string, PreparedMotion> | undefined;
    const next = new Array<PreparedMotion>(objects.length);
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i]!;
      let previous = old[i];
      if (previous !== undefined && previous.source === object) {
        next[i] = previous;
        continue;
      }
      if (previous === undefined || previous.source.id !== object.id) {
        // Objects were inserted, removed or reordered: find the old preparation by id (built once).
        byId ??= new Map(old.map((m) => [m.source.id, m]));
        previous = byId.get(object.id);
        if (previous !== undefined && previous.source === object) {
          next[i] = previous;
          continue;
        }
      }
      next[i] = prepareMotion(object, previous);
    }
    this.motions = next;
    this.updateDuration();
  }

  /** Writes every object's pose at tSec into out (length ≥ count · POSE_STRIDE). */
  evaluate(tSec: number, out: Float32Array | Float64Array): void {
    const motions = this.motions;
    for (let i = 0, o = 0; i < motions.length; i++, o += POSE_STRIDE) evaluatePose(motions[i]!, tSec, out, o);
  }

  /** Writes object i's pose only: the cheap refresh after an edit while the playhead stands still. */
  evaluateObject(index: number, tSec: number, out: Float32Array | Float64Array): void {
    evaluatePose(this.motion(index), tSec, out, index * POSE_STRIDE);
  }

  private updateDuration(): void {
    let longest = 0;
    for (const m of this.motions) if (m.durationSec > longest) longest = m.durationSec;
    this.longestSec = longest;
  }
}
