// The arc-length pieces of a segment are not kept: a segment keeps only the shape of its halving,
// one int (timing/inverse-table.ts), and the piece the playhead is in is derived from it when the
// playhead (or a query) enters that piece, the same numbers bit for bit as the built table's. So a
// played-through scene holds no more than a prepared one (10,000 objects × 8 keys: 30 MB, where
// keeping every table took 65 MB), and a segment entered again builds no table.
//
// The shape comes from building the segment's whole table once, on its first entry (buildAhead does
// it in idle time). Deriving a piece costs a few µs (its arc lengths), so a scene derives the piece
// each object needs next in idle time too (PiecesAhead, below) and a frame copies it. A segment whose
// pieces a shape cannot give (more than 15 pieces, a piece kept as a straight line or unfitted at
// the depth limit: 19 of the bench scene's 70,000) keeps its pieces instead, in `storedPieces`.
//
// pieceShape[i]: 0 until segment i is built; ≥ 2 its shape code; < 0 its pieces are stored at
// storedPieces[−code − 1]: their count, then PIECE_STRIDE numbers each.

import { DESCENT_STRIDE, PIECE_STRIDE, PieceList, SHAPE_NONE, buildInverseTable, pieceAtDistance } from '../timing/inverse-table.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';

// One segment's table is built here (prepare and playback are single-threaded and do not re-enter).
const scratch = new PieceList();

/** Whether segment i of m has been built (its shape, or its stored pieces, are known). */
export function hasPieces(m: PreparedMotion, i: number): boolean {
  return m.pieceShape[i] !== 0;
}

/**
 * Builds segment i's table if it was never built, and keeps its shape (or, rarely, its pieces).
 * Allocates once per segment (a stored segment grows storedPieces), never per frame.
 */
export function ensurePieces(m: PreparedMotion, i: number): void {
  if (m.pieceShape[i] !== 0) return;
  scratch.count = 0;
  const so = i * SEG_STRIDE;
  const count = buildInverseTable(m.seg, so + SEG_CUBIC, m.seg[so + SEG_LENGTH]!, m.fitTolerance, scratch);
  if (scratch.shape !== SHAPE_NONE) {
    m.pieceShape[i] = scratch.shape;
    return;
  }
  const old = m.storedPieces;
  const grown = new Float64Array(old.length + 1 + count * PIECE_STRIDE);
  grown.set(old);
  grown[old.length] = count;
  grown.set(scratch.data.subarray(0, count * PIECE_STRIDE), old.length + 1);
  m.storedPieces = grown;
  m.pieceShape[i] = -(old.length + 1);
}

/**
 * Segment i's shape code, built elsewhere (tables-elsewhere.ts) from the same numbers: kept if the
 * segment is still unbuilt. 0 (no code: its pieces must be stored) builds it here.
 */
export function adoptShape(m: PreparedMotion, i: number, shape: number): void {
  if (m.pieceShape[i] !== 0) return;
  if (shape === 0) ensurePieces(m, i);
  else m.pieceShape[i] = shape;
}

/** Builds every segment that was never built (bench and tests: a played-through motion). */
export function ensureAllPieces(m: PreparedMotion): void {
  for (let i = 0; i < m.keyCount - 1; i++) ensurePieces(m, i);
}

/**
 * The piece of segment i that holds distance s = io[sAt] (the last piece starting at or before s):
 * its PIECE_STRIDE numbers into io[pieceAt..] and the end of its window (the next piece's start, or
 * the segment's length for the last) into io[endAt]. Builds the segment first if it never was.
 * When io is a scene's hot records (PiecesAhead), the piece is copied from the one derived ahead for
 * this record if that is it, and the piece after it is asked for next.
 * Numbers go through io, not as arguments: playback calls this and allocates nothing.
 */
export function writePiece(m: PreparedMotion, i: number, io: Float64Array, sAt: number, pieceAt: number, endAt: number): void {
  const ahead = aheadOf.get(io);
  // The record that holds these offsets.
  const slot = ahead === undefined ? -1 : Math.floor(sAt / ahead.recordStride);
  if (ahead === undefined || slot >= ahead.records) {
    derivePiece(m, i, io, sAt, pieceAt, endAt, undefined, 0);
    return;
  }
  const d = ahead.data, a = slot * AHEAD_STRIDE, s = io[sAt]!;
  if (ahead.owners[slot] === m && d[a] === i && s >= d[a + 1]! && s < d[a + 1 + PIECE_STRIDE]!) {
    for (let k = 0; k < PIECE_STRIDE; k++) io[pieceAt + k] = d[a + 1 + k]!;
    io[endAt] = d[a + 1 + PIECE_STRIDE]!;
    ahead.found++;
  } else {
    derivePiece(m, i, io, sAt, pieceAt, endAt, ahead, slot);
  }
  // This record needs the piece next that the playhead meets next. Going forward: from this
  // window's end, or the next segment's first. Going backward: the piece before this window's
  // start (an s just below it), or the previous segment's last (at its length). It waits in the
  // queue for deriveAhead (written here, not passed: no boxing).
  let next = i, from: number;
  if (ahead.direction < 0) {
    const start = io[pieceAt]!;
    if (start > 0) from = start * (1 - 2 ** -52); // below start by at least an ulp, above the piece before's start
    else {
      next = i - 1;
      if (next < 0) return;
      from = m.seg[next * SEG_STRIDE + SEG_LENGTH]!;
    }
  } else {
    from = io[endAt]!;
    if (!(from < m.seg[i * SEG_STRIDE + SEG_LENGTH]!)) {
      next = i + 1;
      from = 0;
    }
    if (next >= m.keyCount - 1) return;
  }
  d[a] = next;
  d[a + 1] = from;
  ahead.owners[slot] = undefined;
  if (ahead.inQueue[slot] === 0) {
    ahead.inQueue[slot] = 1;
    ahead.queue[(ahead.queueHead + ahead.queued) % ahead.records] = slot;
    ahead.queued++;
  }
  ahead.waiting[slot] = m;
}

