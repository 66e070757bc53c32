// Loading a scene, as a stream of messages: read the text (or the autosave), parse it and check all
// but its objects' records, then check and prepare a chunk of objects at a time and hand each chunk
// over with its packed motion, its hot records at t = 0 and its sampled paths for the 3D view. It
// runs in a worker (load-worker.ts) for big scenes, so the page never waits for it, with helper
// workers that check and prepare a share of the chunks (checking and preparing are most of an open:
// every core works on them), and on the page itself for small ones (scene-loader.ts assembles the
// chunks either way). A file that any check refuses is checked again whole (validateSceneJson), so
// its errors are every error, in the order and form of any other reader.
import { decodeSceneBytes } from '../core/model/decode.ts';
import { findDuplicateKeys } from '../core/model/duplicate-keys.ts';
import { LIMITS } from '../core/model/schema.ts';
import { isPlainObject } from '../core/model/check-fields.ts';
import { objectsNeedNoMigration } from '../core/model/migrations.ts';
import { chunkText, type ObjectSpans } from '../core/model/split-objects.ts';
import { packPlainRecords, unpackPlainRecords, type PlainRecords } from '../core/model/plain-records.ts';
import { plainRecordsPass, readSceneText, readSceneTextSplit, validateObjects, validateSceneHead, validateSceneJson, type ObjectContext } from '../core/model/validate.ts';
import { readPlainText } from '../core/model/plain-text.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { HOT_STRIDE, clearHotRecord, evaluateWithHot } from '../core/motion/evaluate.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { preparePacked, type PackedMotions } from '../core/motion/transfer.ts';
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
  | { readonly type: 'chunk'; readonly at: number; readonly point: number; readonly line: number; readonly keys: number; readonly objects: ChunkRecords; readonly motions: PackedMotions; readonly hot: Float64Array; readonly poses: Float32Array; readonly pathPositions: Float32Array; readonly pathIndex: Uint32Array; readonly times: ChunkTimes }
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
    // A file of the usual shape is split into its objects' texts, which the workers parse a chunk
    // at a time side by side (split-objects.ts); any other is read whole here first.
    const split = readSceneTextSplit(text);
    if (split !== undefined && !split.ok) return post({ type: 'refused', errors: split.errors.map((e) => e.toString()) });
    const parts = split?.ok === true && isPlainObject(split.head) && objectsNeedNoMigration(split.head['version']) ? split : undefined;
    const read = parts === undefined ? readSceneText(text) : undefined;
    if (read !== undefined && !read.ok) return post({ type: 'refused', errors: read.errors.map((e) => e.toString()) });
    // Every error, as parseScene lists them: the whole check again, only for a refused file.
    const refuse = () => {
      const whole = read ?? readSceneText(text);
      if (!whole.ok) return post({ type: 'refused', errors: whole.errors.map((e) => e.toString()) });
      const textErrors = whole.textErrors();
      const r = textErrors.length > 0 ? { ok: false as const, errors: textErrors } : validateSceneJson(whole.json);
      post(r.ok ? { type: 'failed', message: 'a check refused a file that the whole check accepts' } : { type: 'refused', errors: r.errors.map((e) => e.toString()) });
    };
    const head = validateSceneHead(parts?.head ?? read!.json);
    if (!head.ok || (parts !== undefined && parts.spans.starts.length > LIMITS.maxObjects)) return refuse();
    post({ type: 'progress', fraction: CHECK_DONE });
    const times = { read: t1 - t0, check: performance.now() - t1 };
    // The scan for repeated keys runs once the helpers have their first chunks, and counts as check.
    const textPasses = () => {
      const t = performance.now();
      const passes = (parts?.headErrors ?? read!.textErrors)().length === 0;
      times.check += performance.now() - t;
      return passes;
    };
    // Split, each chunk scans its objects' text for repeated keys (the loading worker scans the
    // rest), and knows no other chunk's ids: the look-at targets and the ids' uniqueness are
    // checked once all are in (stream).
    const context = parts === undefined ? head.context : { ...head.context, targetsLater: true };
    const source = parts === undefined ? recordSource(head.scene.objects) : spanSource(parts.body, parts.spans);
    await stream(head.scene, source, undefined, post, pause, helpers, times, { context, refuse, textPasses, scanKeys: parts !== undefined });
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
    await stream(r.doc, recordSource(r.doc.objects), { fileName: r.fileName, dirty: r.dirty, leftovers: r.leftovers, generation: r.generation }, post, pause, helpers, times);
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
  /** The objects' text is a slice of the file's (readSceneTextSplit): scanned for repeated keys here. */
  readonly scanKeys?: boolean;
}

