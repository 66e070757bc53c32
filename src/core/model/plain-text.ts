// A chunk of a scene file's objects read straight from its JSON text into packed plain records
// (plain-records.ts), when every object in it is of the plainest shape: no JSON.parse, no checked
// copy, no scan for repeated keys, no packing (io/load-pipeline.ts).
//
// Why: at 100,000 objects those four were a third of an open's work (issue 17). The scale scene's
// 200 chunks (40 MB of text), on one thread of headless Chromium: JSON.parse, the scan, the check
// and the packing took 675–805 ms; this reader 280–385 ms, and with the records built from what it
// read and the rules checked on them 425–600 ms. Its open (bench:open, 4 rounds against the commit
// before) went from 2,020–2,190 to 1,815–2,040 ms. JSON.parse alone is faster (210–230 ms in Node)
// but builds objects that the check then copies and the collector moves.
//
// This is a reader of a subset, not a check: it accepts only what the full check (validate.ts)
// accepts as written, and gives up (undefined) at anything else, however harmless: an escape in
// a string, an unknown or repeated key, a version-2 field, a number out of its range or written
// in a form JSON does not allow. The chunk then takes the full path, which says what is wrong, if
// anything is. What it accepts, per object:
// - `id` (a string of 1–200 characters), `name` (at most 200; missing: the id), `type` (cube,
//   sphere, cone or camera), `interpolation` (missing: the defaults) with `path` and `rotation`
//   (each missing: its default), `keyframes` (1 to maxKeyframesPerObject keys); in any order;
// - per key: `position` (required), `rotation`, `speed`, `tangent`, `hold`, in any order, within
//   the schema's ranges, the missing ones at their defaults.
// The rules the schema cannot say (a segment that never ends, the 24 h limit) are the caller's
// to check on the records (validate.ts plainRecordsPass). The numbers are the ones JSON.parse
// reads: an integer or a decimal of at most 15 digits is exact in a double, and so is its power
// of ten up to 10²², so one multiplication or division rounds it correctly (Clinger's fast path);
// any other goes through Number(), which reads as JSON.parse does.

import { KEY_NUMBERS, type PlainRecords } from './plain-records.ts';
import { DEFAULTS, interpolationSchema, LIMITS, objectSchema } from './schema.ts';

const QUOTE = 0x22, BACKSLASH = 0x5c, COMMA = 0x2c, COLON = 0x3a, MINUS = 0x2d, PLUS = 0x2b, DOT = 0x2e;
const OPEN_OBJECT = 0x7b, CLOSE_OBJECT = 0x7d, OPEN_ARRAY = 0x5b, CLOSE_ARRAY = 0x5d;
const SPACE = 0x20, TAB = 0x09, LF = 0x0a, CR = 0x0d;
const ZERO = 0x30, NINE = 0x39, LOWER_E = 0x65, UPPER_E = 0x45;

const POW10 = Array.from({ length: 23 }, (_, k) => 10 ** k);
/** Every integer of this many digits or fewer is exact in a double. */
const EXACT_DIGITS = 15;

// The schema's own values, so a value it adds is read here too. Not "model": a model needs an
// asset, which this reader does not take.
const TYPE_WORDS = objectSchema.fields.type.values.filter((t) => t !== 'model');
const PATH_WORDS = interpolationSchema.fields.path.values;
const ROTATION_WORDS = interpolationSchema.fields.rotation.values;
/** The records' `words`: a record's ints index its type, path and rotation in this one list. */
const WORDS: readonly string[] = [...TYPE_WORDS, ...PATH_WORDS, ...ROTATION_WORDS];
const DEFAULT_PATH = PATH_WORDS.indexOf(DEFAULTS.path);
const DEFAULT_ROTATION = ROTATION_WORDS.indexOf(DEFAULTS.rotationInterpolation);

// An object's fields, and a key's, as bits of the set read so far.
const ID = 1, NAME = 2, TYPE = 4, INTERPOLATION = 8, KEYFRAMES = 16;
const POSITION = 1, ROTATION = 2, SPEED = 4, TANGENT = 8, HOLD = 16;
const PATH = 1, ROTATION_KIND = 2;

