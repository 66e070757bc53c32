// Builds the arc-length pieces (pieces.ts) of the segments the playhead is about to enter, before
// it enters them. A segment's pieces are otherwise built in the frame that first needs them, and
// at 100,000 objects many objects enter a new segment in the same few frames (their keys are
// reached at about the same time): 0.3–0.8 s frames on a loaded 2-core machine (issue 17). Built
// a slice per frame ahead of the playhead, in the play direction, the same work is spread over
// the frames before. What is not built in time is still built on entry: no frame waits for this
// and no object is ever posed without its pieces. Building order changes nothing in the result:
// pieces stay in segment order, bit for bit the eager ones (pieces.ts).

//
// With a SegmentBuilder (tables-elsewhere.ts: a worker) the scan only hands the segments over and
// the builder's answers arrive later; a span is then "sent", and a segment entered before its
// answer is built on entry as before.

import { ensurePieces, hasPieces } from './pieces.ts';
import { SEG_START, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import type { SceneMotion } from './scene-motion.ts';
import type { SegmentBuilder } from './tables-elsewhere.ts';

/** One scan of every object makes sure of this much more scene time (s): nearer segments are built first. */
export const AHEAD_STEP_SEC = 0.25;
/**
 * The same with a builder elsewhere, which takes a segment in a fraction of the time it takes to
 * build it: a scan reads every object (~0.2 µs each at 100,000 objects), so fewer, wider ones.
 */
export const AHEAD_STEP_SEC_ELSEWHERE = 1;
/** SegmentsAhead.spliced builds the segments of at most this many new objects at once (an edit's task). */
const SPLICED_BUILT_AT_ONCE = 64;

/**
 * The span of scene time around the playhead whose segments are known to have their pieces, and
 * the scan in progress that widens it. Kept between frames; forget() after any change of the motion.
 */
export class SegmentsAhead {
  /** Every segment that overlaps [from, to] has its pieces (empty when from > to). */
  private from = 1;
  private to = 0;
  /** The scan in progress: the span it makes sure of, and the next object to look at. */
  private scanFrom = 0;
  private scanTo = 0;
  private next = -1;
  /** For a builder: the scan takes only segments starting after newAfter and ending before newBefore. */
  private newAfter = -Infinity;
  private newBefore = Infinity;
  /** The span is only the playhead's point (no scan made sure of it yet). */
  private fresh = true;

  /** The motion changed (an edit, a new document): what was known built may not be any more. */
  forget(): void {
    this.from = 1;
    this.to = 0;
    this.next = -1;
  }

  /**
   * An edit replaced objects [head, head + removed) by the motions now at [head, head + inserted)
   * (SceneMotion.sync prepared those afresh, without pieces; every other object kept its motion and
   * its pieces). The span stays known: the new objects' segments in it (and in the window of a scan
   * in progress) are built here, so an edit of one object at 100,000 does not make idle time scan
   * them all again (e2e/scale: 240 ms of scans after each delete). Many objects: forget().
   */
  spliced(motion: SceneMotion, head: number, removed: number, inserted: number): void {
    if (inserted > SPLICED_BUILT_AT_ONCE) {
      this.forget();
      return;
    }
    const scanning = this.next >= 0;
    const from = scanning ? Math.min(this.from, this.scanFrom) : this.from;
    const to = scanning ? Math.max(this.to, this.scanTo) : this.to;
    if (from <= to) for (let i = head; i < head + inserted; i++) eachOverlapping(motion.motion(i), from, to, -Infinity, Infinity, undefined);
    // The scan in progress goes on with the object it would have looked at next, at its new place.
    if (scanning && this.next > head) this.next = this.next >= head + removed ? this.next + inserted - removed : head + inserted;
  }

  /**
   * Builds the pieces of the segments the playhead enters within `reachSec` of tSec going
   * `direction` (1 forward, −1 backward), nearest first (a scan per AHEAD_STEP_SEC), while `more()`
   * says there is time left (it is asked every few objects). Returns how many segments it built,
   * or with a `builder`, handed to it (and flushed before it returns); while the builder takes no
   * more, it builds them itself.
   */
  run(motion: SceneMotion, tSec: number, direction: 1 | -1, reachSec: number, more: () => boolean, builder?: SegmentBuilder): number {
    if (builder === undefined) return this.scan(motion, tSec, direction, reachSec, more, undefined);
    let taken = this.scan(motion, tSec, direction, reachSec, () => builder.ready && more(), builder);
    builder.flush();
    // The builder is behind: the time left builds here, as without it (else the frames where many
    // objects reach a key would build all their tables on entry: e2e/scale, 0.8–1.2 s frames).
    if (!builder.ready) taken += this.scan(motion, tSec, direction, reachSec, more, undefined);
    return taken;
  }

  private scan(motion: SceneMotion, tSec: number, direction: 1 | -1, reachSec: number, more: () => boolean, builder: SegmentBuilder | undefined): number {
    // A scan in progress makes sure of its window too: a playhead that moved into it is not a seek
    // (the scan goes on; starting again would hand a builder the same segments every frame).
    const scanning = this.next >= 0;
    const lo = scanning ? Math.min(this.from, this.scanFrom) : this.from;
    const hi = scanning ? Math.max(this.to, this.scanTo) : this.to;
    if (tSec < lo || tSec > hi) {
      // A seek, a loop's wrap or a first frame: nothing is known around the new playhead.
      this.from = this.to = tSec;
      this.next = -1;
      this.fresh = true;
    }
    let built = 0;
    const n = motion.count;
    for (;;) {
      if (this.next < 0) {
        if ((direction > 0 ? this.to - tSec : tSec - this.from) >= reachSec) return built;
        const step = builder === undefined ? AHEAD_STEP_SEC : AHEAD_STEP_SEC_ELSEWHERE;
        this.scanFrom = direction > 0 ? this.to : this.from - step;
        this.scanTo = direction > 0 ? this.to + step : this.from;
        // A builder keeps no mark of what it was given: a segment that reaches into the span made
        // sure of already was handed over by an earlier scan, so only the others are taken.
        this.newAfter = this.fresh || direction < 0 ? -Infinity : this.to;
        this.newBefore = this.fresh || direction > 0 ? Infinity : this.from;
        this.next = 0;
      }
      while (this.next < n) {
        if (!more()) return built;
        const end = Math.min(n, this.next + 4);
        for (let i = this.next; i < end; i++) {
          // Built here: every segment in the window without pieces; handed over: only those no earlier scan handed over.
          built += builder === undefined
            ? eachOverlapping(motion.motion(i), this.scanFrom, this.scanTo, -Infinity, Infinity, undefined)
            : eachOverlapping(motion.motion(i), this.scanFrom, this.scanTo, this.newAfter, this.newBefore, builder);
        }
        this.next = end;
      }
      this.next = -1;
      this.fresh = false;
      this.from = Math.min(this.from, this.scanFrom);
      this.to = Math.max(this.to, this.scanTo);
    }
  }
}

/**
 * m's segments that overlap [a, b], have no pieces yet, start after `after` and end before `before`:
 * handed to `builder`, or without one built here; returns how many.
 */
function eachOverlapping(m: PreparedMotion, a: number, b: number, after: number, before: number, builder: SegmentBuilder | undefined): number {
  const segs = m.keyCount - 1, seg = m.seg;
  let count = 0;
  for (let k = 0; k < segs; k++) {
    const start = seg[k * SEG_STRIDE + SEG_START]!;
    if (start > b) break;
    // Segment k is travelled from its start to the next one's (the last to the motion's end).
    const endSec = k + 1 < segs ? seg[(k + 1) * SEG_STRIDE + SEG_START]! : m.durationSec;
    if (endSec < a || !(start > after) || !(endSec < before) || hasPieces(m, k)) continue;
    if (builder === undefined) ensurePieces(m, k);
    else builder.take(m, k);
    count++;
  }
  return count;
}
