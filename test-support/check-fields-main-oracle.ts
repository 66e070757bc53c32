// A test-only copy of main's src/core/model/check-fields.ts as it was before the walk was made
// cheaper (issue 17): the oracle that check-fields.fuzz.test.ts compares the walk against. Not
// used by the app; do not change it, except its import paths.
import { describeValue, displayPath, joinPath, plural, SceneError } from '../src/core/model/errors.ts';
import { base64Length, decodeBase64 } from '../src/core/model/base64.ts';
import { sha256Hex } from '../src/core/model/sha256.ts';
import type { BytesField, Field, ListField, RecordField, StringField, Vec3Field } from '../src/core/model/schema-dsl.ts';

/** Errors beyond this many are counted, not kept: a broken 64 MB file must not make 10⁷ errors. */
export const MAX_ERRORS = 1000;
/** Unknown fields may hold any JSON, nested up to this deep. */
export const MAX_EXTRA_DEPTH = 100;

/**
 * Where a value sits: a path's text, or a parent and a key joined into text only when an error is
 * reported. A valid file reports nothing, and building a text path for each of its 10⁷ values was
 * most of the check of a 100,000-object file.
 */
export type Where = string | { readonly parent: Where; readonly key: string | number };

export const child = (parent: Where, key: string | number): Where => ({ parent, key });

export const pathText = (where: Where): string =>
  typeof where === 'string' ? where : joinPath(pathText(where.parent), where.key);

export class Report {
  readonly errors: SceneError[] = [];
  total = 0;

  add(where: Where, message: string): void {
    this.total++;
    if (this.errors.length < MAX_ERRORS) this.errors.push(new SceneError(displayPath(pathText(where)), message));
  }

  /** The kept errors, with a last line that counts the ones left out. */
  list(): SceneError[] {
    const left = this.total - this.errors.length;
    return left > 0 ? [...this.errors, new ErrorsNotShown(left)] : this.errors;
  }
}

/** The last line of a cut-short list; it carries the number left out, so a summary can give the true total. */
export class ErrorsNotShown extends SceneError {
  constructor(readonly count: number) {
    super('(root)', `${plural(count, 'more error')} not shown`);
  }
}

/** How many errors a list from the validator stands for, the ones left out included. */
export const errorTotal = (errors: readonly SceneError[]): number =>
  errors.reduce((n, e) => n + (e instanceof ErrorsNotShown ? e.count : 1), 0);

export const INVALID: unique symbol = Symbol('invalid');
/** An optional field without a default that is missing: it stays missing in the record. */
export const ABSENT: unique symbol = Symbol('absent');
type Checked = unknown;

export type JsonObject = Record<string, unknown>;

