// The motion's work ahead done elsewhere (tables-elsewhere.ts): the worker's answers are the shape
// codes ensurePieces keeps and the pieces derivePiece writes, bit for bit, and a scene played with
// them (answers arriving late, some never) poses every object exactly as one that does all of it
// in its frames.
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { SegmentsAhead } from './ahead.ts';
import { ensurePieces, hasPieces } from './pieces.ts';
import { prepareMotion } from './prepare.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';
import { AheadRequests, BuiltTables, answerBatch, type AheadBatch } from './tables-elsewhere.ts';

/** Objects whose keys are reached at different times, some with sharp turns (many pieces). */
const objects = (n: number): SceneObject[] => Array.from({ length: n }, (_, o) => makeObject(
  Array.from({ length: 3 + (o % 5) }, (_, i) => key([i * 3 + o, Math.sin(i * 1.7 + o) * (2 + (o % 7)), Math.cos(i * 0.9) * 6], { speed: 1 + ((i + o) % 4) })),
  'catmull-rom', 'euler', `o${o}`));

/**
 * `workers` worker stand-ins, each with its own kept tables (of at most `keep` numbers): batches
 * wait in `queue` until answer() runs them (the workers' own function).
 */
function fakeWorker(workers = 1, keep = 4_000_000) {
  const queue: { batch: AheadBatch; worker: number }[] = [];
  const built = Array.from({ length: workers }, () => new BuiltTables(keep));
  const requests = new AheadRequests((batch, worker) => queue.push({ batch, worker }), workers, 64, 4);
  return {
    requests,
    queue,
    /** Answers up to `n` batches, oldest first. */
    answer(n = Infinity) {
      for (let i = 0; i < n && queue.length > 0; i++) {
        const { batch, worker } = queue.shift()!;
        answerBatch(batch, built[worker]);
        requests.receive(batch);
      }
    },
  };
}

describe('AheadRequests and answerBatch', () => {
  it('a segment built elsewhere keeps the shape code it gets when built here', () => {
    const w = fakeWorker();
    const here = objects(40).map((o) => prepareMotion(o));
    const there = objects(40).map((o) => prepareMotion(o));
    let segments = 0;
    for (const m of there) for (let k = 0; k < m.keyCount - 1; k++, segments++) if (!hasPieces(m, k)) w.requests.take(m, k);
    w.requests.flush();
    w.answer();
    for (const [i, m] of here.entries()) {
      for (let k = 0; k < m.keyCount - 1; k++) {
        ensurePieces(m, k);
        expect(there[i]!.pieceShape[k]).toBe(m.pieceShape[k]);
      }
    }
    expect(segments).toBeGreaterThan(150);
  });

  it('a scene played with its work ahead done elsewhere poses every object exactly as one doing it in its frames', () => {
    // Pieces looked up in the workers' kept tables, derived there (keeping none), one or two workers.
    for (const [lag, workers, keep] of [[0, 1, 4_000_000], [1, 2, 4_000_000], [3, 2, 0], [1, 1, 2_000]] as const) {
      const n = 60;
      const w = fakeWorker(workers, keep);
      const elsewhere = new SceneMotion(objects(n)), here = new SceneMotion(objects(n));
      const ahead = new SegmentsAhead();
      const a = new Float32Array(n * POSE_STRIDE), b = new Float32Array(n * POSE_STRIDE);
      let filled = 0;
      for (let f = 0; f <= 400; f++) {
        const t = f / 40;
        elsewhere.evaluate(t, a);
        here.evaluate(t, b);
        expect(Array.from(a)).toEqual(Array.from(b));
        filled += elsewhere.sendPiecesAhead(w.requests, 1000);
        ahead.run(elsewhere, t, 1, 1, () => true, w.requests);
        // The answers come `lag` frames late (a batch or two a frame): some pieces never in time.
        if (f % (lag + 1) === 0) w.answer(2);
      }
      expect(filled).toBeGreaterThan(100);
    }
  });

  it('an answer for a motion an edit replaced, or after a seek, changes no pose', () => {
    const n = 30;
    const w = fakeWorker(2);
    const list = objects(n);
    const elsewhere = new SceneMotion(list), here = new SceneMotion(list);
    const ahead = new SegmentsAhead();
    const a = new Float32Array(n * POSE_STRIDE), b = new Float32Array(n * POSE_STRIDE);
    const times = [0.5, 0.6, 0.7, 3.1, 3.2, 1.0, 1.1, 6, 6.1, 6.2];
    for (const [f, t] of times.entries()) {
      if (f === 4) {
        // An edit of every third object while its requests are in flight.
        const moved = list.map((o, i) => (i % 3 === 0 ? { ...o, keyframes: o.keyframes.map((k) => ({ ...k, position: [k.position[0], k.position[1] + 1, k.position[2]] as const })) } : o));
        elsewhere.sync(moved);
        here.sync(moved);
        ahead.forget();
      }
      elsewhere.evaluate(t, a);
      here.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
      elsewhere.sendPiecesAhead(w.requests, 1000);
      ahead.run(elsewhere, t, 1, 1, () => true, w.requests);
      if (f % 2 === 1) w.answer();
    }
  });

  it('takes no more segments while its batches of tables are unanswered: the scan builds the rest itself', () => {
    const w = fakeWorker();
    const motion = new SceneMotion(objects(200));
    const ahead = new SegmentsAhead();
    ahead.run(motion, 0, 1, 5, () => true, w.requests);
    expect(w.requests.ready).toBe(false);
    expect(w.queue.length).toBe(4);
    const handed = w.queue.reduce((n, q) => n + q.batch.count, 0);
    let built = 0, segments = 0;
    for (let i = 0; i < motion.count; i++) {
      const m = motion.motion(i);
      for (let k = 0; k < m.keyCount - 1; k++, segments++) if (hasPieces(m, k)) built++;
    }
    expect(built).toBeGreaterThan(0);
    expect(built + handed).toBeGreaterThanOrEqual(segments * 0.5);
    w.answer();
    expect(w.requests.ready).toBe(true);
  });
});
