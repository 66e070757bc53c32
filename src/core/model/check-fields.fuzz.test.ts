// The schema walk (check-fields.ts) against main's walk before it was made cheaper
// (test-support/check-fields-main-oracle.ts, a test-only copy): on random valid and broken records
// both must accept the same records, write them as the same JSON text (key order included), and
// report the same errors, with the same paths, in the same order.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as oracle from '../../../test-support/check-fields-main-oracle.ts';
import { ABSENT, checkField, checkRecord, child, INVALID, Report, type Where } from './check-fields.ts';
import { bytes, record, text } from './schema-dsl.ts';
import { objectSchema, sceneSchema } from './schema.ts';
import { sha256Hex } from './sha256.ts';
import type { Field, ListField, RecordField } from './schema-dsl.ts';

const SCALE = Number(process.env['INBETWEEN_FUZZ_SCALE'] ?? 1) || 1;
const RUNS = Math.max(1, Math.round(1500 * SCALE));

type Json = Record<string, unknown>;

/** Defines an own data property, as JSON.parse does, so a key such as "__proto__" stays a key. */
function put(o: object, key: string | number, value: unknown): void {
  Object.defineProperty(o, key, { value, enumerable: true, writable: true, configurable: true });
}

const cyclic = (): Json => {
  const o: Json = { a: 1 };
  o['self'] = o;
  return o;
};
const deep = (levels: number): unknown => {
  let v: unknown = 0;
  for (let i = 0; i < levels; i++) v = [v];
  return v;
};
const nullProto = (): Json => {
  const o = Object.create(null) as Json;
  o['position'] = [1, 2, 3];
  return o;
};
/** [0, (a hole), 0]: the item in the middle reads as nothing. */
const holey = (): unknown[] => {
  const a: unknown[] = [0];
  a[2] = 0;
  return a;
};
const GLB = new Uint8Array([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 12, 0, 0, 0]);
const GLB_BASE64 = Buffer.from(GLB).toString('base64');

/** Values a field may meet: valid ones of every kind, and the wrong types, ranges and shapes. */
const VALUES: readonly (() => unknown)[] = [
  () => undefined, () => null, () => NaN, () => Infinity, () => -Infinity, () => -0, () => 0, () => 1, () => -1,
  () => 0.5, () => 1.5, () => 2, () => 3, () => 4, () => 5, () => 120, () => 121, () => 1000, () => 1000.5,
  () => 1e-7, () => 3600, () => 3601, () => 86_400, () => 86_401, () => 1e9, () => 1e9 + 1, () => -1e9 - 1,
  () => Number.MAX_VALUE, () => 2 ** 53, () => '', () => 'x', () => '1', () => 'NaN', () => 'Infinity',
  () => '#ffffff', () => '#A0b1C2', () => '#fff', () => '#12345g', () => 'cube', () => 'sphere', () => 'cone',
  () => 'camera', () => 'model', () => 'linear', () => 'smooth', () => 'natural', () => 'catmull-rom',
  () => 'centripetal', () => 'euler', () => 'quaternion', () => 'keys', () => 'path', () => 'look-at',
  () => '+x', () => '-x', () => '+y', () => '-z', () => 'o1', () => 'o2', () => 'm1', () => 'inbetween.scene',
  () => 'x'.repeat(200), () => 'x'.repeat(201), () => 'long text '.repeat(6), () => 'ü\u{1F600}"\\',
  () => true, () => false, () => [], () => [1, 2], () => [1, 2, 3], () => [1, 2, 3, 4], () => [NaN, 0, 0],
  () => [0, '1', 0], () => [1e10, 0, -1e10], () => [-0, 0, -0], () => [Infinity, null, 'a'], () => holey(),
  () => ({}), () => JSON.parse('{"__proto__": {"a": 1}, "b": -0}') as unknown, () => ({ position: [0, 0, 0] }),
  () => [{ position: [0, 0, 0] }], () => ({ path: 'linear', closed: true }), () => ({ mode: 'look-at', target: 'o1' }),
  () => nullProto(), () => new Map(), () => new Date(0), () => new Uint8Array(2), () => cyclic(), () => deep(99),
  () => deep(101), () => () => 1, () => Symbol('s'), () => 1n, () => GLB_BASE64, () => 'not base64!',
  () => sha256Hex(GLB), () => '0'.repeat(64),
];

