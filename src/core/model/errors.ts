// Errors are values with a location (SPEC §1): `objects[0].keyframes[2].speed: must be …`.

export class SceneError {
  constructor(
    /** Where, e.g. `objects[0].keyframes[2].speed`; `(root)` for the whole file. */
    readonly path: string,
    readonly message: string,
  ) {}

  toString(): string {
    return formatSceneError(this);
  }
}

export const ROOT = '(root)';

export function formatSceneError(e: { readonly path: string; readonly message: string }): string {
  return `${e.path}: ${e.message}`;
}

const IDENTIFIER = /^[A-Za-z_$][\w$]*$/;

/**
 * Appends a key or index to a path: `objects` + 0 → `objects[0]`, + `a b` → `["a b"]`. A key of
 * an unknown field may be megabytes long: it is cut like a value (describeValue), so a message
 * stays one line.
 */
export function joinPath(path: string, key: string | number): string {
  if (typeof key === 'number') return `${path}[${key}]`;
  if (key.length > MAX_SHOWN_CHARS) return `${path}[${describeValue(key)}]`;
  if (!IDENTIFIER.test(key)) return `${path}[${JSON.stringify(key)}]`;
  return path === '' ? key : `${path}.${key}`;
}

export const displayPath = (path: string): string => (path === '' ? ROOT : path);

const MAX_SHOWN_CHARS = 40;

/** How a value is shown after "got": strings JSON-quoted and cut to ~40 chars, containers by kind. */
export function describeValue(value: unknown): string {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  if (typeof value === 'string') {
    if (value.length <= MAX_SHOWN_CHARS) return JSON.stringify(value);
    return `${JSON.stringify(value.slice(0, MAX_SHOWN_CHARS))}… (${value.length} characters)`;
  }
  if (typeof value === 'number') {
    if (Number.isNaN(value)) return 'NaN';
    if (!Number.isFinite(value)) return `${value}, a number too large to store`;
    return Object.is(value, -0) ? '-0' : String(value);
  }
  if (typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) return 'array';
  if (typeof value === 'object') {
    const proto: unknown = Object.getPrototypeOf(value);
    if (proto === Object.prototype || proto === null) return 'object';
    const name: unknown = (value as { constructor?: { name?: unknown } }).constructor?.name;
    return typeof name === 'string' && name !== '' ? name : 'object';
  }
  return typeof value;
}

export const plural = (n: number, noun: string): string => `${n} ${noun}${n === 1 ? '' : 's'}`;
