// The validator generated from the schema description: walks a JSON value along a Field, reports
// every problem with its path, and builds the record with defaults filled in and unknown fields
// moved into `extra`.
import { describeValue, displayPath, joinPath, plural, SceneError } from './errors.ts';
import { base64Length, decodeBase64 } from './base64.ts';
import { sha256Hex } from './sha256.ts';
import type { BytesField, Field, ListField, LiteralField, RecordField, StringField } from './schema-dsl.ts';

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

/** What a missing value becomes: decided once per field, in the order the format's rules give. */
type Missing = 'record-defaults' | 'default-from' | 'default' | 'default-copy' | 'absent' | 'error';

/**
 * One field as the walk reads it, made once per field of the schema. The schema's Field objects
 * have a shape per kind, so reading them in the loop over 10⁷ values was megamorphic; every Slot
 * has the same shape, with what each kind needs (and neutral values for the others).
 */
class Slot {
  readonly kind: Field['kind'];
  readonly missing: Missing;
  readonly fallback: unknown;
  readonly min: number;
  readonly max: number;
  readonly exclusiveMin: boolean;
  readonly limit: number;
  readonly values: readonly string[];
  readonly minLength: number;
  readonly maxLength: number | undefined;
  readonly pattern: RegExp | undefined;
  /** A record's own fields, or a list's item's. */
  readonly plan: Plan | undefined;

  constructor(readonly field: Field) {
    this.kind = field.kind;
    const fallback: unknown = 'default' in field ? field.default : undefined;
    this.fallback = fallback;
    this.missing = field.kind === 'record' && !field.required && field.absentWhenMissing !== true ? 'record-defaults'
      : field.kind === 'string' && field.defaultFrom !== undefined ? 'default-from'
        : fallback !== undefined ? (Array.isArray(fallback) ? 'default-copy' : 'default')
          : !field.required ? 'absent' : 'error';
    const numeric = field.kind === 'number' || field.kind === 'integer';
    this.min = numeric ? field.min : 0;
    this.max = numeric ? field.max : 0;
    this.exclusiveMin = field.kind === 'number' && field.exclusiveMin === true;
    this.limit = field.kind === 'vec3' || field.kind === 'id-or-point' ? field.limit : 0;
    this.values = field.kind === 'enum' ? field.values : [];
    this.minLength = field.kind === 'string' ? field.minLength : 0;
    this.maxLength = field.kind === 'string' ? field.maxLength : undefined;
    this.pattern = field.kind === 'string' ? field.pattern : undefined;
    this.plan = field.kind === 'record' ? planOf(field) : field.kind === 'list' ? planOf(field.item) : undefined;
  }
}

/** A record's fields as arrays (names and slots in the schema's order), made once per record kind. */
class Plan {
  readonly names: string[] = [];
  readonly slots: Slot[] = [];
  /** The names as keys of a prototype-less object ("__proto__" is not one of them): a look-up per key read. */
  readonly known = Object.create(null) as Record<string, true | undefined>;

  constructor(readonly field: RecordField) {
    for (const [name, f] of Object.entries(field.fields)) {
      this.names.push(name);
      this.slots.push(slotOf(f));
      this.known[name] = true;
    }
  }
}

const slots = new WeakMap<Field, Slot>();
const plans = new WeakMap<RecordField, Plan>();

function slotOf(field: Field): Slot {
  let s = slots.get(field);
  if (s === undefined) slots.set(field, s = new Slot(field));
  return s;
}

function planOf(field: RecordField): Plan {
  let p = plans.get(field);
  if (p === undefined) plans.set(field, p = new Plan(field));
  return p;
}

/**
 * Where a value sits is handed down as its container's place and its key (null: the place
 * itself), and joined into a Where only when something is reported or a container needs it for
 * its own values: a valid record allocates no path for its numbers, strings and points.
 */
type Key = string | number | null;

const at = (parent: Where, key: Key): Where => (key === null ? parent : child(parent, key));

/**
 * Checks `value` against `field`; returns the checked value or INVALID (after reporting why).
 * `checked` holds the fields of the same record checked so far (a default may come from one).
 */
export function checkField(field: Field, value: unknown, path: Where, r: Report, checked: JsonObject, unchecked?: ListField): Checked {
  return checkSlot(slotOf(field), value, path, null, r, checked, unchecked);
}

