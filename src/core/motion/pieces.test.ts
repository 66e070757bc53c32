// Lazy arc-length pieces (pieces.ts): preparing builds none, entering a segment builds its own,
// and a lazily built motion plays bit for bit as one whose pieces were all built up front.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject, objectArb } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { PIECE_STRIDE, PieceList, buildInverseTable } from '../timing/inverse-table.ts';
import { evaluatePose } from './evaluate.ts';
import { ensureAllPieces, ensurePieces, hasPieces } from './pieces.ts';
import { prepareMotion } from './prepare.ts';
import { SEG_CUBIC, SEG_DURATION, SEG_LENGTH, SEG_START, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { parameterAtDistance } from './query.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';

const wavy = (count: number, id = 'w'): SceneObject =>
  makeObject(Array.from({ length: count }, (_, i) => key([i * 3, Math.sin(i * 1.7) * 5, Math.cos(i * 0.9) * 6], { speed: 2 + (i % 3) })), 'catmull-rom', 'euler', id);

const built = (m: PreparedMotion) => Array.from({ length: m.keyCount - 1 }, (_, i) => hasPieces(m, i));

/** The playhead's path: forward in frames, backward, then seeks to random times (some past the end). */
function playheadTimes(duration: number, seeds: readonly number[]): number[] {
  const times: number[] = [];
  for (let f = 0; f <= 90; f++) times.push((f / 90) * duration * 1.05);
  for (let f = 90; f >= 0; f--) times.push((f / 90) * duration);
  for (const x of seeds) times.push(x * duration * 1.2 - 0.1 * duration);
  return times;
}

/** The whole table built the eager way: every segment in order, straight from inverse-table.ts. */
function eagerTable(m: PreparedMotion): { pieces: number[]; starts: number[] } {
  const list = new PieceList();
  const starts: number[] = [];
  for (let i = 0; i < m.keyCount - 1; i++) {
    starts.push(list.count);
    buildInverseTable(m.seg, i * SEG_STRIDE + SEG_CUBIC, m.seg[i * SEG_STRIDE + SEG_LENGTH]!, m.fitTolerance, list);
  }
  starts.push(list.count);
  return { pieces: Array.from(list.data.subarray(0, list.count * PIECE_STRIDE)), starts };
}

describe('lazy arc-length pieces', () => {
  it('preparing builds none; the first entry into a segment builds that segment only', () => {
    const m = prepareMotion(wavy(8));
    expect(m.pieces.length).toBe(0);
    expect(built(m)).toEqual([false, false, false, false, false, false, false]);
    const so = 3 * SEG_STRIDE;
    evaluatePose(m, m.seg[so + SEG_START]! + m.seg[so + SEG_DURATION]! / 2, new Float64Array(POSE_STRIDE), 0);
    expect(built(m)).toEqual([false, false, false, true, false, false, false]);
    const third = Array.from(m.pieces);
    expect(third.length).toBeGreaterThan(0);
    // Leaving and entering it again (a seek back into it) builds nothing more for it.
    evaluatePose(m, 0, new Float64Array(POSE_STRIDE), 0);
    evaluatePose(m, m.seg[so + SEG_START]! + m.seg[so + SEG_DURATION]! / 3, new Float64Array(POSE_STRIDE), 0);
    expect(built(m)).toEqual([true, false, false, true, false, false, false]);
    expect(Array.from(m.pieces.subarray(m.pieceStart[3]! * PIECE_STRIDE, m.pieceStart[4]! * PIECE_STRIDE))).toEqual(third);
  });

  it('segments entered in any order end as the table an eager preparation builds, bit for bit', () => {
    fc.assert(fc.property(objectArb(2, 9), fc.array(fc.nat(), { maxLength: 12 }), (object, order) => {
      const m = prepareMotion(object);
      const segs = m.keyCount - 1;
      for (const k of order) ensurePieces(m, k % segs);
      ensureAllPieces(m);
      const eager = eagerTable(m);
      expect(Array.from(m.pieces)).toEqual(eager.pieces);
      expect(Array.from(m.pieceStart)).toEqual(eager.starts);
    }), { numRuns: 150 });
  });

  it('a lazily prepared motion plays bit for bit as one whose pieces were built first, forward, backward and seeking', () => {
    fc.assert(fc.property(objectArb(1, 8), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 40 }), (object, seeds) => {
      const lazy = prepareMotion(object);
      const eager = prepareMotion(object);
      ensureAllPieces(eager);
      const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
      for (const t of playheadTimes(lazy.durationSec, seeds)) {
        evaluatePose(lazy, t, a, 0);
        evaluatePose(eager, t, b, 0);
        expect(Array.from(a)).toEqual(Array.from(b));
      }
      ensureAllPieces(lazy);
      expect(Array.from(lazy.pieces)).toEqual(Array.from(eager.pieces));
    }), { numRuns: 200 });
  });

  it('a whole scene (path and look-at orientation too) plays the same lazily as eagerly', () => {
    const objects = Array.from({ length: 6 }, (_, i): SceneObject => {
      const o = wavy(5 + i, `o${i}`);
      if (i % 3 === 1) return { ...o, orientation: { mode: 'path', bank: 0.5 } };
      if (i % 3 === 2) return { ...o, orientation: { mode: 'look-at', target: 'o0' as SceneObject['id'], bank: 0 } };
      return o;
    });
    const lazy = new SceneMotion(objects), eager = new SceneMotion(objects);
    for (let i = 0; i < eager.count; i++) ensureAllPieces(eager.motion(i));
    const a = new Float64Array(objects.length * POSE_STRIDE), b = new Float64Array(objects.length * POSE_STRIDE);
    for (const t of playheadTimes(lazy.durationSec, [0.9, 0.1, 0.5, 0.33, 1, 0])) {
      lazy.evaluate(t, a);
      eager.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });

  it('the inverse a query asks for is built when asked, and is the one playback uses', () => {
    const lazy = prepareMotion(wavy(6)), eager = prepareMotion(wavy(6));
    ensureAllPieces(eager);
    for (const i of [4, 0, 2]) {
      const length = lazy.seg[i * SEG_STRIDE + SEG_LENGTH]!;
      for (const f of [0, 0.25, 0.61, 1]) expect(parameterAtDistance(lazy, i, f * length)).toBe(parameterAtDistance(eager, i, f * length));
    }
    expect(built(lazy)).toEqual([true, false, true, false, true]);
  });

  it('an edit keeps the pieces built for the segments whose shape did not change', () => {
    const object = wavy(20, 'long');
    const scene = new SceneMotion([object]);
    ensureAllPieces(scene.motion(0));
    const before = scene.motion(0);
    const moved = { ...object, keyframes: object.keyframes.map((k, i) => (i === 10 ? { ...k, position: [30, 1, 0.5] as const } : k)) };
    scene.sync([moved]);
    const after = scene.motion(0);
    expect(after.rebuiltSegments).toBe(4);
    // Segments 8–11 use key 10 or its tangent: dropped, to be built on entry; the rest are kept.
    expect(built(after)).toEqual(Array.from({ length: 19 }, (_, i) => i < 8 || i > 11));
    for (const i of [0, 7, 12, 18]) {
      const piecesOf = (m: PreparedMotion) => Array.from(m.pieces.subarray(m.pieceStart[i]! * PIECE_STRIDE, m.pieceStart[i + 1]! * PIECE_STRIDE));
      expect(piecesOf(after)).toEqual(piecesOf(before));
    }
    ensureAllPieces(after);
    const fresh = prepareMotion(moved);
    ensureAllPieces(fresh);
    expect(Array.from(after.pieces)).toEqual(Array.from(fresh.pieces));
  });
});

