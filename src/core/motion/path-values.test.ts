import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { SEG_START, SEG_STRIDE } from './prepared-motion.ts';
import { prepareMotion } from './prepare.ts';
import { samplePathValues, valueRange } from './path-values.ts';
import { accelerationAtSec, distanceAtSec, speedAtSec } from './query.ts';

describe('samplePathValues (colour paths by speed / acceleration)', () => {
  const o = makeObject([
    key([0, 0, 0], { speed: 0, ease: 'smooth' }), key([10, 0, 0], { speed: 6, hold: 1 }), key([10, 0, 10], { speed: 2 }), key([0, 4, 10], { speed: 5 }),
  ], 'linear'); // straight segments: the point at u lies u · L along the segment, exactly
  const m = prepareMotion(o);
  const per = 16;

  it('gives at each drawn point the speed and acceleration the engine has when the object is there', () => {
    const n = m.keyCount - 1;
    const speeds = new Float64Array(n * per + 1), accels = new Float64Array(n * per + 1);
    expect(samplePathValues(m, per, 'speed', speeds, 0)).toBe(n * per + 1);
    samplePathValues(m, per, 'acceleration', accels, 0);
    let before = 0;
    for (let i = 0; i < n; i++) {
      const start = m.seg[i * SEG_STRIDE + SEG_START]!, L = m.seg[i * SEG_STRIDE + 3]!;
      for (let k = 1; k < per; k++) {
        const j = i * per + k;
        // The time at which the object has travelled (k / per) · L along this segment, by bisection.
        const target = before + (k / per) * L;
        let lo = start, hi = start + m.seg[i * SEG_STRIDE + 1]!;
        for (let r = 0; r < 80; r++) { const mid = (lo + hi) / 2; if (distanceAtSec(m, mid) < target) lo = mid; else hi = mid; }
        expect(speeds[j]).toBeCloseTo(speedAtSec(m, lo), 6);
        expect(accels[j]).toBeCloseTo(Math.abs(accelerationAtSec(m, lo)), 6);
      }
      before += L;
    }
    expect(speeds[0]).toBe(0);
    expect(speeds[n * per]).toBe(5);
    expect(accels[0]).toBe(0); // smooth: no acceleration at the key
    expect(valueRange(speeds, 0, speeds.length)).toEqual({ min: 0, max: 6 });
  });
});
