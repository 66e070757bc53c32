import { describe, expect, it } from 'vitest';
import { defaultKeyframe } from '../model/factory.ts';
import type { Keyframe } from '../model/types.ts';
import { retimeKeys, roundPin, scaleKeyTimes } from './retime.ts';

const keys: Keyframe[] = [0, 10, 20, 30].map((x) => defaultKeyframe([x, 0, 0]));
const arrivals = [0, 10, 20, 30];

describe('retimeKeys', () => {
  it('pins the key to the time, stored to the microsecond, and leaves the others', () => {
    const out = retimeKeys(keys, arrivals, 1, 12.0000004, false);
    expect(Array.isArray(out) && out.map((k) => k.time)).toEqual([undefined, 12, undefined, undefined]);
    expect(keys[1]!.time).toBeUndefined(); // the input is not changed
  });

  it('with `later`, pins every later key moved by the same amount', () => {
    const out = retimeKeys(keys, arrivals, 1, 8, true);
    expect(Array.isArray(out) && out.map((k) => k.time)).toEqual([undefined, 8, 18, 28]);
  });

  it('refuses key 1, a time before 0 and a time that is not a number, saying why', () => {
    expect(retimeKeys(keys, arrivals, 0, 3, false)).toBe('Key 1 is where the motion starts (0 s): it cannot be moved in time');
    expect(retimeKeys(keys, arrivals, 2, -1, false)).toBe('Key 3 cannot arrive before 0 s');
    expect(retimeKeys(keys, arrivals, 2, Number.NaN, false)).toBe('Key 3: the time must be a number (got NaN)');
  });
});

describe('scaleKeyTimes', () => {
  it('scales around the anchor, pins the anchor key where it is and never pins key 0', () => {
    const out = scaleKeyTimes(keys, arrivals, [0, 1, 3], 10, 0.5);
    expect(out.map((k) => k.time)).toEqual([undefined, 10, undefined, 20]);
  });

  it('rounds pins to the microsecond', () => {
    expect(roundPin(2.4000000000000004)).toBe(2.4);
    expect(scaleKeyTimes(keys, arrivals, [1, 2], 10, 1 / 3)[2]!.time).toBe(13.333333);
  });
});
