// Starts the workers that do the motion's work ahead of the playhead (the tables of the segments
// it enters next, the pieces the playing objects need next) and hands the editor their side
// (core/motion/tables-elsewhere.ts). Without workers, or if they fail, the editor does that work
// itself, in its frames' and idle time's slices, as before.
import { AheadRequests, type AheadBatch } from '../core/motion/tables-elsewhere.ts';
import type { Editor } from './editor.ts';

/**
 * Workers: one per core beside the page's, at least one, at most 3. Playing 100,000 objects asks
 * ~0.7 s of this work per second of play once a worker keeps the tables it builds (BuiltTables:
 * most pieces are then looked up): one worker beside the page's thread on the 2-core machine, so
 * the page's tasks keep a core to themselves (beside two workers, a task of the page would get
 * two thirds of one: 1.5× its time in wall time).
 */
export function aheadWorkers(cores = navigator.hardwareConcurrency || 2): number {
  return Math.max(1, Math.min(3, cores - 1));
}

export function workAheadInWorkers(editor: Editor, count = aheadWorkers()): void {
  if (typeof Worker === 'undefined') return;
  const workers: Worker[] = [];
  try {
    for (let i = 0; i < count; i++) {
      // The URL written out here, where Vite finds the worker to bundle.
      workers.push(new Worker(new URL('./tables-worker.ts', import.meta.url), { type: 'module', name: `motion ahead ${i + 1}` }));
    }
  } catch {
    for (const w of workers) w.terminate();
    return;
  }
  const requests = new AheadRequests((batch, w) => workers[w]!.postMessage(batch, [batch.data.buffer]), workers.length);
  for (const worker of workers) {
    worker.onmessage = (e: MessageEvent<AheadBatch>) => requests.receive(e.data);
    worker.onerror = () => {
      for (const w of workers) w.terminate();
      requests.drop();
      if (editor.aheadRequests === requests) editor.aheadRequests = undefined;
    };
  }
  editor.aheadRequests = requests;
}