/** A record's plain field names and their bits. No two share both length and first letter. */
interface FieldNames {
  readonly names: readonly string[];
  readonly bits: readonly number[];
}
const OBJECT_FIELDS: FieldNames = { names: ['id', 'name', 'type', 'interpolation', 'keyframes'], bits: [ID, NAME, TYPE, INTERPOLATION, KEYFRAMES] };
const KEY_FIELDS: FieldNames = { names: ['position', 'rotation', 'speed', 'tangent', 'hold'], bits: [POSITION, ROTATION, SPEED, TANGENT, HOLD] };
const INTERPOLATION_FIELDS: FieldNames = { names: ['path', 'rotation'], bits: [PATH, ROTATION_KIND] };

/**
 * The objects of `chunk` (the JSON text of an array of them, as load-pipeline's chunks are) as
 * packed plain records, or undefined where any of them is not as plain as this reader takes.
 */
export function readPlainText(chunk: string): PlainRecords | undefined {
  return READER.read(chunk);
}

/** One read at a time; its number buffer is kept for the next chunk. */
class PlainTextReader {
  private text = '';
  private at = 0;
  private numbers = new Float64Array(4096);
  private used = 0;
  /** The number readNumber read last. */
  private value = 0;
  /** The string readString read last lies from `start` to at − 1 (its quotes excluded). */
  private start = 0;
  private ints: number[] = [];
  private lengths: number[] = [];
  private texts: string[] = [];

  read(chunk: string): PlainRecords | undefined {
    this.text = chunk;
    this.at = 0;
    this.used = 0;
    this.ints = [];
    this.lengths = [];
    this.texts = [];
    const ok = this.readArray();
    this.text = '';
    if (!ok) return undefined;
    return {
      kind: 'plain-records', numbers: this.numbers.slice(0, this.used), ints: Int32Array.from(this.ints),
      text: this.texts.join(''), lengths: Int32Array.from(this.lengths), words: WORDS,
    };
  }

  private readArray(): boolean {
    this.skipSpace();
    if (!this.take(OPEN_ARRAY)) return false;
    this.skipSpace();
    if (!this.take(CLOSE_ARRAY)) {
      for (;;) {
        if (!this.readObject()) return false;
        const c = this.next();
        if (c === CLOSE_ARRAY) break;
        if (c !== COMMA) return false;
        this.skipSpace();
      }
    }
    this.skipSpace();
    return this.at === this.text.length;
  }

  private readObject(): boolean {
    if (!this.take(OPEN_OBJECT)) return false;
    let seen = 0, id = '', name = '', type = -1, path = DEFAULT_PATH, rotation = DEFAULT_ROTATION, keyCount = 0;
    this.skipSpace();
    for (;;) {
      if (!this.readRawString()) return false;
      const field = this.keyField(OBJECT_FIELDS);
      if (field === 0 || (seen & field) !== 0 || !this.colon()) return false;
      seen |= field;
      if (field === ID || field === NAME) {
        if (!this.readString()) return false;
        const length = this.at - 1 - this.start;
        if (field === ID) {
          if (length === 0 || length > LIMITS.maxIdLength) return false;
          id = this.text.slice(this.start, this.at - 1);
        } else {
          if (length > LIMITS.maxNameLength) return false;
          name = this.text.slice(this.start, this.at - 1);
        }
      } else if (field === TYPE) {
        type = this.readWord(TYPE_WORDS);
        if (type < 0) return false;
      } else if (field === INTERPOLATION) {
        const both = this.readInterpolation();
        if (both < 0) return false;
        path = both >> 4;
        rotation = both & 15;
      } else {
        keyCount = this.readKeyframes();
        if (keyCount === 0) return false;
      }
      const c = this.next();
      if (c === CLOSE_OBJECT) break;
      if (c !== COMMA) return false;
      this.skipSpace();
    }
    if ((seen & (ID | TYPE | KEYFRAMES)) !== (ID | TYPE | KEYFRAMES)) return false;
    if ((seen & NAME) === 0) name = id;
    this.texts.push(id, name);
    this.lengths.push(id.length, name.length);
    this.ints.push(keyCount, type, TYPE_WORDS.length + path, TYPE_WORDS.length + PATH_WORDS.length + rotation);
    return true;
  }

