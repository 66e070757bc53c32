// Loading a scene, as a stream of messages: read the text (or the autosave), parse and check it
// like any file, then prepare the motion of a chunk of objects at a time and hand each chunk over
// with its packed motion, its hot records at t = 0 and its sampled paths for the 3D view. It runs in a worker (load-worker.ts) for big
// scenes, so the page never waits for it, and on the page itself for small ones
// (scene-loader.ts assembles the chunks either way).
import { decodeSceneBytes } from '../core/model/decode.ts';
import { LIMITS } from '../core/model/schema.ts';
import { parseScene } from '../core/model/validate.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { HOT_STRIDE, clearHotRecord, evaluateWithHot } from '../core/motion/evaluate.ts';
import { prepareMotion } from '../core/motion/prepare.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { packMotions, type PackedMotions } from '../core/motion/transfer.ts';
import { pathPoints, samplePaths, samplesPerSegment } from '../viewport/path-samples.ts';
import { checkRestored, openAutosaveDb, readAutosave, type SessionInfo } from './autosave-db.ts';

export type LoadRequest =
  | { readonly kind: 'file'; readonly file: Blob }
  | { readonly kind: 'text'; readonly text: string }
  | { readonly kind: 'autosave' };

export type DocumentMeta = Omit<SceneDocument, 'objects'>;

export type LoadMessage =
  | { readonly type: 'progress'; readonly fraction: number }
  /** The file is not a scene this editor reads: every error, in the form of SPEC §1. */
  | { readonly type: 'refused'; readonly errors: readonly string[] }
  /** The autosave is empty, or damaged. */
  | { readonly type: 'none' }
  | { readonly type: 'unreadable' }
  /** `pathPoints` / `pathIndices`: the size of the whole path buffers, `samples` per segment. */
  | { readonly type: 'begin'; readonly meta: DocumentMeta; readonly count: number; readonly samples: number; readonly pathPoints: number; readonly pathIndices: number; readonly session?: SessionInfo & { readonly leftovers: boolean; readonly generation: number } }
  | { readonly type: 'chunk'; readonly objects: readonly SceneObject[]; readonly motions: PackedMotions; readonly hot: Float64Array; readonly pathPositions: Float32Array; readonly pathIndex: Uint32Array }
  | { readonly type: 'end' }
  /** Something this code did not expect (a bug, or the browser ran out of memory). */
  | { readonly type: 'failed'; readonly message: string };

export type Post = (message: LoadMessage, transfer?: Transferable[]) => void;

/** A chunk holds this many keys at most (or one object, if that has more): its hand-over stays short. */
export const CHUNK_KEYS = 20_000;
export const CHUNK_OBJECTS = 2_000;
/** Shares of the progress bar: reading, then parsing and checking, then preparing. */
const READ_DONE = 0.05;
const CHECK_DONE = 0.25;

/**
 * A file over maxFileBytesWithAssets is refused before a byte is read. One below it is read even
 * past maxFileBytes, since only its text tells whether models make up the rest; parseScene then
 * refuses one whose text besides the models' base64 is over maxFileBytes.
 */
export function tooLargeMessage(bytes: number): string {
  const mb = (n: number) => `${(n / 2 ** 20).toFixed(n % 2 ** 20 === 0 ? 0 : 1)} MB`;
  return `(root): the file is too large: ${mb(bytes)}, more than the ${mb(LIMITS.maxFileBytesWithAssets)} a scene file with models may have (${mb(LIMITS.maxFileBytes)} without them)`;
}

/**
 * Runs one load and posts what it finds. `pause` is awaited between chunks (on the page it yields
 * to the event loop; in a worker there is nothing to yield to). Never throws.
 */
export async function runLoad(request: LoadRequest, post: Post, pause: () => Promise<void> = async () => {}): Promise<void> {
  try {
    if (request.kind === 'autosave') return await loadAutosave(post, pause);
    let text: string;
    if (request.kind === 'file') {
      // Refused before reading a byte: a 500 MB file answers at once.
      if (request.file.size > LIMITS.maxFileBytesWithAssets) return post({ type: 'refused', errors: [tooLargeMessage(request.file.size)] });
      // The bytes, decoded by the one rule the command line uses too (UTF-8; UTF-16 is refused by
      // name): file.text() would read UTF-16 with a byte order mark that the command line refuses.
      const decoded = decodeSceneBytes(new Uint8Array(await request.file.arrayBuffer()));
      if (!decoded.ok) return post({ type: 'refused', errors: [decoded.error.toString()] });
      text = decoded.text;
    } else text = request.text;
    post({ type: 'progress', fraction: READ_DONE });
    const r = parseScene(text);
    if (!r.ok) return post({ type: 'refused', errors: r.errors.map((e) => e.toString()) });
    post({ type: 'progress', fraction: CHECK_DONE });
    await stream(r.scene, undefined, post, pause);
  } catch (e) {
    post({ type: 'failed', message: e instanceof Error ? e.message : String(e) });
  }
}

