import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject, objectArb } from '../../../test-support/arbitraries.ts';
import { prepareMotion } from './prepare.ts';
import { TIMING_STRIDE, distanceAtSec, keyArrivalSec, sampleTiming, speedAtSec } from './query.ts';

const curvy = () => prepareMotion(makeObject([
  key([0, 0, 0], { speed: 2, hold: 0.5 }), key([10, 0, 0], { speed: 8 }), key([10, 0, 10], { speed: 3, hold: 1 }),
  key([10, 0, 10], { speed: 5 }), key([0, 5, 10], { speed: 1 }),
]));

describe('speedAtSec', () => {
  it('is the derivative of distanceAtSec', () => {
    const m = curvy();
    const h = 1e-6;
    for (let t = 0.01; t < m.durationSec; t += 0.137) {
      const numeric = (distanceAtSec(m, t + h) - distanceAtSec(m, t - h)) / (2 * h);
      // Skip the few samples that straddle a corner (arrival, end of hold).
      if (Math.abs(speedAtSec(m, t + h) - speedAtSec(m, t - h)) > 1e-3) continue;
      expect(speedAtSec(m, t)).toBeCloseTo(numeric, 4);
    }
  });

  it('reaches each key with its speed and stands still while holding', () => {
    const m = curvy();
    for (let k = 1; k < m.keyCount; k++) {
      const arrival = keyArrivalSec(m, k);
      if (arrival === keyArrivalSec(m, k - 1) + m.source.keyframes[k - 1]!.hold) continue; // a point segment
      expect(speedAtSec(m, arrival - 1e-9)).toBeCloseTo(m.source.keyframes[k]!.speed, 6);
    }
    expect(speedAtSec(m, 0.25)).toBe(0); // hold at key 0
    const a2 = keyArrivalSec(m, 2);
    expect(speedAtSec(m, a2 + 0.5)).toBe(0); // hold at key 2
    expect(speedAtSec(m, a2 + 1 + 1e-9)).toBeCloseTo(5, 6); // key 3 sits on key 2: leaves with v_3
    expect(speedAtSec(m, 0.5 + 1e-9)).toBeCloseTo(2, 6);
    expect(speedAtSec(m, -1)).toBe(0);
    expect(speedAtSec(m, m.durationSec + 1)).toBe(0);
  });

  it('is 0 for a single key', () => {
    const m = prepareMotion(makeObject([key([1, 2, 3], { hold: 2 })]));
    expect(speedAtSec(m, 1)).toBe(0);
    expect(Array.from(sampleTiming(m, 8))).toEqual([0, 0, 0, 2, 0, 0]);
  });
});

describe('sampleTiming', () => {
  it('follows speedAtSec and distanceAtSec, in time order, from rest to rest', () => {
    const m = curvy();
    const s = sampleTiming(m, 16);
    expect(s.length % TIMING_STRIDE).toBe(0);
    for (let o = 0; o < s.length; o += TIMING_STRIDE) {
      const t = s[o]!, v = s[o + 1]!, d = s[o + 2]!;
      if (o > 0) expect(t).toBeGreaterThanOrEqual(s[o - TIMING_STRIDE]!);
      expect(d).toBeCloseTo(distanceAtSec(m, t), 9);
      const next = o + TIMING_STRIDE < s.length ? s[o + TIMING_STRIDE]! : Infinity;
      const prev = o > 0 ? s[o - TIMING_STRIDE]! : -Infinity;
      // Away from corners (two samples at one time) the sampled speed is the speed there.
      if (next > t && prev < t) expect(v).toBeCloseTo(speedAtSec(m, t), 9);
    }
    expect(s[s.length - 3]).toBeCloseTo(m.durationSec, 12);
    expect(s[s.length - 2]).toBe(0);
    expect(s[s.length - 1]).toBeCloseTo(m.pathLength, 9);
  });

  it('never gives a non-finite number', () => {
    fc.assert(fc.property(objectArb(1, 6), (object) => {
      const s = sampleTiming(prepareMotion(object), 4);
      return s.length >= TIMING_STRIDE && s.every(Number.isFinite);
    }), { numRuns: 200 });
  });
});
