import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, keyframeArb, makeObject } from '../../../test-support/arbitraries.ts';
import type { Keyframe, SceneObject } from '../model/types.ts';
import { validateSceneJson } from '../model/validate.ts';
import { pinnedTiming, segmentLengths } from '../model/pin-check.ts';
import { playabilityProblem } from '../model/playable.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { keyArrivalSec, keyDepartureSec, keySpeed, keySpeedFrom } from '../motion/query.ts';
import { PIN_TOLERANCE_SEC, solvePins } from './pins.ts';

const line = (xs: number[], extra: Partial<Keyframe>[] = []): SceneObject =>
  makeObject(xs.map((x, i) => key([x, 0, 0], extra[i] ?? {})), 'linear');

const fileErrors = (objects: SceneObject[]) => {
  const r = validateSceneJson({
    format: 'inbetween.scene', version: 2,
    objects: objects.map((o, i) => ({ id: `o${i}`, type: 'cube', interpolation: o.interpolation, keyframes: o.keyframes })),
  });
  return r.ok ? [] : r.errors.map(String);
};

/** Random objects (any path) whose pins are the typed arrival times stretched or squeezed per pin. */
const pinnedObjectArb = fc.record({
  keys: fc.array(keyframeArb, { minLength: 2, maxLength: 9 }),
  path: fc.constantFrom('linear', 'catmull-rom', 'natural' as const),
  pins: fc.array(fc.option(fc.double({ min: 0.6, max: 1.8, noNaN: true }), { nil: undefined, freq: 2 }), { minLength: 9, maxLength: 9 }),
}).map(({ keys, path, pins }) => {
  const plain = makeObject(keys, path);
  const m = prepareMotion(plain);
  let previous = 0, previousTyped = 0;
  const pinned = keys.map((k, i) => {
    const r = pins[i];
    if (i === 0 || r === undefined) return k;
    // Keep the typed spacing between pins, scaled by r: mostly reachable, sometimes not.
    const typed = keyArrivalSec(m, i);
    const time = previous + (typed - previousTyped) * r;
    previous = time;
    previousTyped = typed;
    return { ...k, time };
  });
  return makeObject(pinned, path);
});

