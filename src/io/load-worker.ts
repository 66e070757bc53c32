// The loading worker: runs load-pipeline.ts off the page's thread and posts its messages back,
// handing the prepared motion over by transfer (no copy).
import { runLoad, type LoadMessage, type LoadRequest } from './load-pipeline.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<LoadRequest>) => void) | null;
  postMessage(message: LoadMessage, transfer: Transferable[]): void;
};

scope.onmessage = (e) => {
  void runLoad(e.data, (message, transfer) => scope.postMessage(message, transfer ?? []));
};