export function isPlainObject(v: unknown): v is JsonObject {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return false;
  const proto: unknown = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

/** "a number from 0 to 1000", "one of "cube", "sphere", "cone"": what a field must be. */
export function expected(field: Field): string {
  switch (field.kind) {
    case 'literal': return JSON.stringify(field.value);
    case 'integer': return field.min === field.max ? `the integer ${field.min}` : `an integer from ${field.min} to ${field.max}`;
    case 'number':
      if (field.min === -Number.MAX_VALUE) return 'a finite number';
      return field.exclusiveMin === true
        ? `a number greater than ${field.min} and at most ${field.max}`
        : `a number from ${field.min} to ${field.max}`;
    case 'color': return 'an sRGB colour "#rrggbb"';
    case 'boolean': return 'true or false';
    case 'id-or-point': return 'an object id or a point [x, y, z]';
    case 'bytes': return 'base64 text';
    case 'string':
      if (field.patternName !== undefined) return field.patternName;
      // A string that is too long has its own message (the length); this one is for the others.
      if (field.minLength > 0) return 'a non-empty string';
      return field.maxLength === undefined ? 'a string' : `a string of at most ${field.maxLength} characters`;
    case 'enum': return `one of ${field.values.map((v) => (field.plainValues === true ? v : JSON.stringify(v))).join(', ')}`;
    case 'vec3': return 'an array of 3 finite numbers';
    case 'record': return 'an object';
    case 'list': return 'an array';
  }
}

export const COLOR_PATTERN = /^#[0-9a-fA-F]{6}$/;

const has = (o: JsonObject, key: string): boolean => Object.hasOwn(o, key);

/**
 * Checks `value` against `field`; returns the checked value or INVALID (after reporting why).
 * `checked` holds the fields of the same record checked so far (a default may come from one).
 */
export function checkField(field: Field, value: unknown, path: Where, r: Report, checked: JsonObject, unchecked?: ListField): Checked {
  if (value === undefined) {
    if (field.kind === 'record' && !field.required && field.absentWhenMissing !== true) return checkRecord(field, {}, path, r);
    if (field.kind === 'string' && field.defaultFrom !== undefined) return defaultFrom(field, field.defaultFrom, path, r, checked);
    if ('default' in field && field.default !== undefined) {
      return Array.isArray(field.default) ? [...field.default] : field.default;
    }
    if (!field.required) return ABSENT;
    r.add(path, `is missing (must be ${expected(field)})`);
    return INVALID;
  }
  const bad = (): typeof INVALID => refuse(field, value, path, r);
  switch (field.kind) {
    case 'literal':
      return value === field.value ? value : bad();
    case 'integer':
      return typeof value === 'number' && Number.isInteger(value) && value >= field.min && value <= field.max
        ? value + 0 : bad();
    case 'number':
      // `+ 0` turns -0 into 0, so what is read always writes back the same.
      return typeof value === 'number' && Number.isFinite(value) && value <= field.max
        && (field.exclusiveMin === true ? value > field.min : value >= field.min)
        ? value + 0 : bad();
    case 'color':
      return typeof value === 'string' && COLOR_PATTERN.test(value) ? value : bad();
    case 'boolean':
      return typeof value === 'boolean' ? value : bad();
    case 'string':
      if (typeof value !== 'string' || value.length < field.minLength) return bad();
      // The length, not the text: an id of 10 million characters gets a one-line message at once.
      if (field.maxLength !== undefined && value.length > field.maxLength) {
        r.add(path, `must be a string of at most ${field.maxLength} characters (got ${value.length} characters)`);
        return INVALID;
      }
      return field.pattern === undefined || field.pattern.test(value) ? value : bad();
    case 'bytes':
      return checkBytes(field, value, path, r, bad, checked);
    case 'enum':
      return typeof value === 'string' && field.values.includes(value) ? value : bad();
    case 'vec3':
      return checkVec3(field, value, path, r, bad);
    case 'id-or-point':
      if (typeof value === 'string') return value.length > 0 ? value : bad();
      return checkVec3({ ...field, kind: 'vec3', required: true }, value, path, r, bad);
    case 'record':
      return checkRecord(field, value, path, r, unchecked);
    case 'list':
      return checkList(field, value, path, r, unchecked);
  }
}

/**
 * A missing string that takes a sibling's value (the name takes the id) obeys its own limits too.
 * A sibling that was itself refused is not in `checked`: it reported its own error.
 */
/** Reports that `value` is not what `field` must be. */
function refuse(field: Field, value: unknown, path: Where, r: Report): typeof INVALID {
  r.add(path, `must be ${expected(field)} (got ${describeValue(value)})`);
  return INVALID;
}

function defaultFrom(field: StringField, source: string, path: Where, r: Report, checked: JsonObject): Checked {
  const from = has(checked, source) ? checked[source] : undefined;
  if (typeof from !== 'string') return INVALID;
  if (field.maxLength !== undefined && from.length > field.maxLength) {
    r.add(path, `is missing, so it takes the ${source}, which is longer than the ${field.maxLength} characters allowed here (got ${from.length} characters)`);
    return INVALID;
  }
  return from;
}

function checkVec3(field: Vec3Field, value: unknown, path: Where, r: Report, bad: () => typeof INVALID): Checked {
  if (!Array.isArray(value)) return bad();
  if (value.length !== 3) {
    r.add(path, `must be an array of 3 finite numbers (got ${plural(value.length, 'item')})`);
    return INVALID;
  }
  let ok = true;
  const out = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const c: unknown = value[i];
    if (typeof c === 'number' && Math.abs(c) <= field.limit) {
      out[i] = c + 0;
      continue;
    }
    r.add(child(path, i), Number.isFinite(c) && typeof c === 'number'
      ? `must be a number from ${-field.limit} to ${field.limit} (got ${describeValue(c)})`
      : `must be a finite number (got ${describeValue(c)})`);
    ok = false;
  }
  return ok ? out : INVALID;
}

function checkBytes(field: BytesField, value: unknown, path: Where, r: Report, bad: () => typeof INVALID, checked: JsonObject): Checked {
  if (typeof value !== 'string') return bad();
  // The size before the work: a 400 MB text is refused at once, not decoded first.
  if (base64Length(value) > field.maxBytes) {
    r.add(path, `must be at most ${field.maxBytes / 2 ** 20} MB (got ${(base64Length(value) / 2 ** 20).toFixed(1)} MB)`);
    return INVALID;
  }
  const out = decodeBase64(value);
  if (typeof out === 'string') {
    r.add(path, out);
    return INVALID;
  }
  // A hash that was itself refused is not in `checked`: it reported its own error.
  const hashIn = field.hashIn;
  const hash = hashIn === undefined ? undefined : checked[hashIn];
  if (hashIn !== undefined && typeof hash === 'string') {
    const actual = sha256Hex(out);
    if (actual !== hash) {
      r.add(sibling(path, hashIn), `does not match its bytes (their SHA-256 is ${actual})`);
      return INVALID;
    }
  }
  return out;
}