async function loadAutosave(post: Post, pause: () => Promise<void>): Promise<void> {
  const db = await openAutosaveDb(indexedDB);
  try {
    const { stored } = await readAutosave(db);
    if (stored === 'none') return post({ type: 'none' });
    if (stored === 'unreadable') return post({ type: 'unreadable' });
    post({ type: 'progress', fraction: READ_DONE });
    const r = checkRestored(stored);
    if (r === 'unreadable') return post({ type: 'unreadable' });
    post({ type: 'progress', fraction: CHECK_DONE });
    await stream(r.doc, { fileName: r.fileName, dirty: r.dirty, leftovers: r.leftovers, generation: r.generation }, post, pause);
  } finally {
    db.close();
  }
}

/** Prepares and posts the objects chunk by chunk, then 'end'. */
async function stream(doc: SceneDocument, session: (SessionInfo & { leftovers: boolean; generation: number }) | undefined, post: Post, pause: () => Promise<void>): Promise<void> {
  const { objects, ...meta } = doc;
  const samples = samplesPerSegment(objects.length);
  let totalKeys = 0, totalPoints = 0;
  for (const o of objects) {
    totalKeys += o.keyframes.length;
    totalPoints += pathPoints(o.keyframes.length, samples);
  }
  const totalIndices = 2 * (totalKeys - objects.length) * samples; // every segment: samples lines of two ends
  // The models' bytes are this worker's own copies (decoded from the file or the store): handed
  // over, not copied, so a 20 MB model costs the page no structured clone.
  const assetBuffers = (meta.assets ?? []).map((x) => x.bytes.buffer).filter((b, i, all): b is ArrayBuffer => b instanceof ArrayBuffer && all.indexOf(b) === i);
  post({ type: 'begin', meta, count: objects.length, samples, pathPoints: totalPoints, pathIndices: totalIndices, ...(session ? { session } : {}) }, assetBuffers);
  const pose = new Float64Array(POSE_STRIDE);
  let doneKeys = 0, donePoints = 0;
  for (let from = 0; from < objects.length;) {
    let to = from, keys = 0;
    while (to < objects.length && to - from < CHUNK_OBJECTS && (to === from || keys + objects[to]!.keyframes.length <= CHUNK_KEYS)) {
      keys += objects[to]!.keyframes.length;
      to++;
    }
    const chunk = objects.slice(from, to);
    const motions = chunk.map((o) => prepareMotion(o));
    // Hot records at t = 0, where a freshly opened scene is shown first: the page's first frame
    // then only reads them.
    const hot = new Float64Array(chunk.length * HOT_STRIDE);
    for (let i = 0; i < motions.length; i++) {
      clearHotRecord(hot, i * HOT_STRIDE);
      evaluateWithHot(motions[i]!, 0, hot, i * HOT_STRIDE, pose, 0);
    }
    let points = 0;
    for (const o of chunk) points += pathPoints(o.keyframes.length, samples);
    const pathPositions = new Float32Array(points * 3);
    const pathIndex = new Uint32Array(2 * (keys - chunk.length) * samples);
    samplePaths(motions, samples, donePoints, pathPositions, 0, pathIndex, 0);
    donePoints += points;
    const packed = packMotions(motions);
    post({ type: 'chunk', objects: chunk, motions: packed, hot, pathPositions, pathIndex },
      [packed.ints.buffer, packed.floats.buffer, hot.buffer, pathPositions.buffer, pathIndex.buffer]);
    doneKeys += keys;
    post({ type: 'progress', fraction: CHECK_DONE + (1 - CHECK_DONE) * (totalKeys === 0 ? 1 : doneKeys / totalKeys) });
    from = to;
    await pause();
  }
  post({ type: 'end' });
}
