// The arc-length pieces of a segment are built when the playhead (or a query) first needs them,
// not when the object is prepared: preparing computes lengths and timing only (a few µs per
// segment), and the degree-7 inverse u(s) (timing/inverse-table.ts, about 25 µs per segment)
// waits until the segment is entered. A segment whose pieces are not built yet has none:
// pieceStart[i] === pieceStart[i + 1]; a built one has at least one. Pieces stay in segment order
// whatever order the segments are entered in, so a fully entered motion holds exactly the array an
// eager preparation would (the same pieces, bit for bit).

import { PIECE_STRIDE, PieceList, buildInverseTable } from '../timing/inverse-table.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';

// One segment's pieces are built here, then copied into the motion at their place (prepare and
// playback are single-threaded and do not re-enter).
const scratch = new PieceList();

/** Whether segment i of m has its arc-length pieces. */
export function hasPieces(m: PreparedMotion, i: number): boolean {
  return m.pieceStart[i] !== m.pieceStart[i + 1];
}

/**
 * Builds segment i's pieces if it has none yet, and inserts them in order (m.pieces is replaced by
 * an array one segment longer; pieceStart after i shifts). Allocates once per segment, never per frame.
 */
export function ensurePieces(m: PreparedMotion, i: number): void {
  const ps = m.pieceStart;
  if (ps[i] !== ps[i + 1]) return;
  scratch.count = 0;
  const so = i * SEG_STRIDE;
  const count = buildInverseTable(m.seg, so + SEG_CUBIC, m.seg[so + SEG_LENGTH]!, m.fitTolerance, scratch);
  const at = ps[i]! * PIECE_STRIDE, added = count * PIECE_STRIDE;
  const old = m.pieces;
  const grown = new Float64Array(old.length + added);
  grown.set(old.subarray(0, at));
  grown.set(scratch.data.subarray(0, added), at);
  grown.set(old.subarray(at), at + added);
  m.pieces = grown;
  for (let k = i + 1; k < ps.length; k++) ps[k] = ps[k]! + count;
}

/** Builds every segment's pieces that is not built yet (a played-through motion; bench and tests). */
export function ensureAllPieces(m: PreparedMotion): void {
  for (let i = 0; i < m.keyCount - 1; i++) ensurePieces(m, i);
}
