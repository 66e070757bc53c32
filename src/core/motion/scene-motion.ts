// The prepared motion of a whole scene: one PreparedMotion per object, in document order.
// sync() re-prepares only the objects whose record changed (records are immutable, so identity
// tells), which keeps the cost of an edit independent of the number of objects.

import type { SceneObject } from '../model/types.ts';
import { POSE_MARK, POSE_SKIP_HELD, HOT_STRIDE, clearHotRecord, evaluatePositionWithHot, evaluateWithHot, type PoseArray } from './evaluate.ts';
import { LOOK_STRIDE, evaluateLook, prepareLook, writeDefaultLook, type PreparedLook } from './look.ts';
import {
  MODE_LOOK_AT, MODE_PATH, REC_STRIDE, TARGET_SCRATCH, fovAt, initRecord, orient, orientLookAt, orientPath, prepareFov, prepareOrientation,
  recordOrients, recordTarget, relinkRecord, type PreparedOrientation,
} from './orient.ts';
import type { AheadRequests } from './tables-elsewhere.ts';
import { deriveWaiting, ensurePieces, forgetAhead, hasPieces, piecesAhead } from './pieces.ts';
import { prepareMotion } from './prepare.ts';
import { DEFAULTS } from '../model/schema.ts';
import type { PreparedMotion } from './prepared-motion.ts';
import { listSplice, type ListSplice } from '../model/list-splice.ts';

/** Numbers per object in an evaluate() buffer: x, y, z, qx, qy, qz, qw. */
export const POSE_STRIDE = 7;

const FRAME_TYPED = 0;
const FRAME_PATH = 1;
const FRAME_LOOK_AT = 2;

/** What a splice keeps of an object that left the run, to reuse when the same id comes back. */
interface Kept {
  readonly motion: PreparedMotion;
  readonly slot: number;
  readonly look: PreparedLook | undefined;
  readonly orient: PreparedOrientation | undefined;
  readonly fov: Float64Array | undefined;
  /** Its orientation record's offset in `records`, −1 in mode keys. */
  readonly rec: number;
}

export class SceneMotion {
  private motions: PreparedMotion[] = [];
  /** The records the motions were prepared from, kept apart so sync compares pointers only. */
  private sources: SceneObject[] = [];
  /**
   * Every object's hot record (HOT_STRIDE numbers each), side by side, so a frame reads memory in
   * order. Object i's record is in slot slots[i]: a record stays in its slot when objects are
   * added or removed before it, so adding or deleting one object moves no records (35 MB at
   * 100,000 objects) and reloads no other object's segment.
   */
  private hot: Float64Array = new Float64Array(0);
  private slots = new Int32Array(0);
  /** Slots handed out so far; freed ones wait in freeSlots. */
  private slotsUsed = 0;
  private freeSlots: number[] = [];
  /** Per object its duration (the first `count` entries; the array has room to grow). */
  private durations = new Float64Array(0);
  private longestSec = 0;
  /** Per object its scale/colour table (look.ts), undefined for the many that have none. */
  private looks: (PreparedLook | undefined)[] = [];
  private lookCount = 0;
  /** Version 2: per object its path/look-at table (orient.ts), undefined in mode keys. */
  private orients: (PreparedOrientation | undefined)[] = [];
  /** The indices of the objects oriented after every position is known (look-at), ascending. */
  private oriented = new Int32Array(0);
  /**
   * Per object what a frame does (the first `count` entries; room to grow, as durations):
   * FRAME_TYPED (position and typed rotation), FRAME_PATH (oriented right after its position,
   * while the hot record is in cache), FRAME_LOOK_AT (position; oriented once every position is known).
   */
  private frameKind = new Uint8Array(0);
  /** The buffer the last evaluate() wrote: where a hold's pose still stands, so it is not written again. */
  private posedInto: PoseArray | undefined;
  /**
   * Per object the offset of its orientation record in `records` (orient.ts), −1 in mode keys (the
   * first `count` entries, as durations). Records are handed out like hot-record slots: a splice
   * moves offsets, never records, and a moved object keeps its record (a look-at's last orientation).
   */
  private recordAt = new Int32Array(0);
  /** The oriented objects' records (REC_STRIDE each): a frame reads these and the hot records only. */
  private records = new Float64Array(0);
  private recordsUsed = 0;
  private freeRecords: number[] = [];
  /** Version 2: per camera its fov per key. */
  private fovs: (Float64Array | undefined)[] = [];
  /** Every object before this index has all its arc-length pieces built (buildAhead). */
  private aheadFrom = 0;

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

