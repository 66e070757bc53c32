// JSON.parse keeps the last of two equal keys in an object and drops the first without a word: a
// file with two "objects" arrays would load only the second. This finds every repeated key in
// text that JSON.parse has accepted, with its place (line, column and the JSON path of the
// object that holds it). One pass over the text, no value built; strings are skipped with indexOf.
import { joinPath } from './errors.ts';

export interface DuplicateKey {
  /** The path of the object that holds the key twice ('' for the top level). */
  readonly path: string;
  readonly key: string;
  /** Where the second (or later) occurrence starts, 1-based; the column counts UTF-16 units. */
  readonly line: number;
  readonly column: number;
}

const QUOTE = 0x22, BACKSLASH = 0x5c, COMMA = 0x2c, LF = 0x0a;
const OPEN_OBJECT = 0x7b, CLOSE_OBJECT = 0x7d, OPEN_ARRAY = 0x5b, CLOSE_ARRAY = 0x5d;
/** 1 for the characters the scan acts on: one table look-up skips all others. */
const STRUCTURAL = new Uint8Array(CLOSE_OBJECT + 1);
for (const c of [QUOTE, COMMA, LF, OPEN_OBJECT, CLOSE_OBJECT, OPEN_ARRAY, CLOSE_ARRAY]) STRUCTURAL[c] = 1;
/** Objects with more keys than this look them up in a Set; smaller ones in a short array. */
const LINEAR_KEYS = 16;

/** One open object or array. Frames are reused by depth, so a file of 600,000 keys allocates little. */
class Frame {
  isObject = false;
  /** The key being read (objects) or the item index (arrays), for the path of a report. */
  key = '';
  index = 0;
  /** The first keys, in a reused array (`count` of them); a Set takes over beyond LINEAR_KEYS. */
  private readonly keys: string[] = [];
  private count = 0;
  private set: Set<string> | undefined;

  open(isObject: boolean): void {
    this.isObject = isObject;
    this.key = '';
    this.index = 0;
    this.count = 0;
    if (this.set !== undefined && this.set.size > 0) this.set.clear();
  }

  /** Records a key; false when the object already has it. */
  add(key: string): boolean {
    this.key = key;
    const keys = this.keys;
    const n = this.count;
    if (n < LINEAR_KEYS) {
      for (let i = 0; i < n; i++) if (keys[i] === key) return false;
      keys[n] = key;
      this.count = n + 1;
      if (n + 1 === LINEAR_KEYS) {
        this.set ??= new Set();
        for (let i = 0; i <= n; i++) this.set.add(keys[i]!);
      }
      return true;
    }
    const set = this.set!;
    if (set.has(key)) return false;
    set.add(key);
    return true;
  }
}

/**
 * Calls `found` for every repeated key in `text`, in text order. `text` must be valid JSON (call
 * this after JSON.parse succeeded). Returns how many there were.
 */
export function findDuplicateKeys(text: string, found: (d: DuplicateKey) => void): number {
  let count = 0;
  const stack: Frame[] = [];
  let depth = 0;
  let expectKey = false;
  let line = 1, lineStart = 0;
  const n = text.length;
  for (let i = 0; i < n; i++) {
    const c = text.charCodeAt(i);
    if (c > CLOSE_OBJECT || STRUCTURAL[c] === 0) continue; // digits, letters, spaces, colons: most of the text
    if (c === QUOTE) {
      const end = stringEnd(text, i);
      if (expectKey) {
        const frame = stack[depth - 1]!;
        const raw = text.slice(i + 1, end);
        const key = raw.includes('\\') ? JSON.parse(`"${raw}"`) as string : raw;
        if (!frame.add(key)) {
          count++;
          found({ path: pathOf(stack, depth - 1), key, line, column: i - lineStart + 1 });
        }
        expectKey = false;
      }
      i = end;
    } else if (c === OPEN_OBJECT || c === OPEN_ARRAY) {
      let frame = stack[depth];
      if (frame === undefined) stack.push((frame = new Frame()));
      frame.open(c === OPEN_OBJECT);
      depth++;
      expectKey = c === OPEN_OBJECT;
    } else if (c === CLOSE_OBJECT || c === CLOSE_ARRAY) {
      depth--;
      expectKey = false;
    } else if (c === COMMA) {
      const frame = stack[depth - 1]!;
      if (frame.isObject) expectKey = true;
      else frame.index++;
    } else if (c === LF) {
      // Raw line feeds occur only between tokens (JSON strings cannot hold them).
      line++;
      lineStart = i + 1;
    }
  }
  return count;
}

/** The index of the quote that closes the string opening at `start`. */
function stringEnd(text: string, start: number): number {
  let end = text.indexOf('"', start + 1);
  for (;;) {
    let slashes = 0;
    while (text.charCodeAt(end - 1 - slashes) === BACKSLASH) slashes++;
    if (slashes % 2 === 0) return end;
    end = text.indexOf('"', end + 1);
  }
}

/** The path of the container at `top`: the keys and indices of the frames above it. */
function pathOf(stack: readonly Frame[], top: number): string {
  let path = '';
  for (let d = 0; d < top; d++) {
    const f = stack[d]!;
    path = f.isObject ? joinPath(path, f.key) : joinPath(path, f.index);
  }
  return path;
}