/**
 * A prepared chunk's checked records on their way to the page: packed when all are plain
 * (core/model/plain-records.ts: the page builds them several times faster than it parses their
 * JSON, and V8 puts them straight in the old generation), else their JSON text.
 */
export type ChunkRecords = string | PlainRecords;

/** The records of a chunk message, as objects (the page's side of ChunkRecords). */
export function chunkObjects(records: ChunkRecords): SceneObject[] {
  return typeof records === 'string' ? JSON.parse(records) as SceneObject[] : unpackPlainRecords(records);
}

/**
 * A chunk that passed its check. `ids` and `targets` where its check left the checks across
 * chunks for later (ObjectContext.targetsLater): its objects' ids, and the ids its look-at targets name.
 */
export interface ChunkPassed {
  readonly ids?: readonly string[];
  readonly targets?: readonly string[];
}

/**
 * Hands a chunk to a helper worker (load-worker.ts), which checks and prepares it and posts it to
 * the page itself; it answers whether the chunk passed its check (undefined: it did not, and
 * nothing was posted).
 */
export type Helper = (job: PrepareJob) => Promise<ChunkPassed | undefined>;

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
 * reads them), the sampled paths, all packed for transfer. `raw` are the chunk's objects, or
 * undefined where only `text`, their JSON, is given (a chunk of `job.scanKeys` needs the text: a
 * chunk of plain objects is read from it directly, any other parsed). Undefined, and nothing
 * posted, when the check refuses the chunk (text that is not JSON included).
 */
export function prepareChunk(job: Omit<PrepareJob, 'objects'>, raw: readonly unknown[] | undefined, post: Post, text?: string): ChunkPassed | undefined {
  const tc = performance.now();
  let chunk: readonly SceneObject[];
  let objects: ChunkRecords;
  let passed: ChunkPassed = {};
  if (job.check) {
    const plain = job.scanKeys === true && text !== undefined ? readCheckedPlainText(text, job.at, job.check) : undefined;
    if (plain !== undefined) {
      chunk = plain.records;
      objects = plain.packed;
    } else {
      // Not JSON: refused (the whole check says why).
      raw ??= parsedOrUndefined(text);
      if (raw === undefined) return undefined;
      // Only whether a key repeats: the whole check says where, if one does.
      if (job.scanKeys === true && (text === undefined || findDuplicateKeys(text, () => {}) > 0)) return undefined;
      const r = validateObjects(raw, job.at, job.check);
      if (!r.ok) return undefined;
      chunk = r.objects;
      objects = packPlainRecords(chunk) ?? JSON.stringify(chunk);
    }
    if (job.check.targetsLater === true) passed = idsOf(chunk);
  } else {
    // Checked records (an autosave's): their text is this code's own JSON, so a parse that throws is a bug.
    raw ??= JSON.parse(text!) as unknown[];
    chunk = raw as readonly SceneObject[];
    objects = packPlainRecords(chunk) ?? text ?? JSON.stringify(chunk);
  }
  const t0 = performance.now();
  const prepared = preparePacked(chunk);
  const motions = prepared.motions;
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
  const packed = prepared.pack();
  const times: ChunkTimes = { check: t0 - tc, prepare: t1 - t0, sample: t2 - t1, pack: performance.now() - t2 };
  const transfer: Transferable[] = [packed.ints.buffer, packed.bytes.buffer, packed.floats.buffer, hot.buffer, poses.buffer, pathPositions.buffer, pathIndex.buffer];
  if (typeof objects !== 'string') transfer.push(objects.numbers.buffer, objects.ints.buffer, objects.lengths.buffer);
  post({ type: 'chunk', at: job.at, point: job.point, line: job.line, keys: job.keys, objects, motions: packed, hot, poses, pathPositions, pathIndex, times }, transfer);
  return passed;
}