  /**
   * Builds up to `maxSegments` arc-length pieces that no playback has needed yet (pieces.ts), in
   * object order, so that a later jump of the playhead finds them built. For idle time: the page
   * calls it while it has time left. Returns how many it built; 0 once every segment has its pieces.
   */
  buildAhead(maxSegments: number): number {
    let built = 0;
    while (this.aheadFrom < this.motions.length) {
      const m = this.motions[this.aheadFrom]!;
      for (let i = 0; i < m.keyCount - 1; i++) {
        if (hasPieces(m, i)) continue;
        if (built >= maxSegments) return built;
        ensurePieces(m, i);
        built++;
      }
      this.aheadFrom++;
    }
    return built;
  }

  /**
   * Derives up to `maxPieces` of the arc-length pieces that playing objects will need next in the
   * direction of play (setAheadDirection: the piece after the one each is in, or before it: pieces.ts,
   * PiecesAhead), so the frame that reaches one copies it instead of deriving it. For idle time,
   * like buildAhead: returns how many it derived, 0 when none is waiting.
   */
  deriveAhead(maxPieces: number): number {
    return deriveWaiting(piecesAhead(this.hot, HOT_STRIDE, this.slotsUsed), maxPieces);
  }

  /**
   * Hands up to `maxPieces` of the pieces deriveAhead would derive to `requests` (a worker:
   * tables-elsewhere.ts) instead, while `more()` says there is time. Returns how many it handed over.
   */
  sendPiecesAhead(requests: AheadRequests, maxPieces: number, more?: () => boolean): number {
    return requests.takePieces(piecesAhead(this.hot, HOT_STRIDE, this.slotsUsed), maxPieces, more);
  }

  /**
   * Which pieces deriveAhead and sendPiecesAhead make ready: the next ones going forward (1) or
   * backward (−1). Pieces asked for before a change are derived all the same; the frames that do
   * not meet them derive their own.
   */
  setAheadDirection(direction: 1 | -1): void {
    piecesAhead(this.hot, HOT_STRIDE, this.slotsUsed).direction = direction;
  }

  /** Pieces the frames took from those derived ahead (pieces.ts PiecesAhead), since the hot records were last replaced. */
  get piecesFoundAhead(): number {
    return piecesAhead(this.hot, HOT_STRIDE, this.slotsUsed).found;
  }

  motion(index: number): PreparedMotion {
    const m = this.motions[index];
    if (m === undefined) throw new RangeError(`no object at index ${index}`);
    return m;
  }

  /** Brings the prepared motion in line with `objects`; unchanged records keep their preparation. */
  sync(objects: readonly SceneObject[], known?: ListSplice): void {
    if (objects.length !== this.motions.length) {
      this.splice(objects, known);
      return;
    }
    // Where the caller knows the run that differs (listSplice from the same lists), only it is looked at.
    const from = known?.head ?? 0, to = known ? known.head + known.inserted : objects.length;
    let first = -1, last = -1, gone = -Infinity, came = -Infinity;
    for (let i = from; i < to; i++) {
      const object = objects[i]!;
      if (object === this.sources[i]) continue;
      const previous = this.motions[i]!;
      if (previous.source.id !== object.id) {
        // Objects moved: match them by id (below), over the run that differs. The durations placed
        // so far changed where the splice does not see them go: every one is looked at.
        this.splice(objects);
        if (first >= 0) this.updateDuration();
        return;
      }
      gone = Math.max(gone, this.durations[i]!);
      this.place(i, this.slots[i]!, object, previous);
      came = Math.max(came, this.durations[i]!);
      if (first < 0) first = i;
      last = i;
    }
    if (first < 0) return;
    this.runDurationsChanged(gone, came);
    // No object came or went: the run of changed places is a splice of equal length.
    this.relink(first, last + 1 - first, last + 1 - first);
    this.aheadFrom = Math.min(this.aheadFrom, first);
  }

