// The motion's work ahead of the playhead, done on another thread (app/tables-worker.ts). Playing
// 100,000 objects, a frame poses every object in ~7 ms, but each second of play also enters ~50,000
// segments whose arc-length table was never built (13 µs each on the 2-core machine) and ~200,000
// pieces that are derived from their segment's shape code (2–3 µs each, pieces.ts): 1–1.5 s of
// work per second of play, which the page's frames cannot take on beside the posing (issue 17: no
// task over 50 ms while playing), and the idle time between frames is too short for it.
//
// Both need only the segment's own numbers: its cubic, length and fit tolerance give its shape code
// (buildInverseTable), and with the code a distance gives its piece (pieceAtDistance). So the page
// copies 17 numbers out per segment or piece, and 12 come back: the code, and the piece with the end
// of its window. A worker keeps the tables it builds (BuiltTables), so most pieces are a lookup
// there. The worker runs the same functions on the same doubles, so what it sends is what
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
export const ENTRY_STRIDE = 17;
/** KEY: the segment's name for the worker's BuiltTables (−1: none), the same for every request of it. */
const LENGTH = 12, TOLERANCE = 13, SHAPE = 14, DISTANCE = 15, KEY = 16;
/** Segments per motion a key can name (motion number × this + segment). */
const KEYS_PER_MOTION = 65_536;

/** A batch of `count` entries; the answer comes back in the same buffer, by transfer. */
export interface AheadBatch {
  readonly id: number;
  readonly count: number;
  readonly data: Float64Array;
  /** In an answer: the worker's milliseconds on it. */
  ms?: number;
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

/**
 * The whole tables a worker built, by segment key: [shape code, piece count, pieces…]. A piece asked
 * for again is then looked up (a binary search) instead of derived (2–3 µs), and the table it comes
 * from is the one the code was made from, so it is the derived piece bit for bit (pieces.test.ts).
 * Kept in the worker, not the page: the page's heap keeps one int per segment (pieces.ts). At most
 * `maxNumbers` numbers; the oldest built go first (the playhead has passed them). Only the tables a
 * worker builds anyway are kept (a segment that came with its code gets its piece derived: building
 * its whole table again to keep it costs 4–5 pieces' derivations).
 */
export class BuiltTables {
  private readonly tables = new Map<number, Float64Array>();
  /** Keys in the order they were kept, from `oldest` on (a Map's own order slows down as its front is deleted). */
  private order: number[] = [];
  private oldest = 0;
  private numbers = 0;
  constructor(private readonly maxNumbers = 4_000_000) {}

  get(key: number): Float64Array | undefined {
    return this.tables.get(key);
  }

