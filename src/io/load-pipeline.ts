// Loading a scene, as a stream of messages: read the text (or the autosave), parse it and check all
// but its objects' records, then check and prepare a chunk of objects at a time and hand each chunk
// over with its packed motion, its hot records at t = 0 and its sampled paths for the 3D view. It
// runs in a worker (load-worker.ts) for big scenes, so the page never waits for it, with helper
// workers that check and prepare a share of the chunks (checking and preparing are most of an open:
// every core works on them), and on the page itself for small ones (scene-loader.ts assembles the
// chunks either way). A file that any check refuses is checked again whole (validateSceneJson), so
// its errors are every error, in the order and form of any other reader.
import { decodeSceneBytes } from '../core/model/decode.ts';
import { LIMITS } from '../core/model/schema.ts';
import { readSceneText, validateObjects, validateSceneHead, validateSceneJson, type ObjectContext } from '../core/model/validate.ts';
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
  /** All `chunks` are on their way (some from helpers) and all passed their check; the reading and the loading worker's check (all but the objects' records) took `times` ms. */
  | { readonly type: 'end'; readonly chunks: number; readonly times: { readonly read: number; readonly check: number } }
  /** Something this code did not expect (a bug, or the browser ran out of memory). */
  | { readonly type: 'failed'; readonly message: string };

export type Post = (message: LoadMessage, transfer?: Transferable[]) => void;

/**
 * A chunk holds this many keys at most (or one object, if that has more): its hand-over stays
 * short. Taking a chunk in is the page's task (JSON.parse of its records, the unpacking): beside
 * two workers that check and prepare at full speed on two cores it stretches 3× (e2e/scale,
 * 100,000 objects: 58–68 ms for chunks of 10,000 keys once the check got faster), so half that.
 */
export const CHUNK_KEYS = 5_000;
export const CHUNK_OBJECTS = 500;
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
 * Runs one load and posts what it finds. `pause` is awaited between chunks: it yields to the event
 * loop, on the page for the page's sake, in the loading worker to hear the helpers' answers.
 * `helpers` check and prepare a share of the chunks in other workers. Never throws.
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
    const read = readSceneText(text);
    if (!read.ok) return post({ type: 'refused', errors: read.errors.map((e) => e.toString()) });
    // Every error, as parseScene lists them: the whole check again, only for a refused file.
    const refuse = () => {
      const text = read.textErrors();
      const r = text.length > 0 ? { ok: false as const, errors: text } : validateSceneJson(read.json);
      post(r.ok ? { type: 'failed', message: 'a check refused a file that the whole check accepts' } : { type: 'refused', errors: r.errors.map((e) => e.toString()) });
    };
    const head = validateSceneHead(read.json);
    if (!head.ok) return refuse();
    post({ type: 'progress', fraction: CHECK_DONE });
    const times = { read: t1 - t0, check: performance.now() - t1 };
    // The scan for repeated keys runs once the helpers have their first chunks, and counts as check.
    const textPasses = () => {
      const t = performance.now();
      const passes = read.textErrors().length === 0;
      times.check += performance.now() - t;
      return passes;
    };
    await stream(head.scene, undefined, post, pause, helpers, times, { context: head.context, refuse, textPasses });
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
 * `check`: the objects are a file's, not yet checked (validateObjects checks them first, with
 * this context); without it they are checked records (an autosave).
 */
export interface PrepareJob {
  readonly at: number;
  readonly point: number;
  readonly line: number;
  readonly samples: number;
  readonly keys: number;
  readonly objects: string;
  readonly check?: ObjectContext;
}

/**
 * Hands a chunk to a helper worker (load-worker.ts), which checks and prepares it and posts it to
 * the page itself; it answers whether the chunk passed its check (false: nothing was posted).
 */
export type Helper = (job: PrepareJob) => Promise<boolean>;

/** Milliseconds of a chunk's check and preparation, by stage, as the preparing worker measured them. */
export interface ChunkTimes {
  readonly check: number;
  readonly prepare: number;
  readonly sample: number;
  readonly pack: number;
}

/**
 * Checks a chunk (when it is a file's: `job.check`) and prepares it: the motions, their hot records
 * and poses at t = 0 (where a freshly opened scene is shown first: the page's first frame then only
 * reads them), the sampled paths, all packed for transfer. `raw` are the chunk's objects (`text`,
 * when given, their JSON). False, and nothing posted, when the check refuses the chunk.
 */
export function prepareChunk(job: Omit<PrepareJob, 'objects'>, raw: readonly unknown[], post: Post, text?: string): boolean {
  const tc = performance.now();
  let chunk: readonly SceneObject[];
  let objects: string;
  if (job.check) {
    const r = validateObjects(raw, job.at, job.check);
    if (!r.ok) return false;
    chunk = r.objects;
    objects = JSON.stringify(chunk);
  } else {
    chunk = raw as readonly SceneObject[];
    objects = text ?? JSON.stringify(chunk);
  }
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
  const times: ChunkTimes = { check: t0 - tc, prepare: t1 - t0, sample: t2 - t1, pack: performance.now() - t2 };
  post({ type: 'chunk', at: job.at, point: job.point, line: job.line, keys: job.keys, objects, motions: packed, hot, poses, pathPositions, pathIndex, times },
    [packed.ints.buffer, packed.bytes.buffer, packed.floats.buffer, hot.buffer, poses.buffer, pathPositions.buffer, pathIndex.buffer]);
  return true;
}