  /**
   * Objects were inserted, removed or reordered: only the run where the lists differ
   * (listSplice) is looked at, its old preparations matched by id; the rest keep theirs, their
   * hot records and their slots. One added or deleted object costs the same at any scene size,
   * but for moving the per-object pointers and numbers after it (memmove).
   */
  private splice(objects: readonly SceneObject[], known?: ListSplice): void {
    // A splice worked out by the caller is used only if it is one of these very lists' (counts agree).
    const fits = known !== undefined && known.head + known.removed + known.tail === this.sources.length
      && known.head + known.inserted + known.tail === objects.length;
    const { head, removed, inserted } = fits ? known : listSplice(this.sources, objects);
    const byId = new Map<string, Kept>();
    for (let i = head; i < head + removed; i++) {
      byId.set(this.motions[i]!.source.id, {
        motion: this.motions[i]!, slot: this.slots[i]!, look: this.looks[i], orient: this.orients[i], fov: this.fovs[i],
        rec: this.recordAt[i]!,
      });
      if (this.looks[i] !== undefined) this.lookCount--;
    }
    const n = objects.length;
    const oldCount = this.motions.length;
    let gone = -Infinity;
    for (let i = head; i < head + removed; i++) gone = Math.max(gone, this.durations[i]!);
    this.reserve(n);
    // The numbers after the run move to their new places (typed arrays, so a memmove).
    this.slots.copyWithin(head + inserted, head + removed, oldCount);
    this.durations.copyWithin(head + inserted, head + removed, oldCount);
    this.frameKind.copyWithin(head + inserted, head + removed, oldCount);
    // Poses move to other places in the caller's buffer while hot records stay in their slots.
    this.posedInto = undefined;
    this.recordAt.copyWithin(head + inserted, head + removed, oldCount);
    // Matched first, so the slots of the objects that went are free before any new one is taken.
    const matched = new Array<Kept | undefined>(inserted);
    for (let j = 0; j < inserted; j++) {
      const id = objects[head + j]!.id;
      matched[j] = byId.get(id);
      byId.delete(id);
    }
    for (const gone of byId.values()) {
      this.freeSlots.push(gone.slot);
      forgetAhead(this.hot, gone.slot);
      if (gone.rec >= 0) this.freeRecords.push(gone.rec);
    }
    const motions = new Array<PreparedMotion>(inserted);
    const sources = new Array<SceneObject>(inserted);
    const looks = new Array<PreparedLook | undefined>(inserted);
    const orients = new Array<PreparedOrientation | undefined>(inserted);
    const fovs = new Array<Float64Array | undefined>(inserted);
    for (let j = 0; j < inserted; j++) {
      const i = head + j;
      const object = objects[i]!;
      const previous = matched[j];
      const slot = previous?.slot ?? this.takeSlot();
      this.slots[i] = slot;
      if (previous !== undefined && previous.motion.source === object) {
        // The same record elsewhere in the list: its preparations and hot record still hold (and a
        // look-at object keeps its last orientation; its target index is re-linked below).
        motions[j] = previous.motion;
        looks[j] = previous.look;
        orients[j] = previous.orient;
        fovs[j] = previous.fov;
        this.durations[i] = previous.motion.durationSec;
        this.recordAt[i] = previous.rec;
      } else {
        const m = prepareMotion(object, previous?.motion);
        motions[j] = m;
        looks[j] = prepareLook(object);
        orients[j] = prepareOrientation(object, m);
        carryTarget(orients[j], previous?.orient);
        fovs[j] = prepareFov(object, DEFAULTS.fovDeg);
        this.durations[i] = m.durationSec;
        clearHotRecord(this.hot, slot * HOT_STRIDE);
        forgetAhead(this.hot, slot);
        this.recordAt[i] = this.placeRecord(orients[j], previous?.rec ?? -1);
      }
      this.frameKind[i] = this.kindOf(orients[j], this.recordAt[i]);
      sources[j] = object;
      if (looks[j] !== undefined) this.lookCount++;
    }
    spliceInto(this.motions, head, removed, motions);
    spliceInto(this.sources, head, removed, sources);
    spliceInto(this.looks, head, removed, looks);
    spliceInto(this.orients, head, removed, orients);
    spliceInto(this.fovs, head, removed, fovs);
    let came = -Infinity;
    for (let i = head; i < head + inserted; i++) came = Math.max(came, this.durations[i]!);
    this.runDurationsChanged(gone, came);
    this.relink(head, removed, inserted);
    this.aheadFrom = Math.min(this.aheadFrom, head);
  }

