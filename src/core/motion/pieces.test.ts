// Arc-length pieces (pieces.ts): preparing builds none, entering a segment builds its table once and
// keeps only its shape (one int), and every piece derived from the shape is the built table's, bit
// for bit: a motion plays exactly as one that keeps its whole table (as every motion did before).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject, objectArb } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { PIECE_STRIDE, PieceList, SHAPE_NONE, buildInverseTable } from '../timing/inverse-table.ts';
import { evaluatePose } from './evaluate.ts';
import { ensureAllPieces, ensurePieces, hasPieces, writePiece } from './pieces.ts';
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

/** Segment i's whole table built the eager way, straight from inverse-table.ts. */
function eagerTable(m: PreparedMotion, i: number): Float64Array {
  const list = new PieceList();
  const count = buildInverseTable(m.seg, i * SEG_STRIDE + SEG_CUBIC, m.seg[i * SEG_STRIDE + SEG_LENGTH]!, m.fitTolerance, list);
  return list.data.slice(0, count * PIECE_STRIDE);
}

/**
 * The same motion keeping every segment's whole table (each "stored", as before pieces were derived):
 * playback then looks pieces up by binary search in the built tables, the old way.
 */
function keepingTables(object: SceneObject): PreparedMotion {
  const m = prepareMotion(object);
  storeUnbuilt(m);
  return m;
}

/** Stores the whole table of every segment of m not built yet (after an edit: the ones it rebuilt). */
function storeUnbuilt(m: PreparedMotion): void {
  const blocks = Array.from(m.storedPieces);
  for (let i = 0; i < m.keyCount - 1; i++) {
    if (hasPieces(m, i)) continue;
    const table = eagerTable(m, i);
    m.pieceShape[i] = -(blocks.length + 1);
    blocks.push(table.length / PIECE_STRIDE, ...table);
  }
  m.storedPieces = Float64Array.from(blocks);
}

/** The piece writePiece gives at s: [start, 1/width, c0 … c7, window end]. */
function pieceAt(m: PreparedMotion, i: number, s: number): number[] {
  const io = new Float64Array(2 + PIECE_STRIDE);
  io[0] = s;
  writePiece(m, i, io, 0, 2, 1);
  return [...io.subarray(2), io[1]!];
}

