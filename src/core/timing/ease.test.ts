import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { evaluatePose } from '../motion/evaluate.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { accelerationAtSec, distanceAtSec, keyArrivalSec, parameterAtDistance, speedAtSec, timeAtDistanceOnSegment } from '../motion/query.ts';
import { SEG_CUBIC, SEG_START, SEG_STRIDE } from '../motion/prepared-motion.ts';
import { cubicPoint } from '../path/hermite.ts';
import {
  EASE_LINEAR, EASE_SMOOTH, TIME_TOLERANCE_SEC, easedAcceleration, easedDistance, easedSpeed, timeAtDistance,
} from './ease.ts';

/** ∫₀^τ v by composite Simpson's rule: the numerical integration the closed forms are checked against. */
function integrate(v: (t: number) => number, tau: number, steps = 2000): number {
  const h = tau / steps;
  let sum = v(0) + v(tau);
  for (let k = 1; k < steps; k++) sum += (k % 2 === 1 ? 4 : 2) * v(k * h);
  return (sum * h) / 3;
}

const speedArb = fc.double({ min: 0, max: 1000, noNaN: true });
const lengthArb = fc.double({ min: 1e-3, max: 1e4, noNaN: true });

describe('smooth speed profile', () => {
  it('s(τ) = v0 τ + (v1 − v0) T (x³ − x⁴/2) is the integral of v(τ) = v0 + (v1 − v0) h(τ/T)', () => {
    fc.assert(fc.property(speedArb, speedArb, lengthArb, fc.double({ min: 0, max: 1, noNaN: true }), (v0, v1, L, x) => {
      fc.pre(v0 + v1 > 1e-3);
      const T = (2 * L) / (v0 + v1);
      const tau = x * T;
      const numeric = integrate((t) => easedSpeed(EASE_SMOOTH, t, v0, v1, T), tau);
      expect(Math.abs(easedDistance(EASE_SMOOTH, tau, v0, v1, T) - numeric)).toBeLessThanOrEqual(1e-9 * Math.max(1, L));
    }));
  });

  it('keeps T = 2L/(v0 + v1): the distance at T is the length, for both eases', () => {
    fc.assert(fc.property(speedArb, speedArb, lengthArb, (v0, v1, L) => {
      fc.pre(v0 + v1 > 1e-3);
      const T = (2 * L) / (v0 + v1);
      for (const ease of [EASE_LINEAR, EASE_SMOOTH]) {
        expect(easedDistance(ease, T, v0, v1, T)).toBeCloseTo(L, 6);
        expect(easedSpeed(ease, T, v0, v1, T)).toBeCloseTo(v1, 9);
        expect(easedSpeed(ease, 0, v0, v1, T)).toBe(v0);
      }
    }));
  });

  it('has zero acceleration at both keys, and the acceleration is the derivative of the speed', () => {
    const v0 = 2, v1 = 9, T = 3;
    expect(easedAcceleration(EASE_SMOOTH, 0, v0, v1, T)).toBe(0);
    expect(easedAcceleration(EASE_SMOOTH, T, v0, v1, T)).toBe(0);
    expect(easedAcceleration(EASE_LINEAR, 0, v0, v1, T)).toBeCloseTo(7 / 3, 12);
    const h = 1e-6;
    for (let tau = 0.05; tau < T; tau += 0.2) {
      const numeric = (easedSpeed(EASE_SMOOTH, tau + h, v0, v1, T) - easedSpeed(EASE_SMOOTH, tau - h, v0, v1, T)) / (2 * h);
      expect(easedAcceleration(EASE_SMOOTH, tau, v0, v1, T)).toBeCloseTo(numeric, 6);
    }
    // Peak acceleration is 1.5 × the linear one, at the middle.
    expect(easedAcceleration(EASE_SMOOTH, T / 2, v0, v1, T)).toBeCloseTo(1.5 * (7 / 3), 12);
  });

  it('inverts s → τ within 1e-12 s (safeguarded Newton from the linear root)', () => {
    fc.assert(fc.property(speedArb, speedArb, lengthArb, fc.double({ min: 0, max: 1, noNaN: true }), (v0, v1, L, x) => {
      fc.pre(v0 + v1 > 1e-3);
      const T = (2 * L) / (v0 + v1);
      const tau = x * T;
      const s = easedDistance(EASE_SMOOTH, tau, v0, v1, T);
      const back = timeAtDistance(EASE_SMOOTH, s, v0, v1, T, L);
      // Where the speed is 0 many τ give the same s; elsewhere τ itself must come back.
      const there = easedDistance(EASE_SMOOTH, back, v0, v1, T);
      expect(Math.abs(there - s)).toBeLessThanOrEqual(1e-12 * Math.max(1, L) + 1e-15);
      // 1e-12 s, plus what double precision cannot resolve: an ulp of s divided by the speed there.
      const v = easedSpeed(EASE_SMOOTH, tau, v0, v1, T);
      if (v > 1e-3) expect(Math.abs(back - tau)).toBeLessThanOrEqual(TIME_TOLERANCE_SEC + 8 * Number.EPSILON * (tau + L / v));
    }));
    // Starting from rest, the linear root is far off: the bracket keeps Newton on it.
    const T = 4, L = 10;
    for (let s = 0.001; s < L; s += 0.37) {
      const tau = timeAtDistance(EASE_SMOOTH, s, 0, 5, T, L);
      expect(easedDistance(EASE_SMOOTH, tau, 0, 5, T)).toBeCloseTo(s, 10);
    }
  });
});

