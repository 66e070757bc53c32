// Loading a scene, as a stream of messages: read the text (or the autosave), parse and check it
// like any file, then prepare the motion of a chunk of objects at a time and hand each chunk over
// with its packed motion, its hot records at t = 0 and its sampled paths for the 3D view. It runs
// in a worker (load-worker.ts) for big scenes, so the page never waits for it, with helper workers
// that prepare a share of the chunks (preparing is most of an open: both cores work on it), and on
// the page itself for small ones (scene-loader.ts assembles the chunks either way).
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
  | { readonly type: 'begin'; readonly meta: DocumentMeta; readonly count: number; readonly keys: number; readonly samples: number; readonly pathPoints: number; readonly pathIndices: number; readonly session?: SessionInfo & { readonly leftovers: boolean; readonly generation: number } }
  /**
   * Objects [at, at + n) with their motions, hot records and paths (points from `point`, index
   * entries from `line`). Chunks may come in any order: the helpers post theirs themselves.
   * `objects` is the records' JSON text (see PrepareJob); `poses` their poses at t = 0 before
   * any orientation (SceneMotion.evaluate's layout).
   */
  | { readonly type: 'chunk'; readonly at: number; readonly point: number; readonly line: number; readonly keys: number; readonly objects: string; readonly motions: PackedMotions; readonly hot: Float64Array; readonly poses: Float32Array; readonly pathPositions: Float32Array; readonly pathIndex: Uint32Array; readonly times: ChunkTimes }
  /** All `chunks` are on their way (some from helpers); the reading and checking took `times` ms. */
  | { readonly type: 'end'; readonly chunks: number; readonly times: { readonly read: number; readonly check: number } }
  /** Something this code did not expect (a bug, or the browser ran out of memory). */
  | { readonly type: 'failed'; readonly message: string };

export type Post = (message: LoadMessage, transfer?: Transferable[]) => void;

/** A chunk holds this many keys at most (or one object, if that has more): its hand-over stays short. */
export const CHUNK_KEYS = 10_000;
export const CHUNK_OBJECTS = 1_000;
/** Shares of the progress bar: reading, then parsing and checking, then preparing (counted by the page, as chunks arrive). */
const READ_DONE = 0.05;
export const CHECK_DONE = 0.25;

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
 * to the event loop; in a worker there is nothing to yield to). `helpers` prepare a share of the
 * chunks in other workers. Never throws.
 */
export async function runLoad(request: LoadRequest, post: Post, pause: () => Promise<void> = async () => {}, helpers: readonly Helper[] = []): Promise<void> {
  try {
    if (request.kind === 'autosave') return await loadAutosave(post, pause, helpers);
    const t0 = performance.now();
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
    const t1 = performance.now();
    const r = parseScene(text);
    if (!r.ok) return post({ type: 'refused', errors: r.errors.map((e) => e.toString()) });
    post({ type: 'progress', fraction: CHECK_DONE });
    await stream(r.scene, undefined, post, pause, helpers, { read: t1 - t0, check: performance.now() - t1 });
  } catch (e) {
    post({ type: 'failed', message: e instanceof Error ? e.message : String(e) });
  }
}

async function loadAutosave(post: Post, pause: () => Promise<void>, helpers: readonly Helper[]): Promise<void> {
  const t0 = performance.now();
  const db = await openAutosaveDb(indexedDB);
  try {
    const { stored } = await readAutosave(db);
    if (stored === 'none') return post({ type: 'none' });
    if (stored === 'unreadable') return post({ type: 'unreadable' });
    post({ type: 'progress', fraction: READ_DONE });
    const t1 = performance.now();
    const r = checkRestored(stored);
    if (r === 'unreadable') return post({ type: 'unreadable' });
    post({ type: 'progress', fraction: CHECK_DONE });
    const times = { read: t1 - t0, check: performance.now() - t1 };
    await stream(r.doc, { fileName: r.fileName, dirty: r.dirty, leftovers: r.leftovers, generation: r.generation }, post, pause, helpers, times);
  } finally {
    db.close();
  }
}

/**
 * One chunk of objects to prepare: where it goes in the scene (its first object, path point and
 * path index entry) and its objects as JSON text. Text, not objects: a structured clone of 2,000
 * small records costs the receiving thread about 3× what JSON.parse of the same records does
 * (V8 builds the objects either way, but JSON.parse does it in one pass over a flat string).
 */
export interface PrepareJob {
  readonly at: number;
  readonly point: number;
  readonly line: number;
  readonly samples: number;
  readonly keys: number;
  readonly objects: string;
}

