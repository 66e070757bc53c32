import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { scaleSceneFile } from '../../../test-support/scale-scene.ts';
import { findDuplicateKeys } from './duplicate-keys.ts';
import { unpackPlainRecords } from './plain-records.ts';
import { readPlainText } from './plain-text.ts';
import { chunkText } from './split-objects.ts';
import type { SceneObject } from './types.ts';
import { plainRecordsPass, readSceneTextSplit, validateObjects, type ObjectContext } from './validate.ts';

const CONTEXT: ObjectContext = { assetIds: [], targetIds: [], targetsLater: true };

/** What a chunk's objects are by the full path: JSON.parse, the scan for repeated keys, the check. */
function fullPath(text: string): SceneObject[] | undefined {
  let raw: unknown[];
  try {
    raw = JSON.parse(text) as unknown[];
  } catch {
    return undefined;
  }
  if (!Array.isArray(raw) || findDuplicateKeys(text, () => {}) > 0) return undefined;
  const r = validateObjects(raw, 0, CONTEXT);
  return r.ok ? r.objects : undefined;
}

/** What the reader makes of it, with the rules the caller checks (load-pipeline.ts). */
function readerPath(text: string): SceneObject[] | undefined {
  const packed = readPlainText(text);
  if (packed === undefined) return undefined;
  const records = unpackPlainRecords(packed);
  return plainRecordsPass(records, 0, CONTEXT) ? records : undefined;
}

// Text as other tools write it: any JSON white space, any order of fields, numbers in every form
// JSON allows, and (in `odd`) what only the full path takes or what nobody takes.
const space = fc.constantFrom('', '', ' ', '\n', '\t', '\r\n  ', '   ');

/** A finite number as JSON text, in one of the forms JSON allows. */
const numberText = (x: number) => fc.constantFrom(
  String(x),
  JSON.stringify(x),
  x.toExponential(),
  x.toExponential(3).replace('e', 'E'),
  x.toExponential(17),
  x.toFixed(4),
  x.toPrecision(21),
  `${x}`.includes('e') ? String(x) : `${x}e0`,
  `${x}`.includes('e') ? String(x) : `${x}E+00`,
).filter((t) => /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?$/.test(t));

const inRange = (min: number, max: number) => fc.oneof(
  fc.integer({ min: Math.ceil(min), max: Math.floor(max) }),
  fc.double({ min, max, noNaN: true }),
  fc.constantFrom(min, max, 0, -0, 0.1, 1 / 3, 5e-324).filter((x) => x >= min && x <= max),
).chain(numberText);

/** Texts no plain reader may take as a number here, some of which JSON.parse takes (and the check refuses). */
const badNumber = fc.constantFrom('01', '1.', '.5', '+1', '1e', '-', '--1', 'NaN', 'Infinity', 'null', '"1"', 'true', '[1]', '{}', '1e999', '-1e999', '1001', '-0.5', '1e400', '0x10');

const string = fc.oneof(fc.string({ unit: 'grapheme-ascii', maxLength: 12 }), fc.string({ unit: 'binary', maxLength: 6 }))
  .map((s) => JSON.stringify(s));

interface Field { readonly key: string; readonly value: string }

function objectText(fields: readonly Field[], spaces: readonly string[]): string {
  const s = (i: number) => spaces[i % spaces.length]!;
  return `{${s(0)}${fields.map((f, i) => `${JSON.stringify(f.key)}${s(i + 1)}:${s(i + 2)}${f.value}`).join(`${s(3)},${s(4)}`)}${s(5)}}`;
}

const shuffled = <T>(items: readonly T[]) => fc.shuffledSubarray(items as T[], { minLength: items.length, maxLength: items.length });
const withOptional = (required: readonly Field[], optional: readonly (Field | undefined)[]) =>
  shuffled([...required, ...optional.filter((f): f is Field => f !== undefined)]);
const maybe = <T>(a: fc.Arbitrary<T>) => fc.option(a, { nil: undefined, freq: 3 });

const point = fc.tuple(inRange(-1e9, 1e9), inRange(-1e9, 1e9), inRange(-1e9, 1e9), fc.array(space, { minLength: 4, maxLength: 4 }))
  .map(([x, y, z, s]) => `[${s[0]}${x},${s[1]}${y}${s[2]},${z}${s[3]}]`);

