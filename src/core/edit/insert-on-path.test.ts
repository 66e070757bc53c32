import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Keyframe, PathInterpolation, RotationInterpolation, SceneObject } from '../model/types.ts';
import { evaluatePose } from '../motion/evaluate.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { SEG_CUBIC, SEG_STRIDE } from '../motion/prepared-motion.ts';
import { keyArrivalSec, samplePath } from '../motion/query.ts';
import { insertOnPath } from './insert-on-path.ts';
import { key, makeObject } from '../../../test-support/records.ts';

const objectWith = (path: PathInterpolation, keys: Keyframe[], rotation: RotationInterpolation = 'euler'): SceneObject =>
  makeObject(keys, path, rotation, 'a');

const k = (x: number, y: number, z: number, speed = 2, rotation: [number, number, number] = [0, 0, 0]): Keyframe =>
  key([x, y, z], { speed, rotation });

/** Largest distance from a point of the new path to the old path (both sampled densely): the shape change. */
function shapeChange(before: SceneObject, after: SceneObject): number {
  const sample = (o: SceneObject) => {
    const m = prepareMotion(o);
    const out = new Float64Array(3 * ((o.keyframes.length - 1) * 200 + 1));
    samplePath(m, 200, out, 0);
    return out;
  };
  const a = sample(before), b = sample(after);
  let worst = 0;
  for (let i = 0; i < b.length; i += 3) {
    let near = Infinity;
    for (let j = 0; j < a.length; j += 3) near = Math.min(near, Math.hypot(b[i]! - a[j]!, b[i + 1]! - a[j + 1]!, b[i + 2]! - a[j + 2]!));
    worst = Math.max(worst, near);
  }
  return worst;
}

/** Largest distance between the poses of two motions over the whole animation (sampled in time). */
function largestGap(before: SceneObject, after: SceneObject): number {
  const m0 = prepareMotion(before), m1 = prepareMotion(after);
  const p0 = new Float64Array(7), p1 = new Float64Array(7);
  let worst = 0;
  const end = Math.max(m0.durationSec, m1.durationSec);
  for (let i = 0; i <= 400; i++) {
    const t = (i / 400) * end;
    evaluatePose(m0, t, p0, 0);
    evaluatePose(m1, t, p1, 0);
    worst = Math.max(worst, Math.hypot(p0[0]! - p1[0]!, p0[1]! - p1[1]!, p0[2]! - p1[2]!));
  }
  return worst;
}

const wavy = [k(-10, 0, 0, 2), k(-4, 3, 2, 4), k(2, -1, 5, 3), k(8, 2, -3, 5), k(14, 0, 0, 2)];

