import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject, objectArb } from '../../../test-support/arbitraries.ts';
import type { ObjectId, SceneObject } from '../model/types.ts';
import { SceneMotion } from '../motion/scene-motion.ts';
import { keyArrivalSec } from '../motion/query.ts';
import { fitToDuration } from './fit-duration.ts';

const scene = (): SceneObject[] => [
  makeObject([key([0, 0, 0], { speed: 2 }), key([10, 0, 0], { speed: 4, hold: 1 }), key([10, 0, 8], { speed: 1 })], 'catmull-rom', 'euler', 'a'),
  makeObject([key([0, 0, 0], { hold: 3 }), key([0, 5, 0], { speed: 3 })], 'linear', 'euler', 'b'),
  makeObject([key([1, 1, 1], { hold: 2 })], 'linear', 'euler', 'still'),
];

const duration = (objects: readonly SceneObject[]) => new SceneMotion(objects).durationSec;

describe('Fit to duration', () => {
  it('scales every speed by one factor so that the animation lasts exactly the seconds asked; holds stay', () => {
    const before = scene();
    for (const target of [4.5, 20, 333.25]) {
      const r = fitToDuration(before, target);
      expect(r.ok).toBe(true);
      if (!r.ok) return;
      expect(Math.abs(duration(r.objects) - target)).toBeLessThanOrEqual(1e-9);
      r.objects.forEach((o, i) => o.keyframes.forEach((k, j) => {
        const old = before[i]!.keyframes[j]!;
        expect(k.hold).toBe(old.hold);
        // One factor, up to the rounding of the written speeds (a few parts in 1e10 here).
        if (i < 2) expect(Math.abs(k.speed / old.speed / r.factor - 1)).toBeLessThan(1e-8);
      }));
      expect(r.objects[2]).toBe(before[2]); // nothing to scale: the same record
    }
  });

  it('writes speeds with the fewest digits that keep the duration: its own length gives back 2, 4, 1 and 3, not 4.000000000000001', () => {
    const before = scene();
    const speeds = (objects: readonly SceneObject[]) => objects.map((o) => o.keyframes.map((k) => k.speed));
    const own = fitToDuration(before, duration(before));
    expect(own.ok && speeds(own.objects)).toEqual(speeds(before));
    // Without holds, twice as long: exactly half the speeds.
    const plain = [makeObject([key([0, 0, 0], { speed: 2 }), key([10, 0, 0], { speed: 4 }), key([10, 3, 0], { speed: 3 })], 'linear', 'euler', 'p')];
    const twice = fitToDuration(plain, 2 * duration(plain));
    expect(twice.ok && speeds(twice.objects)).toEqual([[1, 2, 1.5]]);
    // Any other length: about ten significant digits, which is what 1e-9 s of a few seconds needs.
    const r = fitToDuration(before, 4.5);
    expect(r.ok && speeds(r.objects)).toEqual([[3.93750332, 7.87500665, 1.96875166], [1.968751662, 5.906254985], [1]]);
    expect(r.ok && Math.abs(duration(r.objects) - 4.5)).toBeLessThanOrEqual(1e-9);
  });

  it('counts a closed path\'s way back to key 0, pinned or not', () => {
    const loop = makeObject([key([0, 0, 0], { speed: 2 }), key([10, 0, 0], { speed: 4 }), key([10, 0, 8], { speed: 1 })], 'centripetal', 'euler', 'loop');
    const closed = { ...loop, interpolation: { ...loop.interpolation, closed: true } };
    const pinned = { ...closed, id: 'pinned' as ObjectId, keyframes: closed.keyframes.map((k, i) => (i === 1 ? { ...k, time: 3 } : k)) };
    for (const objects of [[closed], [pinned]]) {
      const r = fitToDuration(objects, 12);
      expect(r.ok).toBe(true);
      if (r.ok) expect(Math.abs(duration(r.objects) - 12)).toBeLessThanOrEqual(1e-9);
    }
  });

  it('on random scenes the rounded speeds still make the scene last the target within 1e-9 s (fast-check)', () => {
    const scenes = fc.array(objectArb(2, 6), { minLength: 1, maxLength: 4 })
      .map((objects) => objects.map((o, i) => ({ ...o, id: `o${i}` as ObjectId, name: `o${i}` })));
    fc.assert(fc.property(scenes, fc.double({ min: 0.2, max: 5, noNaN: true }), (objects, stretch) => {
      const target = duration(objects) * stretch;
      const r = fitToDuration(objects, target);
      if (!r.ok) return;
      expect(Math.abs(duration(r.objects) - target)).toBeLessThanOrEqual(1e-9);
      r.objects.forEach((o, i) => {
        if (o === objects[i]) return;
        o.keyframes.forEach((k, j) => {
          expect(Number(k.speed.toPrecision(15))).toBe(k.speed);
          // What the Speed field shows (four decimals) is the exact factor's.
          expect(Math.abs(k.speed - objects[i]!.keyframes[j]!.speed * r.factor)).toBeLessThanOrEqual(0.5e-4 + 1e-12);
        });
      });
    }), { numRuns: 200 });
  });

  it('scales only the chosen objects, and refuses when one left alone lasts longer than the target', () => {
    const before = scene();
    const r = fitToDuration(before, 30, new Set(['b' as ObjectId]));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.objects[0]).toBe(before[0]);
    expect(Math.abs(new SceneMotion([r.objects[1]!]).durationSec - 30)).toBeLessThanOrEqual(1e-9);
    const a = new SceneMotion([before[0]!]).durationSec;
    const refused = fitToDuration(before, a / 2, new Set(['b' as ObjectId]));
    expect(refused).toEqual({ ok: false, message: `An object that is not scaled lasts ${Number(a.toFixed(3))} s, longer than ${Number((a / 2).toFixed(3))} s.` });
  });

  it('moves pins with the motion, so pinned keys keep their share of the time', () => {
    const o = makeObject([key([0, 0, 0]), key([10, 0, 0], { hold: 1 }), key([20, 0, 0], { time: 8 }), key([20, 0, 5], { speed: 2 })], 'linear', 'euler', 'p');
    const r = fitToDuration([o], 6);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const m = new SceneMotion(r.objects);
    expect(Math.abs(m.durationSec - 6)).toBeLessThanOrEqual(1e-9);
    // Before: 8 s to key 2 of which 1 s is a hold, then the tail; all but the hold shrinks into 6 − 1 s.
    const c = (new SceneMotion([o]).durationSec - 1) / 5;
    expect(r.factor).toBeCloseTo(c, 12);
    expect(r.objects[0]!.keyframes[2]!.time).toBeCloseTo(1 + 7 / c, 12);
    expect(Math.abs(keyArrivalSec(m.motion(0), 2) - r.objects[0]!.keyframes[2]!.time!)).toBeLessThanOrEqual(1e-9);
  });

  it('refuses what no speed can do, with a message', () => {
    const before = scene();
    expect(fitToDuration(before, 2.5)).toEqual({ ok: false, message: 'b holds for 3 s in all: it cannot last 2.5 s. Shorten its holds.' });
    expect(fitToDuration([before[0]!, before[2]!], 1.5)).toEqual({ ok: false, message: 'still holds for 2 s and does not move: it cannot last 1.5 s.' });
    const fast = fitToDuration([before[0]!], 1.01);
    expect(fast.ok).toBe(false);
    expect(!fast.ok && fast.message).toMatch(/^a would need a speed of [\d.]+, above 1000: it lasts at least [\d.]+ s\.$/);
    expect(fitToDuration(before, 0)).toEqual({ ok: false, message: 'The duration must be a number of seconds above 0 and at most 86400 (got 0).' });
    expect(fitToDuration([before[2]!], 5)).toEqual({ ok: false, message: 'Nothing moves, so no speed can make the animation last longer or shorter.' });
  });

  it('an object left alone that lasts the target exactly (up to rounding) is not refused as longer', () => {
    // Two straight 10-unit segments at speed 1: 20 s, whose sum of quadrature lengths is a hair over.
    const fixed = makeObject([key([0, 0, 0]), key([10, 0, 0]), key([10, 0, 10])], 'linear', 'euler', 'fixed');
    const moved = makeObject([key([0, 0, 0], { speed: 2 }), key([0, 10, 0], { speed: 2 })], 'linear', 'euler', 'moved');
    expect(duration([fixed])).not.toBe(20);
    const r = fitToDuration([fixed, moved], 20, new Set(['moved' as ObjectId]));
    expect(r.ok ? 'ok' : r.message).toBe('ok');
  });
});
