import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { eulerXYZDegFromQuat, quatDot, quatFromEulerXYZDeg, quatFromHalfAnglesXYZ, quatLength } from './quat.ts';

/** The textbook formula with Math.sin/Math.cos, as three.js writes it. */
function reference(hx: number, hy: number, hz: number): number[] {
  const [c1, s1, c2, s2, c3, s3] = [Math.cos(hx), Math.sin(hx), Math.cos(hy), Math.sin(hy), Math.cos(hz), Math.sin(hz)];
  return [s1 * c2 * c3 + c1 * s2 * s3, c1 * s2 * c3 - s1 * c2 * s3, c1 * c2 * s3 + s1 * s2 * c3, c1 * c2 * c3 - s1 * s2 * s3];
}

describe('quaternion from Euler XYZ', () => {
  it('matches the textbook formula and stays unit, for angles people type and absurd ones', () => {
    const out = new Float64Array(4);
    const angle = fc.oneof(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -1e12, max: 1e12, noNaN: true }));
    fc.assert(fc.property(angle, angle, angle, (x, y, z) => {
      quatFromHalfAnglesXYZ(out, 0, x, y, z);
      reference(x, y, z).forEach((v, k) => expect(Math.abs(out[k]! - v)).toBeLessThan(1e-14 * Math.max(1, Math.abs(x) + Math.abs(y) + Math.abs(z)) ));
      expect(quatLength(out, 0)).toBeCloseTo(1, 14);
    }), { numRuns: 3000 });
  });

  it('is three.js order XYZ: 90° about x alone', () => {
    const out = new Float64Array(4);
    quatFromEulerXYZDeg(out, 0, 90, 0, 0);
    expect(out[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(out[3]).toBeCloseTo(Math.SQRT1_2, 15);
  });
});

describe('Euler XYZ from a quaternion', () => {
  it('gives angles that make the same rotation again', () => {
    const q = new Float64Array(4), back = new Float64Array(4);
    const angle = fc.double({ min: -720, max: 720, noNaN: true });
    fc.assert(fc.property(angle, angle, angle, (x, y, z) => {
      quatFromEulerXYZDeg(q, 0, x, y, z);
      const [ax, ay, az] = eulerXYZDegFromQuat(q, 0);
      expect(ay).toBeGreaterThanOrEqual(-90);
      expect(ay).toBeLessThanOrEqual(90);
      quatFromEulerXYZDeg(back, 0, ax, ay, az);
      // q and −q are one rotation.
      expect(Math.abs(quatDot(q, 0, back, 0))).toBeCloseTo(1, 6);
    }), { numRuns: 2000 });
  });
});