  /** path · 16 + rotation (their indexes in PATH_WORDS and ROTATION_WORDS), or −1. */
  private readInterpolation(): number {
    if (!this.take(OPEN_OBJECT)) return -1;
    let path = DEFAULT_PATH, rotation = DEFAULT_ROTATION, seen = 0;
    this.skipSpace();
    if (this.take(CLOSE_OBJECT)) return path * 16 + rotation;
    for (;;) {
      if (!this.readRawString()) return -1;
      const field = this.keyField(INTERPOLATION_FIELDS);
      if (field === 0 || (seen & field) !== 0 || !this.colon()) return -1;
      seen |= field;
      if (field === PATH) path = this.readWord(PATH_WORDS);
      else rotation = this.readWord(ROTATION_WORDS);
      if (path < 0 || rotation < 0) return -1;
      const c = this.next();
      if (c === CLOSE_OBJECT) return path * 16 + rotation;
      if (c !== COMMA) return -1;
      this.skipSpace();
    }
  }

  /** The keyframes array, its numbers into `numbers`: its number of keys, or 0 where it is not plain. */
  private readKeyframes(): number {
    if (!this.take(OPEN_ARRAY)) return 0;
    this.skipSpace();
    let count = 0;
    for (;;) {
      if (count === LIMITS.maxKeyframesPerObject || !this.readKey()) return 0;
      count++;
      const c = this.next();
      if (c === CLOSE_ARRAY) return count;
      if (c !== COMMA) return 0;
      this.skipSpace();
    }
  }

  private readKey(): boolean {
    if (!this.take(OPEN_OBJECT)) return false;
    if (this.used + KEY_NUMBERS > this.numbers.length) {
      const more = new Float64Array(this.numbers.length * 2);
      more.set(this.numbers);
      this.numbers = more;
    }
    const numbers = this.numbers, n = this.used;
    numbers[n + 3] = DEFAULTS.rotation[0];
    numbers[n + 4] = DEFAULTS.rotation[1];
    numbers[n + 5] = DEFAULTS.rotation[2];
    numbers[n + 6] = DEFAULTS.speed;
    numbers[n + 7] = DEFAULTS.tangent;
    numbers[n + 8] = DEFAULTS.hold;
    let seen = 0;
    this.skipSpace();
    for (;;) {
      if (!this.readRawString()) return false;
      const field = this.keyField(KEY_FIELDS);
      if (field === 0 || (seen & field) !== 0 || !this.colon()) return false;
      seen |= field;
      if (field === POSITION || field === ROTATION) {
        if (!this.readPoint(field === POSITION ? n : n + 3)) return false;
      } else {
        if (!this.readNumber()) return false;
        const v = this.value;
        const max = field === SPEED ? LIMITS.maxSpeed : field === TANGENT ? LIMITS.maxTangent : LIMITS.maxHoldSec;
        if (!(v >= 0 && v <= max)) return false;
        numbers[n + (field === SPEED ? 6 : field === TANGENT ? 7 : 8)] = v;
      }
      const c = this.next();
      if (c === CLOSE_OBJECT) break;
      if (c !== COMMA) return false;
      this.skipSpace();
    }
    if ((seen & POSITION) === 0) return false;
    this.used = n + KEY_NUMBERS;
    return true;
  }

  /** [x, y, z], each within ±maxCoordinate, into numbers[o..o+2]. */
  private readPoint(o: number): boolean {
    if (!this.take(OPEN_ARRAY)) return false;
    for (let i = 0; i < 3; i++) {
      this.skipSpace();
      if (!this.readNumber() || !(Math.abs(this.value) <= LIMITS.maxCoordinate)) return false;
      this.numbers[o + i] = this.value;
      if (this.next() !== (i < 2 ? COMMA : CLOSE_ARRAY)) return false;
    }
    return true;
  }

