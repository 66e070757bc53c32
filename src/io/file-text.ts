// The scene file's text, for Save: on the page for small scenes, in the save worker
// (save-worker.ts) for big ones. No DOM here.
import { LIMITS } from '../core/model/schema.ts';
import { exceedsUtf8Bytes } from '../core/model/validate.ts';
import { serializeScene, toSceneJson } from '../core/model/write.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';

/**
 * The file text: the readable form (write.ts), or compact JSON where that would pass the 64 MB a
 * scene file may have (100,000 objects of 2–8 keys take ~105 MB readable, ~58 MB compact), so
 * that what Save writes opens again. `oversized`: even compact it is over the limit.
 */
export function sceneFileText(doc: SceneDocument): { text: string; oversized: boolean } {
  const readable = serializeScene(doc);
  if (!exceedsUtf8Bytes(readable, LIMITS.maxFileBytes)) return { text: readable, oversized: false };
  const text = `${JSON.stringify(toSceneJson(doc))}\n`;
  return { text, oversized: exceedsUtf8Bytes(text, LIMITS.maxFileBytes) };
}

/** Page → save worker: the document in pieces (each a short structured clone on the page). */
export type SaveRequest =
  | { readonly type: 'begin'; readonly meta: Omit<SceneDocument, 'objects'> }
  | { readonly type: 'objects'; readonly objects: readonly SceneObject[] }
  | { readonly type: 'end' };

/** Save worker → page: the file as a Blob, so the page never holds the text. */
export type SaveReply =
  | { readonly type: 'started' }
  | { readonly type: 'done'; readonly blob: Blob; readonly oversized: boolean }
  | { readonly type: 'failed'; readonly message: string };
