// The loading worker: runs load-pipeline.ts off the page's thread and posts its messages back,
// handing the prepared motion over by transfer (no copy).
import { runLoad, type LoadMessage, type LoadRequest } from './load-pipeline.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<LoadRequest>) => void) | null;
  postMessage(message: LoadMessage, transfer: Transferable[]): void;
};

scope.onmessage = (e) => {
  // First word back: the worker runs. An error after this is a failed load, not a worker that
  // could not start (only that one does the page redo itself: a big file could sink the page).
  scope.postMessage({ type: 'progress', fraction: 0 }, []);
  void runLoad(e.data, (message, transfer) => scope.postMessage(message, transfer ?? []));
};
