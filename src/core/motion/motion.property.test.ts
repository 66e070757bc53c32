// Properties of the motion engine over random objects (DESIGN.md: property tests for the math).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { makeObject, key, objectArb } from '../../../test-support/arbitraries.ts';
import { distanceAtSec, evaluatePose, keyArrivalSec, parameterAtDistance, prepareMotion } from './index.ts';
import { SEG_CUBIC, SEG_DURATION, SEG_LENGTH, SEG_START, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';

const pose = new Float64Array(7);
function at(m: PreparedMotion, t: number): number[] {
  evaluatePose(m, t, pose, 0);
  return Array.from(pose);
}

/** Q′(u) or Q″(u) of segment i from the prepared cubic. */
function derivative(m: PreparedMotion, i: number, u: number, order: 1 | 2): number[] {
  const c = i * SEG_STRIDE + SEG_CUBIC;
  return [0, 1, 2].map((a) => {
    const [A, B, C] = [m.seg[c + 4 * a]!, m.seg[c + 4 * a + 1]!, m.seg[c + 4 * a + 2]!];
    return order === 1 ? 3 * A * u * u + 2 * B * u + C : 6 * A * u + 2 * B;
  });
}

const close = (a: number[], b: number[], tol: number) => a.every((v, k) => Math.abs(v - b[k]!) <= tol);

describe('motion properties', () => {
  it('passes through every key at the moment it arrives there', () => {
    fc.assert(fc.property(objectArb(1, 8), (object) => {
      const m = prepareMotion(object);
      object.keyframes.forEach((k, i) => {
        const p = at(m, keyArrivalSec(m, i));
        expect(close(p.slice(0, 3), [...k.position], 1e-9 * (1 + m.pathLength))).toBe(true);
      });
    }), { numRuns: 300 });
  });

  it('is C1 at inner keys, and C2 for natural splines', () => {
    fc.assert(fc.property(objectArb(3, 10), (object) => {
      const m = prepareMotion(object);
      const scale = 1 + m.pathLength;
      const keys = m.keys; // a closed path's end in key 0 again
      const point = (j: number) => keys[j]!.position.every((v, a) => v === keys[j + 1]!.position[a]);
      for (let i = 0; i + 2 < m.keyCount; i++) {
        if (point(i) || point(i + 1) || object.interpolation.path === 'linear') continue;
        if (object.interpolation.path === 'centripetal') {
          // Each segment has its own knot interval, so the u-derivatives differ in length: G1, not C1.
          const a = derivative(m, i, 1, 1), b = derivative(m, i + 1, 0, 1);
          const la = Math.hypot(...a), lb = Math.hypot(...b);
          if (la > 1e-6 * scale && lb > 1e-6 * scale) expect(close(a.map((v) => v / la), b.map((v) => v / lb), 1e-7)).toBe(true);
          continue;
        }
        expect(close(derivative(m, i, 1, 1), derivative(m, i + 1, 0, 1), 1e-9 * scale)).toBe(true);
        const equalScales = keys[i + 1]!.tangent === 1 && keys[i]!.tangent === 1 && keys[i + 2]!.tangent === 1;
        if (object.interpolation.path === 'natural' && equalScales) {
          expect(close(derivative(m, i, 1, 2), derivative(m, i + 1, 0, 2), 1e-7 * scale)).toBe(true);
        }
      }
    }), { numRuns: 300 });
  });

  it('distance along the path never decreases with time, and the curve parameter never runs backwards', () => {
    fc.assert(fc.property(objectArb(2, 8), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 2, maxLength: 30 }), (object, fractions) => {
      const m = prepareMotion(object);
      const times = fractions.map((f) => f * m.durationSec).sort((a, b) => a - b);
      let last = -Infinity;
      for (const t of times) {
        const d = distanceAtSec(m, t);
        // Rounding of s(τ) = v0 τ + a τ²/2 may wobble by an ulp; anything larger is a real step back.
        expect(d).toBeGreaterThanOrEqual(last - 1e-12 * (1 + m.pathLength));
        last = d;
      }
      for (let i = 0; i < m.keyCount - 1; i++) {
        const length = m.seg[i * SEG_STRIDE + SEG_LENGTH]!;
        let prevU = -1;
        for (let k = 0; k <= 64; k++) {
          const u = parameterAtDistance(m, i, (length * k) / 64);
          expect(u).toBeGreaterThanOrEqual(prevU);
          prevU = u;
        }
      }
    }), { numRuns: 200 });
  });

  it('passes each key with the speed set on it', () => {
    fc.assert(fc.property(objectArb(2, 6), (object) => {
      const m = prepareMotion(object);
      for (let i = 0; i < m.keyCount - 1; i++) {
        const so = i * SEG_STRIDE;
        const start = m.seg[so + SEG_START]!, duration = m.seg[so + SEG_DURATION]!;
        if (duration < 1e-2) continue;
        const h = duration * 1e-6;
        // One-sided differences inside the segment, at its start and end.
        const v0 = (distanceAtSec(m, start + 2 * h) - distanceAtSec(m, start + h)) / h;
        const v1 = (distanceAtSec(m, start + duration - h) - distanceAtSec(m, start + duration - 2 * h)) / h;
        expect(Math.abs(v0 - m.keys[i]!.speed)).toBeLessThan(1e-3);
        expect(Math.abs(v1 - m.keys[i + 1]!.speed)).toBeLessThan(1e-3);
      }
    }), { numRuns: 200 });
  });

  it('keeps quaternions unit and every number finite, at any time', () => {
    fc.assert(fc.property(objectArb(1, 8), fc.double({ min: -10, max: 1000, noNaN: true }), (object, t) => {
      const m = prepareMotion(object);
      const p = at(m, t);
      expect(p.every(Number.isFinite)).toBe(true);
      expect(Math.hypot(p[3]!, p[4]!, p[5]!, p[6]!)).toBeCloseTo(1, 12);
    }), { numRuns: 500 });
  });
});

