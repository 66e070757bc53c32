// The prepared motion of a whole scene: one PreparedMotion per object, in document order.
// sync() re-prepares only the objects whose record changed (records are immutable, so identity
// tells), which keeps the cost of an edit independent of the number of objects.

import type { SceneObject } from '../model/types.ts';
import { HOT_STRIDE, clearHotRecord, evaluateWithHot } from './evaluate.ts';
import { LOOK_STRIDE, evaluateLook, prepareLook, writeDefaultLook, type PreparedLook } from './look.ts';
import { prepareMotion } from './prepare.ts';
import type { PreparedMotion } from './prepared-motion.ts';

/** Numbers per object in an evaluate() buffer: x, y, z, qx, qy, qz, qw. */
export const POSE_STRIDE = 7;

export class SceneMotion {
  private motions: PreparedMotion[] = [];
  /** The records the motions were prepared from, kept apart so sync compares pointers only. */
  private sources: SceneObject[] = [];
  /** Every object's hot record, side by side, so a frame reads memory in order. */
  private hot: Float64Array = new Float64Array(0);
  private durations = new Float64Array(0);
  private longestSec = 0;
  /** Per object its scale/colour table (look.ts), undefined for the many that have none. */
  private looks: (PreparedLook | undefined)[] = [];
  private lookCount = 0;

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
    if (objects.length !== this.motions.length) {
      this.rebuild(objects);
      return;
    }
    let changed = false;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i]!;
      if (object === this.sources[i]) continue;
      const previous = this.motions[i]!;
      this.place(i, object, previous.source.id === object.id ? previous : undefined);
      changed = true;
    }
    if (changed) {
      this.updateDuration();
      this.countLooks();
    }
  }

  /** Objects were inserted, removed or reordered: match old preparations by id. */
  private rebuild(objects: readonly SceneObject[]): void {
    const byId = new Map(this.motions.map((m) => [m.source.id, m]));
    this.motions = new Array<PreparedMotion>(objects.length);
    this.sources = new Array<SceneObject>(objects.length);
    this.hot = new Float64Array(objects.length * HOT_STRIDE);
    this.durations = new Float64Array(objects.length);
    this.looks = new Array<PreparedLook | undefined>(objects.length);
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i]!;
      const previous = byId.get(object.id);
      if (previous !== undefined && previous.source === object) {
        this.motions[i] = previous;
        this.sources[i] = object;
        this.durations[i] = previous.durationSec;
        this.looks[i] = prepareLook(object);
        clearHotRecord(this.hot, i * HOT_STRIDE);
      } else {
        this.place(i, object, previous);
      }
    }
    this.updateDuration();
    this.countLooks();
  }

  /**
   * Takes motions prepared elsewhere (a worker, in slices) for exactly `objects`: motions[i] must
   * have been prepared from objects[i]. `hot`, when given, holds the objects' hot records side by
   * side (HOT_STRIDE each), e.g. evaluated at the time the scene will be shown first.
   */
  adopt(objects: readonly SceneObject[], motions: readonly PreparedMotion[], hot?: Float64Array): void {
    const n = objects.length;
    if (motions.length !== n) throw new RangeError(`${motions.length} motions for ${n} objects`);
    if (hot !== undefined && hot.length !== n * HOT_STRIDE) throw new RangeError(`hot records for ${hot.length / HOT_STRIDE} objects, not ${n}`);
    for (let i = 0; i < n; i++) if (motions[i]!.source !== objects[i]) throw new RangeError(`motion ${i} was not prepared from object ${i}`);
    this.motions = motions.slice();
    this.sources = objects.slice();
    this.durations = new Float64Array(n);
    for (let i = 0; i < n; i++) this.durations[i] = motions[i]!.durationSec;
    this.looks = objects.map(prepareLook);
    this.countLooks();
    if (hot !== undefined) this.hot = hot;
    else {
      this.hot = new Float64Array(n * HOT_STRIDE);
      for (let i = 0; i < n; i++) clearHotRecord(this.hot, i * HOT_STRIDE);
    }
    this.updateDuration();
  }

  private place(i: number, object: SceneObject, previous: PreparedMotion | undefined): void {
    const m = prepareMotion(object, previous);
    this.motions[i] = m;
    this.sources[i] = object;
    this.durations[i] = m.durationSec;
    this.looks[i] = prepareLook(object);
    clearHotRecord(this.hot, i * HOT_STRIDE);
  }

  private countLooks(): void {
    let n = 0;
    for (const look of this.looks) if (look !== undefined) n++;
    this.lookCount = n;
  }

  /** Whether any key of any object sets a scale or a colour (else nothing needs evaluateLooks). */
  get hasLooks(): boolean {
    return this.lookCount > 0;
  }

  /** LOOK_SCALE | LOOK_COLOR (look.ts): what object i's keys set; 0 for neither. */
  lookKinds(index: number): number {
    return this.looks[index]?.kinds ?? 0;
  }

  /**
   * Writes every object's scale and colour at tSec into out (LOOK_STRIDE per object: scale, then
   * linear r, g, b). A pass of its own, apart from evaluate, so scenes without them pay nothing.
   */
  evaluateLooks(tSec: number, out: Float32Array | Float64Array): void {
    const motions = this.motions, looks = this.looks;
    for (let i = 0, o = 0; i < motions.length; i++, o += LOOK_STRIDE) {
      const look = looks[i];
      const m = motions[i]!;
      if (look === undefined) writeDefaultLook(m.source.type, out, o);
      else evaluateLook(look, m.seg, m.keyCount, tSec, out, o);
    }
  }

  /** Writes every object's pose at tSec into out (length ≥ count · POSE_STRIDE). */
  evaluate(tSec: number, out: Float32Array | Float64Array): void {
    const motions = this.motions, hot = this.hot;
    for (let i = 0, o = 0, h = 0; i < motions.length; i++, o += POSE_STRIDE, h += HOT_STRIDE) {
      evaluateWithHot(motions[i]!, tSec, hot, h, out, o);
    }
  }

  /** Writes object i's pose only: the cheap refresh after an edit while the playhead stands still. */
  evaluateObject(index: number, tSec: number, out: Float32Array | Float64Array): void {
    evaluateWithHot(this.motion(index), tSec, this.hot, index * HOT_STRIDE, out, index * POSE_STRIDE);
  }

  private updateDuration(): void {
    // A flat scan of a Float64Array: a few microseconds even at 100,000 objects.
    let longest = 0;
    const d = this.durations;
    for (let i = 0; i < d.length; i++) if (d[i]! > longest) longest = d[i]!;
    this.longestSec = longest;
  }
}
