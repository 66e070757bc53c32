// The loading worker: runs load-pipeline.ts off the page's thread and posts its messages back,
// handing the prepared motion over by transfer (no copy). The same script is a helper: started
// with a port, it prepares the chunks the loading worker sends there and posts them to the page.
import { runHelperJob, runLoad, type LoadMessage, type PrepareJob } from './load-pipeline.ts';
import type { WorkerRequest } from './scene-loader.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<WorkerRequest>) => void) | null;
  postMessage(message: LoadMessage, transfer: Transferable[]): void;
};

const post = (message: LoadMessage, transfer?: Transferable[]) => scope.postMessage(message, transfer ?? []);

scope.onmessage = (e) => {
  // First word back: the worker runs. An error after this is a failed load, not a worker that
  // could not start (only that one does the page redo itself: a big file could sink the page).
  post({ type: 'progress', fraction: 0 });
  const r = e.data;
  if (r.role === 'helper') {
    r.port.onmessage = (m: MessageEvent<PrepareJob>) => runHelperJob(m.data, post);
    return;
  }
  const helpers = r.helpers.map((port) => (job: PrepareJob) => port.postMessage(job));
  void runLoad(r.request, post, undefined, helpers);
};