describe('arc-length pieces derived from a segment shape', () => {
  it('preparing builds none; the first entry into a segment builds that segment only, and keeps one int for it', () => {
    const m = prepareMotion(wavy(8));
    expect(built(m)).toEqual([false, false, false, false, false, false, false]);
    const so = 3 * SEG_STRIDE;
    evaluatePose(m, m.seg[so + SEG_START]! + m.seg[so + SEG_DURATION]! / 2, new Float64Array(POSE_STRIDE), 0);
    expect(built(m)).toEqual([false, false, false, true, false, false, false]);
    expect(m.pieceShape[3]).toBeGreaterThan(1);
    expect(m.storedPieces.length).toBe(0);
    // Leaving and entering it again (a seek back into it) builds nothing more for it; the very
    // start of segment 0 (t = 0) needs no table, a moment later does.
    const shape = m.pieceShape[3];
    evaluatePose(m, 0, new Float64Array(POSE_STRIDE), 0);
    expect(built(m)).toEqual([false, false, false, true, false, false, false]);
    evaluatePose(m, 0.01, new Float64Array(POSE_STRIDE), 0);
    evaluatePose(m, m.seg[so + SEG_START]! + m.seg[so + SEG_DURATION]! / 3, new Float64Array(POSE_STRIDE), 0);
    expect(built(m)).toEqual([true, false, false, true, false, false, false]);
    expect(m.pieceShape[3]).toBe(shape);
  });

  it('poses an object at the very start of a segment without its table, bit for bit as with it, and builds it a moment later', () => {
    fc.assert(fc.property(objectArb(2, 8), fc.boolean(), (object, smooth) => {
      const o: SceneObject = smooth ? { ...object, interpolation: { ...object.interpolation, ease: 'smooth' } } : object;
      const lazy = prepareMotion(o), eager = prepareMotion(o);
      ensureAllPieces(eager);
      const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
      for (let i = 0; i < lazy.keyCount - 1; i++) {
        const t = lazy.seg[i * SEG_STRIDE + SEG_START]!;
        if (!(lazy.seg[i * SEG_STRIDE + SEG_DURATION]! > 0)) continue;
        evaluatePose(lazy, t, a, 0);
        evaluatePose(eager, t, b, 0);
        for (let k = 0; k < POSE_STRIDE; k++) expect(Object.is(a[k], b[k])).toBe(true);
        expect(hasPieces(lazy, i)).toBe(false);
        const later = t + lazy.seg[i * SEG_STRIDE + SEG_DURATION]! / 7;
        evaluatePose(lazy, later, a, 0);
        evaluatePose(eager, later, b, 0);
        expect(Array.from(a)).toEqual(Array.from(b));
        if (later > t) expect(hasPieces(lazy, i)).toBe(true); // a segment too short for a later double is all start
      }
    }), { numRuns: 150 });
  });

  it('a played-through scene keeps one int per segment for its pieces, not its tables (the heap of issue 17)', () => {
    // Random 8-key objects as the heap bench plays them: every segment entered once.
    const random = (seed: number) => () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    const r = random(7);
    const objects = Array.from({ length: 300 }, (_, o) => makeObject(Array.from({ length: 8 }, () => key([r() * 80 - 40, r() * 20, r() * 80 - 40], { speed: 1 + r() * 9 })), 'catmull-rom', 'euler', `o${o}`));
    const scene = new SceneMotion(objects);
    let tableBytes = 0, keptBytes = 0;
    for (let k = 0; k < scene.count; k++) {
      const m = scene.motion(k);
      ensureAllPieces(m);
      for (let i = 0; i < m.keyCount - 1; i++) tableBytes += eagerTable(m, i).byteLength;
      keptBytes += m.pieceShape.byteLength + m.storedPieces.byteLength;
    }
    // About 490 bytes of table per segment; kept: 4 bytes per segment and the rare stored table.
    expect(tableBytes / (300 * 7)).toBeGreaterThan(300);
    expect(keptBytes).toBeLessThan(tableBytes / 20);
  });

  it('every piece derived from the shape is the built table\'s, bit for bit, with the next piece\'s start as its window end', () => {
    fc.assert(fc.property(objectArb(2, 9), fc.array(fc.nat(), { maxLength: 12 }), (object, order) => {
      const m = prepareMotion(object);
      const segs = m.keyCount - 1;
      for (const k of order) ensurePieces(m, k % segs);
      ensureAllPieces(m);
      for (let i = 0; i < segs; i++) {
        const table = eagerTable(m, i), count = table.length / PIECE_STRIDE;
        const length = m.seg[i * SEG_STRIDE + SEG_LENGTH]!;
        for (let p = 0; p < count; p++) {
          const start = table[p * PIECE_STRIDE]!, end = p + 1 < count ? table[(p + 1) * PIECE_STRIDE]! : length;
          // A piece of zero width is never the last one starting at its start: a search passes over it.
          if (!(end > start) && p + 1 < count) continue;
          expect(pieceAt(m, i, start)).toEqual([...table.subarray(p * PIECE_STRIDE, (p + 1) * PIECE_STRIDE), end]);
        }
      }
    }), { numRuns: 150 });
  });

  it('at any distance, the piece is the one a search of the built table finds (the last starting at or before it)', () => {
    fc.assert(fc.property(objectArb(2, 7), fc.array(fc.double({ min: -0.1, max: 1.1, noNaN: true }), { minLength: 1, maxLength: 30 }), (object, fractions) => {
      const m = prepareMotion(object), kept = keepingTables(object);
      for (let i = 0; i < m.keyCount - 1; i++) {
        const length = m.seg[i * SEG_STRIDE + SEG_LENGTH]!;
        for (const f of fractions) {
          expect(pieceAt(m, i, f * length)).toEqual(pieceAt(kept, i, f * length));
          expect(parameterAtDistance(m, i, f * length)).toBe(parameterAtDistance(kept, i, f * length));
        }
      }
    }), { numRuns: 120 });
  });

  it('a motion plays bit for bit as one keeping its whole tables, forward, backward and seeking', () => {
    fc.assert(fc.property(objectArb(1, 8), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 40 }), (object, seeds) => {
      const derived = prepareMotion(object);
      const kept = keepingTables(object);
      const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
      for (const t of playheadTimes(derived.durationSec, seeds)) {
        evaluatePose(derived, t, a, 0);
        evaluatePose(kept, t, b, 0);
        expect(Array.from(a)).toEqual(Array.from(b));
      }
    }), { numRuns: 200 });
  });

  it('a segment whose pieces a shape cannot give keeps them, and plays the same', () => {
    // A cusp (the keys fold back on themselves) needs many pieces, some shorter than the tolerance.
    const cusp = makeObject([key([0, 0, 0]), key([10, 0, 0]), key([0, 0.000001, 0]), key([10, 0.000002, 0]), key([20, 5, 1])], 'catmull-rom', 'euler', 'cusp');
    const m = prepareMotion(cusp);
    ensureAllPieces(m);
    const list = new PieceList();
    const shapes = Array.from({ length: m.keyCount - 1 }, (_, i) => {
      buildInverseTable(m.seg, i * SEG_STRIDE + SEG_CUBIC, m.seg[i * SEG_STRIDE + SEG_LENGTH]!, m.fitTolerance, list);
      return list.shape;
    });
    expect(shapes).toContain(SHAPE_NONE);
    shapes.forEach((shape, i) => expect(m.pieceShape[i]! < 0).toBe(shape === SHAPE_NONE));
    expect(m.storedPieces.length).toBeGreaterThan(0);
    const kept = keepingTables(cusp);
    const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
    for (const t of playheadTimes(m.durationSec, [0.3, 0.7, 0.51])) {
      evaluatePose(m, t, a, 0);
      evaluatePose(kept, t, b, 0);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });

  it('a whole scene (path and look-at orientation too) plays the same as one keeping its tables', () => {
    const objects = Array.from({ length: 6 }, (_, i): SceneObject => {
      const o = wavy(5 + i, `o${i}`);
      if (i % 3 === 1) return { ...o, orientation: { mode: 'path', bank: 0.5 } };
      if (i % 3 === 2) return { ...o, orientation: { mode: 'look-at', target: 'o0' as SceneObject['id'], bank: 0 } };
      return o;
    });
    const derived = new SceneMotion(objects), kept = new SceneMotion();
    kept.adopt(objects, objects.map(keepingTables));
    const a = new Float64Array(objects.length * POSE_STRIDE), b = new Float64Array(objects.length * POSE_STRIDE);
    for (const t of playheadTimes(derived.durationSec, [0.9, 0.1, 0.5, 0.33, 1, 0])) {
      derived.evaluate(t, a);
      kept.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });

  it('the inverse a query asks for is built when asked, and is the one playback uses', () => {
    const lazy = prepareMotion(wavy(6)), kept = keepingTables(wavy(6));
    for (const i of [4, 0, 2]) {
      const length = lazy.seg[i * SEG_STRIDE + SEG_LENGTH]!;
      for (const f of [0, 0.25, 0.61, 1]) expect(parameterAtDistance(lazy, i, f * length)).toBe(parameterAtDistance(kept, i, f * length));
    }
    expect(built(lazy)).toEqual([true, false, true, false, true]);
  });

  it('an edit keeps what was built for the segments whose shape did not change', () => {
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
    for (const i of [0, 7, 12, 18]) expect(after.pieceShape[i]).toBe(before.pieceShape[i]);
    ensureAllPieces(after);
    const fresh = prepareMotion(moved);
    ensureAllPieces(fresh);
    expect(Array.from(after.pieceShape)).toEqual(Array.from(fresh.pieceShape));
  });
});