  /** Room for n objects in the per-object arrays and for n hot records. */
  private reserve(n: number): void {
    if (this.durations.length < n) {
      // A quarter more each time: a few grows while objects are added one by one.
      const room = Math.max(n + (n >> 2), 16);
      const slots = new Int32Array(room);
      slots.set(this.slots);
      this.slots = slots;
      const durations = new Float64Array(room);
      durations.set(this.durations);
      this.durations = durations;
      const frameKind = new Uint8Array(room);
      frameKind.set(this.frameKind);
      this.frameKind = frameKind;
      const recordAt = new Int32Array(room);
      recordAt.set(this.recordAt);
      this.recordAt = recordAt;
    }
    // Live objects never hold more than n slots, and free slots are taken first.
    const need = Math.max(n, this.slotsUsed);
    if (this.hot.length < need * HOT_STRIDE) {
      const hot = new Float64Array(Math.max(need + (need >> 2), 16) * HOT_STRIDE);
      hot.set(this.hot);
      this.hot = hot;
    }
  }

  /** What a frame does for an object with orientation `p` and its record at `ro`. */
  private kindOf(p: PreparedOrientation | undefined, ro: number): number {
    // A path with no tangent anywhere keeps its typed rotations.
    if (p === undefined || !recordOrients(this.records, ro)) return FRAME_TYPED;
    return p.mode === MODE_PATH ? FRAME_PATH : FRAME_LOOK_AT;
  }

  private takeSlot(): number {
    return this.freeSlots.pop() ?? this.slotsUsed++;
  }

  /**
   * The record for a new preparation `p` of an object whose record was at `old` (−1 for none): the
   * same offset re-initialised, a new one, or none (freed) when p is in mode keys.
   */
  private placeRecord(p: PreparedOrientation | undefined, old: number): number {
    if (p === undefined) {
      if (old >= 0) this.freeRecords.push(old);
      return -1;
    }
    let ro = old;
    if (ro < 0) {
      const free = this.freeRecords.pop();
      if (free !== undefined) ro = free;
      else {
        ro = this.recordsUsed * REC_STRIDE;
        this.recordsUsed++;
        if (this.records.length < this.recordsUsed * REC_STRIDE) {
          const records = new Float64Array(Math.max(this.recordsUsed * 2, 16) * REC_STRIDE);
          records.set(this.records);
          this.records = records;
        }
      }
    }
    initRecord(p, this.records, ro);
    return ro;
  }

