import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import type { PathInterpolation, SceneObject } from '../model/types.ts';
import { evaluatePose, keyArrivalSec, keyTangent, prepareMotion } from './index.ts';
import { SEG_CUBIC, SEG_STRIDE } from './prepared-motion.ts';
import { speedAtSec } from './query.ts';

const loop = (path: PathInterpolation, hold = 0): SceneObject => ({
  ...makeObject([key([0, 0, 0], { speed: 2, hold }), key([6, 0, 1], { speed: 3 }), key([7, 4, -1]), key([1, 5, 2], { speed: 4 }), key([-3, 2, 0])], path),
  interpolation: { path, rotation: 'euler', closed: true },
});

const pos = (m: ReturnType<typeof prepareMotion>, t: number) => {
  const out = new Float64Array(7);
  evaluatePose(m, t, out, 0);
  return [out[0]!, out[1]!, out[2]!];
};
const dist = (a: number[], b: number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
/** Unit direction of travel at t, by a central difference of positions. */
const heading = (m: ReturnType<typeof prepareMotion>, t: number, h = 1e-5) => {
  const a = pos(m, t - h), b = pos(m, t + h);
  const d = dist(a, b);
  return [(b[0]! - a[0]!) / d, (b[1]! - a[1]!) / d, (b[2]! - a[2]!) / d];
};

describe('closed paths (issue 12 §0)', () => {
  for (const path of ['linear', 'catmull-rom', 'natural', 'centripetal'] as const) {
    it(`${path}: runs on from the last key back to the first, and the seam has no jump in position or speed`, () => {
      const m = prepareMotion(loop(path));
      expect(m.keyCount).toBe(6);
      expect(keyArrivalSec(m, 5)).toBeCloseTo(m.durationSec, 12);
      expect(pos(m, m.durationSec)).toEqual([0, 0, 0]);
      const eps = 1e-7;
      // Looping plays D − ε, then 0 + ε: positions a speed · 2ε apart, speeds equal.
      expect(dist(pos(m, m.durationSec - eps), pos(m, eps))).toBeLessThan(2 * eps * 2 + 1e-12);
      expect(speedAtSec(m, m.durationSec - eps)).toBeCloseTo(speedAtSec(m, eps), 5);
      expect(speedAtSec(m, eps)).toBeCloseTo(2, 5);
    });
  }

  for (const path of ['catmull-rom', 'natural', 'centripetal'] as const) {
    it(`${path}: the heading is continuous across the seam (periodic tangents)`, () => {
      const m = prepareMotion(loop(path));
      const a = heading(m, m.durationSec - 1e-3), b = heading(m, 1e-3);
      expect(dist(a, b)).toBeLessThan(5e-3);
    });
  }

  it('catmull-rom wraps: m_0 = (P_1 − P_{n−1}) / 2', () => {
    const m = prepareMotion(loop('catmull-rom'));
    const t = new Float64Array(3);
    keyTangent(m, 0, t);
    expect([...t]).toEqual([(6 - -3) / 2, (0 - 2) / 2, (1 - 0) / 2]);
  });

  it('natural solves the cyclic system m_{i−1} + 4 m_i + m_{i+1} = 3 (P_{i+1} − P_{i−1}) at every key', () => {
    const o = loop('natural');
    const m = prepareMotion(o);
    const n = o.keyframes.length;
    const T = (i: number) => {
      const t = new Float64Array(3);
      keyTangent(m, ((i % n) + n) % n, t);
      return t;
    };
    for (let i = 0; i < n; i++) {
      for (let a = 0; a < 3; a++) {
        const lhs = T(i - 1)[a]! + 4 * T(i)[a]! + T(i + 1)[a]!;
        const rhs = 3 * (o.keyframes[(i + 1) % n]!.position[a]! - o.keyframes[(i - 1 + n) % n]!.position[a]!);
        expect(lhs).toBeCloseTo(rhs, 10);
      }
    }
    // C2 at the seam too: the second derivative of the closing segment at u = 1 equals the first segment's at u = 0.
    const c0 = SEG_CUBIC, cl = (n - 1) * SEG_STRIDE + SEG_CUBIC;
    for (let a = 0; a < 3; a++) {
      const endSecond = 6 * m.seg[cl + 4 * a]! + 2 * m.seg[cl + 4 * a + 1]!;
      const startSecond = 2 * m.seg[c0 + 4 * a + 1]!;
      expect(endSecond).toBeCloseTo(startSecond, 9);
    }
  });

  it('a hold at key 0 is played once, at the start; open paths are unchanged', () => {
    const m = prepareMotion(loop('catmull-rom', 1.5));
    expect(pos(m, 1)).toEqual([0, 0, 0]);
    expect(m.keys[5]!.hold).toBe(0);
    const open = makeObject(loop('catmull-rom').keyframes, 'catmull-rom');
    expect(prepareMotion(open).keyCount).toBe(5);
    expect(prepareMotion(open).durationSec).toBeLessThan(prepareMotion(loop('catmull-rom')).durationSec);
  });
});
