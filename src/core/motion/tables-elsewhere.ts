// The motion's work ahead of the playhead, done on another thread (app/tables-worker.ts). Playing
// 100,000 objects, a frame poses every object in ~7 ms, but each second of play also enters ~50,000
// segments whose arc-length table was never built (13 µs each on the 2-core machine) and ~150,000
// pieces that are derived from their segment's shape code (2–3 µs each, pieces.ts): 1–1.5 s of
// work per second of play, which the page's frames cannot take on beside the posing (issue 17: no
// task over 50 ms while playing), and the idle time between frames is too short for it.
//
// Both need only the segment's own numbers: its cubic, length and fit tolerance give its shape code
// (buildInverseTable), and with the code a distance gives its piece (pieceAtDistance). So the page
// copies 16 numbers out per segment or piece, and 12 come back: the code, and the piece with the end
// of its window. The worker runs the same functions on the same doubles, so what it sends is what
// ensurePieces would keep and derivePiece would write, bit for bit.
//
// A segment the frame enters before its answer came is built on entry, and a piece a frame reaches
// first is derived there, as without a worker; an answer for a segment already built, for a motion
// an edit replaced, or for a piece no record waits for any more changes nothing.

import { PIECE_STRIDE, PieceList, SHAPE_NONE, buildInverseTable, pieceAtDistance } from '../timing/inverse-table.ts';
import { adoptShape, deriveSlot, fillSlot, nextWaiting, waitingDistance, waitingSegment, type PiecesAhead } from './pieces.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';

/**
 * Numbers per entry of a batch: the 12 cubic coefficients, the length, the fit tolerance, the
 * segment's shape code (0: build the table first) and the distance whose piece is asked for (NaN:
 * the table only). The answer is written over the entry: the code (0: none, SHAPE_NONE), then for a
 * piece its PIECE_STRIDE numbers and the end of its window.
 */
export const ENTRY_STRIDE = 16;
const LENGTH = 12, TOLERANCE = 13, SHAPE = 14, DISTANCE = 15;

/** A batch of `count` entries; the answer comes back in the same buffer, by transfer. */
export interface AheadBatch {
  readonly id: number;
  readonly count: number;
  readonly data: Float64Array;
}

/** Whether a batch holds tables only (no piece asked for): the worker answers batches of pieces first. */
export function isTableBatch(batch: AheadBatch): boolean {
  return batch.count > 0 && Number.isNaN(batch.data[DISTANCE]!);
}

/** Takes the segments ahead to be built elsewhere (SegmentsAhead.run). */
export interface SegmentBuilder {
  /** Segment k of m has no pieces: build it. */
  take(m: PreparedMotion, k: number): void;
  /** Whether it takes more segments now (false: the scan stops and goes on in a later call). */
  readonly ready: boolean;
  /** Sends what it took since the last flush. */
  flush(): void;
}

const scratch = new PieceList();
const entry = new Float64Array(ENTRY_STRIDE);

/** The worker's side: answers each entry of `batch` in place (see ENTRY_STRIDE). */
export function answerBatch(batch: AheadBatch): void {
  const d = batch.data;
  for (let j = 0; j < batch.count; j++) {
    const o = j * ENTRY_STRIDE;
    for (let k = 0; k < ENTRY_STRIDE; k++) entry[k] = d[o + k]!;
    let shape = entry[SHAPE]!;
    if (shape === 0) {
      scratch.count = 0;
      buildInverseTable(entry, 0, entry[LENGTH]!, entry[TOLERANCE]!, scratch);
      shape = scratch.shape === SHAPE_NONE ? 0 : scratch.shape;
    }
    d[o] = shape;
    if (shape === 0 || Number.isNaN(entry[DISTANCE]!)) continue;
    // pieceAtDistance reads the distance from where the piece goes, before it writes the piece.
    d[o + 1] = entry[DISTANCE]!;
    pieceAtDistance(entry, 0, LENGTH, shape, d, o + 1, o + 1, o + 1 + PIECE_STRIDE);
  }
}

/** A batch as the page fills and keeps it: per entry the motion, segment, distance and record. */
class Batch {
  count = 0;
  readonly motions: PreparedMotion[] = [];
  readonly segments: Int32Array;
  readonly distances: Float64Array;
  /** Per entry the segment's shape code when it was sent (0: the worker builds its table). */
  readonly shapes: Int32Array;
  /** Per entry the record waiting for its piece, −1 for a table only. */
  readonly slots: Int32Array;
  /** The PiecesAhead those records are in. */
  ahead: PiecesAhead | undefined;
  constructor(readonly id: number, readonly data: Float64Array, size: number) {
    this.segments = new Int32Array(size);
    this.distances = new Float64Array(size);
    this.shapes = new Int32Array(size);
    this.slots = new Int32Array(size);
  }
  get tables(): boolean {
    return this.slots[0]! < 0;
  }
}

/**
 * The page's side: fills batches with segments to build (take, from SegmentsAhead) and pieces the
 * records wait for (takePieces), sends them with `post`, and puts each answer where it belongs. At
 * most `tablesInFlight` batches of tables ahead are unanswered at a time (the worker answers in
 * order, and pieces, which are needed sooner, should not wait behind far-off tables).
 */