  /**
   * A JSON number at `at` into `value` (−0 read as 0, as the check reads it); false where the text
   * there is not one (the full path then says so).
   */
  private readNumber(): boolean {
    const text = this.text, begin = this.at;
    let i = begin;
    let c = text.charCodeAt(i);
    const negative = c === MINUS;
    if (negative) c = text.charCodeAt(++i);
    if (!(c >= ZERO && c <= NINE)) return false;
    let mantissa = 0, digits = 0, scale = 0;
    if (c === ZERO) {
      c = text.charCodeAt(++i); // a leading 0 stands alone
    } else {
      do {
        mantissa = mantissa * 10 + (c - ZERO);
        digits++;
        c = text.charCodeAt(++i);
      } while (c >= ZERO && c <= NINE);
    }
    if (c === DOT) {
      c = text.charCodeAt(++i);
      if (!(c >= ZERO && c <= NINE)) return false;
      do {
        // Zeros that lead the digits (0.005) add to the scale only.
        mantissa = mantissa * 10 + (c - ZERO);
        if (mantissa > 0) digits++;
        scale--;
        c = text.charCodeAt(++i);
      } while (c >= ZERO && c <= NINE);
    }
    // An exponent of more digits than this is not added up (it would lose its digits): Number() reads it.
    let longExponent = false;
    if (c === LOWER_E || c === UPPER_E) {
      c = text.charCodeAt(++i);
      const minus = c === MINUS;
      if (minus || c === PLUS) c = text.charCodeAt(++i);
      if (!(c >= ZERO && c <= NINE)) return false;
      let exponent = 0;
      do {
        if (exponent < 100_000) exponent = exponent * 10 + (c - ZERO);
        else longExponent = true;
        c = text.charCodeAt(++i);
      } while (c >= ZERO && c <= NINE);
      scale += minus ? -exponent : exponent;
    }
    this.at = i;
    let v: number;
    if (!longExponent && digits <= EXACT_DIGITS && scale >= -22 && scale <= 22) {
      v = scale >= 0 ? mantissa * POW10[scale]! : mantissa / POW10[-scale]!;
      if (negative) v = -v;
    } else {
      v = Number(text.slice(begin, i));
    }
    this.value = v + 0;
    return true;
  }

  /** One of `words` (a string at `at`): its index, or −1. */
  private readWord(words: readonly string[]): number {
    if (!this.readRawString()) return -1;
    const length = this.at - 1 - this.start;
    for (let w = 0; w < words.length; w++) {
      const word = words[w]!;
      if (word.length === length && this.text.startsWith(word, this.start)) return w;
    }
    return -1;
  }

  /**
   * A string at `at` without escapes or control characters (JSON refuses those unescaped): its
   * text lies from `start` to the closing quote, and `at` is past that. False for any other.
   */
  private readString(): boolean {
    if (!this.readRawString()) return false;
    const text = this.text, end = this.at - 1;
    for (let i = this.start; i < end; i++) {
      const c = text.charCodeAt(i);
      if (c < SPACE || c === BACKSLASH) return false;
    }
    return true;
  }

  /**
   * As readString, without looking inside: for a string that must then equal a field's name or
   * an enum's word, none of which holds a backslash or a control character, so one that holds
   * either (or ends at an escaped quote) matches none of them.
   */
  private readRawString(): boolean {
    const text = this.text;
    if (text.charCodeAt(this.at) !== QUOTE) return false;
    const begin = this.at + 1;
    const end = text.indexOf('"', begin);
    if (end < 0) return false;
    this.start = begin;
    this.at = end + 1;
    return true;
  }

  /** The bit of the field whose name readString read last (0: none of `fields`). */
  private keyField(fields: FieldNames): number {
    const length = this.at - 1 - this.start;
    const first = this.text.charCodeAt(this.start);
    for (let f = 0; f < fields.names.length; f++) {
      const name = fields.names[f]!;
      if (name.length === length && name.charCodeAt(0) === first) return this.text.startsWith(name, this.start) ? fields.bits[f]! : 0;
    }
    return 0;
  }

  /** Past the colon after a key, and the space after it. */
  private colon(): boolean {
    this.skipSpace();
    if (!this.take(COLON)) return false;
    this.skipSpace();
    return true;
  }

  /** Whether the next character is `c` (then it is passed). */
  private take(c: number): boolean {
    if (this.text.charCodeAt(this.at) !== c) return false;
    this.at++;
    return true;
  }

  /** The next character after any space, passed. */
  private next(): number {
    this.skipSpace();
    return this.text.charCodeAt(this.at++);
  }

  private skipSpace(): void {
    const text = this.text;
    let i = this.at, c = text.charCodeAt(i);
    while (c === SPACE || c === LF || c === CR || c === TAB) c = text.charCodeAt(++i);
    this.at = i;
  }
}

const READER = new PlainTextReader();
