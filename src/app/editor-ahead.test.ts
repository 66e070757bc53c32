// Played frames build the arc-length pieces of the segments the playhead enters next (Editor.buildAhead,
// core/motion/ahead.ts), so the frame where many objects reach a key does not build them all (issue 17).
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import { hasPieces } from '../core/motion/pieces.ts';
import { SEG_START, SEG_STRIDE } from '../core/motion/prepared-motion.ts';
import { AheadRequests, answerBatch, BuiltTables, type AheadBatch } from '../core/motion/tables-elsewhere.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const scene = (n: number) => createScene(Array.from({ length: n }, (_, i) => createObject(
  (['cube', 'sphere', 'cone'] as const)[i % 3]!, `o-${i}`, `Object ${i}`,
  Array.from({ length: 6 }, (_, k) => ({ ...defaultKeyframe([i + k * 2, (k * 7 + i) % 5, (k % 2) * 3]), speed: 1 + ((i + k) % 5) })),
)));

/** Whether every segment travelled in [a, b] has its pieces. */
function builtWithin(t: TestEditor, a: number, b: number): boolean {
  const motion = t.editor.motion;
  for (let i = 0; i < motion.count; i++) {
    const m = motion.motion(i);
    for (let k = 0; k < m.keyCount - 1; k++) {
      const start = m.seg[k * SEG_STRIDE + SEG_START]!;
      const end = k + 2 < m.keyCount ? m.seg[(k + 1) * SEG_STRIDE + SEG_START]! : m.durationSec;
      if (start <= b && end >= a && !hasPieces(m, k)) return false;
    }
  }
  return true;
}

describe('Editor: played frames build ahead of the playhead', () => {
  it('a frame of play builds the segments entered in the next second, forward and backward', () => {
    const t = new TestEditor(scene(40));
    t.play().tick(16, 3);
    const now = t.timeSec;
    expect(now).toBeGreaterThan(0);
    expect(builtWithin(t, now, now + 1)).toBe(true);

    t.pause().seek(t.editor.durationSec - 0.5).playBackward().tick(16, 3);
    const back = t.timeSec;
    expect(builtWithin(t, back - 1, back)).toBe(true);
  });

  it('playing backward, the pieces derived ahead in idle time are the ones before: the frames find them', () => {
    const t = new TestEditor(scene(40));
    t.seek(t.editor.durationSec - 0.1).playBackward();
    for (let f = 0; f < 240; f++) {
      t.tick(16, 1);
      t.editor.motion.deriveAhead(Infinity); // the page's idle time between frames (app.ts)
    }
    expect(t.timeSec).toBeLessThan(t.editor.durationSec - 3);
    const backward = t.editor.motion.piecesFoundAhead;
    expect(backward).toBeGreaterThan(40);
    // Forward again: the direction follows the play.
    t.pause().play();
    for (let f = 0; f < 120; f++) {
      t.tick(16, 1);
      t.editor.motion.deriveAhead(Infinity);
    }
    expect(t.editor.motion.piecesFoundAhead).toBeGreaterThan(backward + 20);
  });

  it('with a worker (aheadRequests), frames hand the work over and pose every object exactly as without', () => {
    const here = new TestEditor(scene(60)), there = new TestEditor(scene(60));
    const queue: AheadBatch[] = [];
    const built = new BuiltTables();
    const requests = new AheadRequests((batch) => queue.push(batch));
    there.editor.aheadRequests = requests;
    here.play();
    there.play();
    for (let f = 0; f < 240; f++) {
      here.tick(16);
      there.tick(16);
      expect(Array.from(there.view.poses)).toEqual(Array.from(here.view.poses));
      // The worker answers a batch every other frame.
      if (f % 2 === 0) {
        const batch = queue.shift();
        if (batch !== undefined) {
          answerBatch(batch, built);
          requests.receive(batch);
        }
      }
    }
    expect(there.timeSec).toBeGreaterThan(3);
    expect(requests.counts.tables).toBeGreaterThan(0);
    expect(requests.counts.filled).toBeGreaterThan(0);
  });

  it('standing (idle time after an open), the worker takes the segments at the playhead, and the rest of the reach is built here', () => {
    // Fast objects: their first segments end well within the worker's first second.
    const fast = createScene(scene(40).objects.map((o) => ({ ...o, keyframes: o.keyframes.map((k) => ({ ...k, speed: k.speed * 6 })) })));
    const t = new TestEditor(fast);
    const queue: AheadBatch[] = [];
    const requests = new AheadRequests((batch) => queue.push(batch));
    t.editor.aheadRequests = requests;
    // The open poses t = 0 without tables: nothing is built yet.
    expect(builtWithin(t, 0, 0)).toBe(false);
    t.editor.buildAhead(1000, 3);
    // Every segment at the playhead was handed to the worker; those that end within its first
    // second are not built here (the later ones overlap the reach built here as well)…
    expect(requests.counts.tables).toBeGreaterThanOrEqual(40);
    const motion = t.editor.motion;
    let leftToWorker = 0;
    for (let i = 0; i < motion.count; i++) {
      const m = motion.motion(i);
      const end = m.keyCount > 2 ? m.seg[SEG_STRIDE + SEG_START]! : m.durationSec;
      if (end < 1) {
        expect(hasPieces(m, 0)).toBe(false);
        leftToWorker++;
      }
    }
    expect(leftToWorker).toBeGreaterThan(0);
    expect(builtWithin(t, 1.01, 3)).toBe(true);
    // …and its answers build them; later segments (1–3 s ahead) were built here.
    const built = new BuiltTables();
    for (const batch of queue.splice(0)) {
      answerBatch(batch, built);
      requests.receive(batch);
    }
    expect(builtWithin(t, 0, 3)).toBe(true);
  });
});