describe('SceneMotion.buildAhead', () => {
  it('builds the segments no playback needed yet, a few at a time, again after an edit, and plays the same', () => {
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

describe('SceneMotion.deriveAhead', () => {
  it('derives the piece each playing object needs next; playing forward, backward, looping, seeking, editing, deleting and adding gives the same numbers as a scene keeping its tables', () => {
    fc.assert(fc.property(fc.array(objectArb(2, 7), { minLength: 1, maxLength: 5 }), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 12 }), fc.nat(), (list, seeds, budget) => {
      const objects = list.map((o, i) => ({ ...o, id: `o${i}` as SceneObject['id'] }));
      const scene = new SceneMotion(objects), kept = new SceneMotion();
      kept.adopt(objects, objects.map(keepingTables));
      const duration = scene.durationSec;
      const a = new Float64Array(objects.length * POSE_STRIDE), b = new Float64Array(objects.length * POSE_STRIDE);
      const frame = (t: number) => {
        scene.evaluate(t, a);
        kept.evaluate(t, b);
        expect(Array.from(a)).toEqual(Array.from(b));
        // Idle time between frames, sometimes too short to derive all that waits.
        scene.deriveAhead(budget % 4 === 0 ? Infinity : 1 + (budget % 3));
      };
      const forward = Array.from({ length: 121 }, (_, f) => (f / 120) * duration);
      // Forward twice (a loop), backward (the pieces ahead are then the ones before, or still the
      // ones after: either gives the same numbers), seeks.
      for (const t of [...forward, ...forward]) frame(t);
      if (budget % 2 === 0) scene.setAheadDirection(-1);
      for (const t of [...forward].reverse()) frame(t);
      scene.setAheadDirection(1);
      for (const t of seeds.map((x) => x * duration * 1.1)) frame(t);
      // An edit (one object's key moved) and playing on.
      const edited = objects.map((o, i) => (i === 0 ? { ...o, keyframes: o.keyframes.map((k, j) => (j === 1 ? { ...k, position: [k.position[0] + 1, k.position[1], k.position[2]] as const } : k)) } : o));
      // The reference goes through the same edit: the segments it kept keep their tables (as
      // before), the ones it rebuilt get whole tables.
      scene.sync(edited);
      kept.sync(edited);
      for (let i = 0; i < kept.count; i++) storeUnbuilt(kept.motion(i));
      for (const t of forward.slice(0, 60)) frame(t);
      // The first object deleted and a new one added (records stay in their slots; a freed one is reused).
      const spliced = [...edited.slice(1), { ...edited[0]!, id: 'added' as SceneObject['id'] }];
      scene.sync(spliced);
      kept.sync(spliced);
      for (let i = 0; i < kept.count; i++) storeUnbuilt(kept.motion(i));
      for (const t of forward.slice(60)) frame(t);
    }), { numRuns: 60 });
  });

  it('playing backward, the frames find the pieces derived ahead once the direction says so', () => {
    const objects = [wavy(8, 'a'), wavy(11, 'b'), wavy(5, 'c')];
    /** Plays from the end to 0 at 60 frames a second with idle time between frames; returns the pieces found ahead, and the pieces the frames entered. */
    const playBackward = (direction: 1 | -1) => {
      const scene = new SceneMotion(objects), out = new Float64Array(3 * POSE_STRIDE);
      for (let i = 0; i < scene.count; i++) ensureAllPieces(scene.motion(i));
      scene.setAheadDirection(direction);
      const frames = Math.ceil(scene.durationSec * 60);
      for (let f = frames; f >= 0; f--) {
        scene.evaluate(f / 60, out);
        scene.deriveAhead(Infinity);
      }
      return scene.piecesFoundAhead;
    };
    const backward = playBackward(-1), asIfForward = playBackward(1);
    // Each object changes piece dozens of times on the way: nearly every change finds its piece.
    expect(backward).toBeGreaterThan(30);
    expect(asIfForward).toBeLessThan(backward / 5);
  });

  it('adding an object keeps the pieces derived ahead (their store has room for more records)', () => {
    const objects = [wavy(8, 'a'), wavy(11, 'b'), wavy(5, 'c')];
    const scene = new SceneMotion(objects), out = new Float64Array(4 * POSE_STRIDE);
    for (let f = 0; f < 300; f++) {
      scene.evaluate(f / 60, out);
      scene.deriveAhead(Infinity);
    }
    const found = scene.piecesFoundAhead;
    expect(found).toBeGreaterThan(10);
    scene.sync([...objects, wavy(6, 'd')]);
    // The same store: what was derived ahead is still there, and so is its count.
    expect(scene.piecesFoundAhead).toBe(found);
    scene.evaluate(300 / 60, out);
    expect(scene.piecesFoundAhead).toBeGreaterThanOrEqual(found);
  });

  it('has nothing left to derive once the next pieces are derived, and something again once playback moved on', () => {
    const objects = [wavy(6, 'a'), wavy(9, 'b')];
    const scene = new SceneMotion(objects);
    const out = new Float64Array(2 * POSE_STRIDE);
    scene.deriveAhead(Infinity);
    scene.evaluate(0.5, out);
    // Each object asked for the piece after the one it entered.
    expect(scene.deriveAhead(Infinity)).toBe(2);
    expect(scene.deriveAhead(Infinity)).toBe(0);
    let asked = 0;
    for (let f = 0; f < 600; f++) {
      scene.evaluate(0.5 + f / 60, out);
      asked += scene.deriveAhead(Infinity);
    }
    expect(asked).toBeGreaterThan(2);
  });
});