function checkSlot(s: Slot, value: unknown, parent: Where, key: Key, r: Report, checked: JsonObject, unchecked: ListField | undefined): Checked {
  if (value === undefined) return missingValue(s, parent, key, r, checked);
  switch (s.kind) {
    case 'number':
      // `+ 0` turns -0 into 0, so what is read always writes back the same.
      return typeof value === 'number' && Number.isFinite(value) && value <= s.max
        && (s.exclusiveMin ? value > s.min : value >= s.min)
        ? value + 0 : refuse(s.field, value, at(parent, key), r);
    case 'enum':
      return typeof value === 'string' && s.values.includes(value) ? value : refuse(s.field, value, at(parent, key), r);
    case 'vec3':
      return checkVec3(s, value, parent, key, r);
    case 'string':
      if (typeof value !== 'string' || value.length < s.minLength) return refuse(s.field, value, at(parent, key), r);
      // The length, not the text: an id of 10 million characters gets a one-line message at once.
      if (s.maxLength !== undefined && value.length > s.maxLength) {
        r.add(at(parent, key), `must be a string of at most ${s.maxLength} characters (got ${value.length} characters)`);
        return INVALID;
      }
      return s.pattern === undefined || s.pattern.test(value) ? value : refuse(s.field, value, at(parent, key), r);
    case 'record':
      return walkRecord(s.plan!, value, at(parent, key), r, unchecked);
    case 'list':
      return checkList(s.field as ListField, s.plan!, value, at(parent, key), r, unchecked);
    case 'literal':
      return value === (s.field as LiteralField).value ? value : refuse(s.field, value, at(parent, key), r);
    case 'integer':
      return typeof value === 'number' && Number.isInteger(value) && value >= s.min && value <= s.max
        ? value + 0 : refuse(s.field, value, at(parent, key), r);
    case 'color':
      return typeof value === 'string' && COLOR_PATTERN.test(value) ? value : refuse(s.field, value, at(parent, key), r);
    case 'boolean':
      return typeof value === 'boolean' ? value : refuse(s.field, value, at(parent, key), r);
    case 'bytes':
      return checkBytes(s.field as BytesField, value, parent, key, r, checked);
    case 'id-or-point':
      if (typeof value === 'string') return value.length > 0 ? value : refuse(s.field, value, at(parent, key), r);
      return checkVec3(s, value, parent, key, r);
  }
}

function missingValue(s: Slot, parent: Where, key: Key, r: Report, checked: JsonObject): Checked {
  switch (s.missing) {
    case 'absent': return ABSENT;
    case 'default': return s.fallback;
    case 'default-copy': return [...(s.fallback as readonly unknown[])];
    case 'record-defaults': return walkRecord(s.plan!, {}, at(parent, key), r, undefined);
    case 'default-from': return defaultFrom(s.field as StringField, parent, key, r, checked);
    case 'error':
      r.add(at(parent, key), `is missing (must be ${expected(s.field)})`);
      return INVALID;
  }
}

/** Reports that `value` is not what `field` must be. */
function refuse(field: Field, value: unknown, path: Where, r: Report): typeof INVALID {
  r.add(path, `must be ${expected(field)} (got ${describeValue(value)})`);
  return INVALID;
}

/**
 * A missing string that takes a sibling's value (the name takes the id) obeys its own limits too.
 * A sibling that was itself refused is not in `checked`: it reported its own error.
 */
function defaultFrom(field: StringField, parent: Where, key: Key, r: Report, checked: JsonObject): Checked {
  const source = field.defaultFrom!;
  const from = has(checked, source) ? checked[source] : undefined;
  if (typeof from !== 'string') return INVALID;
  if (field.maxLength !== undefined && from.length > field.maxLength) {
    r.add(at(parent, key), `is missing, so it takes the ${source}, which is longer than the ${field.maxLength} characters allowed here (got ${from.length} characters)`);
    return INVALID;
  }
  return from;
}

/** A point (a vec3, or the point of an id-or-point): three numbers within ±limit, -0 read as 0. */
function checkVec3(s: Slot, value: unknown, parent: Where, key: Key, r: Report): Checked {
  if (!Array.isArray(value)) return refuse(s.field, value, at(parent, key), r);
  if (value.length !== 3) {
    r.add(at(parent, key), `must be an array of 3 finite numbers (got ${plural(value.length, 'item')})`);
    return INVALID;
  }
  const x: unknown = value[0], y: unknown = value[1], z: unknown = value[2];
  const limit = s.limit;
  if (typeof x === 'number' && Math.abs(x) <= limit && typeof y === 'number' && Math.abs(y) <= limit
    && typeof z === 'number' && Math.abs(z) <= limit) return [x + 0, y + 0, z + 0];
  const path = at(parent, key);
  for (let i = 0; i < 3; i++) {
    const c: unknown = value[i];
    if (typeof c === 'number' && Math.abs(c) <= limit) continue;
    r.add(child(path, i), Number.isFinite(c) && typeof c === 'number'
      ? `must be a number from ${-limit} to ${limit} (got ${describeValue(c)})`
      : `must be a finite number (got ${describeValue(c)})`);
  }
  return INVALID;
}

