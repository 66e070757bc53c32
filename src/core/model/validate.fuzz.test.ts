// Property tests of reading and writing: valid scenes round-trip exactly; mutated scenes (as
// values and as text) never throw and are either refused with located errors or load with every
// number finite and in range; the JSON Schema never refuses what the validator accepts.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { POSE_STRIDE, SceneMotion } from '../motion/index.ts';
import { objectTooLongSec } from './duration-limit.ts';
import { locateJsonError } from './json-error.ts';
import { sceneJsonSchema } from './json-schema.ts';
import { CURRENT_VERSION, type Keyframe, type ObjectId, type SceneDocument, type SceneObject } from './types.ts';
import { parseScene, validateObjects, validateSceneHead, validateSceneJson, type SceneResult } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

/** INBETWEEN_FUZZ_SCALE=10 runs ten times as many cases. */
const SCALE = Number(process.env['INBETWEEN_FUZZ_SCALE'] ?? 1) || 1;
const RUNS = { roundTrip: 500 * SCALE, valueMutations: 2000 * SCALE, textMutations: 2000 * SCALE, randomText: 3000 * SCALE, hugeNumbers: 700 * SCALE };
for (const k of Object.keys(RUNS) as (keyof typeof RUNS)[]) RUNS[k] = Math.max(1, Math.round(RUNS[k]));

type Json = Record<string, unknown>;
const zeroed = (x: number): number => x + 0; // documents in normal form hold no -0
const finite = fc.oneof(fc.constantFrom(-1e9, 1e9), fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e9, max: 1e9 })).map(zeroed);
const inRange = (min: number, max: number) =>
  fc.oneof(fc.constantFrom(min, max), fc.double({ min, max, noNaN: true }).map(zeroed));
const vec = fc.tuple(finite, finite, finite);
const noNegZero = (v: unknown): unknown => JSON.parse(JSON.stringify(v)) as unknown;
const extraOf = (known: readonly string[]) => fc.option(
  fc.dictionary(fc.string({ maxLength: 8 }).filter((k) => !known.includes(k)), fc.jsonValue({ maxDepth: 3 }), { minKeys: 1, maxKeys: 3 })
    .map((d) => noNegZero(d) as Json), // plain prototypes, no -0
  { nil: undefined, freq: 3 },
);
const withExtra = <T extends object>(base: T, extra: Json | undefined): T => (extra === undefined ? base : { ...base, extra });

