import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chunkText, headText, splitObjects, type ObjectSpans } from './split-objects.ts';

/** Strings that a naive scan would misread: brackets, commas, quotes, backslashes and escapes. */
const trickyString = fc.oneof(
  fc.string(),
  fc.constantFrom('', '[', ']', '{', '}', ',', '"', '\\', '\\"', '"objects"', 'keyframes', '"keyframes":[{', '\u2028', 'é', '😀'),
  fc.array(fc.constantFrom('[', ']', '{', '}', ',', '"', '\\', ':', 'a', ' '), { maxLength: 8 }).map((a) => a.join('')),
);
const json: fc.Arbitrary<unknown> = fc.letrec((tie) => ({
  value: fc.oneof({ depthSize: 'small' }, fc.integer(), fc.double({ noNaN: true, noDefaultInfinity: true }), fc.boolean(), fc.constant(null), trickyString,
    fc.array(tie('value'), { maxLength: 3 }), fc.dictionary(trickyString, tie('value'), { maxKeys: 3 })),
})).value;
const key = fc.record({ position: fc.array(fc.integer(), { minLength: 3, maxLength: 3 }), note: trickyString, extra: json });
const record = fc.oneof(
  fc.record({ id: trickyString, name: trickyString, keyframes: fc.array(key, { maxLength: 5 }), more: json }),
  json, // items a check refuses are split all the same
);
const scene = fc.record({ format: trickyString, before: json, objects: fc.array(record, { maxLength: 8 }), after: json });
/** JSON.stringify's layouts, and one with white space around every separator. */
const layout = fc.constantFrom<(v: unknown) => string>(
  (v) => JSON.stringify(v),
  (v) => JSON.stringify(v, null, 2),
  (v) => JSON.stringify(v, null, '\t'),
  (v) => ` \r\n${JSON.stringify(v, null, 1).replaceAll(',\n', ' ,\n ')}\n `,
);

const keyCount = (o: unknown): number => {
  const k = typeof o === 'object' && o !== null && !Array.isArray(o) ? (o as { keyframes?: unknown }).keyframes : undefined;
  return Array.isArray(k) ? k.filter((x) => typeof x === 'object' && x !== null && !Array.isArray(x)).length : 0;
};

/** The file as the parts the loading workers parse: its head, and its objects in chunks of `size`. */
function reassembled(text: string, spans: ObjectSpans, size: number): unknown {
  const head = JSON.parse(headText(text, spans)) as Record<string, unknown>;
  const objects: unknown[] = [];
  for (let from = 0; from < spans.starts.length; from += size) {
    objects.push(...(JSON.parse(chunkText(text, spans, from, Math.min(spans.starts.length, from + size))) as unknown[]));
  }
  expect(head['objects']).toEqual([]);
  return { ...head, objects };
}

describe('splitObjects', () => {
  it('finds every object of a scene file, in any layout, with its keys; head and chunks parse back to the file', () => {
    fc.assert(fc.property(scene, layout, fc.integer({ min: 1, max: 4 }), (value, write, size) => {
      const text = write(value);
      const spans = splitObjects(text);
      expect(spans).toBeDefined();
      const parsed = JSON.parse(text) as { objects: unknown[] };
      expect(spans!.starts.length).toBe(parsed.objects.length);
      expect(Array.from(spans!.keys)).toEqual(parsed.objects.map(keyCount));
      parsed.objects.forEach((o, i) => expect(JSON.parse(text.slice(spans!.starts[i], spans!.ends[i]))).toEqual(o));
      // Key order of the head changes (objects moves to where it was written), values do not.
      expect(reassembled(text, spans!, size)).toEqual(parsed);
    }), { numRuns: 300 });
  });

  it('never lets a broken file through: where the scan and every part parse, the whole file parses to the same', () => {
    // Valid files with one character deleted, doubled or replaced by a structural one.
    const mutated = fc.tuple(scene, layout, fc.nat(), fc.constantFrom('delete', 'double', '[', ']', '{', '}', ',', '"', ':', ' ')).map(([value, write, at, how]) => {
      const text = write(value);
      const i = at % text.length;
      return how === 'delete' ? text.slice(0, i) + text.slice(i + 1) : how === 'double' ? text.slice(0, i + 1) + text.slice(i) : text.slice(0, i) + how + text.slice(i + 1);
    });
    fc.assert(fc.property(mutated, (text) => {
      const spans = splitObjects(text);
      let parts: unknown;
      try {
        parts = spans === undefined ? undefined : reassembled(text, spans, 2);
      } catch {
        return; // a part does not parse: the file is read whole, as before
      }
      if (parts === undefined) return;
      expect(parts).toEqual(JSON.parse(text));
    }), { numRuns: 1500 });
  });

  it('gives up on text not shaped as a scene file, which is then read whole', () => {
    for (const text of [
      '', '   ', '[]', '"objects"', '{}', '{"format":"x"}', '{"objects":{}}', '{"objects":1}', '{"objects":[1,]}', '{"objects":[,1]}',
      '{"objects":[1,,2]}', '{"objects":[ , ]}', '{"objects":[1}', '{"objects":[1', '{"objects":["a]}', '{"a":{"objects":[]}}',
      '{"obj\\u0065cts":[]}', '{"a":"objects","b":1}',
    ]) expect(splitObjects(text), text).toBeUndefined();
  });

  it('takes an empty list and the objects key in any place', () => {
    expect(splitObjects('{"objects":[]}')!.starts.length).toBe(0);
    expect(splitObjects('{"objects":[ \n ]}')!.starts.length).toBe(0);
    const text = '{"a":{"objects":[9]},"b":["objects",[1]],"objects" : [ {"keyframes":[{},{},[]]} , 2, {"keyframesX":[{}],"k":{"keyframes":[{}]}} ],"c":0}';
    const spans = splitObjects(text)!;
    expect(Array.from(spans.keys)).toEqual([2, 0, 0]);
    expect(JSON.parse(chunkText(text, spans, 0, 3))).toEqual([{ keyframes: [{}, {}, []] }, 2, { keyframesX: [{}], k: { keyframes: [{}] } }]);
    expect(JSON.parse(headText(text, spans))).toEqual({ a: { objects: [9] }, b: ['objects', [1]], objects: [], c: 0 });
  });
});