/** Hands a chunk to a helper worker (load-worker.ts), which prepares it and posts it to the page itself. */
export type Helper = (job: PrepareJob) => void;

/** Milliseconds of a chunk's preparation, by stage, as the preparing worker measured them. */
export interface ChunkTimes {
  readonly prepare: number;
  readonly sample: number;
  readonly pack: number;
}

/**
 * Prepares a chunk: the motions, their hot records and poses at t = 0 (where a freshly opened scene
 * is shown first: the page's first frame then only reads them), the sampled paths, all packed for
 * transfer.
 */
export function prepareChunk(job: PrepareJob, chunk: readonly SceneObject[], post: Post): void {
  const t0 = performance.now();
  const motions = chunk.map((o) => prepareMotion(o));
  const hot = new Float64Array(chunk.length * HOT_STRIDE);
  const poses = new Float32Array(chunk.length * POSE_STRIDE);
  for (let i = 0; i < motions.length; i++) {
    clearHotRecord(hot, i * HOT_STRIDE);
    evaluateWithHot(motions[i]!, 0, hot, i * HOT_STRIDE, poses, i * POSE_STRIDE);
  }
  const t1 = performance.now();
  let points = 0;
  for (const o of chunk) points += pathPoints(o.keyframes.length, job.samples);
  const pathPositions = new Float32Array(points * 3);
  const pathIndex = new Uint32Array(2 * (job.keys - chunk.length) * job.samples);
  samplePaths(motions, job.samples, job.point, pathPositions, 0, pathIndex, 0);
  const t2 = performance.now();
  const packed = packMotions(motions);
  const times: ChunkTimes = { prepare: t1 - t0, sample: t2 - t1, pack: performance.now() - t2 };
  post({ type: 'chunk', at: job.at, point: job.point, line: job.line, keys: job.keys, objects: job.objects, motions: packed, hot, poses, pathPositions, pathIndex, times },
    [packed.ints.buffer, packed.floats.buffer, hot.buffer, poses.buffer, pathPositions.buffer, pathIndex.buffer]);
}

/** A helper worker's side: one job in, one chunk (or a failure) out. */
export function runHelperJob(job: PrepareJob, post: Post): void {
  try {
    prepareChunk(job, JSON.parse(job.objects) as SceneObject[], post);
  } catch (e) {
    post({ type: 'failed', message: e instanceof Error ? e.message : String(e) });
  }
}

/**
 * Plans the chunks, then prepares them: every (helpers + 1)-th chunk here, the others in the
 * helpers, each round's helper jobs sent before this worker starts its own, so all work at once.
 * Posts 'end' with the number of chunks once its own are posted; the page waits for the helpers' too.
 */
async function stream(doc: SceneDocument, session: (SessionInfo & { leftovers: boolean; generation: number }) | undefined, post: Post, pause: () => Promise<void>, helpers: readonly Helper[], times: { read: number; check: number }): Promise<void> {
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
  post({ type: 'begin', meta, count: objects.length, keys: totalKeys, samples, pathPoints: totalPoints, pathIndices: totalIndices, ...(session ? { session } : {}) }, assetBuffers);
  const plan: { from: number; to: number; job: Omit<PrepareJob, 'objects'> }[] = [];
  for (let from = 0, point = 0, line = 0; from < objects.length;) {
    let to = from, keys = 0, points = 0;
    while (to < objects.length && to - from < CHUNK_OBJECTS && (to === from || keys + objects[to]!.keyframes.length <= CHUNK_KEYS)) {
      keys += objects[to]!.keyframes.length;
      points += pathPoints(objects[to]!.keyframes.length, samples);
      to++;
    }
    plan.push({ from, to, job: { at: from, point, line, samples, keys } });
    point += points;
    line += 2 * (keys - (to - from)) * samples;
    from = to;
  }
  const ways = helpers.length + 1;
  const jobOf = (c: number): PrepareJob => {
    const { from, to, job } = plan[c]!;
    return { ...job, objects: JSON.stringify(objects.slice(from, to)) };
  };
  for (let round = 0; round * ways < plan.length; round++) {
    for (let h = 1; h < ways && round * ways + h < plan.length; h++) helpers[h - 1]!(jobOf(round * ways + h));
    const c = round * ways;
    prepareChunk(jobOf(c), objects.slice(plan[c]!.from, plan[c]!.to), post);
    await pause();
  }
  post({ type: 'end', chunks: plan.length, times });
}