  /**
   * Takes motions prepared elsewhere (a worker, in slices) for exactly `objects`: motions[i] must
   * have been prepared from objects[i]. `hot`, when given, holds the objects' hot records side by
   * side (HOT_STRIDE each), e.g. evaluated at the time the scene will be shown first; records
   * beyond the n-th are room for objects added later.
   */
  adopt(objects: readonly SceneObject[], motions: readonly PreparedMotion[], hot?: Float64Array, tables?: ObjectTables): void {
    const n = objects.length;
    if (motions.length !== n) throw new RangeError(`${motions.length} motions for ${n} objects`);
    if (hot !== undefined && (hot.length < n * HOT_STRIDE || hot.length % HOT_STRIDE !== 0)) throw new RangeError(`hot records for ${hot.length / HOT_STRIDE} objects, not ${n}`);
    for (let i = 0; i < n; i++) if (motions[i]!.source !== objects[i]) throw new RangeError(`motion ${i} was not prepared from object ${i}`);
    this.motions = motions.slice();
    this.sources = objects.slice();
    this.aheadFrom = 0;
    // Room to add objects without growing (and copying) right after the scene opened.
    const room = n + Math.max(16, n >> 4);
    this.durations = new Float64Array(room);
    for (let i = 0; i < n; i++) this.durations[i] = motions[i]!.durationSec;
    this.slots = new Int32Array(room);
    for (let i = 0; i < n; i++) this.slots[i] = i;
    this.slotsUsed = n;
    this.freeSlots = [];
    // Built beside the loading (prepareObjectTables, a chunk at a time) or here.
    const t = tables?.looks.length === n && tables.orients.length === n && tables.fovs.length === n ? tables : prepareObjectTables(objects, motions, 0, n);
    this.looks = t.looks;
    this.countLooks();
    this.orients = t.orients;
    this.fovs = t.fovs;
    this.frameKind = new Uint8Array(room);
    this.posedInto = undefined;
    this.recordAt = new Int32Array(room);
    this.records = new Float64Array(0);
    this.recordsUsed = 0;
    this.freeRecords = [];
    this.oriented = new Int32Array(0);
    for (let i = 0; i < n; i++) {
      const p = this.orients[i];
      this.recordAt[i] = this.placeRecord(p, -1);
      this.frameKind[i] = this.kindOf(p, this.recordAt[i]!);
    }
    // Every object is new: the whole list is the run to link.
    this.relink(0, 0, n);
    if (hot !== undefined) this.hot = hot;
    else {
      this.hot = new Float64Array(room * HOT_STRIDE);
      for (let i = 0; i < n; i++) clearHotRecord(this.hot, i * HOT_STRIDE);
    }
    this.updateDuration();
  }

  /**
   * Becomes `other` (a SceneMotion adopted aside, in a task of its own, while this one still showed
   * the open scene): every field is taken over, in one step. `other` must not be used afterwards.
   */
  takeFrom(other: SceneMotion): void {
    // Every own field, so a field added later is carried too.
    Object.assign(this, other);
  }

  private place(i: number, slot: number, object: SceneObject, previous: PreparedMotion | undefined): void {
    const m = prepareMotion(object, previous);
    this.motions[i] = m;
    this.sources[i] = object;
    this.durations[i] = m.durationSec;
    const look = prepareLook(object);
    this.lookCount += (look !== undefined ? 1 : 0) - (this.looks[i] !== undefined ? 1 : 0);
    this.looks[i] = look;
    const p = prepareOrientation(object, m);
    carryTarget(p, this.orients[i]);
    this.orients[i] = p;
    this.recordAt[i] = this.placeRecord(p, this.recordAt[i]!);
    this.frameKind[i] = this.kindOf(p, this.recordAt[i]);
    this.fovs[i] = prepareFov(object, DEFAULTS.fovDeg);
    clearHotRecord(this.hot, slot * HOT_STRIDE);
    forgetAhead(this.hot, slot);
  }

