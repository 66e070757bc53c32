// Reading a scene file (SPEC §1): text → JSON (no key twice in an object) → version gate and
// migrations → schema check → the rules a schema cannot say (a segment that never ends, a scene
// longer than 24 h, a pinned key that cannot be reached). All errors are collected; a file either loads completely or not at all.
// Never throws for bad input. Every reader (the editor's open and paste, the autosave restore,
// the command line) goes through parseScene or validateSceneJson.
import { checkField, checkRecord, child, INVALID, isPlainObject, Report, type JsonObject } from './check-fields.ts';
import { findDuplicateKeys } from './duplicate-keys.ts';
import { headText, splitObjects, type ObjectSpans } from './split-objects.ts';
import { checkDurations, checkPins, closedRaw } from './duration-limit.ts';
import { describeValue, ROOT, SceneError } from './errors.ts';
import { locateJsonError } from './json-error.ts';
import { checkOrientations } from './orientation-check.ts';
import { migrate, MIGRATIONS, type Migration } from './migrations.ts';
import { DEFAULTS, LIMITS, sceneSchema } from './schema.ts';
import { CURRENT_VERSION, type SceneDocument, type SceneObject } from './types.ts';

export type SceneResult =
  | { readonly ok: true; readonly scene: SceneDocument; readonly warnings: readonly SceneError[] }
  | { readonly ok: false; readonly errors: readonly SceneError[] };

export interface ReadOptions {
  /** The migration steps to use; tests inject their own. */
  readonly migrations?: readonly Migration[];
}

const fail = (errors: readonly SceneError[]): SceneResult => ({ ok: false, errors });
const refusal = (errors: readonly SceneError[]) => ({ ok: false as const, errors });

/** Parses and validates the text of a `*.inbetween.json` file. */
export function parseScene(text: string, options: ReadOptions = {}): SceneResult {
  const read = readSceneText(text);
  if (!read.ok) return read;
  const refused = read.textErrors();
  return refused.length > 0 ? fail(refused) : validateSceneJson(read.json, options);
}

/**
 * The JSON of a file's text, with the checks only the text allows: its size and JSON syntax at
 * once, and in `textErrors` (none when the file passes) no key twice in an object and the size
 * beyond its models. parseScene's first half, for the loading worker, which can hand out the
 * objects' chunks before it scans the text for keys, and checks the rest with validateSceneHead
 * and validateObjects.
 */
export function readSceneText(text: string): { readonly ok: true; readonly json: unknown; readonly textErrors: () => readonly SceneError[] } | { readonly ok: false; readonly errors: readonly SceneError[] } {
  const size = checkTextSize(text);
  if (!size.ok) return size;
  const body = size.body;
  let json: unknown;
  try {
    json = JSON.parse(body);
  } catch (e) {
    const at = locateJsonError(body);
    const message = body.trim() === '' ? 'the text is empty' : at === null
      ? (e instanceof Error ? e.message : String(e))
      : `${at.message} at line ${at.line}, column ${at.column}`;
    return refusal([new SceneError(ROOT, `not valid JSON: ${message}`)]);
  }
  return { ok: true, json, textErrors: textChecks(text, body, size.large, json) };
}

/**
 * readSceneText for the loading workers, which parse a big file's objects themselves, a chunk at a
 * time side by side (split-objects.ts): `head` is the file's JSON with its objects as [], `spans`
 * where each object's text lies in `body` (the text without a byte order mark). Undefined where the
 * file is not shaped for that, or its head is not valid JSON: readSceneText then reads it whole
 * (and says what is wrong). `headErrors` are textErrors for all but the objects, whose texts their
 * chunks scan for repeated keys (findDuplicateKeys): none means the file passes them; any is
 * said, with every other error, by reading the file whole.
 */
export function readSceneTextSplit(text: string): { readonly ok: true; readonly head: unknown; readonly body: string; readonly spans: ObjectSpans; readonly headErrors: () => readonly SceneError[] } | { readonly ok: false; readonly errors: readonly SceneError[] } | undefined {
  if (typeof text !== 'string') return undefined;
  const size = checkTextSize(text);
  if (!size.ok) return size;
  const body = size.body;
  const spans = splitObjects(body);
  if (spans === undefined) return undefined;
  const headJson = headText(body, spans);
  let head: unknown;
  try {
    head = JSON.parse(headJson);
  } catch {
    return undefined;
  }
  // A second "objects" (which JSON.parse would keep) is in the head: read whole, where the scan
  // for repeated keys refuses it.
  if (!isPlainObject(head) || !Array.isArray(head['objects']) || head['objects'].length > 0) return undefined;
  return { ok: true, head, body, spans, headErrors: textChecks(text, headJson, size.large, head) };
}

