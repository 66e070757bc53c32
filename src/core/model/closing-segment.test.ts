// A closed path runs on from the last key back to key 0 (issue 12 §0): that segment must end and
// count towards the 24 h limit like any other, in the file loader and in the editor's edit check,
// or a file that validates would not play (prepare throws RangeError for a segment that never ends).
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { playabilityProblem } from './playable.ts';
import { neverEndingSegment, standstillProblem } from './standstill.ts';
import type { Keyframe, SceneObject } from './types.ts';
import { parseScene } from './validate.ts';

const square = (first: Partial<Keyframe>, last: Partial<Keyframe>, closed = true): SceneObject => {
  const o = makeObject([key([0, 0, 0], first), key([4, 0, 0]), key([4, 0, 4]), key([0, 0, 4], last)], 'catmull-rom', 'euler', 'Loop');
  return { ...o, interpolation: { ...o.interpolation, closed } };
};

const file = (o: SceneObject): string => JSON.stringify({ format: 'inbetween.scene', version: 2, objects: [o] });

const errorsOf = (text: string): string[] => {
  const r = parseScene(text);
  return r.ok ? [] : r.errors.map((e) => `${e.path}: ${e.message}`);
};

describe('the closing segment of a closed path', () => {
  const stopped = square({ speed: 0 }, { speed: 0 });

  it('is a segment that never ends when its two keys both stand still apart', () => {
    expect(neverEndingSegment(stopped.keyframes, true)).toBe(4);
    expect(neverEndingSegment(stopped.keyframes, false)).toBe(-1); // open, keys 3 and 0 are not a segment
    expect(() => prepareMotion(stopped)).toThrow(RangeError); // what the checks keep from happening
    // Two keys closed go there and back on the one pair: reported once, as segment 0 → 1.
    expect(neverEndingSegment([key([0, 0, 0], { speed: 0 }), key([1, 0, 0], { speed: 0 })], true)).toBe(1);
    // At one point the closing segment is a point: nothing to travel.
    expect(neverEndingSegment([key([0, 0, 0], { speed: 0 }), key([1, 0, 0]), key([0, 0, 0], { speed: 0 })], true)).toBe(-1);
  });

  it('is refused by the file loader, located at key 0', () => {
    expect(errorsOf(file(stopped))).toEqual([
      'objects[0].keyframes[0].speed: keys 3 and 0 both have speed 0 but lie apart, so the object would never arrive (the closed path runs on from the last key back to key 0)',
    ]);
    expect(errorsOf(file(square({ speed: 3e-7 }, { speed: 4e-7 })))).toEqual([
      'objects[0].keyframes[0].speed: keys 3 and 0 lie apart but their speeds (4e-7 and 3e-7) add up to less than 0.000001, so the object would never arrive (the closed path runs on from the last key back to key 0)',
    ]);
    expect(errorsOf(file(square({ speed: 0 }, { speed: 0 }, false)))).toEqual([]); // open: no closing segment
  });

  it('counts towards the 24 h limit in the loader', () => {
    // Keys 3 and 0 at 1e-6 units/s: 4 units take 2·4/2e-6 = 4e6 s; the other segments are quick.
    const slow = square({ speed: 1e-6 }, { speed: 1e-6 });
    const sec = prepareMotion(slow).durationSec;
    expect(sec).toBeGreaterThan(86_400);
    expect(errorsOf(file(slow))).toEqual([
      `objects[0]: lasts ${sec.toExponential(1).replace('e+', 'e')} s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds`,
    ]);
    expect(errorsOf(file(square({ speed: 1e-6 }, { speed: 1e-6 }, false)))).toEqual([]); // open, it lasts seconds
  });

  it('is refused by the editor\'s edit check, with keys counted from 1', () => {
    const open = square({ speed: 0 }, { speed: 0 }, false);
    expect(standstillProblem([stopped], [open])).toBe(
      'Keys 4 and 1 of Loop would lie apart with speeds 0 and 0: the object would never arrive (its closed path runs on from the last key back to the first). Give one of them a speed above 0.',
    );
    expect(playabilityProblem([stopped], [open])).toBe(standstillProblem([stopped], [open]));
    const slow = square({ speed: 1e-6 }, { speed: 1e-6 });
    expect(playabilityProblem([slow], [open])).toMatch(/^Loop would last 4\.\de6 s; a scene may last at most 86,400 s/);
  });

  it('counts for pinned keys too: a pinned closed path lasts its lap', () => {
    const pinned = square({}, {});
    const keys = pinned.keyframes.map((k, i) => (i === 2 ? { ...k, time: 5 } : k));
    const o = { ...pinned, keyframes: keys };
    const slowBack = { ...o, keyframes: keys.map((k, i) => (i === 0 || i === 3 ? { ...k, speed: 1e-6 } : k)) };
    expect(playabilityProblem([slowBack], [o])).toMatch(/^Loop would last .* s; a scene may last at most 86,400 s/);
  });

  it('centripetal paths, open or closed, count towards the 24 h limit too (the loader left them out)', () => {
    for (const closed of [false, true]) {
      const base = square({}, {}, closed);
      const o: SceneObject = {
        ...base, interpolation: { ...base.interpolation, path: 'centripetal' },
        keyframes: base.keyframes.map((k, i) => (i === 1 || i === 2 ? { ...k, speed: 1e-6 } : k)),
      };
      const sec = prepareMotion(o).durationSec;
      expect(sec).toBeGreaterThan(86_400);
      expect(errorsOf(file(o))).toEqual([`objects[0]: lasts ${sec.toExponential(1).replace('e+', 'e')} s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds`]);
    }
  });
});