describe('ease in playback', () => {
  const keys = [key([0, 0, 0], { speed: 0, ease: 'smooth' }), key([10, 0, 0], { speed: 6 }), key([10, 0, 10], { speed: 2, hold: 0.5 }), key([0, 3, 10], { speed: 4 })];

  it('a smooth segment keeps the linear one’s arrival times; the object default applies to keys without their own', () => {
    const linear = prepareMotion(makeObject(keys.map((k) => ({ ...k, ease: undefined }))));
    const mixed = prepareMotion(makeObject(keys));
    const allSmooth = prepareMotion({ ...makeObject(keys.map((k) => ({ ...k, ease: undefined }))), interpolation: { path: 'catmull-rom', rotation: 'euler', ease: 'smooth' } });
    expect(Array.from(mixed.ease)).toEqual([EASE_SMOOTH, EASE_LINEAR, EASE_LINEAR]);
    expect(Array.from(allSmooth.ease)).toEqual([EASE_SMOOTH, EASE_SMOOTH, EASE_SMOOTH]);
    for (let k = 0; k < keys.length; k++) {
      expect(keyArrivalSec(mixed, k)).toBe(keyArrivalSec(linear, k));
      expect(keyArrivalSec(allSmooth, k)).toBe(keyArrivalSec(linear, k));
    }
  });

  it('evaluate moves by the smooth distance, and the speed graph has no corners at the keys', () => {
    const m = prepareMotion({ ...makeObject(keys.map((k) => ({ ...k, ease: undefined }))), interpolation: { path: 'catmull-rom', rotation: 'euler', ease: 'smooth' } });
    const pose = new Float64Array(7), expected = new Float64Array(3);
    for (let t = 0.01; t < m.durationSec; t += 0.173) {
      evaluatePose(m, t, pose, 0);
      let i = 0;
      while (i + 1 < m.keyCount - 1 && m.seg[(i + 1) * SEG_STRIDE + SEG_START]! <= t) i++;
      const sOnSeg = distanceAtSec(m, t) - Array.from({ length: i }, (_, j) => m.seg[j * SEG_STRIDE + 3]!).reduce((a, b) => a + b, 0);
      const u = parameterAtDistance(m, i, Math.max(0, sOnSeg));
      cubicPoint(m.seg, i * SEG_STRIDE + SEG_CUBIC, u, expected, 0);
      for (let a = 0; a < 3; a++) expect(pose[a]).toBeCloseTo(expected[a]!, 5);
    }
    const arrival = keyArrivalSec(m, 1);
    expect(accelerationAtSec(m, arrival - 1e-9)).toBeCloseTo(0, 6);
    expect(accelerationAtSec(m, arrival + 1e-9)).toBeCloseTo(0, 6);
    expect(speedAtSec(m, arrival - 1e-9)).toBeCloseTo(6, 6);
    // The inverse used by insert-on-path: the time at which half of segment 1 is travelled.
    const L1 = m.seg[SEG_STRIDE + 3]!;
    const tau = timeAtDistanceOnSegment(m, 1, L1 / 2);
    expect(distanceAtSec(m, arrival + tau) - m.seg[3]!).toBeCloseTo(L1 / 2, 9);
  });
});