/**
 * A file's chunk whose objects are all of the plainest shape, read from its text at once
 * (core/model/plain-text.ts) and checked for the rules besides the schema's: its checked records,
 * and those packed for the page. Undefined for any other chunk, which takes the full check.
 */
function readCheckedPlainText(text: string, at: number, context: ObjectContext): { records: SceneObject[]; packed: PlainRecords } | undefined {
  const packed = readPlainText(text);
  if (packed === undefined) return undefined;
  const records = unpackPlainRecords(packed);
  return plainRecordsPass(records, at, context) ? { records, packed } : undefined;
}

function parsedOrUndefined(text: string | undefined): unknown[] | undefined {
  if (text === undefined) return undefined;
  try {
    return JSON.parse(text) as unknown[];
  } catch {
    return undefined;
  }
}

/** What the checks across chunks need of these checked objects (ChunkPassed). */
function idsOf(objects: readonly SceneObject[]): ChunkPassed {
  const ids: string[] = [], targets: string[] = [];
  for (const o of objects) {
    ids.push(o.id);
    const target = o.orientation?.target;
    if (typeof target === 'string' && target !== '') targets.push(target);
  }
  return { ids, targets };
}

/**
 * The checks across chunks that a split file's chunks left for later (ObjectContext.targetsLater),
 * as the whole check makes them: no object id twice (empty ids aside), and every look-at target
 * that names an object names one of the file's.
 */
function idsHold(chunks: readonly ChunkPassed[]): boolean {
  const ids = new Set<string>();
  let named = 0;
  for (const c of chunks) for (const id of c.ids ?? []) {
    if (id === '') continue;
    ids.add(id);
    named++;
  }
  if (ids.size !== named) return false;
  for (const c of chunks) for (const target of c.targets ?? []) if (!ids.has(target)) return false;
  return true;
}

/**
 * A helper worker's side: one job in, one chunk (or a failure) out; returns whether the chunk
 * passed its check (a failure has been said to the page, which ends the load: passed). A file's
 * chunk is its own slice of the file's text, which may not be JSON: then it did not pass.
 */