/**
 * Segment i's piece at io[sAt] into io (writePiece's arguments). With `ahead`, record `slot`'s
 * descent memo there is used and kept (pieceAtDistance): it holds motion m's segment i, or is
 * cleared for it first.
 */
function derivePiece(m: PreparedMotion, i: number, io: Float64Array, sAt: number, pieceAt: number, endAt: number, ahead: PiecesAhead | undefined, slot: number): void {
  ensurePieces(m, i);
  const so = i * SEG_STRIDE;
  const shape = m.pieceShape[i]!;
  if (shape > 0) {
    if (ahead === undefined) {
      pieceAtDistance(m.seg, so + SEG_CUBIC, so + SEG_LENGTH, shape, io, sAt, pieceAt, endAt);
      return;
    }
    if (ahead.descentOwner[slot] !== m || ahead.descentSegment[slot] !== i) {
      ahead.descentOwner[slot] = m;
      ahead.descentSegment[slot] = i;
      ahead.descent.fill(-1, slot * DESCENT_STRIDE, (slot + 1) * DESCENT_STRIDE);
    }
    pieceAtDistance(m.seg, so + SEG_CUBIC, so + SEG_LENGTH, shape, io, sAt, pieceAt, endAt, ahead.descent, slot * DESCENT_STRIDE);
    return;
  }
  // A stored segment: a binary search over its pieces' starts.
  const pieces = m.storedPieces, s = io[sAt]!;
  const first = -shape, count = pieces[first - 1]!;
  let lo = 0, hi = count - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (pieces[first + mid * PIECE_STRIDE]! <= s) lo = mid;
    else hi = mid - 1;
  }
  const p = first + lo * PIECE_STRIDE;
  const end = lo + 1 < count ? pieces[p + PIECE_STRIDE]! : m.seg[so + SEG_LENGTH]!;
  for (let k = 0; k < PIECE_STRIDE; k++) io[pieceAt + k] = pieces[p + k]!;
  io[endAt] = end;
}

/** Per record: the segment, the piece (PIECE_STRIDE numbers), the end of its window. */
const AHEAD_STRIDE = PIECE_STRIDE + 2;

/**
 * Pieces derived ahead for a scene's hot records (SceneMotion), one per record: the piece its
 * playhead needs next, in the direction of play (`direction`). A frame that leaves its piece asks for the next (writePiece
 * queues it), idle time derives it (deriveWaiting), and the frame that reaches it copies it instead
 * of deriving it (several µs). 12 numbers per record; a piece belongs to one motion and segment.
 */
export class PiecesAhead {
  /** Per record: the segment, the piece, its window's end; while waiting: the segment and the s asked for. */
  readonly data: Float64Array;
  /** The motion whose piece data holds, undefined while it waits. */
  readonly owners: (PreparedMotion | undefined)[];
  /** The motion a waiting record's piece is for (undefined: not waiting). */
  readonly waiting: (PreparedMotion | undefined)[];
  /** Waiting records, oldest first (a ring of `queued` from queueHead), each at most once. */
  readonly queue: Int32Array;
  /** Per record: 1 while it is in the queue (a forgotten one stays there until its turn). */
  readonly inQueue: Uint8Array;
  queueHead = 0;
  queued = 0;
  /** 1: the pieces asked for are the next going forward; −1: going backward (SceneMotion.setAheadDirection). */
  direction = 1;
  /** Pieces the frames took from those derived ahead, since this was made (tests, benchmarks). */
  found = 0;
  /**
   * Per record: the left-half lengths of the last descent to a piece (DESCENT_STRIDE numbers,
   * pieceAtDistance's memo), of segment descentSegment[slot] of motion descentOwner[slot]: frames
   * and idle time derive one record's pieces in order, and neighbours share the upper halvings.
   */
  readonly descent: Float64Array;
  readonly descentOwner: (PreparedMotion | undefined)[];
  readonly descentSegment: Int32Array;
  constructor(readonly recordStride: number, readonly records: number) {
    this.descent = new Float64Array(records * DESCENT_STRIDE);
    this.descentOwner = new Array<PreparedMotion | undefined>(records).fill(undefined);
    this.descentSegment = new Int32Array(records);
    this.data = new Float64Array(records * AHEAD_STRIDE);
    this.owners = new Array<PreparedMotion | undefined>(records).fill(undefined);
    this.waiting = new Array<PreparedMotion | undefined>(records).fill(undefined);
    this.queue = new Int32Array(records);
    this.inQueue = new Uint8Array(records);
  }
}