function checkBytes(field: BytesField, value: unknown, parent: Where, key: Key, r: Report, checked: JsonObject): Checked {
  if (typeof value !== 'string') return refuse(field, value, at(parent, key), r);
  // The size before the work: a 400 MB text is refused at once, not decoded first.
  if (base64Length(value) > field.maxBytes) {
    r.add(at(parent, key), `must be at most ${field.maxBytes / 2 ** 20} MB (got ${(base64Length(value) / 2 ** 20).toFixed(1)} MB)`);
    return INVALID;
  }
  const out = decodeBase64(value);
  if (typeof out === 'string') {
    r.add(at(parent, key), out);
    return INVALID;
  }
  // A hash that was itself refused is not in `checked`: it reported its own error.
  const hashIn = field.hashIn;
  const hash = hashIn === undefined ? undefined : checked[hashIn];
  if (hashIn !== undefined && typeof hash === 'string') {
    const actual = sha256Hex(out);
    if (actual !== hash) {
      r.add(key === null ? sibling(parent, hashIn) : child(parent, hashIn), `does not match its bytes (their SHA-256 is ${actual})`);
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

/**
 * `unchecked`: a list whose items are taken as they are (their checks run elsewhere, as the
 * loading workers check a big file's objects a chunk at a time); the list itself, its length and
 * its unique ids are checked.
 */
export function checkRecord(field: RecordField, value: unknown, path: Where, r: Report, unchecked?: ListField): Checked {
  return walkRecord(planOf(field), value, path, r, unchecked);
}

function walkRecord(plan: Plan, value: unknown, path: Where, r: Report, unchecked: ListField | undefined): Checked {
  if (!isPlainObject(value)) return refuse(plan.field, value, path, r);
  const out: JsonObject = {};
  let ok = true;
  const names = plan.names, fieldSlots = plan.slots;
  for (let i = 0; i < names.length; i++) {
    const name = names[i]!;
    // An own field only: the lookup first, and hasOwn only for what it found (most fields are absent).
    let v: unknown = value[name];
    if (v !== undefined && !has(value, name)) v = undefined;
    const s = fieldSlots[i]!;
    if (v === undefined && s.missing === 'absent') continue; // most optional fields of most records
    const c = checkSlot(s, v, path, name, r, out, unchecked);
    if (c === INVALID) ok = false;
    else if (c !== ABSENT) out[name] = c;
  }
  if (hasUnknownKeys(plan, value) && !keepExtra(plan, value, path, r, out)) ok = false;
  return ok ? out : INVALID;
}

/**
 * Whether the record may hold fields the schema does not know. for-in visits every key
 * Object.keys gives (and inherited ones), without building an array: a record of known fields only
 * answers false here, and the others take keepExtra's exact walk.
 */
function hasUnknownKeys(plan: Plan, value: JsonObject): boolean {
  for (const key in value) if (plan.known[key] !== true) return true;
  return false;
}

/** Unknown fields go into `extra`, checked as JSON; false when one of them is not. */
function keepExtra(plan: Plan, value: JsonObject, path: Where, r: Report, out: JsonObject): boolean {
  let ok = true;
  const extra: [string, unknown][] = [];
  for (const key of Object.keys(value)) {
    if (has(plan.field.fields, key)) continue;
    if (checkJson(value[key], child(path, key), r, 1, new Set())) extra.push([key, copyJson(value[key])]);
    else ok = false; // and not copied: it may be cyclic
  }
  // fromEntries defines own properties, so a key such as "__proto__" stays data.
  if (extra.length > 0) out['extra'] = Object.fromEntries(extra);
  return ok;
}

/** Lists up to this long are made at their size. */
const SIZED_LIST = 1024;

function checkList(field: ListField, itemPlan: Plan, value: unknown, path: Where, r: Report, unchecked: ListField | undefined): Checked {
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
  const key = field.uniqueBy;
  const seen = key === undefined ? undefined : new Map<string, number>();
  const taken = field === unchecked;
  // Made at its size (a list that grows by push keeps room for 17 items, memory the collector
  // then moves for every object's keys); only a long one grows, as `new Array(100_000)` would be
  // a slow dictionary array. The list is returned only when every item passed, so full either way.
  const sized = value.length <= SIZED_LIST;
  const out: unknown[] = sized ? new Array<unknown>(value.length) : [];
  for (let i = 0; i < value.length; i++) {
    const v: unknown = taken ? value[i] : walkRecord(itemPlan, value[i], child(path, i), r, undefined);
    if (v === INVALID) ok = false;
    else if (sized) out[i] = v;
    else out.push(v);
    if (seen === undefined) continue;
    const item: unknown = value[i];
    if (isPlainObject(item) && typeof item[key!] === 'string' && item[key!] !== '') {
      const id = item[key!] as string;
      const first = seen.get(id);
      if (first === undefined) seen.set(id, i);
      else {
        r.add(child(child(path, i), key!), `${describeValue(id)} is already the ${key} of ${joinPath(pathText(path), first)}`);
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
