import { describe, expect, it } from 'vitest';
import { computeTangents } from './tangents.ts';

const P = new Float64Array([0, 0, 0, 1, 2, 0, 4, 2, 1, 6, -1, 3, 7, 0, 0]);
const n = 5;

function tangents(kind: 'catmull-rom' | 'natural' | 'linear', scales = new Float64Array(n).fill(1)) {
  const out = new Float64Array(3 * n);
  computeTangents(kind, P, scales, n, out, new Float64Array(n));
  return out;
}

describe('tangents', () => {
  it('catmull-rom: eq. 3.15 inside, eq. 3.18 at the start, its mirror at the end', () => {
    const m = tangents('catmull-rom');
    for (let a = 0; a < 3; a++) {
      expect(m[a]).toBeCloseTo((2 * P[3 + a]! - P[6 + a]! - P[a]!) / 2, 14);
      expect(m[3 * 2 + a]).toBeCloseTo((P[9 + a]! - P[3 + a]!) / 2, 14);
      expect(m[3 * 4 + a]).toBeCloseTo((P[12 + a]! - 2 * P[9 + a]! + P[6 + a]!) / 2, 14);
    }
  });

  it('natural: solves m_{i−1} + 4 m_i + m_{i+1} = 3 (P_{i+1} − P_{i−1}) with the same ends', () => {
    const m = tangents('natural'), cr = tangents('catmull-rom');
    for (let a = 0; a < 3; a++) {
      expect(m[a]).toBe(cr[a]);
      expect(m[12 + a]).toBe(cr[12 + a]);
      for (let i = 1; i < n - 1; i++) {
        const lhs = m[3 * (i - 1) + a]! + 4 * m[3 * i + a]! + m[3 * (i + 1) + a]!;
        expect(lhs).toBeCloseTo(3 * (P[3 * (i + 1) + a]! - P[3 * (i - 1) + a]!), 12);
      }
    }
  });

  it('scales each tangent by its key’s tangent length, after the solve', () => {
    const scales = new Float64Array([1, 2, 0, 1, 0.5]);
    const m = tangents('natural', scales), base = tangents('natural');
    for (let i = 0; i < n; i++) for (let a = 0; a < 3; a++) expect(m[3 * i + a]).toBeCloseTo(base[3 * i + a]! * scales[i]!, 14);
  });

  it('linear paths have no tangents', () => {
    expect(Array.from(tangents('linear')).every((v) => v === 0)).toBe(true);
  });
});
