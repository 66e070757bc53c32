// Reading a scene file (SPEC §1): text → JSON (no key twice in an object) → version gate and
// migrations → schema check → the rules a schema cannot say (a segment that never ends, a scene
// longer than 24 h, a pinned key that cannot be reached). All errors are collected; a file either loads completely or not at all.
// Never throws for bad input. Every reader (the editor's open and paste, the autosave restore,
// the command line) goes through parseScene or validateSceneJson.
import { checkField, checkRecord, INVALID, isPlainObject, Report, type JsonObject } from './check-fields.ts';
import { findDuplicateKeys } from './duplicate-keys.ts';
import { checkDurations, checkPins, closedRaw } from './duration-limit.ts';
import { describeValue, ROOT, SceneError } from './errors.ts';
import { locateJsonError } from './json-error.ts';
import { checkOrientations } from './orientation-check.ts';
import { migrate, MIGRATIONS, type Migration } from './migrations.ts';
import { DEFAULTS, LIMITS, sceneSchema } from './schema.ts';
import { CURRENT_VERSION, type SceneDocument } from './types.ts';

export type SceneResult =
  | { readonly ok: true; readonly scene: SceneDocument; readonly warnings: readonly SceneError[] }
  | { readonly ok: false; readonly errors: readonly SceneError[] };

export interface ReadOptions {
  /** The migration steps to use; tests inject their own. */
  readonly migrations?: readonly Migration[];
}

const fail = (errors: readonly SceneError[]): SceneResult => ({ ok: false, errors });

/** Parses and validates the text of a `*.inbetween.json` file. */
export function parseScene(text: string, options: ReadOptions = {}): SceneResult {
  if (typeof text !== 'string') return fail([new SceneError(ROOT, `must be text (got ${describeValue(text)})`)]);
  // A file with models may be larger by their base64 text (checked once it is parsed, below).
  const tooLarge = () => fail([new SceneError(ROOT, `the file is too large: more than ${LIMITS.maxFileBytes / 2 ** 20} MB (the limit for a scene file)`)]);
  const large = exceedsUtf8Bytes(text, LIMITS.maxFileBytes);
  if (large && exceedsUtf8Bytes(text, LIMITS.maxFileBytesWithAssets)) {
    return fail([new SceneError(ROOT, `the file is too large: more than ${LIMITS.maxFileBytesWithAssets / 2 ** 20} MB with its models, or ${LIMITS.maxFileBytes / 2 ** 20} MB without them (the limits for a scene file)`)]);
  }
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text; // a UTF-8 byte order mark
  let json: unknown;
  try {
    json = JSON.parse(body);
  } catch (e) {
    const at = locateJsonError(body);
    const message = body.trim() === '' ? 'the text is empty' : at === null
      ? (e instanceof Error ? e.message : String(e))
      : `${at.message} at line ${at.line}, column ${at.column}`;
    return fail([new SceneError(ROOT, `not valid JSON: ${message}`)]);
  }
  // JSON.parse kept the last of equal keys: which one the author meant is unknown, so refuse.
  const duplicates = new Report();
  findDuplicateKeys(body, (d) => duplicates.add(d.path,
    `duplicate key ${describeValue(d.key)} at line ${d.line}, column ${d.column}: a key may appear only once in an object`));
  if (duplicates.total > 0) return fail(duplicates.list());
  if (large && text.length - assetTextLength(json) > LIMITS.maxFileBytes) return tooLarge();
  return validateSceneJson(json, options);
}

/** Validates an already parsed value (a file's JSON, or a document handed over by other code). */
export function validateSceneJson(value: unknown, options: ReadOptions = {}): SceneResult {
  const r = new Report();
  if (!isPlainObject(value)) {
    r.add('', `must be an object (got ${describeValue(value)})`);
    return fail(r.list());
  }
  const warnings: SceneError[] = [];
  let json: JsonObject;
  const steps = options.migrations ?? MIGRATIONS;
  const m = migrate(value, steps);
  if (m.ok) {
    json = m.json;
    if (m.from !== CURRENT_VERSION && !steps.every((s) => s.from < m.from || s.quiet === true)) {
      warnings.push(new SceneError('version', `migrated from version ${m.from} to ${CURRENT_VERSION}; saving writes version ${CURRENT_VERSION}`));
    }
  } else {
    const v = value['version'];
    const malformed = typeof v !== 'number' || !Number.isInteger(v);
    // A newer or unmigratable file would be checked against the wrong rules: stop here. A missing
    // or malformed version is checked against the current rules, so every error is listed.
    if (!malformed) {
      checkField(sceneSchema.fields.format, value['format'], 'format', r, value);
      r.add(m.error.path, m.error.message);
      return fail(r.list());
    }
    r.add(m.error.path, m.error.message);
    json = { ...value, version: CURRENT_VERSION };
  }
  const checked = checkRecord(sceneSchema, json, '', r);
  checkStandstill(json, r);
  checkModelRefs(json, r);
  checkDurations(json, r);
  checkOrientations(json, r);
  if (checked === INVALID || r.total > 0) return fail(r.list());
  checkPins(checked as SceneDocument, r);
  if (r.total > 0) return fail(r.list());
  return { ok: true, scene: checked as SceneDocument, warnings };
}

/**
 * Two consecutive keys that lie apart with speeds adding up to (almost) 0 make a segment that takes forever
 * (T_i = 2 L_i / (v_i + v_{i+1}), SPEC §2). Checked on the raw JSON so it is reported alongside
 * any other error; only keys whose speed and position are themselves valid take part.
 */
function checkStandstill(json: JsonObject, r: Report): void {
  const objects = json['objects'];
  if (!Array.isArray(objects) || objects.length > LIMITS.maxObjects) return;
  objects.forEach((o: unknown, oi) => {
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
function checkModelRefs(json: JsonObject, r: Report): void {
  const objects = json['objects'];
  if (!Array.isArray(objects) || objects.length > LIMITS.maxObjects) return;
  const assets = json['assets'];
  const ids = new Set<string>();
  if (Array.isArray(assets)) for (const a of assets) if (isPlainObject(a) && typeof a['id'] === 'string') ids.add(a['id']);
  objects.forEach((o: unknown, i) => {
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
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) n += 1;
    else if (c < 0x800) n += 2;
    else if (c >= 0xd800 && c <= 0xdbff && (text.charCodeAt(i + 1) & 0xfc00) === 0xdc00) { n += 4; i++; }
    else n += 3;
    if (n > limit) return true;
  }
  return false;
}
