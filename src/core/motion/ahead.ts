// Builds the arc-length pieces (pieces.ts) of the segments the playhead is about to enter, before
// it enters them. A segment's pieces are otherwise built in the frame that first needs them, and
// at 100,000 objects many objects enter a new segment in the same few frames (their keys are
// reached at about the same time): 0.3–0.8 s frames on a loaded 2-core machine (issue 17). Built
// a slice per frame ahead of the playhead, in the play direction, the same work is spread over
// the frames before. What is not built in time is still built on entry: no frame waits for this
// and no object is ever posed without its pieces. Building order changes nothing in the result:
// pieces stay in segment order, bit for bit the eager ones (pieces.ts).

import { ensurePieces, hasPieces } from './pieces.ts';
import { SEG_START, SEG_STRIDE } from './prepared-motion.ts';
import type { SceneMotion } from './scene-motion.ts';

/** One scan of every object makes sure of this much more scene time (s): nearer segments are built first. */
export const AHEAD_STEP_SEC = 0.25;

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

  /** The motion changed (an edit, a new document): what was known built may not be any more. */
  forget(): void {
    this.from = 1;
    this.to = 0;
    this.next = -1;
  }

  /**
   * Builds the pieces of the segments the playhead enters within `reachSec` of tSec going
   * `direction` (1 forward, −1 backward), nearest first (a scan per AHEAD_STEP_SEC), while `more()`
   * says there is time left (it is asked every few objects). Returns how many segments it built.
   */
  run(motion: SceneMotion, tSec: number, direction: 1 | -1, reachSec: number, more: () => boolean): number {
    if (tSec < this.from || tSec > this.to) {
      // A seek, a loop's wrap or a first frame: nothing is known around the new playhead.
      this.from = this.to = tSec;
      this.next = -1;
    }
    let built = 0;
    const n = motion.count;
    for (;;) {
      if (this.next < 0) {
        if ((direction > 0 ? this.to - tSec : tSec - this.from) >= reachSec) return built;
        this.scanFrom = direction > 0 ? this.to : this.from - AHEAD_STEP_SEC;
        this.scanTo = direction > 0 ? this.to + AHEAD_STEP_SEC : this.from;
        this.next = 0;
      }
      while (this.next < n) {
        if (!more()) return built;
        const end = Math.min(n, this.next + 4);
        for (let i = this.next; i < end; i++) built += buildOverlapping(motion, i, this.scanFrom, this.scanTo);
        this.next = end;
      }
      this.next = -1;
      this.from = Math.min(this.from, this.scanFrom);
      this.to = Math.max(this.to, this.scanTo);
    }
  }
}

/** Builds object i's segments that overlap [a, b] and have no pieces yet; returns how many. */
function buildOverlapping(motion: SceneMotion, i: number, a: number, b: number): number {
  const m = motion.motion(i);
  const segs = m.keyCount - 1, seg = m.seg;
  let built = 0;
  for (let k = 0; k < segs; k++) {
    const start = seg[k * SEG_STRIDE + SEG_START]!;
    if (start > b) break;
    // Segment k is travelled from its start to the next one's (the last to the motion's end).
    const endSec = k + 1 < segs ? seg[(k + 1) * SEG_STRIDE + SEG_START]! : m.durationSec;
    if (endSec < a || hasPieces(m, k)) continue;
    ensurePieces(m, k);
    built++;
  }
  return built;
}
