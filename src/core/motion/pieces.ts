// The arc-length pieces of a segment are not kept: a segment keeps only the shape of its halving,
// one int (timing/inverse-table.ts), and the piece the playhead is in is derived from it when the
// playhead (or a query) enters that piece, the same numbers bit for bit as the built table's. So a
// played-through scene holds no more than a prepared one (10,000 objects × 8 keys: 31 MB, not 65 MB
// with every piece kept), and a segment entered again costs no rebuild of its table.
//
// The shape comes from building the segment's whole table once, on its first entry (about 25 µs
// per segment; buildAhead does it in idle time). A segment whose pieces a shape cannot give (more
// than 15 pieces, a piece kept as a straight line or unfitted at the depth limit: a few in 10,000)
// keeps its pieces instead, in `storedPieces`.
//
// pieceShape[i]: 0 until segment i is built; ≥ 2 its shape code; < 0 its pieces are stored at
// storedPieces[−code − 1]: their count, then PIECE_STRIDE numbers each.

import { PIECE_STRIDE, PieceList, SHAPE_NONE, buildInverseTable, pieceAtDistance } from '../timing/inverse-table.ts';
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

/** Builds every segment that was never built (bench and tests: a played-through motion). */
export function ensureAllPieces(m: PreparedMotion): void {
  for (let i = 0; i < m.keyCount - 1; i++) ensurePieces(m, i);
}

/**
 * The piece of segment i that holds distance s = io[sAt] (the last piece starting at or before s):
 * its PIECE_STRIDE numbers into io[pieceAt..] and the end of its window (the next piece's start, or
 * the segment's length for the last) into io[endAt]. Builds the segment first if it never was.
 * Numbers go through io, not as arguments: playback calls this and allocates nothing.
 */
export function writePiece(m: PreparedMotion, i: number, io: Float64Array, sAt: number, pieceAt: number, endAt: number): void {
  ensurePieces(m, i);
  const so = i * SEG_STRIDE;
  const shape = m.pieceShape[i]!;
  if (shape > 0) {
    pieceAtDistance(m.seg, so + SEG_CUBIC, m.seg[so + SEG_LENGTH]!, shape, io, sAt, pieceAt, endAt);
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
  io[endAt] = lo + 1 < count ? pieces[p + PIECE_STRIDE]! : m.seg[so + SEG_LENGTH]!;
  for (let k = 0; k < PIECE_STRIDE; k++) io[pieceAt + k] = pieces[p + k]!;
}