describe('SceneMotion.buildAhead', () => {
  it('builds the pieces no playback needed yet, a few at a time, again after an edit, and plays the same', () => {
    const objects = [wavy(5, 'a'), wavy(3, 'b'), wavy(4, 'c')];
    const scene = new SceneMotion(objects), reference = new SceneMotion(objects);
    const segments = () => Array.from({ length: scene.count }, (_, k) => built(scene.motion(k)));
    expect(scene.buildAhead(3)).toBe(3);
    expect(segments()).toEqual([[true, true, true, false], [false, false], [false, false, false]]);
    // A segment the playhead entered is not built twice.
    scene.evaluateObject(2, scene.motion(2).seg[SEG_START]! + 1e-3, new Float64Array(3 * POSE_STRIDE));
    expect(scene.buildAhead(100)).toBe(1 + 2 + 2);
    expect(scene.buildAhead(100)).toBe(0);
    expect(segments().flat().every((b) => b)).toBe(true);
    // An edit to b drops the tables of its changed segments; buildAhead finds them again.
    const moved = { ...objects[1]!, keyframes: objects[1]!.keyframes.map((k, i) => (i === 2 ? { ...k, position: [9, 9, 9] as const } : k)) };
    scene.sync([objects[0]!, moved, objects[2]!]);
    reference.sync([objects[0]!, moved, objects[2]!]);
    expect(segments()[1]).toEqual([false, false]);
    expect(scene.buildAhead(100)).toBe(2);
    const a = new Float64Array(3 * POSE_STRIDE), b = new Float64Array(3 * POSE_STRIDE);
    for (const t of playheadTimes(scene.durationSec, [0.7, 0.2])) {
      scene.evaluate(t, a);
      reference.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });
});
