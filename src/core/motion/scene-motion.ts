// The prepared motion of a whole scene: one PreparedMotion per object, in document order.
// sync() re-prepares only the objects whose record changed (records are immutable, so identity
// tells), which keeps the cost of an edit independent of the number of objects.

import type { SceneObject } from '../model/types.ts';
import { POSE_MARK, POSE_SKIP_HELD, HOT_STRIDE, clearHotRecord, evaluatePositionWithHot, evaluateWithHot, type PoseArray } from './evaluate.ts';
import { LOOK_STRIDE, evaluateLook, prepareLook, writeDefaultLook, type PreparedLook } from './look.ts';
import {
  MODE_PATH, REC_STRIDE, TARGET_SCRATCH, fovAt, initRecord, orient, orientLookAt, orientPath, prepareFov, prepareOrientation, recordOrients,
  recordTarget, relinkRecord, type PreparedOrientation,
} from './orient.ts';
import { prepareMotion } from './prepare.ts';
import { DEFAULTS } from '../model/schema.ts';
import type { PreparedMotion } from './prepared-motion.ts';

/** Numbers per object in an evaluate() buffer: x, y, z, qx, qy, qz, qw. */
export const POSE_STRIDE = 7;

const FRAME_TYPED = 0;
const FRAME_PATH = 1;
const FRAME_LOOK_AT = 2;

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
  /** Version 2: per object its path/look-at table (orient.ts), undefined in mode keys; the indices that have one. */
  private orients: (PreparedOrientation | undefined)[] = [];
  private oriented = new Int32Array(0);
  /** Per object the offset of its orientation record in `records` (orient.ts), −1 in mode keys. */
  private recordAt = new Int32Array(0);
  /** The oriented objects' records side by side (REC_STRIDE each): a frame reads these and the hot records only. */
  private records = new Float64Array(0);
  /** Which preparation each record was made for, so an edit elsewhere keeps it (and a look-at's last orientation). */
  private recordOwners: (PreparedOrientation | undefined)[] = [];
  /**
   * Per object what a frame does: FRAME_TYPED (position and typed rotation), FRAME_PATH (oriented
   * right after its position, while the hot record is in cache), FRAME_LOOK_AT (position; oriented
   * once every position is known).
   */
  private frameKind = new Uint8Array(0);
  /** The buffer the last evaluate() wrote: where a hold's pose still stands, so it is not written again. */
  private posedInto: PoseArray | undefined;
  /** Version 2: per camera its fov per key. */
  private fovs: (Float64Array | undefined)[] = [];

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
      this.linkOrientations();
    }
  }

  /** Objects were inserted, removed or reordered: match old preparations by id. */
  private rebuild(objects: readonly SceneObject[]): void {
    const byId = new Map(this.motions.map((m) => [m.source.id, m]));
    this.motions = new Array<PreparedMotion>(objects.length);
    this.sources = new Array<SceneObject>(objects.length);
    this.hot = new Float64Array(objects.length * HOT_STRIDE);
    this.posedInto = undefined;
    this.durations = new Float64Array(objects.length);
    this.looks = new Array<PreparedLook | undefined>(objects.length);
    this.orients = new Array<PreparedOrientation | undefined>(objects.length);
    this.fovs = new Array<Float64Array | undefined>(objects.length);
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i]!;
      const previous = byId.get(object.id);
      if (previous !== undefined && previous.source === object) {
        this.motions[i] = previous;
        this.sources[i] = object;
        this.durations[i] = previous.durationSec;
        this.looks[i] = prepareLook(object);
        this.prepareExtras(i, object, previous);
        clearHotRecord(this.hot, i * HOT_STRIDE);
      } else {
        this.place(i, object, previous);
      }
    }
    this.updateDuration();
    this.countLooks();
    this.linkOrientations();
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
    this.orients = new Array<PreparedOrientation | undefined>(n);
    this.fovs = new Array<Float64Array | undefined>(n);
    for (let i = 0; i < n; i++) this.prepareExtras(i, objects[i]!, motions[i]!);
    this.countLooks();
    this.linkOrientations();
    this.posedInto = undefined;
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
    this.prepareExtras(i, object, m);
    clearHotRecord(this.hot, i * HOT_STRIDE);
  }

  /** Version 2: the orientation table and the camera's fov per key. */
  private prepareExtras(i: number, object: SceneObject, m: PreparedMotion): void {
    this.orients[i] = prepareOrientation(object, m);
    this.fovs[i] = prepareFov(object, DEFAULTS.fovDeg);
  }

  /** Look-at targets by id → index, the list of objects with a look-at pass, and every oriented object's record. */
  private linkOrientations(): void {
    const list: number[] = [];
    let byId: Map<string, number> | undefined;
    const n = this.orients.length;
    this.frameKind = new Uint8Array(n);
    const oldAt = this.recordAt, oldRecords = this.records, oldOwners = this.recordOwners;
    const kept = new Map<PreparedOrientation, number>();
    for (let i = 0; i < oldOwners.length; i++) {
      const owner = oldOwners[i];
      if (owner !== undefined && i < oldAt.length && oldAt[i]! >= 0) kept.set(owner, oldAt[i]!);
    }
    let count = 0;
    for (const p of this.orients) if (p !== undefined) count++;
    this.recordAt = new Int32Array(n).fill(-1);
    this.records = new Float64Array(count * REC_STRIDE);
    this.recordOwners = new Array<PreparedOrientation | undefined>(n);
    for (let i = 0, slot = 0; i < n; i++) {
      const p = this.orients[i];
      if (p === undefined) continue;
      if (p.mode === MODE_PATH) this.frameKind[i] = FRAME_PATH;
      else {
        this.frameKind[i] = FRAME_LOOK_AT;
        list.push(i);
        if (p.targetId !== undefined) {
          byId ??= new Map(this.motions.map((m, k) => [m.source.id as string, k]));
          // An id no longer in the scene (its object deleted): the object keeps its last orientation.
          p.targetIndex = byId.get(p.targetId) ?? -2;
        }
      }
      const ro = slot * REC_STRIDE;
      slot++;
      this.recordAt[i] = ro;
      this.recordOwners[i] = p;
      const old = kept.get(p);
      if (old !== undefined) {
        this.records.set(oldRecords.subarray(old, old + REC_STRIDE), ro);
        relinkRecord(p, this.records, ro);
      } else {
        initRecord(p, this.records, ro);
      }
      // A path with no tangent anywhere keeps its typed rotations.
      if (!recordOrients(this.records, ro)) this.frameKind[i] = FRAME_TYPED;
    }
    this.oriented = Int32Array.from(list);
  }

  /** Version 2: whether object i has a `path` or `look-at` orientation (else its typed rotations). */
  isOriented(index: number): boolean {
    return this.orients[index] !== undefined;
  }

  /** Version 2: whether object i is a camera (it has a fov). */
  isCamera(index: number): boolean {
    return this.fovs[index] !== undefined;
  }

  /**
   * Version 2: camera i's vertical field of view in degrees at tSec (linear in the segment's time
   * fraction, the key's during a hold); NaN for an object that is not a camera. No allocation.
   */
  fovAt(index: number, tSec: number): number {
    const fov = this.fovs[index];
    if (fov === undefined) return NaN;
    const h = index * HOT_STRIDE;
    evaluateWithHot(this.motion(index), tSec, this.hot, h, TARGET_SCRATCH, 0);
    return fovAt(fov, this.hot, h, tSec);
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
    const motions = this.motions, hot = this.hot, frameKind = this.frameKind;
    const records = this.records, recordAt = this.recordAt, orients = this.orients;
    // A hold writes the same pose every frame: into the buffer the last frame wrote, it is written once.
    const holds = out === this.posedInto ? POSE_SKIP_HELD : POSE_MARK;
    this.posedInto = out;
    for (let i = 0, o = 0, h = 0; i < motions.length; i++, o += POSE_STRIDE, h += HOT_STRIDE) {
      const kind = frameKind[i];
      if (kind === FRAME_TYPED) {
        evaluateWithHot(motions[i]!, tSec, hot, h, out, o, holds);
      } else {
        // Oriented: the typed rotation would be overwritten, so it is not worked out.
        evaluatePositionWithHot(motions[i]!, tSec, hot, h, out, o);
        if (kind === FRAME_PATH) orientPath(orients[i]!, records, recordAt[i]!, tSec, hot, h, out, o + 3);
      }
    }
    // Version 2: look-at orientations, once every position at tSec is known.
    const oriented = this.oriented;
    for (let k = 0; k < oriented.length; k++) {
      const i = oriented[k]!, ro = recordAt[i]!;
      const target = recordTarget(records, ro);
      orientLookAt(orients[i]!, motions[i]!, records, ro, tSec, hot, i * HOT_STRIDE, out, i * POSE_STRIDE, target >= 0 ? out : undefined, target * POSE_STRIDE);
    }
  }

  /** Writes object i's pose only: the cheap refresh after an edit while the playhead stands still. */
  evaluateObject(index: number, tSec: number, out: Float32Array | Float64Array): void {
    const p = this.orients[index];
    if (p === undefined) {
      evaluateWithHot(this.motion(index), tSec, this.hot, index * HOT_STRIDE, out, index * POSE_STRIDE);
      return;
    }
    evaluatePositionWithHot(this.motion(index), tSec, this.hot, index * HOT_STRIDE, out, index * POSE_STRIDE);
    const target = p.targetIndex;
    if (target >= 0 && target !== index) evaluatePositionWithHot(this.motions[target]!, tSec, this.hot, target * HOT_STRIDE, TARGET_SCRATCH, 0);
    const pose = target === index ? out : TARGET_SCRATCH;
    const at = target === index ? index * POSE_STRIDE : 0;
    orient(p, this.motions[index]!, this.records, this.recordAt[index]!, tSec, this.hot, index * HOT_STRIDE, out, index * POSE_STRIDE, target >= 0 ? pose : undefined, at);
  }

  private updateDuration(): void {
    // A flat scan of a Float64Array: a few microseconds even at 100,000 objects.
    let longest = 0;
    const d = this.durations;
    for (let i = 0; i < d.length; i++) if (d[i]! > longest) longest = d[i]!;
    this.longestSec = longest;
  }
}