/** The PiecesAhead of a scene's hot records, by the array that holds them. */
const aheadOf = new WeakMap<Float64Array, PiecesAhead>();

/**
 * The PiecesAhead for `hot` (records of `recordStride` numbers), with room for `records` of them
 * and some more: made on first use, and again when the scene's hot array was replaced or has more
 * records in use than that room
 * (frames then derive their pieces until idle time has derived the next ones).
 */
export function piecesAhead(hot: Float64Array, recordStride: number, records: number): PiecesAhead {
  const known = aheadOf.get(hot);
  if (known !== undefined && known.records >= records) return known;
  // With room for more, as the hot records have (SceneMotion.adopt): at 100,000 objects a new one
  // is ~12 MB to clear, and it drops every piece derived ahead; adding an object should cost neither.
  const ahead = new PiecesAhead(recordStride, records + Math.max(16, records >> 4));
  aheadOf.set(hot, ahead);
  return ahead;
}

/** Derives up to `max` of the pieces waiting in `ahead`, oldest first. Returns how many. */
export function deriveWaiting(ahead: PiecesAhead, max: number): number {
  let done = 0;
  while (done < max) {
    const slot = nextWaiting(ahead);
    if (slot < 0) break;
    deriveSlot(ahead, slot);
    done++;
  }
  return done;
}

/**
 * Takes the oldest record off `ahead`'s queue that still waits for its piece and returns it (−1 when
 * none does). It goes on waiting (`waiting[slot]`) until deriveSlot or fillSlot gives it its piece.
 */
export function nextWaiting(ahead: PiecesAhead): number {
  while (ahead.queued > 0) {
    const slot = ahead.queue[ahead.queueHead]!;
    ahead.queueHead = (ahead.queueHead + 1) % ahead.records;
    ahead.queued--;
    ahead.inQueue[slot] = 0;
    if (ahead.waiting[slot] !== undefined) return slot; // else forgotten while it waited
  }
  return -1;
}

/** Derives the piece record `slot` waits for, here. */
export function deriveSlot(ahead: PiecesAhead, slot: number): void {
  const m = ahead.waiting[slot];
  if (m === undefined) return;
  ahead.waiting[slot] = undefined;
  const d = ahead.data, a = slot * AHEAD_STRIDE;
  // The s asked for sits where the piece goes: derivePiece reads it before it writes the piece.
  derivePiece(m, d[a]! | 0, d, a + 1, a + 1, a + 1 + PIECE_STRIDE, ahead, slot);
  ahead.owners[slot] = m;
}

/** The segment record `slot` waits for a piece of (read it before the record is given one). */
export function waitingSegment(ahead: PiecesAhead, slot: number): number {
  return ahead.data[slot * AHEAD_STRIDE]! | 0;
}

/** The distance record `slot` waits for the piece at. */
export function waitingDistance(ahead: PiecesAhead, slot: number): number {
  return ahead.data[slot * AHEAD_STRIDE + 1]!;
}

/**
 * Gives record `slot` the piece derived elsewhere (tables-elsewhere.ts) for motion m's segment k at
 * distance s: PIECE_STRIDE numbers and the window's end from piece[at..]. Only while the record still
 * waits for exactly that (a frame that needed it first derived it itself and asked for the next).
 * Returns whether it was taken.
 */
export function fillSlot(ahead: PiecesAhead, slot: number, m: PreparedMotion, k: number, s: number, piece: Float64Array, at: number): boolean {
  const d = ahead.data, a = slot * AHEAD_STRIDE;
  if (slot >= ahead.records || ahead.waiting[slot] !== m || d[a] !== k || d[a + 1] !== s) return false;
  ahead.waiting[slot] = undefined;
  for (let j = 0; j <= PIECE_STRIDE; j++) d[a + 1 + j] = piece[at + j]!;
  ahead.owners[slot] = m;
  return true;
}

/**
 * Record `slot` of `hot` was given another preparation or freed: its piece derived ahead and its
 * wait are dropped (they would keep the old motion alive, and could never be used).
 */
export function forgetAhead(hot: Float64Array, slot: number): void {
  const ahead = aheadOf.get(hot);
  if (ahead === undefined || slot >= ahead.records) return;
  ahead.owners[slot] = undefined;
  ahead.waiting[slot] = undefined;
  ahead.descentOwner[slot] = undefined;
}
