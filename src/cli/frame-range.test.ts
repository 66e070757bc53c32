import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseFrames, parsePart, partFrames, pngName } from './frame-range.ts';

describe('--part I/N', () => {
  it('N parts cover frames 0 … T−1 exactly once, in order, none empty', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 100_000 }), fc.integer({ min: 1, max: 500 }), (total, n) => {
      fc.pre(n <= total);
      let next = 0;
      for (let i = 0; i < n; i++) {
        const { first, last } = partFrames(i, n, total);
        expect(first).toBe(next);
        expect(last).toBeGreaterThanOrEqual(first);
        next = last + 1;
      }
      expect(next).toBe(total);
    }));
  });

  it('parses INDEX/COUNT and refuses what is not a part', () => {
    expect(parsePart('1/3', 51)).toEqual({ first: 17, last: 33 });
    expect(parsePart('0/1', 51)).toEqual({ first: 0, last: 50 });
    expect(parsePart('07/16', 51)).toEqual(partFrames(7, 16, 51)); // `seq -w` pads the index
    expect(parsePart('3/3', 51)).toMatch(/^--part: must be INDEX\/COUNT .*got "3\/3"/);
    expect(parsePart('0/0', 51)).toMatch(/^--part: must be INDEX\/COUNT/);
    expect(parsePart('-1/3', 51)).toMatch(/^--part: must be INDEX\/COUNT/);
    expect(parsePart(undefined, 51)).toMatch(/got nothing/);
    expect(parsePart('0/60', 51)).toBe('--part: 60 parts of a 51-frame render would leave parts empty; use at most 51 parts');
  });
});

describe('--frames A-B', () => {
  it('takes frames of the scene and refuses others with the range it has', () => {
    expect(parseFrames('0-24', 51)).toEqual({ first: 0, last: 24 });
    expect(parseFrames('50-50', 51)).toEqual({ first: 50, last: 50 });
    expect(parseFrames('40-60', 51)).toBe('--frames: the scene has frames 0-50 at this frame rate (got "40-60")');
    expect(parseFrames('9-3', 51)).toMatch(/first frame comes after the last/);
    expect(parseFrames('1e1-20', 51)).toMatch(/^--frames: must be FIRST-LAST/);
    expect(parseFrames('0x1-2', 51)).toMatch(/^--frames: must be FIRST-LAST/);
  });
});

describe('PNG names', () => {
  it('pads to four digits, or more when the scene has more frames, the same for every part', () => {
    expect(pngName(7, 51)).toBe('frame-0007.png');
    expect(pngName(7, 123_457)).toBe('frame-000007.png');
    expect(pngName(10_000, 10_001)).toBe('frame-10000.png');
  });
});
