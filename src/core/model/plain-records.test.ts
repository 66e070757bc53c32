import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { scaleSceneFile } from '../../../test-support/scale-scene.ts';
import { packPlainRecords, unpackPlainRecords } from './plain-records.ts';
import type { SceneObject } from './types.ts';
import { parseScene } from './validate.ts';

const number = fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer(), fc.constant(-0));
const vec3 = fc.tuple(number, number, number);
const key = fc.record({ position: vec3, rotation: vec3, speed: number, tangent: number, hold: number });
const plainRecord = fc.record({
  id: fc.string({ unit: 'binary' }),
  name: fc.string({ unit: 'binary' }),
  type: fc.constantFrom('cube', 'sphere', 'cone', 'camera'),
  interpolation: fc.record({ path: fc.constantFrom('linear', 'catmull-rom', 'natural', 'centripetal'), rotation: fc.constantFrom('euler', 'quaternion') }),
  keyframes: fc.array(key, { minLength: 1, maxLength: 8 }),
}) as unknown as fc.Arbitrary<SceneObject>;

/** What the page got before: the records' JSON, parsed. */
const throughJson = (objects: readonly SceneObject[]) => JSON.parse(JSON.stringify(objects)) as SceneObject[];

describe('plain records packed for the page', () => {
  it('unpack to what JSON.parse of their JSON gives, key order included (names of any UTF-16, −0, any finite number)', () => {
    fc.assert(fc.property(fc.array(plainRecord, { minLength: 1, maxLength: 12 }), (objects) => {
      const packed = packPlainRecords(objects);
      expect(packed).toBeDefined();
      const back = unpackPlainRecords(packed!);
      expect(back).toStrictEqual(throughJson(objects));
      expect(JSON.stringify(back)).toBe(JSON.stringify(objects));
      // −0 comes back as 0, as through JSON (toStrictEqual tells them apart).
      for (const o of back) for (const k of o.keyframes) for (const x of [...k.position, ...k.rotation, k.speed, k.tangent, k.hold]) expect(Object.is(x, -0)).toBe(false);
    }), { numRuns: 300 });
  });

  it('the 100,000-object scene\'s checked records are plain, and come back as their JSON gives them', () => {
    const r = parseScene(scaleSceneFile(2_000));
    if (!r.ok) throw new Error('the scale scene does not parse');
    const packed = packPlainRecords(r.scene.objects);
    expect(packed).toBeDefined();
    expect(unpackPlainRecords(packed!)).toStrictEqual(throughJson(r.scene.objects));
  });

  it('a chunk with any record of another shape is not packed (it goes as JSON)', () => {
    const base = fc.sample(plainRecord, { numRuns: 1, seed: 7 })[0]!;
    const k0 = base.keyframes[0]!;
    const others: unknown[] = [
      { ...base, orientation: { mode: 'path', bank: 0 } },
      { ...base, model: 'm1' },
      { name: base.name, id: base.id, type: base.type, interpolation: base.interpolation, keyframes: base.keyframes },
      { ...base, interpolation: { ...base.interpolation, ease: 'smooth' } },
      { ...base, interpolation: { rotation: base.interpolation.rotation, path: base.interpolation.path } },
      { ...base, keyframes: [{ ...k0, time: 2 }] },
      { ...base, keyframes: [{ ...k0, scale: [1, 1, 1] }] },
      { ...base, keyframes: [{ position: k0.position, rotation: k0.rotation, speed: k0.speed, tangent: k0.tangent }] },
      { ...base, keyframes: [{ ...k0, position: [1, 2, 3, 4] }] },
      { ...base, keyframes: [{ ...k0, speed: Infinity }] },
      { ...base, keyframes: [{ ...k0, hold: Number.NaN }] },
      { ...base, keyframes: [null] },
    ];
    expect(packPlainRecords([base])).toBeDefined();
    for (const other of others) expect(packPlainRecords([base, other as SceneObject]), JSON.stringify(other)).toBeUndefined();
  });
});
