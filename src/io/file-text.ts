// The scene file's text, for Save: on the page for small scenes, in the save worker
// (save-worker.ts) for big ones. No DOM here.
import { LIMITS } from '../core/model/schema.ts';
import { exceedsUtf8Bytes } from '../core/model/validate.ts';
import { serializeScene, toSceneJson } from '../core/model/write.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';

/**
 * The file text: the readable form (write.ts), or compact JSON where that would pass the 64 MB a
 * scene file may have besides its models' base64 text (fileLimit; 100,000 objects of 2–8 keys take
 * ~105 MB readable, ~58 MB compact), so that what Save writes opens again. `oversized`: even
 * compact it is over the limit.
 *
 * The readable form takes about twice the bytes of the compact one. Small scenes are written
 * readable at once; from COMPACT_FIRST_KEYS keys on the compact text comes first, and the readable
 * one is made only when the compact one leaves room for it, so a huge scene is not written twice.
 */
export function sceneFileText(doc: SceneDocument): { text: string; oversized: boolean } {
  const limit = fileLimit(doc);
  let keys = 0;
  for (const o of doc.objects) keys += o.keyframes.length;
  const compact = () => {
    const text = `${JSON.stringify(toSceneJson(doc))}\n`;
    return { text, oversized: exceedsUtf8Bytes(text, limit) };
  };
  if (keys < COMPACT_FIRST_KEYS) {
    const readable = serializeScene(doc);
    return exceedsUtf8Bytes(readable, limit) ? compact() : { text: readable, oversized: false };
  }
  const first = compact();
  if (exceedsUtf8Bytes(first.text, limit * READABLE_ROOM)) return first;
  const readable = serializeScene(doc);
  return exceedsUtf8Bytes(readable, limit) ? first : { text: readable, oversized: false };
}

/**
 * The most bytes the file may have, as the reader counts them (validate.ts): 64 MB, plus the
 * models' base64 text (4 characters per 3 bytes), and 400 MB in all.
 */
export function fileLimit(doc: SceneDocument): number {
  let assetText = 0;
  for (const a of doc.assets ?? []) assetText += 4 * Math.ceil(a.bytes.byteLength / 3);
  return assetText === 0 ? LIMITS.maxFileBytes : Math.min(LIMITS.maxFileBytesWithAssets, LIMITS.maxFileBytes + assetText);
}

/** From here on a readable file could pass 64 MB (it takes some 200 bytes a key). */
const COMPACT_FIRST_KEYS = 250_000;
/** A compact text over this share of the limit leaves no room for the readable one. */
const READABLE_ROOM = 0.55;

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