export function runHelperJob(job: PrepareJob, post: Post): ChunkPassed | undefined {
  try {
    return prepareChunk(job, undefined, post, job.objects);
  } catch (e) {
    post({ type: 'failed', message: e instanceof Error ? e.message : String(e) });
    return {};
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

/**
 * A scene's objects as the chunks need them: how many keys each has (before any check), and a run
 * of them as JSON text (a helper's job) or as this worker's own chunk: values, or their text
 * (a file's, which prepareChunk reads or parses).
 */
interface ObjectSource {
  readonly count: number;
  keyCount(i: number): number;
  text(from: number, to: number): string;
  values(from: number, to: number): { readonly raw?: readonly unknown[]; readonly text?: string };
}

/** Objects already parsed (a file read whole, an autosave). */
function recordSource(objects: readonly unknown[]): ObjectSource {
  return {
    count: objects.length,
    keyCount: (i) => keyCount(objects[i]),
    text: (from, to) => JSON.stringify(objects.slice(from, to)),
    values: (from, to) => ({ raw: objects.slice(from, to) }),
  };
}

/** A split file's objects (readSceneTextSplit): slices of its text, parsed where they are checked. */
function spanSource(body: string, spans: ObjectSpans): ObjectSource {
  return {
    count: spans.starts.length,
    keyCount: (i) => Math.max(1, spans.keys[i]!),
    text: (from, to) => chunkText(body, spans, from, to),
    values: (from, to) => ({ text: chunkText(body, spans, from, to) }),
  };
}

/** A file's objects, not yet checked: the context of their check, and how to refuse the file. */
interface Unchecked {
  readonly context: ObjectContext;
  readonly refuse: () => void;
  /** The checks of the file's text still to make (repeated keys): false when they refuse it. */
  readonly textPasses: () => boolean;
  /** Each chunk scans its objects' text for repeated keys (PrepareJob.scanKeys). */
  readonly scanKeys?: boolean;
}

/** Chunks each helper has been given and not yet answered: one to work on, one waiting. */
const AHEAD = 2;

/**
 * Plans the chunks, then checks (`unchecked`: the objects are a file's) and prepares them, here
 * and in the helpers, handed out in order to whoever is free. Posts 'end' with the number of
 * chunks once its own are posted and every helper's passed its check (the page waits for the
 * helpers' chunks too); a chunk refused refuses the file.
 */
async function stream(doc: SceneDocument, source: ObjectSource, session: (SessionInfo & { leftovers: boolean; generation: number }) | undefined, post: Post, pause: () => Promise<void>, helpers: readonly Helper[], times: { read: number; check: number }, unchecked?: Unchecked): Promise<void> {
  const { objects: _records, ...meta } = doc;
  const count = source.count;
  const samples = samplesPerSegment(count);
  let totalKeys = 0, totalPoints = 0;
  for (let i = 0; i < count; i++) {
    const keys = source.keyCount(i);
    totalKeys += keys;
    totalPoints += pathPoints(keys, samples);
  }
  const totalIndices = 2 * (totalKeys - count) * samples; // every segment: samples lines of two ends
  // The models' bytes are this worker's own copies (decoded from the file or the store): handed
  // over, not copied, so a 20 MB model costs the page no structured clone.
  const assetBuffers = (meta.assets ?? []).map((x) => x.bytes.buffer).filter((b, i, all): b is ArrayBuffer => b instanceof ArrayBuffer && all.indexOf(b) === i);
  post({ type: 'begin', meta, count, keys: totalKeys, samples, pathPoints: totalPoints, pathIndices: totalIndices, ...(session ? { session } : {}) }, assetBuffers);
  const plan: { from: number; to: number; job: Omit<PrepareJob, 'objects'> }[] = [];
  for (let from = 0, point = 0, line = 0; from < count;) {
    let to = from, keys = 0, points = 0;
    while (to < count && to - from < CHUNK_OBJECTS && (to === from || keys + source.keyCount(to) <= CHUNK_KEYS)) {
      keys += source.keyCount(to);
      points += pathPoints(source.keyCount(to), samples);
      to++;
    }
    plan.push({ from, to, job: { at: from, point, line, samples, keys, ...(unchecked ? { check: unchecked.context } : {}), ...(unchecked?.scanKeys === true ? { scanKeys: true } : {}) } });
    point += points;
    line += 2 * (keys - (to - from)) * samples;
    from = to;
  }
  const jobOf = (c: number): PrepareJob => {
    const { from, to, job } = plan[c]!;
    return { ...job, objects: source.text(from, to) };
  };
  // The chunks go out in order, to whoever is free: each helper gets its next chunk when it
  // answers one (heard between this worker's own chunks), so this worker, which also did the
  // serial part of the check, takes what is left, and all finish at about the same time.
  let next = 0;
  const verdicts: Promise<ChunkPassed | undefined>[] = [];
  const give = (h: number) => {
    if (next >= plan.length) return;
    const answer = helpers[h]!(jobOf(next++));
    verdicts.push(answer);
    void answer.then((passed) => { if (passed) give(h); });
  };
  for (let k = 0; k < AHEAD; k++) for (let h = 0; h < helpers.length; h++) give(h);
  if (unchecked && !unchecked.textPasses()) return unchecked.refuse();
  const own: ChunkPassed[] = [];
  while (next < plan.length) {
    const { from, to, job } = plan[next++]!;
    const values = source.values(from, to);
    const passed = prepareChunk(job, values.raw, post, values.text);
    if (passed === undefined) return unchecked!.refuse();
    own.push(passed);
    await pause();
  }
  const answers = await Promise.all(verdicts);
  if (!answers.every((a) => a !== undefined)) return unchecked!.refuse();
  if (unchecked?.context.targetsLater === true && !idsHold([...own, ...answers])) return unchecked.refuse();
  post({ type: 'end', chunks: plan.length, times });
}
