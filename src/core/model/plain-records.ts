// Checked scene records of the plainest shape, packed into numbers and one string for the trip
// from a loading worker to the page (io/load-pipeline.ts), instead of JSON text.
//
// Why: the page took each chunk in with JSON.parse, 3.4–4.1 µs per record of the 100,000-object
// scene (issue 17), and every record it built survived, so the young generation's collections
// copied all of them while the workers held both cores (the open's long tasks). Built by this code
// instead, a record costs 0.9–1.4 µs, and V8 sees the allocation sites' objects survive and
// allocates them in the old generation directly: in Node, 100,000 records were built in 86 ms
// with 5 scavenges (71 ms in all) where JSON.parse took 575 ms with 20 (222 ms). Packing costs the
// worker 0.5 µs where JSON.stringify cost 1.9.
//
// Plain: exactly the keys below, in this order (the order validate.ts writes a checked record in,
// so a record comes out of unpacking as JSON.parse would have given it from the record's JSON).
// Any other record (an orientation, a model, timing or look fields, a key more or less) makes
// the chunk go as JSON; a chunk is packed whole or not at all.

import type { Keyframe, ObjectId, PathInterpolation, ObjectType, RotationInterpolation, SceneObject } from './types.ts';

const OBJECT_KEYS = ['id', 'name', 'type', 'interpolation', 'keyframes'] as const;
const INTERPOLATION_KEYS = ['path', 'rotation'] as const;
const KEY_KEYS = ['position', 'rotation', 'speed', 'tangent', 'hold'] as const;
/** Numbers per key: position (3), rotation (3), speed, tangent, hold. */
export const KEY_NUMBERS = 9;
/** Ints per record: its key count, then the indexes in `words` of its type, path and rotation. */
const RECORD_INTS = 4;

/** Plain records of a chunk, ready to post: `numbers` and `ints` go as transferred buffers. */
export interface PlainRecords {
  readonly kind: 'plain-records';
  readonly numbers: Float64Array;
  readonly ints: Int32Array;
  /** Every record's id, then its name, end to end; their lengths (UTF-16 units) are in `lengths`. */
  readonly text: string;
  readonly lengths: Int32Array;
  /** The distinct type, path and rotation strings of the chunk. */
  readonly words: readonly string[];
}

function hasExactly(o: object, keys: readonly string[]): boolean {
  const own = Object.keys(o);
  if (own.length !== keys.length) return false;
  for (let i = 0; i < keys.length; i++) if (own[i] !== keys[i]) return false;
  return true;
}

const isVec3 = (v: unknown): v is readonly [number, number, number] =>
  Array.isArray(v) && v.length === 3 && typeof v[0] === 'number' && typeof v[1] === 'number' && typeof v[2] === 'number';

function isPlainKey(k: Keyframe): boolean {
  return hasExactly(k, KEY_KEYS) && isVec3(k.position) && isVec3(k.rotation) &&
    typeof k.speed === 'number' && typeof k.tangent === 'number' && typeof k.hold === 'number';
}

function isPlain(o: SceneObject): boolean {
  if (!hasExactly(o, OBJECT_KEYS) || typeof o.id !== 'string' || typeof o.name !== 'string' || typeof o.type !== 'string') return false;
  const interpolation: unknown = o.interpolation;
  if (typeof interpolation !== 'object' || interpolation === null || !hasExactly(interpolation, INTERPOLATION_KEYS)) return false;
  if (typeof o.interpolation.path !== 'string' || typeof o.interpolation.rotation !== 'string') return false;
  const keyframes: unknown = o.keyframes;
  if (!Array.isArray(keyframes)) return false;
  for (const k of keyframes as unknown[]) if (typeof k !== 'object' || k === null || !isPlainKey(k as Keyframe)) return false;
  return true;
}

/**
 * The checked records `objects` packed, or undefined when any of them is not plain (or a number
 * is not finite: JSON would have written null). −0 is packed as 0, as JSON writes it.
 */