/**
 * A helper worker's side: one job in, one chunk (or a failure) out; returns whether the chunk
 * passed its check (a failure has been said to the page, which ends the load: true).
 */
export function runHelperJob(job: PrepareJob, post: Post): boolean {
  try {
    return prepareChunk(job, JSON.parse(job.objects) as unknown[], post, job.objects);
  } catch (e) {
    post({ type: 'failed', message: e instanceof Error ? e.message : String(e) });
    return true;
  }
}

/**
 * Keys of an object not yet checked, for the plan and the buffers' sizes: at least 1, as every
 * object has (one without keys, or without a list of them, is refused by its chunk's check).
 */
const keyCount = (o: unknown): number => {
  const keys = typeof o === 'object' && o !== null ? (o as { keyframes?: unknown }).keyframes : undefined;
  return Array.isArray(keys) ? Math.max(1, keys.length) : 1;
};

/** A file's objects, not yet checked: the context of their check, and how to refuse the file. */
interface Unchecked {
  readonly context: ObjectContext;
  readonly refuse: () => void;
  /** The checks of the file's text still to make (repeated keys): false when they refuse it. */
  readonly textPasses: () => boolean;
}

/** Chunks each helper has been given and not yet answered: one to work on, one waiting. */
const AHEAD = 2;

/**
 * Plans the chunks, then checks (`unchecked`: the objects are a file's) and prepares them, here
 * and in the helpers, handed out in order to whoever is free. Posts 'end' with the number of
 * chunks once its own are posted and every helper's passed its check (the page waits for the
 * helpers' chunks too); a chunk refused refuses the file.
 */
async function stream(doc: SceneDocument, session: (SessionInfo & { leftovers: boolean; generation: number }) | undefined, post: Post, pause: () => Promise<void>, helpers: readonly Helper[], times: { read: number; check: number }, unchecked?: Unchecked): Promise<void> {
  const { objects: records, ...meta } = doc;
  const objects: readonly unknown[] = records;
  const samples = samplesPerSegment(objects.length);
  let totalKeys = 0, totalPoints = 0;
  for (const o of objects) {
    const keys = keyCount(o);
    totalKeys += keys;
    totalPoints += pathPoints(keys, samples);
  }
  const totalIndices = 2 * (totalKeys - objects.length) * samples; // every segment: samples lines of two ends
  // The models' bytes are this worker's own copies (decoded from the file or the store): handed
  // over, not copied, so a 20 MB model costs the page no structured clone.
  const assetBuffers = (meta.assets ?? []).map((x) => x.bytes.buffer).filter((b, i, all): b is ArrayBuffer => b instanceof ArrayBuffer && all.indexOf(b) === i);
  post({ type: 'begin', meta, count: objects.length, keys: totalKeys, samples, pathPoints: totalPoints, pathIndices: totalIndices, ...(session ? { session } : {}) }, assetBuffers);
  const plan: { from: number; to: number; job: Omit<PrepareJob, 'objects'> }[] = [];
  for (let from = 0, point = 0, line = 0; from < objects.length;) {
    let to = from, keys = 0, points = 0;
    while (to < objects.length && to - from < CHUNK_OBJECTS && (to === from || keys + keyCount(objects[to]) <= CHUNK_KEYS)) {
      keys += keyCount(objects[to]);
      points += pathPoints(keyCount(objects[to]), samples);
      to++;
    }
    plan.push({ from, to, job: { at: from, point, line, samples, keys, ...(unchecked ? { check: unchecked.context } : {}) } });
    point += points;
    line += 2 * (keys - (to - from)) * samples;
    from = to;
  }
  const jobOf = (c: number): PrepareJob => {
    const { from, to, job } = plan[c]!;
    return { ...job, objects: JSON.stringify(objects.slice(from, to)) };
  };
  // The chunks go out in order, to whoever is free: each helper gets its next chunk when it
  // answers one (heard between this worker's own chunks), so this worker, which also did the
  // serial part of the check, takes what is left, and all finish at about the same time.
  let next = 0;
  const verdicts: Promise<boolean>[] = [];
  const give = (h: number) => {
    if (next >= plan.length) return;
    const answer = helpers[h]!(jobOf(next++));
    verdicts.push(answer);
    void answer.then((passed) => { if (passed) give(h); });
  };
  for (let k = 0; k < AHEAD; k++) for (let h = 0; h < helpers.length; h++) give(h);
  if (unchecked && !unchecked.textPasses()) return unchecked.refuse();
  while (next < plan.length) {
    const c = next++;
    if (!prepareChunk(plan[c]!.job, objects.slice(plan[c]!.from, plan[c]!.to), post)) return unchecked!.refuse();
    await pause();
  }
  if (!(await Promise.all(verdicts)).every(Boolean)) return unchecked!.refuse();
  post({ type: 'end', chunks: plan.length, times });
}