  /**
   * After old places [head, head + removed) became new places [head, head + inserted): the list of
   * look-at objects and their targets' indices follow. Indices before the run stay, those after it
   * shift; a target inside the run is looked for there by id, and only a target id that is new to
   * an object is looked for in the whole list. A target that is not in the scene gives −2: the
   * object keeps its last orientation (orient.ts).
   */
  private relink(head: number, removed: number, inserted: number): void {
    const end = head + removed, delta = inserted - removed;
    const list: number[] = [];
    for (const i of this.oriented) {
      if (i < head) list.push(i);
      else if (i >= end) list.push(i + delta);
    }
    for (let i = head; i < head + inserted; i++) {
      const p = this.orients[i];
      if (p !== undefined && p.mode !== MODE_PATH) list.push(i);
    }
    if (list.length === 0 && this.oriented.length === 0) return;
    list.sort((a, b) => a - b);
    this.oriented = Int32Array.from(list);
    let inRun: Map<string, number> | undefined;
    let all: Map<string, number> | undefined;
    const runIndex = (id: string): number => {
      if (inRun === undefined) {
        inRun = new Map();
        for (let k = head; k < head + inserted; k++) inRun.set(this.sources[k]!.id, k);
      }
      return inRun.get(id) ?? -2;
    };
    const anyIndex = (id: string): number => {
      all ??= new Map(this.sources.map((o, k) => [o.id as string, k]));
      return all.get(id) ?? -2;
    };
    for (const i of list) {
      const p = this.orients[i]!;
      const id = p.targetId;
      if (p.mode !== MODE_LOOK_AT || id === undefined) continue;
      let t = p.targetIndex;
      // UNLINKED: a new preparation; −2: not in the old list, so only the run can have brought it.
      if (t === UNLINKED) t = anyIndex(id);
      else if (t === -2 || (t >= head && t < end)) t = runIndex(id);
      else if (t >= end) t += delta;
      // The ids are unique, so this holds; checked all the same, as a wrong index turns an object away.
      if (t >= 0 && this.sources[t]?.id !== id) t = anyIndex(id);
      p.targetIndex = t;
      relinkRecord(p, this.records, this.recordAt[i]!);
    }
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
    const h = this.slots[index]! * HOT_STRIDE;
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
    const holds = this.beginEvaluate(out);
    this.evaluateRange(tSec, out, 0, this.motions.length, holds);
    this.evaluateLookAts(tSec, out);
  }

  /**
   * The start of a whole evaluation into out, which may then be done in parts: evaluateRange over
   * every object (in any number of calls, with what this returns), then evaluateLookAts. A hold
   * writes the same pose every frame: into the buffer the last evaluation wrote, it is written
   * once. The mode is fixed here for the whole evaluation, not per part: a later part must not
   * take `out` for the buffer whose holds it marked.
   */
  beginEvaluate(out: Float32Array | Float64Array): number {
    // Made here, not only when idle time first derives ahead: the records' descent memos live in
    // it (pieces.ts), which frames with no idle time (an export, the engine bench) use too.
    piecesAhead(this.hot, HOT_STRIDE, this.slotsUsed);
    const holds = out === this.posedInto ? POSE_SKIP_HELD : POSE_MARK;
    this.posedInto = out;
    return holds;
  }

  /** Objects [from, to) at tSec into out, `holds` from beginEvaluate; look-at orientations are evaluateLookAts'. */
  evaluateRange(tSec: number, out: Float32Array | Float64Array, from: number, to: number, holds: number): void {
    const motions = this.motions, hot = this.hot, frameKind = this.frameKind, slots = this.slots;
    const records = this.records, recordAt = this.recordAt, orients = this.orients;
    for (let i = from, o = from * POSE_STRIDE; i < to; i++, o += POSE_STRIDE) {
      const h = slots[i]! * HOT_STRIDE;
      const kind = frameKind[i];
      if (kind === FRAME_TYPED) {
        evaluateWithHot(motions[i]!, tSec, hot, h, out, o, holds);
      } else {
        // Oriented: the typed rotation would be overwritten, so it is not worked out.
        evaluatePositionWithHot(motions[i]!, tSec, hot, h, out, o);
        if (kind === FRAME_PATH) orientPath(orients[i]!, records, recordAt[i]!, tSec, hot, h, out, o + 3);
      }
    }
  }

  /** Version 2: the look-at orientations at tSec, once every position at tSec stands in out. */
  evaluateLookAts(tSec: number, out: Float32Array | Float64Array): void {
    const motions = this.motions, hot = this.hot, slots = this.slots;
    const records = this.records, recordAt = this.recordAt, orients = this.orients;
    const oriented = this.oriented;
    for (let k = 0; k < oriented.length; k++) {
      const i = oriented[k]!, ro = recordAt[i]!;
      const target = recordTarget(records, ro);
      orientLookAt(orients[i]!, motions[i]!, records, ro, tSec, hot, slots[i]! * HOT_STRIDE, out, i * POSE_STRIDE, target >= 0 ? out : undefined, target * POSE_STRIDE);
    }
  }