export function packPlainRecords(objects: readonly SceneObject[]): PlainRecords | undefined {
  let keyTotal = 0;
  for (const o of objects) {
    if (!isPlain(o)) return undefined;
    keyTotal += o.keyframes.length;
  }
  const numbers = new Float64Array(keyTotal * KEY_NUMBERS);
  const ints = new Int32Array(objects.length * RECORD_INTS);
  const lengths = new Int32Array(objects.length * 2);
  const texts: string[] = new Array<string>(objects.length * 2);
  const words: string[] = [];
  const wordAt = new Map<string, number>();
  const word = (s: string) => {
    let w = wordAt.get(s);
    if (w === undefined) {
      w = words.length;
      words.push(s);
      wordAt.set(s, w);
    }
    return w;
  };
  let n = 0;
  for (let i = 0; i < objects.length; i++) {
    const o = objects[i]!;
    texts[2 * i] = o.id;
    texts[2 * i + 1] = o.name;
    lengths[2 * i] = o.id.length;
    lengths[2 * i + 1] = o.name.length;
    const r = i * RECORD_INTS;
    ints[r] = o.keyframes.length;
    ints[r + 1] = word(o.type);
    ints[r + 2] = word(o.interpolation.path);
    ints[r + 3] = word(o.interpolation.rotation);
    for (const k of o.keyframes) {
      const p = k.position, q = k.rotation;
      // + 0 turns −0 into 0, as JSON writes it.
      numbers[n] = p[0] + 0;
      numbers[n + 1] = p[1] + 0;
      numbers[n + 2] = p[2] + 0;
      numbers[n + 3] = q[0] + 0;
      numbers[n + 4] = q[1] + 0;
      numbers[n + 5] = q[2] + 0;
      numbers[n + 6] = k.speed + 0;
      numbers[n + 7] = k.tangent + 0;
      numbers[n + 8] = k.hold + 0;
      n += KEY_NUMBERS;
    }
  }
  // Not finite: JSON would not give the number back, so this chunk goes as JSON (checked records
  // never hold one; the check is one pass over the numbers).
  for (let j = 0; j < numbers.length; j++) if (!Number.isFinite(numbers[j]!)) return undefined;
  return { kind: 'plain-records', numbers, ints, text: texts.join(''), lengths, words };
}

/**
 * x, as an int where it is one (and fits 32 bits): V8 then keeps it as a small integer, as JSON.parse
 * does, not as a boxed double (a number read from a Float64Array is a double, and a record's
 * fields and arrays take the representation of what is stored in them). 100,000 records of the
 * scale scene: 153.6 MB of heap without this, 129.6 MB with it, 132.6 MB from JSON.parse (Node).
 */
const small = (x: number): number => ((x | 0) === x ? x | 0 : x);

/** The records packPlainRecords packed, as new objects (the keys in the same order). */
export function unpackPlainRecords(p: PlainRecords): SceneObject[] {
  const { numbers, ints, text, lengths, words } = p;
  const count = ints.length / RECORD_INTS;
  const objects = new Array<SceneObject>(count);
  let n = 0, at = 0;
  for (let i = 0; i < count; i++) {
    const id = text.slice(at, (at += lengths[2 * i]!));
    const name = text.slice(at, (at += lengths[2 * i + 1]!));
    const r = i * RECORD_INTS;
    const keyCount = ints[r]!;
    const keyframes = new Array<Keyframe>(keyCount);
    for (let k = 0; k < keyCount; k++, n += KEY_NUMBERS) {
      keyframes[k] = {
        position: [small(numbers[n]!), small(numbers[n + 1]!), small(numbers[n + 2]!)],
        rotation: [small(numbers[n + 3]!), small(numbers[n + 4]!), small(numbers[n + 5]!)],
        speed: small(numbers[n + 6]!),
        tangent: small(numbers[n + 7]!),
        hold: small(numbers[n + 8]!),
      };
    }
    // The strings are the checked record's own (packed from a SceneObject), so the casts hold.
    objects[i] = {
      id: id as ObjectId, name, type: words[ints[r + 1]!] as ObjectType,
      interpolation: { path: words[ints[r + 2]!] as PathInterpolation, rotation: words[ints[r + 3]!] as RotationInterpolation },
      keyframes,
    };
  }
  return objects;
}
