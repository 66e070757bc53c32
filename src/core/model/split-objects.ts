// A scene file's objects found in its text, without parsing it: where the "objects" array opens
// and closes, where each of its items starts and ends, and how many keys each has. The loading
// workers then parse the objects a chunk at a time, side by side, each its own slice of the text,
// instead of one worker parsing the whole file before any other can start (at 100,000 objects
// that parse was 0.5–1 s of an open spent on one core while the others waited: io/load-pipeline.ts).
//
// This is a scan, not a check: it finds the structure a valid file has, and gives up (undefined)
// on anything else. What it hands on is checked by JSON.parse all the same: the text without its
// objects (headText) and each chunk of items (chunkText), which together with the separators the
// scan itself checked (one comma between items, white space around) are the whole file. Strings
// are skipped with indexOf, as in duplicate-keys.ts.

const QUOTE = 0x22, BACKSLASH = 0x5c, COMMA = 0x2c, COLON = 0x3a;
const OPEN_OBJECT = 0x7b, CLOSE_OBJECT = 0x7d, OPEN_ARRAY = 0x5b, CLOSE_ARRAY = 0x5d;
const SPACE = 0x20, TAB = 0x09, LF = 0x0a, CR = 0x0d;
/** 1 for the characters the scan acts on: one table look-up skips all others. */
const STRUCTURAL = new Uint8Array(CLOSE_OBJECT + 1);
for (const c of [QUOTE, COMMA, OPEN_OBJECT, CLOSE_OBJECT, OPEN_ARRAY, CLOSE_ARRAY]) STRUCTURAL[c] = 1;

export interface ObjectSpans {
  /** The index of the objects array's '[' and the index just after its ']'. */
  readonly open: number;
  readonly close: number;
  /** Object i is text.slice(starts[i], ends[i]) (white space around it included). */
  readonly starts: Int32Array;
  readonly ends: Int32Array;
  /**
   * Keys of object i: the items of its "keyframes" array that are objects (every item, in a valid
   * file). 0 where it has none, or no such array (a record its check refuses).
   */
  readonly keys: Int32Array;
}

/**
 * The objects of the scene file `text` (a byte order mark already removed), or undefined where the
 * text is not shaped as a scene file is: not an object, no top-level "objects" array (or one whose
 * key is written with escapes), brackets that do not pair, an empty item. A file refused here is
 * read the whole way (validate.ts readSceneText), which says what is wrong with it.
 */
export function splitObjects(text: string): ObjectSpans | undefined {
  const n = text.length;
  let i = skipSpace(text, 0);
  if (text.charCodeAt(i) !== OPEN_OBJECT) return undefined;
  // The top level: its keys, to find "objects". Values other than the objects array are skipped
  // by depth.
  let depth = 1, expectKey = true, open = -1;
  for (i++; i < n && open < 0; i++) {
    const c = text.charCodeAt(i);
    if (c > CLOSE_OBJECT || STRUCTURAL[c] === 0) continue;
    if (c === QUOTE) {
      const end = stringEnd(text, i);
      if (end < 0) return undefined;
      if (expectKey && depth === 1) {
        expectKey = false;
        if (end - i === 8 && text.startsWith('objects', i + 1)) {
          open = arrayAfterKey(text, end);
          if (open < 0) return undefined;
        }
      }
      i = end;
    } else if (c === OPEN_OBJECT || c === OPEN_ARRAY) depth++;
    else if (c === CLOSE_OBJECT || c === CLOSE_ARRAY) {
      if (--depth === 0) return undefined; // the top level closed without "objects"
    } else if (c === COMMA && depth === 1) expectKey = true;
  }
  if (open < 0) return undefined;
  return splitItems(text, open);
}