/** The size checks of a file's text, and the text without a UTF-8 byte order mark. */
function checkTextSize(text: string): { readonly ok: true; readonly body: string; readonly large: boolean } | { readonly ok: false; readonly errors: readonly SceneError[] } {
  if (typeof text !== 'string') return refusal([new SceneError(ROOT, `must be text (got ${describeValue(text)})`)]);
  const large = exceedsUtf8Bytes(text, LIMITS.maxFileBytes);
  if (large && exceedsUtf8Bytes(text, LIMITS.maxFileBytesWithAssets)) {
    return refusal([new SceneError(ROOT, `the file is too large: more than ${LIMITS.maxFileBytesWithAssets / 2 ** 20} MB with its models, or ${LIMITS.maxFileBytes / 2 ** 20} MB without them (the limits for a scene file)`)]);
  }
  return { ok: true, body: text.charCodeAt(0) === 0xfeff ? text.slice(1) : text, large };
}

/**
 * The checks of textErrors: no key twice in an object of `scanned` (the file's text, or all of it
 * but its objects), and the size of `text` beyond the models' text (`json` holds the assets).
 */
function textChecks(text: string, scanned: string, large: boolean, json: unknown): () => readonly SceneError[] {
  return () => {
    // JSON.parse kept the last of equal keys: which one the author meant is unknown, so refuse.
    const duplicates = new Report();
    findDuplicateKeys(scanned, (d) => duplicates.add(d.path,
      `duplicate key ${describeValue(d.key)} at line ${d.line}, column ${d.column}: a key may appear only once in an object`));
    if (duplicates.total > 0) return duplicates.list();
    // A file with models may be larger by their base64 text.
    if (large && text.length - assetTextLength(json) > LIMITS.maxFileBytes) {
      return [new SceneError(ROOT, `the file is too large: more than ${LIMITS.maxFileBytes / 2 ** 20} MB (the limit for a scene file)`)];
    }
    return [];
  };
}

/** Validates an already parsed value (a file's JSON, or a document handed over by other code). */
export function validateSceneJson(value: unknown, options: ReadOptions = {}): SceneResult {
  const r = new Report();
  const warnings: SceneError[] = [];
  const json = migrated(value, options, r, warnings);
  if (json === undefined) return fail(r.list());
  const checked = checkRecord(sceneSchema, json, '', r);
  const objects = json['objects'];
  if (Array.isArray(objects) && objects.length <= LIMITS.maxObjects) checkObjectRules(objects, 0, objectContext(json, objects), r);
  if (checked === INVALID || r.total > 0) return fail(r.list());
  checkPins((checked as SceneDocument).objects, 0, r);
  if (r.total > 0) return fail(r.list());
  return { ok: true, scene: checked as SceneDocument, warnings };
}

/**
 * The JSON brought to the current version (`undefined`, with the error in `r`, when that cannot be
 * done). A missing or malformed version is reported and the rest checked against the current rules.
 */
function migrated(value: unknown, options: ReadOptions, r: Report, warnings: SceneError[]): JsonObject | undefined {
  if (!isPlainObject(value)) {
    r.add('', `must be an object (got ${describeValue(value)})`);
    return undefined;
  }
  const steps = options.migrations ?? MIGRATIONS;
  const m = migrate(value, steps);
  if (m.ok) {
    if (m.from !== CURRENT_VERSION && !steps.every((s) => s.from < m.from || s.quiet === true)) {
      warnings.push(new SceneError('version', `migrated from version ${m.from} to ${CURRENT_VERSION}; saving writes version ${CURRENT_VERSION}`));
    }
    return m.json;
  }
  const v = value['version'];
  const malformed = typeof v !== 'number' || !Number.isInteger(v);
  // A newer or unmigratable file would be checked against the wrong rules: stop here. A missing
  // or malformed version is checked against the current rules, so every error is listed.
  if (!malformed) {
    checkField(sceneSchema.fields.format, value['format'], 'format', r, value);
    r.add(m.error.path, m.error.message);
    return undefined;
  }
  r.add(m.error.path, m.error.message);
  return { ...value, version: CURRENT_VERSION };
}

/**
 * What checking some of a file's objects needs to know of the others and of the file: its assets'
 * ids, and which of the ids that look-at targets name belong to an object of the file. Plain
 * arrays, so it travels to the loading workers (a few ids, not 100,000).
 */