export class AheadRequests implements SegmentBuilder {
  private nextId = 1;
  private readonly sent = new Map<number, Batch>();
  private tableBatches = 0;
  private piecesSent = 0;
  private filling: Batch;
  private readonly spare: Float64Array[] = [];
  /** Counts since the start, for the benchmarks: entries sent and answered, pieces given to waiting records. */
  readonly counts = { tables: 0, pieces: 0, answered: 0, filled: 0 };

  constructor(
    private readonly post: (batch: AheadBatch) => void,
    private readonly batchSize = 256,
    private readonly tablesInFlight = 16,
    private readonly piecesInFlight = 16_384,
  ) {
    this.filling = this.fresh();
  }

  get ready(): boolean {
    return this.tableBatches < this.tablesInFlight;
  }

  /** Batches sent and not answered yet. */
  get inFlight(): number {
    return this.sent.size;
  }

  take(m: PreparedMotion, k: number): void {
    this.add(m, k, Number.NaN, -1);
  }

  /**
   * Sends up to `max` of the pieces waiting in `ahead` (oldest first), and flushes; a record of a
   * segment kept as stored pieces gets its piece here (a binary search). Returns how many it took.
   */
  takePieces(ahead: PiecesAhead, max: number): number {
    let taken = 0;
    // A worker that falls behind answers too late to be of use (the frames derive those pieces
    // themselves): past this many unanswered, the records wait in the queue for the next call.
    while (taken < max && this.piecesSent < this.piecesInFlight) {
      const slot = nextWaiting(ahead);
      if (slot < 0) break;
      const m = ahead.waiting[slot]!, k = waitingSegment(ahead, slot);
      if (m.pieceShape[k]! < 0) {
        deriveSlot(ahead, slot);
        continue;
      }
      if (this.filling.ahead !== ahead && this.filling.ahead !== undefined) this.flush();
      this.filling.ahead = ahead;
      this.add(m, k, waitingDistance(ahead, slot), slot);
      taken++;
    }
    this.flush();
    return taken;
  }

  flush(): void {
    const f = this.filling;
    if (f.count === 0) return;
    this.sent.set(f.id, f);
    if (f.tables) this.tableBatches++;
    else this.piecesSent += f.count;
    this.post({ id: f.id, count: f.count, data: f.data });
    this.filling = this.fresh();
  }

  /** An answer came (`data` is the batch's buffer, given back): each entry goes where it belongs. */
  receive(answer: AheadBatch): void {
    const batch = this.sent.get(answer.id);
    if (batch === undefined) return;
    this.sent.delete(answer.id);
    if (batch.tables) this.tableBatches--;
    else this.piecesSent -= batch.count;
    const d = answer.data;
    this.counts.answered += batch.count;
    for (let j = 0; j < batch.count; j++) {
      const o = j * ENTRY_STRIDE, m = batch.motions[j]!, k = batch.segments[j]!, slot = batch.slots[j]!;
      const shape = d[o]!;
      // A piece of a segment that had its code when it was sent needs only the piece.
      if (batch.shapes[j] === 0) adoptShape(m, k, shape);
      if (slot < 0 || batch.ahead === undefined) continue;
      // A segment with no code has stored pieces now (adoptShape built it): derive the piece here.
      if (shape === 0) deriveSlot(batch.ahead, slot);
      else if (fillSlot(batch.ahead, slot, m, k, batch.distances[j]!, d, o + 1)) this.counts.filled++;
    }
    if (this.spare.length < 8) this.spare.push(d);
  }

  /** The worker is gone: nothing sent will be answered (frames build and derive what they need). */
  drop(): void {
    this.sent.clear();
    this.tableBatches = 0;
    this.piecesSent = 0;
    this.filling = this.fresh();
  }

  private add(m: PreparedMotion, k: number, s: number, slot: number): void {
    let f = this.filling;
    // A batch holds tables or pieces, not both (only tables count against tablesInFlight).
    if (f.count > 0 && f.tables !== (slot < 0)) {
      this.flush();
      f = this.filling;
    }
    const o = f.count * ENTRY_STRIDE, so = k * SEG_STRIDE, d = f.data;
    for (let c = 0; c < 12; c++) d[o + c] = m.seg[so + SEG_CUBIC + c]!;
    d[o + LENGTH] = m.seg[so + SEG_LENGTH]!;
    d[o + TOLERANCE] = m.fitTolerance;
    const shape = m.pieceShape[k]!;
    d[o + SHAPE] = shape;
    f.shapes[f.count] = shape;
    d[o + DISTANCE] = s;
    f.distances[f.count] = s;
    f.motions.push(m);
    f.segments[f.count] = k;
    f.slots[f.count] = slot;
    f.count++;
    if (slot < 0) this.counts.tables++;
    else this.counts.pieces++;
    if (f.count === this.batchSize) this.flush();
  }

  private fresh(): Batch {
    return new Batch(this.nextId++, this.spare.pop() ?? new Float64Array(this.batchSize * ENTRY_STRIDE), this.batchSize);
  }
}
