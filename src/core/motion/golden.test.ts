// Golden tests: the engine against the independent slow reference (test-support/reference-motion.ts:
// dense Gaussian elimination, Hermite basis, adaptive Simpson, bisection, rotation matrices).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { makeObject, key, objectArb } from '../../../test-support/arbitraries.ts';
import { refPose, refTimeline, type RefObject } from '../../../test-support/reference-motion.ts';
import type { SceneObject } from '../model/types.ts';
import { evaluatePose, prepareMotion } from './index.ts';

const toRef = (o: SceneObject): RefObject => ({
  path: o.interpolation.path,
  rotation: o.interpolation.rotation,
  closed: o.interpolation.closed === true,
  keys: o.keyframes.map((k) => ({
    position: [...k.position] as [number, number, number], rotation: [...k.rotation] as [number, number, number],
    speed: k.speed, tangent: k.tangent, hold: k.hold,
  })),
});

function compare(object: SceneObject, samples: number): void {
  const m = prepareMotion(object);
  const ref = toRef(object);
  const tl = refTimeline(ref);
  // Relative: the reference's adaptive Simpson is good to about 1e-10 of a length, and slow keys
  // (speed 0.05) stretch a length error twentyfold into the duration.
  expect(Math.abs(m.pathLength - tl.pathLength)).toBeLessThanOrEqual(1e-9 * tl.pathLength + 1e-9);
  expect(Math.abs(m.durationSec - tl.duration)).toBeLessThanOrEqual(1e-8 * tl.duration + 1e-9);
  const out = new Float64Array(7);
  for (let k = 0; k <= samples; k++) {
    const t = (tl.duration * k) / samples;
    evaluatePose(m, t, out, 0);
    const p = refPose(ref, t, tl);
    const err = Math.hypot(out[0]! - p.position[0], out[1]! - p.position[1], out[2]! - p.position[2]);
    expect(err, `position at t=${t}`).toBeLessThanOrEqual(1e-6 * tl.pathLength + 1e-9); // 1e-9 units: below TINY_LENGTH, see inverse-table.ts
    // On a microscopic segment (≪ 1e-6 units) a 1000° turn happens in nanoseconds; its phase is noise.
    if (tl.lengths.some((l) => l > 0 && l < 1e-6)) continue;
    const dot = Math.abs(out[3]! * p.quaternion[0] + out[4]! * p.quaternion[1] + out[5]! * p.quaternion[2] + out[6]! * p.quaternion[3]);
    expect(dot, `orientation at t=${t}`).toBeGreaterThan(1 - 1e-9);
  }
}

describe('engine against the independent reference', () => {
  it('random objects of every path and rotation kind', () => {
    fc.assert(fc.property(objectArb(2, 6), (object) => compare(object, 12)), { numRuns: 60 });
  });

  it('a thesis-like path: accelerating, braking, holding', () => {
    compare(makeObject([
      key([0, 0, 0], { speed: 1 }),
      key([10, 2, 5], { speed: 8, rotation: [0, 90, 0], hold: 1 }),
      key([20, 0, -5], { speed: 2, rotation: [45, 180, 30] }),
      key([5, 4, -12], { speed: 0, rotation: [0, 720, 0], tangent: 2 }),
    ], 'natural', 'euler'), 200);
  });

  it('euler 0 → 720 turns twice; quaternion takes the shorter arc', () => {
    const euler = prepareMotion(makeObject([key([0, 0, 0]), key([10, 0, 0], { rotation: [0, 720, 0] })]));
    const out = new Float64Array(7);
    evaluatePose(euler, euler.durationSec / 4, out, 0); // 180° about y
    expect(Math.abs(out[4]!)).toBeCloseTo(1, 9);
    const quat = prepareMotion(makeObject([key([0, 0, 0]), key([10, 0, 0], { rotation: [0, 270, 0] })], 'linear', 'quaternion'));
    evaluatePose(quat, quat.durationSec / 2, out, 0); // shorter arc: −45° about y
    expect(out[4]! * Math.sign(out[6]!)).toBeCloseTo(-Math.sin(Math.PI / 8), 9);
  });

  it('constant speed on a straight line: exact distance over time', () => {
    const m = prepareMotion(makeObject([key([0, 0, 0], { speed: 2 }), key([10, 0, 0], { speed: 2, hold: 3 })], 'linear'));
    const out = new Float64Array(7);
    expect(m.durationSec).toBe(8);
    evaluatePose(m, 2.5, out, 0);
    expect(out[0]).toBeCloseTo(5, 12);
    evaluatePose(m, 100, out, 0);
    expect(out[0]).toBe(10);
  });
});
