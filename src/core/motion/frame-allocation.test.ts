// A played frame allocates nothing (evaluate.ts): an allocation per object and frame is tens of
// megabytes a second at 100,000 objects, collected on the page's thread while it plays. Measured
// with the collector's own count of the heap, after objects of every orientation have played,
// since what V8 inlines into the frame (and so what it boxes) depends on what ran before.
import v8 from 'node:v8';
import vm from 'node:vm';
import { describe, expect, it } from 'vitest';
import { randomObjects } from '../../../bench/scenes.ts';
import type { SceneObject } from '../model/types.ts';
import { ensureAllPieces } from './pieces.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';

v8.setFlagsFromString('--expose-gc');
const gc = vm.runInNewContext('gc') as () => void;

const OBJECTS = 10_000;

/** A motion of `objects` with every segment entered once (its first entry allocates; a frame must not). */
function entered(objects: readonly SceneObject[]): SceneMotion {
  const motion = new SceneMotion(objects);
  for (let i = 0; i < motion.count; i++) ensureAllPieces(motion.motion(i));
  return motion;
}

/** `frames` frames of `objects` with idle time between them (pieces derived ahead), as the editor plays. */
function play(objects: readonly SceneObject[], frames: number): void {
  const motion = entered(objects);
  const out = new Float32Array(objects.length * POSE_STRIDE);
  for (let f = 0; f < frames; f++) {
    motion.deriveAhead(Infinity);
    motion.evaluate(f / 60, out);
  }
}

describe('a played frame', () => {
  it('allocates nothing, also once path and look-at objects have played (10,000 objects, 300 frames)', () => {
    const objects = randomObjects(OBJECTS, 8, 5);
    play(objects.map((o) => ({ ...o, orientation: { mode: 'path' as const, bank: 0.5 } })), 200);
    play(objects.map((o, i) => ({ ...o, orientation: { mode: 'look-at' as const, target: objects[(i + 1) % OBJECTS]!.id, bank: 0 } })), 200);
    const smooth = objects.map((o) => ({ ...o, interpolation: { ...o.interpolation, ease: 'smooth' as const } }));
    for (const scene of [objects, smooth]) {
      const motion = entered(scene);
      const out = new Float32Array(OBJECTS * POSE_STRIDE);
      for (let f = 0; f < 100; f++) motion.evaluate(f / 60, out);
      gc();
      const before = process.memoryUsage().heapUsed;
      // No idle time: every piece the frames enter is derived in the frame (the costly path).
      for (let f = 100; f < 400; f++) motion.evaluate(f / 60, out);
      const grown = process.memoryUsage().heapUsed - before;
      // 3 million evaluations: one boxed number each would be 48 MB; V8's own bookkeeping reads
      // up to a few hundred KB here. Before the frame passed its euler angles through an array, 12–15 MB.
      expect(grown, `${grown} bytes`).toBeLessThan(4 * 2 ** 20);
    }
  }, 60_000);
});