const NAMES: readonly string[] = [
  'format', 'version', 'fps', 'objects', 'background', 'exportHelpers', 'assets',
  'id', 'name', 'type', 'interpolation', 'orientation', 'keyframes', 'asset', 'scale', 'pivot',
  'position', 'rotation', 'speed', 'tangent', 'hold', 'color', 'ease', 'time', 'roll', 'fov',
  'path', 'closed', 'mode', 'target', 'forward', 'up', 'bank', 'hash', 'bytes',
  'extra', '__proto__', 'constructor', 'toString', 'hasOwnProperty', 'a b', '0', '10', '', 'é', 'k'.repeat(50),
];

const pick = <T>(list: readonly T[]) => fc.nat({ max: list.length - 1 }).map((i) => list[i]!);
const maybe = <T>(a: fc.Arbitrary<T>) => fc.option(a, { nil: undefined, freq: 2 });
const coord = fc.oneof(fc.double({ min: -1e9, max: 1e9, noNaN: true }), fc.integer({ min: -300, max: 300 }));
const vec = fc.tuple(coord, coord, coord);
/** Drops the fields left undefined, so that a record has only the fields drawn. */
const defined = (o: Json): Json => Object.fromEntries(Object.entries(o).filter(([, v]) => v !== undefined));

const keyframe = fc.record({
  position: vec, rotation: maybe(vec), speed: maybe(fc.double({ min: 0, max: 1000, noNaN: true })),
  tangent: maybe(fc.double({ min: 0, max: 10, noNaN: true })), hold: maybe(fc.double({ min: 0, max: 3600, noNaN: true })),
  // Version 2.
  scale: maybe(fc.double({ min: 1e-9, max: 1000, noNaN: true })), color: maybe(fc.stringMatching(/^#[0-9a-fA-F]{6}$/)),
  ease: maybe(fc.constantFrom('linear', 'smooth')), time: maybe(fc.double({ min: 0, max: 86_400, noNaN: true })),
  roll: maybe(coord), fov: maybe(fc.double({ min: 5, max: 120, noNaN: true })),
}).map(defined);

const object = fc.record({
  id: fc.constantFrom('o1', 'o2', 'o3', 'x'.repeat(200)),
  name: maybe(fc.string({ maxLength: 12 })),
  type: fc.constantFrom('cube', 'sphere', 'cone', 'camera', 'model'),
  interpolation: maybe(fc.record({
    path: maybe(fc.constantFrom('linear', 'catmull-rom', 'natural', 'centripetal')),
    rotation: maybe(fc.constantFrom('euler', 'quaternion')),
    ease: maybe(fc.constantFrom('linear', 'smooth')), closed: maybe(fc.boolean()),
  }).map(defined)),
  orientation: maybe(fc.record({
    mode: maybe(fc.constantFrom('keys', 'path', 'look-at')), target: maybe(fc.oneof(fc.constantFrom('o1', 'o9'), vec)),
    forward: maybe(fc.constantFrom('+x', '-x', '+y', '-y', '+z', '-z')), up: maybe(fc.constantFrom('+x', '+y', '-z')),
    bank: maybe(fc.double({ min: 0, max: 1, noNaN: true })),
  }).map(defined)),
  keyframes: fc.array(keyframe, { minLength: 1, maxLength: 6 }),
  asset: maybe(fc.constantFrom('m1', 'm2')), scale: maybe(fc.double({ min: 1e-9, max: 1000, noNaN: true })), pivot: maybe(vec),
}).map(defined);

const asset = fc.record({
  id: fc.constantFrom('m1', 'm2'), name: maybe(fc.string({ maxLength: 8 })),
  hash: fc.constantFrom(sha256Hex(GLB), 'f'.repeat(64)), bytes: fc.constant(GLB_BASE64),
}).map(defined);

const scene = fc.record({
  format: fc.constant('inbetween.scene'), version: fc.constantFrom(1, 2), fps: maybe(fc.integer({ min: 1, max: 240 })),
  objects: fc.array(object, { maxLength: 4 }), background: maybe(fc.constant('#102030')),
  exportHelpers: maybe(fc.boolean()), assets: maybe(fc.array(asset, { maxLength: 2 })),
}).map(defined);

/** One change somewhere in a value: a field or item set to one of VALUES, deleted, or added. */
const mutation = fc.record({
  node: fc.nat(), slot: fc.nat(), op: fc.constantFrom('set', 'set', 'delete', 'add'),
  value: pick(VALUES), name: pick(NAMES),
});
type Mutation = typeof mutation extends fc.Arbitrary<infer M> ? M : never;

/** The objects and arrays of a value, outer first (each once, so a cycle ends the walk). */
function containers(v: unknown, out: object[] = []): object[] {
  if (typeof v !== 'object' || v === null || out.includes(v) || ArrayBuffer.isView(v) || v instanceof Map || v instanceof Date) return out;
  out.push(v);
  for (const k of Object.keys(v)) containers((v as Json)[k], out);
  return out;
}

/** A changed copy (fast-check's values stay as drawn, so that a failure shrinks from them). */
function mutate(drawn: unknown, changes: readonly Mutation[]): unknown {
  const value = structuredClone(drawn);
  for (const m of changes) {
    const nodes = containers(value);
    if (nodes.length === 0) return value;
    const node = nodes[m.node % nodes.length]!;
    const keys = Object.keys(node);
    if (Array.isArray(node)) {
      const i = m.slot % (node.length + 1);
      if (m.op === 'delete') Reflect.deleteProperty(node, i); // a hole: the item reads as nothing
      else put(node, i, m.value());
    } else if (m.op === 'add' || keys.length === 0) put(node, m.name, m.value());
    else if (m.op === 'delete') delete (node as Json)[keys[m.slot % keys.length]!];
    else put(node, keys[m.slot % keys.length]!, m.value());
  }
  return value;
}

/** JSON text, or why there is none (a head check takes its objects unchecked, BigInts included). */
function jsonText(value: unknown): string {
  try {
    return JSON.stringify(value);
  } catch (e) {
    return `not JSON: ${String(e)}`;
  }
}

/**
 * What a walk gave: the record as JSON text and as a value, or "refused" or "absent" (each module
 * has its own symbols), and the errors as text.
 */
function outcome(result: unknown, symbols: { INVALID: symbol; ABSENT: symbol }, errors: readonly { toString(): string }[], total: number) {
  const refused = result === symbols.INVALID, absent = result === symbols.ABSENT;
  const value = refused || absent ? undefined : result;
  return { refused, absent, text: value === undefined ? '' : jsonText(value), value, errors: errors.map(String), total };
}

function expectSameWalk(field: RecordField, value: unknown, path: Where, unchecked?: ListField): void {
  const before = new oracle.Report();
  const old = outcome(oracle.checkRecord(field, value, path, before, unchecked), oracle, before.list(), before.total);
  const now = new Report();
  const next = outcome(checkRecord(field, value, path, now, unchecked), { INVALID, ABSENT }, now.list(), now.total);
  expect(next.errors).toEqual(old.errors);
  expect(next.total).toBe(old.total);
  expect(next.refused).toBe(old.refused);
  expect(next.absent).toBe(old.absent);
  expect(next.text).toBe(old.text);
  expect(next.value).toEqual(old.value);
}

function expectSameField(field: Field, value: unknown, path: Where, checked: Json): void {
  const before = new oracle.Report();
  const old = outcome(oracle.checkField(field, value, path, before, checked), oracle, before.list(), before.total);
  const now = new Report();
  const next = outcome(checkField(field, value, path, now, checked), { INVALID, ABSENT }, now.list(), now.total);
  expect(next).toEqual(old);
}

describe('the schema walk gives exactly what main\'s walk gave', () => {
  it('for objects, valid and mutated (wrong types, NaN-like strings, missing, extra and __proto__ fields, out of range)', () => {
    fc.assert(fc.property(object, fc.array(mutation, { maxLength: 6 }), fc.nat({ max: 99_999 }), (o, changes, index) => {
      expectSameWalk(objectSchema, mutate(o, changes), child('objects', index));
    }), { numRuns: RUNS });
  });

  it('for whole scenes, and for their head alone (objects taken unchecked)', () => {
    fc.assert(fc.property(scene, fc.array(mutation, { maxLength: 8 }), (s, changes) => {
      const value = mutate(s, changes);
      expectSameWalk(sceneSchema, value, '');
      expectSameWalk(sceneSchema, value, '', sceneSchema.fields.objects);
    }), { numRuns: RUNS });
  });

  it('for any value where a record or a single field is expected', () => {
    fc.assert(fc.property(pick(VALUES), pick(NAMES), (make, name) => {
      expectSameWalk(objectSchema, make(), child('objects', 0));
      expectSameField(sceneSchema.fields.format, make(), 'format', {});
      const fields: Record<string, Field> = { ...objectSchema.fields, ...sceneSchema.fields };
      const field = Object.hasOwn(fields, name) ? fields[name] : undefined;
      if (field !== undefined) expectSameField(field, make(), name, { id: 'o1' });
    }), { numRuns: Math.min(RUNS, 500) });
  });

  it('for a file with more errors than are kept, and the line that counts the rest', () => {
    const keys = Array.from({ length: 1500 }, (_, i) => ({ position: [i, 'y', 0], speed: -i }));
    expectSameWalk(objectSchema, { id: 'o1', type: 'cube', keyframes: keys }, child('objects', 0));
    const objects = Array.from({ length: 1200 }, () => ({ id: 'same', type: 'cube', keyframes: [{ position: [0, 0, 0] }] }));
    expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects }, '');
    expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects }, '', sceneSchema.fields.objects);
  });

  it('for valid lists longer than those made at their size, and for lists with holes', () => {
    for (const length of [1023, 1024, 1025, 1100]) {
      const keys = Array.from({ length }, (_, i) => ({ position: [i, -0, 0], speed: 1 + (i % 3) }));
      expectSameWalk(objectSchema, { id: 'o1', type: 'cube', keyframes: keys }, child('objects', 0));
      const objects = Array.from({ length }, (_, i) => ({ id: `o${i}`, type: 'cone', keyframes: [{ position: [0, 0, i] }] }));
      expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects }, '');
      expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects }, '', sceneSchema.fields.objects);
    }
    const sparse: unknown[] = [{ id: 'a', type: 'cube', keyframes: [{ position: [0, 0, 0] }] }];
    sparse[2] = { id: 'b', type: 'cube', keyframes: [{ position: [1, 0, 0] }] };
    expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects: sparse }, '');
    expectSameWalk(sceneSchema, { format: 'inbetween.scene', version: 2, objects: sparse }, '', sceneSchema.fields.objects);
  });

  it('for schemas the scene does not use: a name longer than its source allows, bytes whose hash sits beside them', () => {
    const wide = record('Wide', { id: text({ maxLength: 500 }, 'id'), name: text({ maxLength: 10, defaultFrom: 'id' }, 'name') }, {}, 'wide');
    for (const id of ['short', 'x'.repeat(11), 7]) expectSameWalk(wide, { id }, 'w');
    const blob = bytes({ maxBytes: 8, hashIn: 'hash' }, 'blob');
    for (const [path, hash] of [['a.b.blob', sha256Hex(GLB)], ['blob', 'f'.repeat(64)], [child('x', 'blob'), 'e'.repeat(64)]] as const) {
      expectSameField(blob, Buffer.from(GLB.subarray(0, 8)).toString('base64'), path, { hash });
      expectSameField(blob, GLB_BASE64, path, { hash });
    }
  });
});