const keyframeArb: fc.Arbitrary<Keyframe> = fc.record({
  position: vec, rotation: vec, speed: fc.oneof(fc.constant(0), inRange(0, 1000)),
  tangent: inRange(0, 10), hold: inRange(0, 3600),
  // Version 2's optional per-key fields, present or not.
  scale: fc.option(fc.oneof(fc.constant(1000), fc.double({ min: 1e-9, max: 1000, noNaN: true })), { nil: undefined }),
  color: fc.option(fc.stringMatching(/^#[0-9a-fA-F]{6}$/), { nil: undefined }),
  extra: extraOf(['position', 'rotation', 'speed', 'tangent', 'hold', 'scale', 'color']),
}).map(({ extra, scale, color, ...k }) => withExtra({
  ...k, ...(scale === undefined ? {} : { scale: scale + 0 }), ...(color === undefined ? {} : { color }),
}, extra));

/** Speeds adding up to less than 1e-6 on a segment that has length are invalid: lift one end to speed 1. */
const fixStandstill = (keys: Keyframe[]): Keyframe[] => keys.map((k, i) => {
  const prev = keys[i - 1];
  return prev !== undefined && prev.speed + k.speed < 1e-6 && prev.position.some((c, j) => c !== k.position[j])
    ? { ...k, speed: 1 } : k;
});

/**
 * Keys up to ±1e9 apart at speeds up to 1000 mostly make objects longer than the 24 h a scene may
 * last (LIMITS.maxDurationSec): such an object keeps its first key's position on every key, so
 * the extreme coordinates stay and only the holds take time.
 */
const fitDuration = (o: SceneObject): SceneObject => objectTooLongSec(o) === undefined ? o
  : { ...o, keyframes: o.keyframes.map((k) => ({ ...k, position: o.keyframes[0]!.position })) };

const objectArb: fc.Arbitrary<SceneObject> = fc.record({
  id: fc.string({ minLength: 1, maxLength: 12, unit: 'binary' }),
  name: fc.string({ maxLength: 60, unit: 'binary' }),
  type: fc.constantFrom('cube', 'sphere', 'cone' as const),
  interpolation: fc.record({
    path: fc.constantFrom('linear', 'catmull-rom', 'natural' as const),
    rotation: fc.constantFrom('euler', 'quaternion' as const),
    extra: extraOf(['path', 'rotation']),
  }).map(({ extra, ...i }) => withExtra(i, extra)),
  keyframes: fc.array(keyframeArb, { minLength: 1, maxLength: 8 }).map(fixStandstill),
  extra: extraOf(['id', 'name', 'type', 'interpolation', 'keyframes']),
}).map(({ extra, id, ...o }) => fitDuration(withExtra({ id: id as ObjectId, ...o }, extra)));

export const sceneArb: fc.Arbitrary<SceneDocument> = fc.record({
  fps: inRange(1, 240),
  objects: fc.uniqueArray(objectArb, { selector: (o) => o.id, maxLength: 6 }),
  background: fc.option(fc.stringMatching(/^#[0-9a-fA-F]{6}$/), { nil: undefined }),
  exportHelpers: fc.option(fc.boolean(), { nil: undefined }),
  extra: extraOf(['format', 'version', 'fps', 'objects', 'background', 'exportHelpers']),
}).map(({ extra, background, exportHelpers, ...s }) => withExtra({
  format: 'inbetween.scene' as const, version: CURRENT_VERSION, ...s,
  ...(background === undefined ? {} : { background }), ...(exportHelpers === undefined ? {} : { exportHelpers }),
}, extra));

/** What every loaded scene must satisfy, written independently of the validator. */
function assertSound(s: SceneDocument): void {
  const isFinite3 = (v: readonly number[]) => v.length === 3 && v.every((c) => Number.isFinite(c) && Math.abs(c) <= 1e9);
  const within = (x: number, lo: number, hi: number) => typeof x === 'number' && x >= lo && x <= hi;
  expect(s.format).toBe('inbetween.scene');
  expect(s.version).toBe(CURRENT_VERSION);
  expect(within(s.fps, 1, 240)).toBe(true);
  expect(new Set(s.objects.map((o) => o.id)).size).toBe(s.objects.length);
  for (const o of s.objects) {
    expect(typeof o.id === 'string' && o.id.length > 0 && typeof o.name === 'string' && o.name.length <= 200).toBe(true);
    expect(['cube', 'sphere', 'cone']).toContain(o.type);
    expect(['linear', 'catmull-rom', 'natural']).toContain(o.interpolation.path);
    expect(['euler', 'quaternion']).toContain(o.interpolation.rotation);
    expect(o.keyframes.length).toBeGreaterThan(0);
    o.keyframes.forEach((k, i) => {
      expect(isFinite3(k.position) && isFinite3(k.rotation)).toBe(true);
      expect(within(k.speed, 0, 1000) && within(k.tangent, 0, 10) && within(k.hold, 0, 3600)).toBe(true);
      const prev = o.keyframes[i - 1];
      if (prev !== undefined && prev.speed + k.speed < 1e-6) expect(prev.position).toEqual(k.position);
    });
  }
  // Whatever loaded plays without a NaN in any pose, at any time.
  const motion = new SceneMotion(s.objects);
  const pose = new Float64Array(s.objects.length * POSE_STRIDE);
  const d = motion.durationSec;
  expect(Number.isFinite(d)).toBe(true);
  for (const t of [-1, 0, d / 7, d / 3, d / 2, (2 * d) / 3, d - 1e-9, d, d + 1]) {
    motion.evaluate(t, pose);
    expect(pose.every(Number.isFinite), `pose at t=${t}`).toBe(true);
  }
  // Whatever loaded writes back and reads again as the same document.
  const again = parseScene(serializeScene(s));
  expect(again.ok && again.scene).toStrictEqual(s);
}

const PATH = /^(\(root\)|([A-Za-z_$][\w$]*|\["(?:[^"\\]|\\.)*"\])(\.[A-Za-z_$][\w$]*|\[\d+\]|\["(?:[^"\\]|\\.)*"\])*)$/;

const seen = { ok: 0, refused: 0 };

function assertOutcome(r: SceneResult): void {
  seen[r.ok ? 'ok' : 'refused']++;
  if (r.ok) {
    assertSound(r.scene);
    return;
  }
  expect(r.errors.length).toBeGreaterThan(0);
  for (const e of r.errors) {
    expect(e.path).toMatch(PATH);
    expect(e.message.length).toBeGreaterThan(0);
    expect(e.message).not.toMatch(/[\n\r]/); // one error, one line
    expect(String(e)).toBe(`${e.path}: ${e.message}`);
  }
}

const nasty = fc.oneof(
  fc.jsonValue({ maxDepth: 2 }),
  fc.constantFrom(NaN, Infinity, -Infinity, -0, 1e308, -1e308, Number.MAX_VALUE, Number.MIN_VALUE, 5e-324,
    'NaN', 'Infinity', '1e400', '-1', '', ' ', '0x10', 'abc'.repeat(30), null, [], {}, [0, 0], [0, 0, 0, 0],
    [NaN, 0, 0], true, 'cube', 'linear', 'inbetween.scene', 0, 1, 2, 1000, 1001),
  fc.double(),
  fc.integer(),
);

/** Every (container, key) slot of a JSON tree, so a mutation can hit any of them. */
function slots(v: unknown, out: [Json | unknown[], string | number][] = []): [Json | unknown[], string | number][] {
  if (Array.isArray(v)) v.forEach((c, i) => { out.push([v, i]); slots(c, out); });
  else if (typeof v === 'object' && v !== null) for (const k of Object.keys(v)) { out.push([v as Json, k]); slots((v as Json)[k], out); }
  return out;
}

const mutationArb = fc.record({ pick: fc.nat(), op: fc.constantFrom('delete', 'replace', 'add'), value: nasty, key: fc.string({ maxLength: 6 }) });

function mutate(json: unknown, ms: { pick: number; op: string; value: unknown; key: string }[]): unknown {
  let root = json;
  for (const { value: shared, ...rest } of ms) {
    // fast-check hands out the same constant objects again; never let a mutation change them.
    const m = { ...rest, value: structuredClone(shared) };
    const all = slots(root);
    if (all.length === 0 || m.pick % (all.length + 1) === all.length) { root = m.value; continue; }
    const [container, key] = all[m.pick % all.length] as [Json | unknown[], string | number];
    if (m.op === 'delete') {
      if (Array.isArray(container)) container.splice(key as number, 1);
      else delete container[key as string];
    } else if (m.op === 'add' && !Array.isArray(container)) container[m.key] = m.value;
    else (container as Json)[key as string] = m.value;
  }
  return root;
}

describe('round trip', () => {
  it(`parseScene(serializeScene(doc)) equals doc (${RUNS.roundTrip} random scenes)`, () => {
    fc.assert(fc.property(sceneArb, (doc) => {
      const text = serializeScene(doc);
      const r = parseScene(text);
      if (!r.ok) throw new Error(r.errors.join('\n'));
      expect(r.scene).toStrictEqual(doc);
      expect(serializeScene(r.scene)).toBe(text);
      expect(JSON.parse(text)).toStrictEqual(toSceneJson(doc));
      expect(validateSceneJson(toSceneJson(doc))).toStrictEqual(r);
    }), { numRuns: RUNS.roundTrip });
  });
});

describe('mutations never throw and never half-load', () => {
  /** Both outcomes must really occur, or the mutations test nothing. */
  const expectBothOutcomes = () => {
    const total = seen.ok + seen.refused;
    expect(seen.ok).toBeGreaterThan(total / 100);
    expect(seen.refused).toBeGreaterThan(total / 2);
    seen.ok = 0;
    seen.refused = 0;
  };

  /**
   * The loading workers' check of a file, in parts: validateSceneHead, then validateObjects over
   * chunks of `size` objects. It must accept what validateSceneJson accepts, with the same scene.
   */
  const inParts = (json: unknown, size: number): { ok: true; scene: SceneDocument; warnings: unknown[] } | { ok: false } => {
    const head = validateSceneHead(json);
    if (!head.ok) return head;
    const objects: readonly unknown[] = head.scene.objects, out: SceneObject[] = [];
    for (let at = 0; at < objects.length; at += size) {
      const r = validateObjects(objects.slice(at, at + size), at, head.context);
      if (!r.ok) return { ok: false };
      out.push(...r.objects);
    }
    return { ok: true, scene: { ...head.scene, objects: out }, warnings: [...head.warnings] };
  };

  it(`mutated scene values (${RUNS.valueMutations} cases); the check in chunks says the same`, () => {
    fc.assert(fc.property(sceneArb, fc.array(mutationArb, { minLength: 1, maxLength: 4 }), fc.integer({ min: 1, max: 4 }), (doc, ms, size) => {
      const json = mutate(toSceneJson(doc), ms);
      const r = validateSceneJson(json);
      assertOutcome(r);
      expect(schemaAccepts(json) || !r.ok).toBe(true);
      expect(inParts(json, size)).toEqual(r.ok ? { ok: true, scene: r.scene, warnings: r.warnings } : { ok: false });
    }), { numRuns: RUNS.valueMutations });
    expectBothOutcomes();
  });

  const textEdit = fc.record({
    at: fc.nat(), len: fc.nat({ max: 6 }),
    insert: fc.oneof(fc.constantFrom('', '{', '}', '[', ']', ',', ':', '"', '0', '-', 'e', '.', '1e400', '-1e400', '1e-400', 'NaN', 'null', '\n', '\\', '\u0000'), fc.string({ maxLength: 4 })),
  });

  it(`edited scene text (${RUNS.textMutations} cases)`, () => {
    fc.assert(fc.property(sceneArb, fc.array(textEdit, { minLength: 1, maxLength: 3 }), (doc, edits) => {
      let text = serializeScene(doc);
      for (const e of edits) {
        const at = e.at % (text.length + 1);
        text = text.slice(0, at) + e.insert + text.slice(at + e.len);
      }
      const r = parseScene(text);
      assertOutcome(r);
      let parses = true;
      try { JSON.parse(text); } catch { parses = false; }
      if (!parses) {
        expect(r.ok).toBe(false);
        if (!r.ok) expect(String(r.errors[0])).toMatch(/^\(root\): not valid JSON: .+ at line \d+, column \d+$|the text is empty$/);
      }
    }), { numRuns: RUNS.textMutations });
    expectBothOutcomes();
  });

  it(`numbers replaced by 1e400 in the text are refused (${RUNS.hugeNumbers} cases)`, () => {
    fc.assert(fc.property(sceneArb, fc.nat(), fc.constantFrom('1e400', '-1e400'), (doc, pick, huge) => {
      const json = toSceneJson(doc);
      const numbers = slots(json).filter(([c, k]) => typeof (c as Json)[k as string] === 'number');
      fc.pre(numbers.length > 0 && !JSON.stringify(json).includes('7.77e+77'));
      const [container, key] = numbers[pick % numbers.length] as [Json, string];
      container[key] = 7.77e77; // a marker, then swapped for the literal in the text
      const r = parseScene(JSON.stringify(json, null, 2).replace('7.77e+77', huge));
      expect(r.ok).toBe(false);
      assertOutcome(r);
    }), { numRuns: RUNS.hugeNumbers });
  });
});

describe('locateJsonError agrees with JSON.parse', () => {
  const jsonish = fc.array(fc.oneof(
    fc.constantFrom('{', '}', '[', ']', ',', ':', '"', ' ', '\n', '0', '1', '-', '.', 'e', 'E', '+', 'true', 'false', 'null', 'nul', '\\', '\\u12', '\\u00e9', '"a"', 'é', '\t', '\u0001'),
    fc.string({ maxLength: 2 }),
  ), { maxLength: 25 }).map((parts) => parts.join(''));

  it(`on random JSON-like text and JSON values (${RUNS.randomText} + ${RUNS.randomText} cases)`, () => {
    const agrees = (text: string) => {
      let parses = true;
      try { JSON.parse(text); } catch { parses = false; }
      const at = locateJsonError(text);
      expect(at === null).toBe(parses);
      if (at !== null) expect(at.offset).toBeLessThanOrEqual(text.length);
    };
    fc.assert(fc.property(jsonish, agrees), { numRuns: RUNS.randomText });
    fc.assert(fc.property(fc.jsonValue(), fc.nat(), (v, cut) => {
      const text = JSON.stringify(v, null, cut % 3);
      agrees(text);
      agrees(text.slice(0, cut % (text.length + 1)));
    }), { numRuns: RUNS.randomText });
  });
});

// A small evaluator for the JSON Schema keywords json-schema.ts emits, to check that the
// generated schema and the validator describe the same format.
const schema = sceneJsonSchema();
function schemaAccepts(value: unknown, s: Json = schema): boolean {
  if (typeof s['$ref'] === 'string') {
    const name = s['$ref'].replace('#/$defs/', '');
    return schemaAccepts(value, (schema['$defs'] as Record<string, Json>)[name]);
  }
  if ('const' in s && value !== s['const']) return false;
  if (Array.isArray(s['enum']) && !s['enum'].includes(value)) return false;
  const type = s['type'];
  const isNum = typeof value === 'number' && Number.isFinite(value);
  if (type === 'number' && !isNum) return false;
  if (type === 'integer' && !(isNum && Number.isInteger(value))) return false;
  if (type === 'string' && typeof value !== 'string') return false;
  if (type === 'boolean' && typeof value !== 'boolean') return false;
  if (type === 'array' && !Array.isArray(value)) return false;
  if (type === 'object' && (typeof value !== 'object' || value === null || Array.isArray(value))) return false;
  if (isNum) {
    if (typeof s['minimum'] === 'number' && value < s['minimum']) return false;
    if (typeof s['maximum'] === 'number' && value > s['maximum']) return false;
    if (typeof s['exclusiveMinimum'] === 'number' && value <= s['exclusiveMinimum']) return false;
  }
  if (typeof value === 'string') {
    if (typeof s['minLength'] === 'number' && [...value].length < s['minLength']) return false;
    if (typeof s['maxLength'] === 'number' && [...value].length > s['maxLength']) return false;
    if (typeof s['pattern'] === 'string' && !new RegExp(s['pattern'], 'u').test(value)) return false;
  }
  if (Array.isArray(value)) {
    if (typeof s['minItems'] === 'number' && value.length < s['minItems']) return false;
    if (typeof s['maxItems'] === 'number' && value.length > s['maxItems']) return false;
    if (typeof s['items'] === 'object' && !value.every((v) => schemaAccepts(v, s['items'] as Json))) return false;
  }
  if (type === 'object') {
    const o = value as Json;
    if (Array.isArray(s['required']) && !s['required'].every((k: string) => Object.hasOwn(o, k))) return false;
    const props = (s['properties'] ?? {}) as Record<string, Json>;
    for (const k of Object.keys(props)) if (Object.hasOwn(o, k) && !schemaAccepts(o[k], props[k])) return false;
  }
  return true;
}

describe('the JSON Schema agrees with the validator', () => {
  it('accepts every valid random scene', () => {
    fc.assert(fc.property(sceneArb, (doc) => schemaAccepts(toSceneJson(doc))), { numRuns: 200 });
  });
});