describe('inserting a key on the path', () => {
  it('puts the key on the old path, where the object was at that moment, at the speed it had there', () => {
    for (const path of ['catmull-rom', 'natural', 'linear'] as const) {
      const o = objectWith(path, wavy);
      const m = prepareMotion(o);
      const { keyframes, key } = insertOnPath(o, m, 1, 0.37);
      expect(key).toBe(2);
      expect(keyframes).toHaveLength(wavy.length + 1);
      const added = keyframes[key]!;
      // The old curve at u = 0.37 (power basis, from the prepared segment), to the file's 3 decimals.
      const c = m.seg, co = SEG_STRIDE + SEG_CUBIC, u = 0.37;
      for (let a = 0; a < 3; a++) {
        const expected = ((c[co + 4 * a]! * u + c[co + 4 * a + 1]!) * u + c[co + 4 * a + 2]!) * u + c[co + 4 * a + 3]!;
        expect(Math.abs(added.position[a]! - expected)).toBeLessThanOrEqual(5e-4 + 1e-12);
      }
      const after = prepareMotion({ ...o, keyframes });
      expect(added.speed).toBeGreaterThan(Math.min(wavy[1]!.speed, wavy[2]!.speed) - 1e-9);
      expect(added.speed).toBeLessThan(Math.max(wavy[1]!.speed, wavy[2]!.speed) + 1e-9);
      // Every later key is reached when it was before, to within 1 % of the animation (the path's
      // length changes a little).
      for (let j = 2; j < wavy.length; j++) expect(Math.abs(keyArrivalSec(after, j + 1) - keyArrivalSec(m, j))).toBeLessThan(0.01 * m.durationSec);
    }
  });

  it('changes the path\'s shape less than a key with default tangents would', () => {
    let fittedSum = 0, plainSum = 0;
    for (const path of ['catmull-rom', 'natural'] as const) {
      const o = objectWith(path, wavy);
      for (const [segment, u] of [[0, 0.5], [1, 0.3], [2, 0.5], [3, 0.8]] as const) {
        const { keyframes, key } = insertOnPath(o, prepareMotion(o), segment, u);
        const fitted = shapeChange(o, { ...o, keyframes });
        const naive = keyframes.map((kf, i) => (i >= key - 1 && i <= key + 1 ? { ...kf, tangent: i === key ? 1 : wavy[i < key ? i : i - 1]!.tangent } : kf));
        const plain = shapeChange(o, { ...o, keyframes: naive });
        // The fit judges shape by the segments it changes, this by the whole path: never
        // noticeably worse, and better on the whole.
        expect(fitted).toBeLessThanOrEqual(plain + 0.05);
        fittedSum += fitted;
        plainSum += plain;
      }
    }
    expect(fittedSum).toBeLessThan(0.85 * plainSum);
  });

  it('on a straight path nothing moves at all', () => {
    const o = objectWith('catmull-rom', [k(0, 0, 0, 1), k(10, 0, 0, 3)]);
    const { keyframes } = insertOnPath(o, prepareMotion(o), 0, 0.25);
    expect(keyframes[1]!.position).toEqual([2.5, 0, 0]);
    expect(largestGap(o, { ...o, keyframes })).toBeLessThan(1e-3);
  });

  it('takes the orientation the object had there, for euler and quaternion rotation', () => {
    for (const rotation of ['euler', 'quaternion'] as const) {
      const o = objectWith('catmull-rom', [k(0, 0, 0, 2, [0, 0, 0]), k(10, 0, 0, 2, [0, 90, 0]), k(20, 5, 0, 2, [0, 90, 45])], rotation);
      const m = prepareMotion(o);
      const { keyframes } = insertOnPath(o, m, 0, 0.5);
      const after = prepareMotion({ ...o, keyframes });
      const q0 = new Float64Array(7), q1 = new Float64Array(7);
      evaluatePose(m, keyArrivalSec(after, 1), q0, 0);
      evaluatePose(after, keyArrivalSec(after, 1), q1, 0);
      const dot = Math.abs(q0[3]! * q1[3]! + q0[4]! * q1[4]! + q0[5]! * q1[5]! + q0[6]! * q1[6]!);
      expect(dot).toBeGreaterThan(0.9999);
    }
  });

  it('never gives a value outside the fields\' ranges or NaN, for any path and point', () => {
    const num = (max: number) => fc.integer({ min: -max * 10, max: max * 10 }).map((v) => v / 10);
    const keyArb = fc.record({
      position: fc.tuple(num(50), num(50), num(50)),
      rotation: fc.tuple(num(360), num(360), num(360)),
      speed: fc.integer({ min: 1, max: 200 }).map((v) => v / 10),
      tangent: fc.integer({ min: 0, max: 30 }).map((v) => v / 10),
      hold: fc.constant(0),
    }) as fc.Arbitrary<Keyframe>;
    fc.assert(fc.property(
      fc.array(keyArb, { minLength: 2, maxLength: 7 }), fc.constantFrom('catmull-rom', 'natural', 'linear') as fc.Arbitrary<PathInterpolation>,
      fc.constantFrom('euler', 'quaternion') as fc.Arbitrary<RotationInterpolation>, fc.nat(), fc.double({ min: 0, max: 1, noNaN: true }),
      (keys, path, rotation, seg, u) => {
        const o = objectWith(path, keys, rotation);
        const segment = seg % (keys.length - 1);
        const { keyframes } = insertOnPath(o, prepareMotion(o), segment, u);
        for (const kf of keyframes) {
          for (const v of [...kf.position, ...kf.rotation, kf.speed, kf.tangent, kf.hold]) expect(Number.isFinite(v)).toBe(true);
          expect(kf.speed).toBeGreaterThanOrEqual(0);
          expect(kf.tangent).toBeGreaterThanOrEqual(0);
          expect(kf.tangent).toBeLessThanOrEqual(10);
        }
        prepareMotion({ ...o, keyframes }); // and it plays
      },
    ), { numRuns: 300 });
  });
});
