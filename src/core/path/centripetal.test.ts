// Centripetal segments (path/centripetal.ts): each key's `tangent` factor scales its own Hermite
// tangents only, and keys at the same point make a point segment, never a loop or a NaN.
import { describe, expect, it } from 'vitest';
import { centripetalSegment } from './centripetal.ts';
import { CUBIC_STRIDE, cubicPoint } from './hermite.ts';

const POINTS = new Float64Array([0, 0, 0, 10, 0, 0, 10.3, 0.4, 0, 10.2, 5, 1, -3, 6, -2]);
const N = 5;

function segment(points: Float64Array, scales: number[], i: number, closed = false) {
  const cubic = new Float64Array(CUBIC_STRIDE), m = new Float64Array(6);
  centripetalSegment(points, new Float64Array(scales), points.length / 3, closed, i, cubic, 0, m);
  return { cubic, m0: Array.from(m.subarray(0, 3)), m1: Array.from(m.subarray(3, 6)) };
}

const at = (cubic: Float64Array, u: number): number[] => {
  const p = new Float64Array(3);
  cubicPoint(cubic, 0, u, p, 0);
  return Array.from(p);
};

describe('centripetal tangent factors', () => {
  it('key i\'s factor scales the tangent leaving it and key i+1\'s the one arriving, nothing else', () => {
    for (const closed of [false, true]) {
      for (let i = 0; i < (closed ? N : N - 1); i++) {
        const plain = segment(POINTS, [1, 1, 1, 1, 1], i, closed);
        const scales = [0.5, 2, 3, 0.25, 1.5];
        const scaled = segment(POINTS, scales, i, closed);
        const k0 = scales[i]!, k1 = scales[(i + 1) % N]!;
        plain.m0.forEach((v, a) => expect(scaled.m0[a]).toBeCloseTo(v * k0, 12));
        plain.m1.forEach((v, a) => expect(scaled.m1[a]).toBeCloseTo(v * k1, 12));
        // The ends stay on the keys.
        expect(at(scaled.cubic, 0)).toEqual(Array.from(POINTS.subarray(3 * i, 3 * i + 3)));
        at(scaled.cubic, 1).forEach((v, a) => expect(v).toBeCloseTo(POINTS[3 * ((i + 1) % N) + a]!, 12));
      }
    }
  });

  it('factor 0 on both keys makes the segment the straight line between them', () => {
    const s = segment(POINTS, [1, 0, 0, 1, 1], 1);
    expect(s.m0).toEqual([0, 0, 0]);
    expect(s.m1).toEqual([0, 0, 0]);
    for (const u of [0.1, 0.37, 0.8]) {
      const p = at(s.cubic, u);
      // On the line P1 + f (P2 − P1): the cross product with the chord vanishes.
      const d = [p[0]! - 10, p[1]! - 0, p[2]! - 0], chord = [0.3, 0.4, 0];
      expect(Math.hypot(d[1]! * chord[2]! - d[2]! * chord[1]!, d[2]! * chord[0]! - d[0]! * chord[2]!, d[0]! * chord[1]! - d[1]! * chord[0]!)).toBeLessThan(1e-12);
    }
  });
});

describe('centripetal coincident keys', () => {
  const twin = new Float64Array([0, 0, 0, 4, 0, 0, 4, 0, 0, 8, 2, 0, 12, 0, 0]); // keys 1 and 2 at one point

  it('two keys at exactly one point make a point segment: it stays there, with no loop', () => {
    const s = segment(twin, [1, 1, 1, 1, 1], 1);
    for (const u of [0, 0.25, 0.5, 1]) expect(at(s.cubic, u)).toEqual([4, 0, 0]);
  });

  it('the segments beside them are finite and end on their keys (the knot interval under 1e-4 is replaced)', () => {
    for (const i of [0, 2]) {
      const s = segment(twin, [1, 1, 1, 1, 1], i);
      for (const v of [...s.m0, ...s.m1, ...s.cubic]) expect(Number.isFinite(v)).toBe(true);
      expect(at(s.cubic, 0)).toEqual(Array.from(twin.subarray(3 * i, 3 * i + 3)));
      at(s.cubic, 1).forEach((v, a) => expect(v).toBeCloseTo(twin[3 * (i + 1) + a]!, 12));
    }
    // All keys at one point: every segment a point, nothing NaN.
    const one = new Float64Array(12).fill(3);
    for (let i = 0; i < 3; i++) for (const v of segment(one, [1, 1, 1, 1], i).cubic) expect(Number.isFinite(v)).toBe(true);
  });
});