  /** The table just built into `list` (its pieces from the start), with its code. */
  keep(key: number, shape: number, list: PieceList): Float64Array {
    const table = new Float64Array(2 + list.count * PIECE_STRIDE);
    table[0] = shape;
    table[1] = list.count;
    table.set(list.data.subarray(0, list.count * PIECE_STRIDE), 2);
    const before = this.tables.get(key);
    if (before !== undefined) this.numbers -= before.length;
    else this.order.push(key);
    this.tables.set(key, table);
    this.numbers += table.length;
    while (this.numbers > this.maxNumbers && this.oldest < this.order.length) {
      const old = this.order[this.oldest++]!;
      const t = this.tables.get(old);
      if (t !== undefined) this.numbers -= t.length;
      this.tables.delete(old);
    }
    if (this.oldest > 65_536 && this.oldest * 2 > this.order.length) {
      this.order = this.order.slice(this.oldest);
      this.oldest = 0;
    }
    return table;
  }
}

/**
 * The worker's side: answers each entry of `batch` in place (see ENTRY_STRIDE), from `built` where
 * it has the segment's table; a segment without a code is built (and kept there).
 */
export function answerBatch(batch: AheadBatch, built = new BuiltTables(0)): void {
  const d = batch.data;
  for (let j = 0; j < batch.count; j++) {
    const o = j * ENTRY_STRIDE;
    for (let k = 0; k < ENTRY_STRIDE; k++) entry[k] = d[o + k]!;
    const key = entry[KEY]!;
    let table = key >= 0 ? built.get(key) : undefined;
    let shape = table === undefined ? entry[SHAPE]! : table[0]!;
    if (table === undefined && shape === 0) {
      scratch.count = 0;
      buildInverseTable(entry, 0, entry[LENGTH]!, entry[TOLERANCE]!, scratch);
      shape = scratch.shape === SHAPE_NONE ? 0 : scratch.shape;
      if (shape !== 0 && key >= 0) table = built.keep(key, shape, scratch);
    }
    d[o] = shape;
    const s = entry[DISTANCE]!;
    if (shape === 0 || Number.isNaN(s)) continue;
    if (table !== undefined) {
      pieceOfTable(table, s, entry[LENGTH]!, d, o + 1);
      continue;
    }
    // pieceAtDistance reads the distance from where the piece goes, before it writes the piece.
    d[o + 1] = s;
    pieceAtDistance(entry, 0, LENGTH, shape, d, o + 1, o + 1, o + 1 + PIECE_STRIDE);
  }
}

/** The piece of `table` (BuiltTables) that holds distance s, and its window's end, into out[at..]. */
function pieceOfTable(table: Float64Array, s: number, length: number, out: Float64Array, at: number): void {
  const count = table[1]!;
  let lo = 0, hi = count - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (table[2 + mid * PIECE_STRIDE]! <= s) lo = mid;
    else hi = mid - 1;
  }
  const p = 2 + lo * PIECE_STRIDE;
  for (let k = 0; k < PIECE_STRIDE; k++) out[at + k] = table[p + k]!;
  out[at + PIECE_STRIDE] = lo + 1 < count ? table[p + PIECE_STRIDE]! : length;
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
 * records wait for (takePieces), sends them with `post` to one of `workers` workers (all of one
 * motion's to the same one, which keeps its tables: BuiltTables), and puts each answer where it
 * belongs. At most `tablesInFlight` batches of tables and `piecesInFlight` pieces are unanswered at
 * a time: a worker that falls behind would only answer too late (the frames do that work then).
 */
export class AheadRequests implements SegmentBuilder {
  private nextId = 1;
  private readonly sent = new Map<number, Batch>();
  private tableBatches = 0;
  private piecesSent = 0;
  /** Per worker, the batch being filled. */
  private readonly filling: Batch[] = [];
  private readonly spare: Float64Array[] = [];
  /** Each motion's number: its segments' keys, and which worker gets them. */
  private readonly numbers = new WeakMap<PreparedMotion, number>();
  private nextNumber = 0;
  /** Counts since the start, for the benchmarks: entries sent and answered, pieces given to waiting records, the workers' ms. */
  readonly counts = { tables: 0, pieces: 0, answered: 0, filled: 0, workerMs: 0 };

  constructor(
    private readonly post: (batch: AheadBatch, worker: number) => void,
    private readonly workers = 1,
    private readonly batchSize = 1024,
    private readonly tablesInFlight = 8,
    private readonly piecesInFlight = 32_768,
  ) {
    for (let w = 0; w < workers; w++) this.filling.push(this.fresh());
  }

  get ready(): boolean {
    return this.tableBatches < this.tablesInFlight;
  }

  take(m: PreparedMotion, k: number): void {
    this.add(m, k, Number.NaN, -1, undefined);
  }

  /**
   * Sends up to `max` of the pieces waiting in `ahead` (oldest first) while `more()` says there is
   * time, and flushes; a record of a segment kept as stored pieces gets its piece here (a binary
   * search). Returns how many it took; the others wait in the queue for the next call.
   */
  takePieces(ahead: PiecesAhead, max: number, more: () => boolean = () => true): number {
    let taken = 0;
    // ~0.5–1 µs a piece: `more` is asked every 256, so a frame after which thousands of objects
    // changed piece does not become a long task of its own.
    while (taken < max && this.piecesSent < this.piecesInFlight && ((taken & 255) !== 255 || more())) {
      const slot = nextWaiting(ahead);
      if (slot < 0) break;
      const m = ahead.waiting[slot]!, k = waitingSegment(ahead, slot);
      if (this.add(m, k, waitingDistance(ahead, slot), slot, ahead)) taken++;
      else deriveSlot(ahead, slot);
    }
    this.flush();
    return taken;
  }

  flush(): void {
    for (let w = 0; w < this.workers; w++) this.send(w);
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
    this.counts.workerMs += answer.ms ?? 0;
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

  /** The workers are gone: nothing sent will be answered (frames build and derive what they need). */
  drop(): void {
    this.sent.clear();
    this.tableBatches = 0;
    this.piecesSent = 0;
    for (let w = 0; w < this.workers; w++) this.filling[w] = this.fresh();
  }

  private send(w: number): void {
    const f = this.filling[w]!;
    if (f.count === 0) return;
    this.sent.set(f.id, f);
    if (f.tables) this.tableBatches++;
    this.post({ id: f.id, count: f.count, data: f.data }, w);
    this.filling[w] = this.fresh();
  }

  /** Adds segment k of m to the batch of its worker; false (nothing added) for a piece of a segment kept as stored pieces. */
  private add(m: PreparedMotion, k: number, s: number, slot: number, ahead: PiecesAhead | undefined): boolean {
    const shape = m.pieceShape[k]!;
    if (shape < 0) return false;
    let number = this.numbers.get(m);
    if (number === undefined) {
      number = this.nextNumber++;
      this.numbers.set(m, number);
    }
    const w = number % this.workers;
    let f = this.filling[w]!;
    // A batch holds tables or pieces (only tables count against tablesInFlight), of one PiecesAhead.
    if (f.count > 0 && (f.tables !== (slot < 0) || f.ahead !== ahead)) {
      this.send(w);
      f = this.filling[w]!;
    }
    f.ahead = ahead;
    const o = f.count * ENTRY_STRIDE, so = k * SEG_STRIDE, d = f.data;
    for (let c = 0; c < 12; c++) d[o + c] = m.seg[so + SEG_CUBIC + c]!;
    d[o + LENGTH] = m.seg[so + SEG_LENGTH]!;
    d[o + TOLERANCE] = m.fitTolerance;
    d[o + SHAPE] = shape;
    d[o + DISTANCE] = s;
    d[o + KEY] = k < KEYS_PER_MOTION ? number * KEYS_PER_MOTION + k : -1;
    f.shapes[f.count] = shape;
    f.distances[f.count] = s;
    f.motions.push(m);
    f.segments[f.count] = k;
    f.slots[f.count] = slot;
    f.count++;
    if (slot < 0) this.counts.tables++;
    else {
      this.counts.pieces++;
      this.piecesSent++;
    }
    if (f.count === this.batchSize) this.send(w);
    return true;
  }

  private fresh(): Batch {
    return new Batch(this.nextId++, this.spare.pop() ?? new Float64Array(this.batchSize * ENTRY_STRIDE), this.batchSize);
  }
}