/** The items of the array opening at `open`: see ObjectSpans. */
function splitItems(text: string, open: number): ObjectSpans | undefined {
  const n = text.length;
  let starts: Int32Array = new Int32Array(1024), ends: Int32Array = new Int32Array(1024), keys: Int32Array = new Int32Array(1024);
  let count = 0;
  // Depth 0 is the array itself, 1 an item, 2 what an item holds (a record's "keyframes" array), 3 a key.
  let depth = 0, start = open + 1, expectKey = false, counting = false, keyCount = 0;
  for (let i = open + 1; i < n; i++) {
    const c = text.charCodeAt(i);
    if (c > CLOSE_OBJECT || STRUCTURAL[c] === 0) continue;
    if (c === QUOTE) {
      const end = stringEnd(text, i);
      if (end < 0) return undefined;
      if (expectKey && depth === 1) {
        expectKey = false;
        // A record's "keyframes" array: its items are counted as they open.
        if (end - i === 10 && text.startsWith('keyframes', i + 1) && arrayAfterKey(text, end) >= 0) {
          counting = true;
          keyCount = 0; // a second "keyframes" counts afresh, as JSON.parse keeps the last
        }
      }
      i = end;
    } else if (c === OPEN_OBJECT || c === OPEN_ARRAY) {
      if (depth === 2 && counting && c === OPEN_OBJECT) keyCount++;
      depth++;
      if (depth === 1) expectKey = c === OPEN_OBJECT;
    } else if (c === CLOSE_OBJECT || c === CLOSE_ARRAY) {
      if (depth === 2 && counting) counting = false; // the keyframes array closed
      if (depth === 0) {
        // The array closed: its last item ends here (an empty array has none; "[1,]" is refused).
        if (c !== CLOSE_ARRAY) return undefined;
        const blank = skipSpace(text, start) === i;
        if (count > 0 || !blank) {
          if (blank) return undefined;
          if (count === starts.length) ({ starts, ends, keys } = grown(starts, ends, keys));
          starts[count] = start;
          ends[count] = i;
          keys[count++] = keyCount;
        }
        return { open, close: i + 1, starts: starts.slice(0, count), ends: ends.slice(0, count), keys: keys.slice(0, count) };
      }
      depth--;
    } else if (c === COMMA) {
      if (depth === 0) {
        if (skipSpace(text, start) === i) return undefined; // "[,1]" or "[1,,2]"
        if (count === starts.length) ({ starts, ends, keys } = grown(starts, ends, keys));
        starts[count] = start;
        ends[count] = i;
        keys[count++] = keyCount;
        start = i + 1;
        keyCount = 0;
        counting = false;
      } else if (depth === 1) expectKey = true;
    }
  }
  return undefined; // the array never closed
}

function grown(starts: Int32Array, ends: Int32Array, keys: Int32Array): { starts: Int32Array; ends: Int32Array; keys: Int32Array } {
  const more = (a: Int32Array) => {
    const b = new Int32Array(a.length * 2);
    b.set(a);
    return b;
  };
  return { starts: more(starts), ends: more(ends), keys: more(keys) };
}

/** The text without its objects: the objects array written as []. */
export function headText(text: string, spans: ObjectSpans): string {
  return `${text.slice(0, spans.open)}[]${text.slice(spans.close)}`;
}

/** Objects [from, to) as the JSON text of an array. */
export function chunkText(text: string, spans: ObjectSpans, from: number, to: number): string {
  return from >= to ? '[]' : `[${text.slice(spans.starts[from], spans.ends[to - 1])}]`;
}

/** Where the array opens that is the value of the key whose closing quote is at `quote`; −1 where the value is not an array. */
function arrayAfterKey(text: string, quote: number): number {
  const colon = skipSpace(text, quote + 1);
  if (text.charCodeAt(colon) !== COLON) return -1;
  const value = skipSpace(text, colon + 1);
  return text.charCodeAt(value) === OPEN_ARRAY ? value : -1;
}

function skipSpace(text: string, i: number): number {
  for (;;) {
    const c = text.charCodeAt(i);
    if (c !== SPACE && c !== LF && c !== CR && c !== TAB) return i;
    i++;
  }
}

/** The index of the quote that closes the string opening at `start`; −1 where none does. */
function stringEnd(text: string, start: number): number {
  let end = text.indexOf('"', start + 1);
  while (end >= 0) {
    let slashes = 0;
    while (text.charCodeAt(end - 1 - slashes) === BACKSLASH) slashes++;
    if (slashes % 2 === 0) return end;
    end = text.indexOf('"', end + 1);
  }
  return -1;
}
