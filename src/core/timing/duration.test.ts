// The duration check must give the number playback uses, and its shortcut (a bound from the
// control polygons) must never let an object that is too long through.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { objectArb } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { isClosed } from '../path/closed-keys.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { durationBeyondSec, exactDurationSec, TimingBuffers, type TimingInput } from './duration.ts';

function inputOf(o: SceneObject): TimingInput {
  const b = new TimingBuffers();
  b.reserve(o.keyframes.length);
  o.keyframes.forEach((k, i) => {
    b.positions.set(k.position, 3 * i);
    b.tangentScales[i] = k.tangent;
    b.speeds[i] = k.speed;
    b.holds[i] = k.hold;
  });
  return b.input(o.interpolation.path, o.keyframes.length, isClosed(o));
}

describe('object duration', () => {
  it('exactDurationSec is the duration prepareMotion lays out, to the last bit', () => {
    fc.assert(fc.property(objectArb(1, 10), (o) => {
      expect(exactDurationSec(inputOf(o))).toBe(prepareMotion(o).durationSec);
    }), { numRuns: 300 });
  });

  it('durationBeyondSec is the exact duration when over the limit, else a bound at or under the limit', () => {
    fc.assert(fc.property(objectArb(1, 10), fc.double({ min: 0, max: 200, noNaN: true }), (o, limit) => {
      const exact = prepareMotion(o).durationSec;
      const r = durationBeyondSec(inputOf(o), limit);
      if (exact > limit) expect(r).toBe(exact);
      else {
        expect(r).toBeLessThanOrEqual(limit);
        expect(r).toBeGreaterThanOrEqual(exact);
      }
    }), { numRuns: 500 });
  });

  it('the bound covers rounding: holds summed in another order than prepare sums them (a case fast-check found)', () => {
    const o: SceneObject = {
      id: 'obj' as SceneObject['id'], name: 'obj', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [
        { position: [0, 0, 0], rotation: [0, 0, 0], speed: 0.05, tangent: 0, hold: 2.544076139381128e-38 },
        { position: [0, 0, -8.670508851654167e-30], rotation: [0, 0, 0], speed: 0.631623303012388, tangent: 0, hold: 2.4756298561299726e-15 },
      ],
    };
    const exact = prepareMotion(o).durationSec;
    expect(durationBeyondSec(inputOf(o), 2.475629856129998e-15)).toBe(exact);
  });
});
