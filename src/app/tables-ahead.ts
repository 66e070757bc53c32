// Starts the worker that does the motion's work ahead of the playhead (the tables of the segments
// it enters next, the pieces the playing objects need next) and hands the editor its side
// (core/motion/tables-elsewhere.ts). Without workers, or if it fails, the editor does that work
// itself, in its frames' and idle time's slices, as before.
import { AheadRequests, type AheadBatch } from '../core/motion/tables-elsewhere.ts';
import type { Editor } from './editor.ts';

export function workAheadInWorker(editor: Editor): void {
  if (typeof Worker === 'undefined') return;
  let worker: Worker;
  try {
    // The URL written out here, where Vite finds the worker to bundle.
    worker = new Worker(new URL('./tables-worker.ts', import.meta.url), { type: 'module', name: 'motion ahead' });
  } catch {
    return;
  }
  const requests = new AheadRequests((batch) => worker.postMessage(batch, [batch.data.buffer]));
  worker.onmessage = (e: MessageEvent<AheadBatch>) => requests.receive(e.data);
  worker.onerror = () => {
    worker.terminate();
    requests.drop();
    if (editor.aheadRequests === requests) editor.aheadRequests = undefined;
  };
  editor.aheadRequests = requests;
}