const key = fc.record({
  position: point,
  rotation: maybe(point),
  speed: maybe(inRange(0, 1000)),
  tangent: maybe(inRange(0, 10)),
  hold: maybe(inRange(0, 3600)),
  spaces: fc.array(space, { minLength: 6, maxLength: 6 }),
}).chain((k) => withOptional([{ key: 'position', value: k.position }], [
  k.rotation === undefined ? undefined : { key: 'rotation', value: k.rotation },
  k.speed === undefined ? undefined : { key: 'speed', value: k.speed },
  k.tangent === undefined ? undefined : { key: 'tangent', value: k.tangent },
  k.hold === undefined ? undefined : { key: 'hold', value: k.hold },
]).map((fields) => objectText(fields, k.spaces)));

const interpolation = fc.record({
  path: maybe(fc.constantFrom('linear', 'catmull-rom', 'natural', 'centripetal')),
  rotation: maybe(fc.constantFrom('euler', 'quaternion')),
  spaces: fc.array(space, { minLength: 6, maxLength: 6 }),
}).chain((i) => withOptional([], [
  i.path === undefined ? undefined : { key: 'path', value: JSON.stringify(i.path) },
  i.rotation === undefined ? undefined : { key: 'rotation', value: JSON.stringify(i.rotation) },
]).map((fields) => objectText(fields, i.spaces)));

const plainObject = fc.record({
  id: string.filter((s) => s !== '""'),
  name: maybe(string),
  type: fc.constantFrom('cube', 'sphere', 'cone', 'camera'),
  interpolation: maybe(interpolation),
  keyframes: fc.tuple(fc.array(key, { minLength: 1, maxLength: 5 }), space).map(([keys, s]) => `[${s}${keys.join(`,${s}`)}${s}]`),
  spaces: fc.array(space, { minLength: 6, maxLength: 6 }),
}).chain((o) => withOptional([{ key: 'id', value: o.id }, { key: 'type', value: JSON.stringify(o.type) }, { key: 'keyframes', value: o.keyframes }], [
  o.name === undefined ? undefined : { key: 'name', value: o.name },
  o.interpolation === undefined ? undefined : { key: 'interpolation', value: o.interpolation },
]).map((fields) => objectText(fields, o.spaces)));

const arrayText = (items: readonly string[], s: string) => `${s}[${s}${items.join(`${s},${s}`)}${s}]${s}`;

/** One change to a plain object's text that makes it not plain, or not valid, or not JSON. */
const oddity = fc.oneof(
  badNumber.map((bad) => (t: string) => t.replace(/("speed"\s*:\s*)[^,}\s]+/, `$1${bad}`)),
  badNumber.map((bad) => (t: string) => t.replace(/("position"\s*:\s*\[\s*)[^,\]\s]+/, `$1${bad}`)),
  badNumber.map((bad) => (t: string) => t.replace(/("position"\s*:\s*\[)/, `"hold": ${bad}, $1`)),
  fc.constantFrom(
    (t: string) => t.replace('"position"', '"position": [0, 0, 0], "position"'), // a key twice
    (t: string) => t.replace('"keyframes"', '"id": "again", "keyframes"'),
    (t: string) => t.replace('"type"', '"note": "kept in extra", "type"'), // an unknown field: only the full path keeps it
    (t: string) => t.replace(/"type"\s*:\s*"[a-z]+"/, '"type": "model"'),
    (t: string) => t.replace(/"type"\s*:\s*"[a-z]+"/, '"type": "cub\\u0065"'), // an escape JSON.parse reads as "cube"
    (t: string) => t.replace(/"id"\s*:\s*"/, '"id": "\\u0041'),
    (t: string) => t.replace(/"id"\s*:\s*"/, '"id": "\\"'),
    (t: string) => t.replace(/"id"\s*:\s*"/, '"id": "\u0001'), // a control character JSON refuses
    (t: string) => t.replace('"position"', '"pos\\u0069tion"'),
    (t: string) => t.replace('"position"', '"time": 3, "position"'),
    (t: string) => t.replace('"position"', '"ease": "smooth", "position"'),
    (t: string) => t.replace(/"position"\s*:\s*\[[^\]]*\]\s*,?/, ''),
    (t: string) => t.replace(/"keyframes"\s*:\s*\[/, '"keyframes": [null, '),
    (t: string) => t.replace(/"keyframes"\s*:\s*\[/, '"keyframes": [{}, '),
    (t: string) => t.replace(/"speed"\s*:\s*[^,}\s]+/, '"speed": 0'), // may stand still: the rules refuse it then
    (t: string) => t.replace(/\}\s*\]\s*\}$/, '},]}'),
    (t: string) => t.replace(/\]\s*\}$/, '], "orientation": {"mode": "path"}}'),
    (t: string) => t.replace(/^\{/, '{"interpolation": {"path": "linear", "closed": true}, '),
    (t: string) => `${t.slice(0, -1)}, "scale": 2}`,
    (t: string) => t.replace(/\d/, '\u0661'),
  ),
);

