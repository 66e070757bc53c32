// The save worker: gathers the document the page sends in pieces, writes the file text and
// answers with it as a Blob (files.ts).
import { sceneFileText, type SaveReply, type SaveRequest } from './file-text.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<SaveRequest>) => void) | null;
  postMessage(message: SaveReply): void;
};

let meta: Omit<SceneDocument, 'objects'> | undefined;
let objects: SceneObject[] = [];

scope.onmessage = (e) => {
  const m = e.data;
  if (m.type === 'begin') {
    meta = m.meta;
    objects = [];
    // The page now knows the worker runs: an error from here on fails the save instead of
    // writing the whole scene again on the page.
    scope.postMessage({ type: 'started' });
  } else if (m.type === 'objects') {
    for (const o of m.objects) objects.push(o);
  } else {
    try {
      if (!meta) throw new Error('no document');
      const { text, oversized } = sceneFileText({ ...meta, objects });
      scope.postMessage({ type: 'done', blob: new Blob([text], { type: 'application/json' }), oversized });
    } catch (error) {
      scope.postMessage({ type: 'failed', message: error instanceof Error ? error.message : String(error) });
    }
    meta = undefined;
    objects = [];
  }
};