export interface ObjectContext {
  readonly assetIds: readonly string[];
  readonly targetIds: readonly string[];
  /**
   * The loading workers of a file whose objects they parse themselves (readSceneTextSplit) know
   * no other chunk's ids: a look-at target that names an object is checked once all chunks are
   * in (load-pipeline.ts), with the object ids, which are unique then too.
   */
  readonly targetsLater?: boolean;
}

export function objectContext(json: JsonObject, objects: readonly unknown[]): ObjectContext {
  const assets = json['assets'];
  const assetIds: string[] = [];
  if (Array.isArray(assets)) for (const a of assets) if (isPlainObject(a) && typeof a['id'] === 'string') assetIds.push(a['id']);
  const targets = new Set<string>();
  for (const o of objects) {
    const or = isPlainObject(o) ? o['orientation'] : undefined;
    if (isPlainObject(or) && typeof or['target'] === 'string') targets.add(or['target']);
  }
  const targetIds: string[] = [];
  if (targets.size > 0) for (const o of objects) if (isPlainObject(o) && typeof o['id'] === 'string' && targets.has(o['id'])) targetIds.push(o['id']);
  return { assetIds, targetIds };
}

/**
 * The rules of objects the schema cannot say, for `objects`, which are the file's objects from
 * index `base` on (all of them, or a loading worker's chunk): the paths name their place in the file.
 */
function checkObjectRules(objects: readonly unknown[], base: number, context: ObjectContext, r: Report): void {
  checkStandstill(objects, base, r);
  checkModelRefs(objects, base, new Set(context.assetIds), r);
  checkDurations(objects, base, r);
  checkOrientations(objects, base, context.targetsLater === true ? undefined : new Set(context.targetIds), r);
}

export type HeadResult =
  | {
    readonly ok: true;
    /** The checked scene, but its `objects` are the file's, not yet checked: validateObjects checks them. */
    readonly scene: SceneDocument;
    readonly context: ObjectContext;
    readonly warnings: readonly SceneError[];
  }
  /** The file is refused: validateSceneJson says why (with every error, in its order). */
  | { readonly ok: false };

/**
 * validateSceneJson in two parts, so a big file's objects can be checked a chunk at a time, in
 * several workers: this part checks all but the objects' records (the version, the scene's own
 * fields, the list of objects, its length and unique ids); validateObjects checks the records.
 * The file is valid when both pass, and then the records are those validateSceneJson gives.
 */
export function validateSceneHead(value: unknown, options: ReadOptions = {}): HeadResult {
  const r = new Report();
  const warnings: SceneError[] = [];
  const json = migrated(value, options, r, warnings);
  if (json === undefined) return { ok: false };
  const checked = checkRecord(sceneSchema, json, '', r, sceneSchema.fields.objects);
  if (checked === INVALID || r.total > 0) return { ok: false };
  const scene = checked as SceneDocument;
  return { ok: true, scene, context: objectContext(json, scene.objects), warnings };
}

/**
 * Checks objects [at, at + objects.length) of a file whose head passed validateSceneHead: the
 * checks validateSceneJson makes of them, with the same paths (`objects[at + i]…`).
 */
export function validateObjects(objects: readonly unknown[], at: number, context: ObjectContext): { readonly ok: true; readonly objects: SceneObject[] } | { readonly ok: false; readonly errors: readonly SceneError[] } {
  const r = new Report();
  const item = sceneSchema.fields.objects.item;
  const out = new Array<SceneObject>(objects.length);
  for (let i = 0; i < objects.length; i++) out[i] = checkRecord(item, objects[i], child('objects', at + i), r) as SceneObject;
  checkObjectRules(objects, at, context, r);
  if (r.total === 0) checkPins(out, at, r);
  return r.total > 0 ? { ok: false, errors: r.list() } : { ok: true, objects: out };
}

/**
 * Whether records of objects [at, at + objects.length) that are already of the checked form (as
 * plain-text.ts reads them) pass the rules the schema cannot say: the rest of validateObjects.
 */
export function plainRecordsPass(objects: readonly SceneObject[], at: number, context: ObjectContext): boolean {
  const r = new Report();
  checkObjectRules(objects, at, context, r);
  if (r.total === 0) checkPins(objects, at, r);
  return r.total === 0;
}

/**
 * Two consecutive keys that lie apart with speeds adding up to (almost) 0 make a segment that takes forever
 * (T_i = 2 L_i / (v_i + v_{i+1}), SPEC §2). Checked on the raw JSON so it is reported alongside
 * any other error; only keys whose speed and position are themselves valid take part.
 */