/** The field next to the one at `path`, in the same record. */
function sibling(path: Where, name: string): Where {
  if (typeof path !== 'string') return child(path.parent, name);
  return `${path.slice(0, path.lastIndexOf('.') + 1)}${name}`;
}

/** Each record's fields as a list, made once per record kind (not once per record checked). */
const fieldLists = new WeakMap<RecordField, readonly (readonly [string, Field])[]>();
const fieldsOf = (field: RecordField): readonly (readonly [string, Field])[] => {
  let list = fieldLists.get(field);
  if (list === undefined) fieldLists.set(field, list = Object.entries(field.fields));
  return list;
};

/**
 * `unchecked`: a list whose items are taken as they are (their checks run elsewhere, as the
 * loading workers check a big file's objects a chunk at a time); the list itself, its length and
 * its unique ids are checked.
 */
export function checkRecord(field: RecordField, value: unknown, path: Where, r: Report, unchecked?: ListField): Checked {
  if (!isPlainObject(value)) return refuse(field, value, path, r);
  const out: JsonObject = {};
  let ok = true;
  for (const [name, f] of fieldsOf(field)) {
    const v = checkField(f, has(value, name) ? value[name] : undefined, child(path, name), r, out, unchecked);
    if (v === INVALID) ok = false;
    else if (v !== ABSENT) out[name] = v;
  }
  const extra: [string, unknown][] = [];
  for (const key of Object.keys(value)) {
    if (has(field.fields, key)) continue;
    if (checkJson(value[key], child(path, key), r, 1, new Set())) extra.push([key, copyJson(value[key])]);
    else ok = false; // and not copied: it may be cyclic
  }
  // fromEntries defines own properties, so a key such as "__proto__" stays data.
  if (extra.length > 0) out['extra'] = Object.fromEntries(extra);
  return ok ? out : INVALID;
}

function checkList(field: ListField, value: unknown, path: Where, r: Report, unchecked?: ListField): Checked {
  if (!Array.isArray(value)) return refuse(field, value, path, r);
  if (value.length > field.maxItems) {
    r.add(path, `must have at most ${plural(field.maxItems, field.itemNoun)} (got ${value.length})`);
    return INVALID;
  }
  let ok = true;
  if (value.length < field.minItems) {
    r.add(path, `must have at least ${plural(field.minItems, field.itemNoun)} (got ${value.length})`);
    ok = false;
  }
  const seen = new Map<string, number>();
  const out: unknown[] = [];
  for (let i = 0; i < value.length; i++) {
    const itemPath = child(path, i);
    const v: unknown = field === unchecked ? value[i] : checkRecord(field.item, value[i], itemPath, r);
    if (v === INVALID) ok = false;
    else out.push(v);
    const key = field.uniqueBy;
    const item: unknown = value[i];
    if (key !== undefined && isPlainObject(item) && typeof item[key] === 'string' && item[key] !== '') {
      const id = item[key];
      const first = seen.get(id);
      if (first === undefined) seen.set(id, i);
      else {
        r.add(child(itemPath, key), `${describeValue(id)} is already the ${key} of ${joinPath(pathText(path), first)}`);
        ok = false;
      }
    }
  }
  return ok ? out : INVALID;
}

/** Unknown fields are kept as they are, so they must be JSON that writes back the same. */
function checkJson(value: unknown, path: Where, r: Report, depth: number, open: Set<object>): boolean {
  if (value === null || typeof value === 'string' || typeof value === 'boolean') return true;
  if (typeof value === 'number') {
    if (Number.isFinite(value)) return true;
    r.add(path, `must be a finite number (got ${describeValue(value)})`);
    return false;
  }
  if (!Array.isArray(value) && !isPlainObject(value)) {
    r.add(path, `must be a JSON value (got ${describeValue(value)})`);
    return false;
  }
  if (depth > MAX_EXTRA_DEPTH || open.has(value)) {
    r.add(path, open.has(value) ? 'contains itself' : `is nested more than ${MAX_EXTRA_DEPTH} levels deep`);
    return false;
  }
  open.add(value);
  let ok = true;
  if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) ok = checkJson(value[i], child(path, i), r, depth + 1, open) && ok;
  } else {
    for (const k of Object.keys(value)) ok = checkJson(value[k], child(path, k), r, depth + 1, open) && ok;
  }
  open.delete(value);
  return ok;
}

/**
 * A deep copy of checked JSON with -0 read as 0 (JSON writes both as 0, so only this way does
 * what is read write back the same). Own keys are defined, so "__proto__" stays data.
 */
export function copyJson(value: unknown): unknown {
  if (typeof value === 'number') return value + 0;
  if (Array.isArray(value)) return value.map(copyJson);
  if (typeof value !== 'object' || value === null) return value;
  return Object.fromEntries(Object.keys(value).map((k) => [k, copyJson((value as JsonObject)[k])]));
}
