// The duration check must give the number playback uses, and its shortcut (a bound from the
// control polygons) must never let an object that is too long through.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { objectArb } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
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
  return b.input(o.interpolation.path, o.keyframes.length);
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
});