function checkStandstill(objects: readonly unknown[], base: number, r: Report): void {
  objects.forEach((o: unknown, i) => {
    const oi = base + i;
    const keys = isPlainObject(o) ? o['keyframes'] : undefined;
    if (!Array.isArray(keys) || keys.length > LIMITS.maxKeyframesPerObject) return;
    const n = keys.length;
    // A closed path runs on from the last key back to key 0 (two keys closed: the same pair twice, checked once).
    const last = closedRaw(o) && n >= 3 ? n : n - 1;
    for (let i = 1; i <= last; i++) {
      const a: unknown = keys[i - 1];
      const b: unknown = keys[i % n];
      if (!isPlainObject(a) || !isPlainObject(b)) continue;
      const va = a['speed'] ?? DEFAULTS.speed, vb = b['speed'] ?? DEFAULTS.speed;
      if (!isSpeed(va) || !isSpeed(vb) || va + vb >= LIMITS.minSpeedSum) continue;
      const pa = a['position'];
      const pb = b['position'];
      if (!isVec3(pa) || !isVec3(pb) || (pa[0] === pb[0] && pa[1] === pb[1] && pa[2] === pb[2])) continue;
      const j = i % n;
      const closing = j === 0 ? ' (the closed path runs on from the last key back to key 0)' : '';
      r.add(`objects[${oi}].keyframes[${j}].speed`, va === 0 && vb === 0
        ? `keys ${i - 1} and ${j} both have speed 0 but lie apart, so the object would never arrive${closing}`
        : `keys ${i - 1} and ${j} lie apart but their speeds (${va} and ${vb}) add up to less than ${LIMITS.minSpeedSum}, so the object would never arrive${closing}`);
    }
  });
}

/** Characters of the assets' base64 text: what a file with models may hold beyond maxFileBytes. */
function assetTextLength(json: unknown): number {
  const assets = isPlainObject(json) ? json['assets'] : undefined;
  if (!Array.isArray(assets)) return 0;
  let n = 0;
  for (const a of assets) {
    const b: unknown = isPlainObject(a) ? a['bytes'] : undefined;
    if (typeof b === 'string') n += b.length;
  }
  return n;
}

const MODEL_FIELDS = ['asset', 'scale', 'pivot'] as const;

/**
 * A model names one of the scene's assets; `asset`, `scale` and `pivot` belong to models only
 * (on a cube they would do nothing, silently). Checked on the raw JSON, beside every other error.
 */
function checkModelRefs(objects: readonly unknown[], base: number, ids: ReadonlySet<string>, r: Report): void {
  objects.forEach((o: unknown, oi) => {
    const i = base + oi;
    if (!isPlainObject(o)) return;
    const type = o['type'];
    const asset = o['asset'];
    if (type === 'model') {
      if (asset === undefined) r.add(`objects[${i}].asset`, 'is missing (an object of type "model" names one of the scene\'s assets)');
      else if (typeof asset === 'string' && asset !== '' && !ids.has(asset)) r.add(`objects[${i}].asset`, `no asset with id ${describeValue(asset)}`);
      return;
    }
    if (typeof type !== 'string') return;
    for (const f of MODEL_FIELDS) {
      if (o[f] !== undefined) r.add(`objects[${i}].${f}`, `only an object of type "model" has ${f === 'asset' ? 'an' : 'a'} ${f} (this one is of type ${describeValue(type)})`);
    }
  });
}

const isSpeed = (v: unknown): v is number => typeof v === 'number' && v >= 0 && v <= 1000;

const isVec3 = (v: unknown): v is [number, number, number] =>
  Array.isArray(v) && v.length === 3 && v.every((c) => typeof c === 'number' && Number.isFinite(c));

/** Whether `text` takes more than `limit` bytes as UTF-8, without encoding it. */
export function exceedsUtf8Bytes(text: string, limit: number): boolean {
  if (text.length > limit) return true;
  if (text.length * 3 <= limit) return false;
  // One byte per ASCII unit: only the runs beyond ASCII add bytes, and a regular expression finds
  // them about five times as fast as a loop over every unit (most files have none).
  const runs = /[\u0080-\uffff]+/g;
  let n = text.length;
  for (let m = runs.exec(text); m !== null; m = runs.exec(text)) {
    n += extraUtf8Bytes(text, m.index, m.index + m[0].length);
    if (n > limit) return true;
  }
  return false;
}

/** UTF-8 bytes beyond one per unit in [start, end), all beyond ASCII: a pair of surrogates takes 4 bytes, a lone one 3. */
function extraUtf8Bytes(text: string, start: number, end: number): number {
  let n = 0;
  for (let i = start; i < end; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x800) n += 1;
    else if (c >= 0xd800 && c <= 0xdbff && (text.charCodeAt(i + 1) & 0xfc00) === 0xdc00) { n += 2; i++; }
    else n += 2;
  }
  return n;
}
