// The loading worker: runs load-pipeline.ts off the page's thread and posts its messages back,
// handing the prepared motion over by transfer (no copy). The same script is a helper: started
// with a port, it checks and prepares the chunks the loading worker sends there, posts them to the
// page and answers the loading worker on the port whether each passed its check.
import { runHelperJob, runLoad, type ChunkPassed, type Helper, type LoadMessage, type PrepareJob } from './load-pipeline.ts';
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
    const port = r.port;
    port.onmessage = (m: MessageEvent<PrepareJob>) => port.postMessage({ at: m.data.at, passed: runHelperJob(m.data, post) } satisfies Verdict);
    return;
  }
  void runLoad(r.request, post, yieldTask, r.helpers.map(helperOn));
};

/**
 * Lets the tasks waiting in this worker run (the helpers' answers), by a message to itself: a
 * setTimeout would wait 4 ms once nested, a few hundred times per open.
 */
const wakeUp = new MessageChannel();
let wake: (() => void) | undefined;
wakeUp.port1.onmessage = () => wake?.();
const yieldTask = () => new Promise<void>((resolve) => {
  wake = resolve;
  wakeUp.port2.postMessage(0);
});

/** A helper's answer to a job: whether the chunk at `at` passed its check (undefined: it did not). */
interface Verdict {
  readonly at: number;
  readonly passed: ChunkPassed | undefined;
}

/** Sends jobs to the helper at the other end of `port`; each job's promise is its verdict. */
function helperOn(port: MessagePort): Helper {
  const waiting = new Map<number, (passed: ChunkPassed | undefined) => void>();
  port.onmessage = (m: MessageEvent<Verdict>) => {
    waiting.get(m.data.at)?.(m.data.passed);
    waiting.delete(m.data.at);
  };
  return (job) => new Promise((resolve) => {
    waiting.set(job.at, resolve);
    port.postMessage(job);
  });
}