describe('plain objects read from their text (plain-text.ts)', () => {
  it('reads what the full path reads, or gives up; and reads every chunk of plain objects however written, unless a string holds an escape', () => {
    fc.assert(fc.property(fc.array(plainObject, { maxLength: 6 }), space, (objects, s) => {
      const text = arrayText(objects, s);
      const full = fullPath(text);
      const read = readerPath(text);
      // The reader gives up only on an escape in a string (or where the full path refuses too:
      // the rules refuse two keys that never meet, or an object of over 24 h).
      if (full === undefined) expect(read).toBeUndefined();
      else if (!text.includes('\\')) expect(read).toBeDefined();
      if (read !== undefined) {
        expect(read).toStrictEqual(full);
        expect(JSON.stringify(read)).toBe(JSON.stringify(full));
      }
    }), { numRuns: 2000 });
  });

  it('a chunk with anything else in it is refused by both or read the same; never taken where the full path refuses', () => {
    fc.assert(fc.property(fc.array(plainObject, { minLength: 1, maxLength: 4 }), fc.nat(), oddity, space, (objects, at, change, s) => {
      const i = at % objects.length;
      const changed = objects.map((o, j) => (j === i ? change(o) : o));
      const text = arrayText(changed, s);
      const read = readerPath(text);
      if (read === undefined) return;
      const full = fullPath(text);
      expect(full).toBeDefined();
      expect(read).toStrictEqual(full);
      expect(JSON.stringify(read)).toBe(JSON.stringify(full));
    }), { numRuns: 3000 });
  });

  it('numbers are read as JSON.parse reads them, bit for bit, in every form (digits past 15, exponents, −0)', () => {
    const texts = ['0', '-0', '-0.0', '0e5', '1', '-1', '123456789012345', '1234567890123456', '12345678901234567890',
      '0.1', '0.3', '1.7976931348623157e308', '5e-324', '2.2250738585072014e-308', '0.000001', '1e-7', '1e22', '1e23',
      '999999999.9999999', '-999999999.99999999999', '3.141592653589793238462643', '1E+2', '1e-0', '100e-2', '0.0000000000000000000000000001e28'];
    for (const t of texts) {
      const packed = readPlainText(`[{"id":"a","type":"cube","keyframes":[{"position":[${t},0,0]}]}]`);
      const expected = JSON.parse(t) as number;
      if (Math.abs(expected) > 1e9) {
        expect(packed, t).toBeUndefined();
        continue;
      }
      expect(packed, t).toBeDefined();
      expect(Object.is(packed!.numbers[0], expected + 0), t).toBe(true);
    }
    // A fraction of 100,000 digits against an exponent of 7 digits: the true value is 10^899,999
    // (Infinity, refused), not the 1 that a cut exponent would make of it (found in review).
    const zeros = '0'.repeat(99_999);
    for (const [t, expected] of [[`0.${zeros}1e1000000`, undefined], [`0.${zeros}5e1000009`, undefined], [`0.${zeros}1e100000`, 1], [`0.${zeros}1e99999`, 0.1]] as const) {
      const packed = readPlainText(`[{"id":"a","type":"cube","keyframes":[{"position":[${t},0,0]}]}]`);
      expect(packed?.numbers[0], t.slice(-12)).toBe(expected);
      expect(readPlainText(`[{"id":"a","type":"cube","keyframes":[{"position":[0,0,0],"speed":${t}}]}]`)?.numbers[6], t.slice(-12)).toBe(expected);
    }
    fc.assert(fc.property(fc.double({ min: -1e9, max: 1e9, noNaN: true }).chain(numberText), (t) => {
      const packed = readPlainText(`[{"id":"a","type":"cube","keyframes":[{"position":[${t},0,0]}]}]`);
      expect(Object.is(packed!.numbers[0], (JSON.parse(t) as number) + 0)).toBe(true);
    }), { numRuns: 5000 });
  });

  it('reads every chunk of the 100,000-object scene\'s file as the full path does', () => {
    const split = readSceneTextSplit(scaleSceneFile(5_000));
    if (split === undefined || !split.ok) throw new Error('the scale scene does not split');
    for (let from = 0; from < split.spans.starts.length; from += 500) {
      const text = chunkText(split.body, split.spans, from, from + 500);
      expect(readerPath(text)).toStrictEqual(fullPath(text));
    }
  });
});
