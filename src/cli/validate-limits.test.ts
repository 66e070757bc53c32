import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import { limitViolations } from '../core/motion/limits.ts';
import { prepareMotion } from '../core/motion/prepare.ts';
import { accelerationAtSec, keyArrivalSec, speedAtSec } from '../core/motion/query.ts';
import { runValidate, type ValidateIo } from './validate.ts';

const fixture = (name: string) => fileURLToPath(new URL(`fixtures/${name}`, import.meta.url));

async function run(args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const io: ValidateIo = { readFile: (path) => readFileSync(fixture(path)), stdout: (l) => out.push(l), stderr: (l) => err.push(l) };
  return { code: await runValidate(args, io), out, err };
}

describe('inbetween validate --max-speed --max-accel --max-lateral-accel', () => {
  it('lists every violation with object, segment, time and value, and exits 1', async () => {
    // pinned.inbetween.json: runner at speed 2 (solved) on segments 0–1, then 2 → 3 on segment 2; plain at 2.
    const r = await run(['pinned.inbetween.json', '--max-speed', '2.5', '--max-accel', '0.3']);
    expect(r.code).toBe(1);
    expect(r.out).toEqual(['pinned.inbetween.json: valid (2 objects, 6 keyframes, fps 25)']);
    expect(r.err).toEqual([
      'objects[0] (id "runner"), segment 2 (keys 2 to 3), at 14.400 s: speed 3 units/s is above --max-speed 2.5',
      // Segment 2 leaves key 2, which takes the object's ease (smooth): 1.5 · (3 − 2) / 2.4 s, at its middle.
      'objects[0] (id "runner"), segment 2 (keys 2 to 3), at 13.200 s: acceleration 0.625 units/s² is above --max-accel 0.3',
      'pinned.inbetween.json: 2 violations of the limits',
    ]);
    const ok = await run(['pinned.inbetween.json', '--max-speed=3', '--max-accel', '0.7', '--max-lateral-accel', '1']);
    expect([ok.code, ok.err, ok.out[1]]).toEqual([0, [], 'pinned.inbetween.json: within the limits']);
  });

  it('finds lateral acceleration v²κ on a curve: a circle-like path at speed v has about v²/r', () => {
    // Catmull-rom through 37 points on a circle of radius 10, at constant speed 5: v²/r = 2.5.
    const pts = Array.from({ length: 37 }, (_, i) => {
      const a = (i / 36) * 2 * Math.PI;
      return key([10 * Math.cos(a), 0, 10 * Math.sin(a)], { speed: 5 });
    });
    const m = prepareMotion(makeObject(pts));
    const found = limitViolations(m, { maxLateralAccel: 2 });
    expect(found.length).toBeGreaterThan(30);
    for (const v of found.slice(2, -2)) {
      expect(v.kind).toBe('lateral-accel');
      expect(v.value).toBeGreaterThan(2.4);
      expect(v.value).toBeLessThan(2.6);
      expect(v.timeSec).toBeGreaterThanOrEqual(keyArrivalSec(m, v.segment));
      expect(v.timeSec).toBeLessThanOrEqual(keyArrivalSec(m, v.segment + 1));
    }
    // Above 2.6 only the open ends, where catmull-rom's end tangents bend the path more tightly.
    expect(limitViolations(m, { maxLateralAccel: 2.6 }).every((v) => v.segment < 2 || v.segment > 33)).toBe(true);
    // A straight line has none, whatever the speed.
    expect(limitViolations(prepareMotion(makeObject([key([0, 0, 0], { speed: 900 }), key([100, 0, 0])], 'linear')), { maxLateralAccel: 1e-9 })).toEqual([]);
  });

  it('reports the peak of a smooth segment’s acceleration (1.5 × linear, at the middle) and the speed at its key', () => {
    const o = makeObject([key([0, 0, 0], { speed: 0, ease: 'smooth' }), key([10, 0, 0], { speed: 4 })], 'linear');
    const m = prepareMotion(o);
    const T = keyArrivalSec(m, 1); // 2·10/4 = 5 s
    const [speed, accel] = limitViolations(m, { maxSpeed: 3, maxAccel: 1 });
    expect(speed).toMatchObject({ kind: 'speed', segment: 0, value: 4, timeSec: T });
    expect(accel!.kind).toBe('accel');
    expect(accel!.timeSec).toBeCloseTo(T / 2, 12);
    expect(accel!.value).toBeCloseTo(1.5 * 4 / T, 12);
    expect(accelerationAtSec(m, T / 2)).toBeCloseTo(accel!.value, 12);
    expect(speedAtSec(m, T / 2)).toBeCloseTo(2, 12);
  });

  it('refuses a limit that is not a positive number, with today’s form of message', async () => {
    const r = await run(['pinned.inbetween.json', '--max-speed', 'fast']);
    expect(r.code).toBe(1);
    expect(r.err[0]).toBe('inbetween validate: --max-speed: must be a number greater than 0, as a plain decimal like 12.5 (got "fast")');
    expect((await run(['pinned.inbetween.json', '--max-accel'])).err[0]).toBe('inbetween validate: --max-accel: must be a number greater than 0, as a plain decimal like 12.5 (got nothing)');
    expect((await run(['pinned.inbetween.json', '--max-lateral-accel', '0'])).code).toBe(1);
  });
});