  /** Writes object i's pose only: the cheap refresh after an edit while the playhead stands still. */
  evaluateObject(index: number, tSec: number, out: Float32Array | Float64Array): void {
    const h = this.slots[index]! * HOT_STRIDE;
    const p = this.orients[index];
    if (p === undefined) {
      evaluateWithHot(this.motion(index), tSec, this.hot, h, out, index * POSE_STRIDE);
      return;
    }
    evaluatePositionWithHot(this.motion(index), tSec, this.hot, h, out, index * POSE_STRIDE);
    const target = p.targetIndex;
    if (target >= 0 && target !== index) {
      evaluatePositionWithHot(this.motions[target]!, tSec, this.hot, this.slots[target]! * HOT_STRIDE, TARGET_SCRATCH, 0);
    }
    const pose = target === index ? out : TARGET_SCRATCH;
    const at = target === index ? index * POSE_STRIDE : 0;
    orient(p, this.motions[index]!, this.records, this.recordAt[index]!, tSec, this.hot, h, out, index * POSE_STRIDE, target >= 0 ? pose : undefined, at);
  }

  /**
   * The durations of a run of objects changed: `gone` is the longest of those before, `came` of
   * those after (−∞ for none). Every object is looked at again only where the longest may have
   * gone: an edit of one object at 100,000 scanned them all (0.18 ms per edit in Node, issue 17).
   */
  private runDurationsChanged(gone: number, came: number): void {
    if (gone < this.longestSec) this.longestSec = Math.max(this.longestSec, came);
    else this.updateDuration();
  }

  private updateDuration(): void {
    // A flat scan of a Float64Array: a few microseconds even at 100,000 objects.
    let longest = 0;
    const d = this.durations;
    for (let i = 0; i < this.motions.length; i++) if (d[i]! > longest) longest = d[i]!;
    this.longestSec = longest;
  }
}

/** The per-object tables besides the motion that SceneMotion.adopt takes: scale/colour, orientation, fov. */
export interface ObjectTables {
  readonly looks: (PreparedLook | undefined)[];
  readonly orients: (PreparedOrientation | undefined)[];
  readonly fovs: (Float64Array | undefined)[];
}

/**
 * Fills objects [from, to) of `out` (a new one for all n when not given): what adopt would build,
 * so an open can build it a chunk at a time as the chunks arrive instead of in the swap.
 */
export function prepareObjectTables(objects: readonly SceneObject[], motions: readonly PreparedMotion[], from: number, to: number, out?: ObjectTables): ObjectTables {
  const n = objects.length;
  const t = out ?? { looks: new Array<PreparedLook | undefined>(n), orients: new Array<PreparedOrientation | undefined>(n), fovs: new Array<Float64Array | undefined>(n) };
  for (let i = from; i < to; i++) {
    const o = objects[i]!;
    t.looks[i] = prepareLook(o);
    t.orients[i] = prepareOrientation(o, motions[i]!);
    t.fovs[i] = prepareFov(o, DEFAULTS.fovDeg);
  }
  return t;
}

/** A look-at preparation whose target index is not known yet (relink looks for it in the whole list). */
const UNLINKED = -3;

/**
 * A new look-at preparation of an object: aiming at the same id as its previous one, it takes the
 * previous target index (in the old places, which relink moves); else it is UNLINKED.
 */
function carryTarget(p: PreparedOrientation | undefined, previous: PreparedOrientation | undefined): void {
  if (p?.mode !== MODE_LOOK_AT || p.targetId === undefined) return;
  p.targetIndex = previous?.mode === MODE_LOOK_AT && previous.targetId === p.targetId ? previous.targetIndex : UNLINKED;
}

/**
 * list.splice(at, removed, ...items) without spreading (a spread of 100,000 arguments overflows
 * the stack): a small run is spliced in place, a large one rebuilds the list.
 */
function spliceInto<T>(list: T[], at: number, removed: number, items: readonly T[]): void {
  if (items.length <= 1024) {
    list.splice(at, removed, ...items);
    return;
  }
  const rest = list.slice(at + removed);
  list.length = at;
  for (const x of items) list.push(x);
  for (const x of rest) list.push(x);
}