describe('degenerate input stays finite', () => {
  const finiteEverywhere = (m: PreparedMotion) => {
    for (let k = -2; k <= 102; k++) {
      const p = at(m, (m.durationSec * k) / 100);
      expect(p.every(Number.isFinite), `t index ${k}`).toBe(true);
    }
  };

  it('coincident keys make a point segment of length 0 and no loop', () => {
    const m = prepareMotion(makeObject([key([0, 0, 0]), key([5, 0, 0]), key([5, 0, 0]), key([5, 5, 0])]));
    expect(m.seg[1 * SEG_STRIDE + SEG_LENGTH]).toBe(0);
    expect(m.seg[1 * SEG_STRIDE + SEG_DURATION]).toBe(0);
    finiteEverywhere(m);
    // All keys at one spot: nothing moves, nothing divides by zero.
    const still = prepareMotion(makeObject([key([1, 2, 3]), key([1, 2, 3]), key([1, 2, 3])], 'natural'));
    expect(still.durationSec).toBe(0);
    expect(at(still, 0.5).slice(0, 3)).toEqual([1, 2, 3]);
  });

  it('zero tangents, speed 0 at one end, one key, NaN time', () => {
    const zero = prepareMotion(makeObject([key([0, 0, 0], { tangent: 0 }), key([4, 1, 0], { tangent: 0 }), key([8, 0, 3], { tangent: 0 })]));
    finiteEverywhere(zero);
    const stop = prepareMotion(makeObject([key([0, 0, 0], { speed: 2 }), key([10, 0, 0], { speed: 0 })]));
    expect(stop.durationSec).toBeCloseTo(10, 12); // 2 L / (2 + 0)
    finiteEverywhere(stop);
    const start = prepareMotion(makeObject([key([0, 0, 0], { speed: 0 }), key([10, 0, 0], { speed: 2 })]));
    expect(at(start, 1e-3)[0]).toBeCloseTo(0, 5); // starts at rest
    const single = prepareMotion(makeObject([key([3, 4, 5], { rotation: [90, 0, 0] })]));
    expect(at(single, 10).slice(0, 3)).toEqual([3, 4, 5]);
    expect(at(single, Number.NaN).every(Number.isFinite)).toBe(true);
  });

  it('speed 0 on both ends of a real segment is refused, not turned into Infinity', () => {
    expect(() => prepareMotion(makeObject([key([0, 0, 0], { speed: 0 }), key([1, 0, 0], { speed: 0 })]))).toThrow(/never end/);
  });

  it('10,000 keys', () => {
    const keys = Array.from({ length: 10_000 }, (_, i) => key([Math.cos(i) * 20, (i % 7) - 3, Math.sin(i * 0.7) * 20], { speed: 1 + (i % 5) }));
    for (const path of ['catmull-rom', 'natural'] as const) {
      const m = prepareMotion(makeObject(keys, path));
      expect(Number.isFinite(m.durationSec) && m.durationSec > 0).toBe(true);
      finiteEverywhere(m);
    }
  });
});
