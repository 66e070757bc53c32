// arcLength runs its adaptive rule on a stack instead of recursing (so playback can call it without
// allocating): it must give the recursion's numbers bit for bit.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cubicSpeed } from '../path/hermite.ts';
import { arcLength, arcLengthIo, gaussPanel, quadratureTolerance, segmentLength } from './arc-length.ts';

/** The recursive rule arcLength used before, kept here as the reference. */
function recursive(c: Float64Array, o: number, ua: number, ub: number, whole: number, tol: number, depth: number): number {
  const mid = (ua + ub) / 2;
  const left = gaussPanel(c, o, ua, mid), right = gaussPanel(c, o, mid, ub);
  const both = left + right;
  if (depth >= 30 || Math.abs(both - whole) <= tol) return both;
  return recursive(c, o, ua, mid, left, tol / 2, depth + 1) + recursive(c, o, mid, ub, right, tol / 2, depth + 1);
}

const reference = (c: Float64Array, ua: number, ub: number, tol: number) => (ub <= ua ? 0 : recursive(c, 0, ua, ub, gaussPanel(c, 0, ua, ub), tol, 0));

const coefficient = fc.double({ min: -50, max: 50, noNaN: true });
const cubic = fc.array(coefficient, { minLength: 12, maxLength: 12 }).map((a) => Float64Array.from(a));

describe('gaussPanel', () => {
  // The rule as it was written before, with cubicSpeed at each node: the panel now reads the
  // derivative's coefficients once, and must give the same numbers bit for bit.
  const X = [-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498, 0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363];
  const W = [0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620, 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];
  const byNodes = (c: Float64Array, o: number, ua: number, ub: number) => {
    const half = (ub - ua) / 2, mid = (ua + ub) / 2;
    let sum = 0;
    for (let k = 0; k < 8; k++) sum += W[k]! * cubicSpeed(c, o, mid + half * X[k]!);
    return sum * half;
  };

  it('gives the node-by-node rule\'s value bit for bit, on any cubic and interval', () => {
    const wide = fc.oneof(coefficient, fc.double({ min: -1e9, max: 1e9, noNaN: true }), fc.constantFrom(0, -0, 1e-300));
    fc.assert(fc.property(fc.array(wide, { minLength: 14, maxLength: 14 }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (a, u0, u1) => {
      const c = Float64Array.from(a);
      expect(gaussPanel(c, 2, u0, u1)).toBe(byNodes(c, 2, u0, u1));
    }), { numRuns: 3000 });
  });
});

describe('arcLength on a stack', () => {
  it('gives the recursive rule\'s length bit for bit, on any cubic and interval, at the tolerances the engine uses', () => {
    fc.assert(fc.property(cubic, fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: -14, max: -2 }), (c, a, b, exponent) => {
      const tol = 10 ** exponent * gaussPanel(c, 0, 0, 1) + 1e-18;
      const ua = Math.min(a, b), ub = Math.max(a, b);
      expect(arcLength(c, 0, ua, ub, tol)).toBe(reference(c, ua, ub, tol));
      const io = Float64Array.of(ua, ub, tol, NaN);
      arcLengthIo(c, 0, io, 0);
      expect(io[3]).toBe(reference(c, ua, ub, tol));
    }), { numRuns: 400 });
  });

  it('a cusp (the speed falls to zero inside) splits deep and still agrees; an empty interval is 0', () => {
    // x = (u − 0.3)³ · 3: the speed 9 (u − 0.3)² vanishes at u = 0.3.
    const c = Float64Array.of(3, -2.7, 0.81, -0.081, 0, 0, 0, 0, 0, 0, 0, 0);
    const tol = quadratureTolerance(segmentLength(c, 0));
    expect(arcLength(c, 0, 0, 1, tol)).toBe(reference(c, 0, 1, tol));
    expect(arcLength(c, 0, 0.5, 0.5, tol)).toBe(0);
    expect(arcLength(c, 0, 0.7, 0.2, tol)).toBe(0);
  });
});

describe('segmentLength of a cubic that is not a number', () => {
  it('answers NaN at once instead of halving to the depth limit (a record no check passed: prepareMotion of raw JSON hung)', () => {
    const c = new Float64Array(12).fill(1);
    c[5] = Number.NaN;
    // The old split went on to 2^30 panels (the test's timeout ends it).
    expect(segmentLength(c, 0)).toBeNaN();
  });
});