describe('pinned keys', () => {
  it('arrive at their time within 1e-9 s on random scenes, or are refused with a located message (fast-check)', () => {
    let met = 0, refused = 0;
    fc.assert(fc.property(pinnedObjectArb, (o) => {
      const timing = pinnedTiming(o);
      if (timing === undefined) return;
      const errors = fileErrors([o]);
      if (timing.problem !== undefined) {
        refused++;
        expect(errors).toEqual([`objects[0].keyframes[${timing.problem.key}].time: ${timing.problem.message}`]);
        expect(timing.problem.message).toMatch(/^cannot be reached (by|as late as) \d+\.\d+ s, the (earliest|latest) possible is \d+\.\d+ s/);
        expect(() => prepareMotion(o)).toThrow(RangeError);
        return;
      }
      met++;
      expect(errors).toEqual([]);
      const m = prepareMotion(o);
      const lengths = segmentLengths(o);
      let runStart = 0;
      for (let k = 0; k < m.keyCount; k++) {
        const pin = o.keyframes[k]!.time;
        if (pin === undefined || k === 0) continue;
        expect(Math.abs(keyArrivalSec(m, k) - pin)).toBeLessThanOrEqual(PIN_TOLERANCE_SEC);
        // The solved speeds, summed independently of prepare, meet the pin too.
        let t = runStart === 0 ? 0 : o.keyframes[runStart]!.time!;
        for (let i = runStart; i < k; i++) t += o.keyframes[i]!.hold + (lengths[i]! > 0 ? (2 * lengths[i]!) / (m.speeds[i]! + m.speeds[i + 1]!) : 0);
        expect(Math.abs(t - pin)).toBeLessThanOrEqual(PIN_TOLERANCE_SEC);
        // One common factor per run: solved / typed is the same for every key of it.
        const first = runStart === 0 ? 0 : runStart + 1;
        const c = m.speeds[k]! / o.keyframes[k]!.speed;
        for (let i = first; i <= k; i++) {
          expect(keySpeedFrom(m, i)).toBe('solved');
          expect(m.speeds[i]!).toBeCloseTo(o.keyframes[i]!.speed * c, 9);
          expect(m.speeds[i]!).toBeLessThanOrEqual(1000);
        }
        runStart = k;
      }
      for (let i = runStart + 1; i < m.keyCount; i++) {
        expect(keySpeedFrom(m, i)).toBe('typed');
        expect(keySpeed(m, i)).toBe(o.keyframes[i]!.speed);
      }
    }), { numRuns: 300 });
    expect(met).toBeGreaterThan(100);
    expect(refused).toBeGreaterThan(0);
  });

  it('counts holds: the run fills the pin’s time minus the holds before it', () => {
    // 20 units at typed speed 1 take 20 s; the pin leaves 12 − 2 (hold at key 1) = 10 s: factor 2.
    const o = line([0, 10, 20], [{}, { hold: 2 }, { time: 12 }]);
    const m = prepareMotion(o);
    for (const v of m.speeds) expect(v).toBeCloseTo(2, 12);
    expect(keyArrivalSec(m, 1)).toBeCloseTo(5, 12);
    expect(keyDepartureSec(m, 1)).toBeCloseTo(7, 12);
    expect(Math.abs(keyArrivalSec(m, 2) - 12)).toBeLessThanOrEqual(1e-9);
    expect([0, 1, 2].map((k) => keySpeedFrom(m, k))).toEqual(['solved', 'solved', 'solved']);
  });

  it('keeps the previous pin’s speed in a later run and solves the rest so both pins hold', () => {
    const o = line([0, 10, 20, 30, 40], [{ speed: 2 }, { speed: 2, time: 5 }, { speed: 3 }, { speed: 1, time: 9 }, { speed: 5 }]);
    const m = prepareMotion(o);
    expect(m.speeds[0]).toBeCloseTo(2, 12);
    expect(m.speeds[1]).toBeCloseTo(2, 12);
    expect(keyArrivalSec(m, 3)).toBeCloseTo(9, 12);
    expect(m.speeds[2]! / m.speeds[3]!).toBeCloseTo(3, 12);
    expect(m.speeds[4]).toBe(5); // after the last pin: typed
    expect(keySpeedFrom(m, 4)).toBe('typed');
  });

  it('refuses a pin that needs a speed above 1000 with the earliest time, located', () => {
    const first = line([0, 10]);
    const o = line([0, 1000, 2000, 3000, 3420], [{}, {}, {}, {}, { time: 3 }]);
    expect(fileErrors([first, o])).toEqual(['objects[1].keyframes[4].time: cannot be reached by 3.00 s, the earliest possible is 3.42 s']);
    expect(playabilityProblem([o], [])).toBe('Key 5 of obj cannot be reached by 3.00 s, the earliest possible is 3.42 s.');
  });

  it('refuses a time before the previous pin, and one later than a run can be stretched', () => {
    const before = line([0, 10, 20], [{}, { time: 5 }, { time: 4 }]);
    expect(fileErrors([before])).toEqual(['objects[0].keyframes[2].time: cannot be reached by 4.00 s, the earliest possible is 5.02 s']);
    // One segment after a pin: the fixed speed 2 at key 1 alone gives the slowest arrival, 5 + 10/2 · 2 = 15 s.
    const late = line([0, 10, 20], [{ speed: 2 }, { speed: 2, time: 5 }, { time: 90 }]);
    expect(fileErrors([late])).toEqual(['objects[0].keyframes[2].time: cannot be reached as late as 90.00 s, the latest possible is 15.00 s']);
    const start = line([0, 10], [{ time: 1 }]);
    expect(fileErrors([start])).toEqual(['objects[0].keyframes[0].time: must be 0 (got 1): the first key is where the motion starts']);
  });

  it('a run with no free speed keeps its time: the pin must already hold', () => {
    // Keys 2 and 3 lie on key 1's point with speed 0: nothing in the run can be solved.
    const still = line([0, 10, 10, 10], [{}, { time: 10 }, { speed: 0, hold: 1 }, { speed: 0, time: 11 }]);
    expect(fileErrors([still])).toEqual([]);
    const wrong = line([0, 10, 10, 10], [{}, { time: 10 }, { speed: 0, hold: 1 }, { speed: 0, time: 12 }]);
    expect(fileErrors([wrong])[0]).toBe('objects[0].keyframes[3].time: cannot be reached as late as 12.00 s, the latest possible is 11.00 s (the keys since the previous pin lie on one point; change a hold instead)');
  });

  it('solves nothing for a file without pins: the typed speeds, all typed', () => {
    const o = line([0, 3, 9], [{ speed: 2 }, { speed: 5 }, { speed: 1 }]);
    const speeds = new Float64Array(3), solved = new Uint8Array(3);
    expect(solvePins(o.keyframes, segmentLengths(o), speeds, solved)).toBeUndefined();
    expect([Array.from(speeds), Array.from(solved)]).toEqual([[2, 5, 1], [0, 0, 0]]);
    expect(pinnedTiming(o)).toBeUndefined();
  });
});
