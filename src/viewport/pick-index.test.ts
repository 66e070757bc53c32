import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PickIndex, type RayCandidate } from './pick-index.ts';

/** What the index must find: every point within radius + tan·t of the ray, t ≥ −radius. */
function bruteForce(points: Float64Array, n: number, r: number, o: number[], d: number[], tan: number): number[] {
  const hits: number[] = [];
  for (let i = 0; i < n; i++) {
    const px = points[i * 3]! - o[0]!, py = points[i * 3 + 1]! - o[1]!, pz = points[i * 3 + 2]! - o[2]!;
    const t = px * d[0]! + py * d[1]! + pz * d[2]!;
    if (t < -r) continue;
    const off = Math.sqrt(Math.max(0, px * px + py * py + pz * pz - t * t));
    if (off <= r + tan * Math.max(0, t)) hits.push(i);
  }
  return hits;
}

function query(index: PickIndex, o: number[], d: number[], tan: number): number[] {
  const out: RayCandidate[] = [];
  const n = index.queryRay(o, d, tan, out);
  return out.slice(0, n).map((c) => c.item).sort((a, b) => a - b);
}

/** Coordinates as a scene has them (hundredths), not the subnormals a raw double draw gives. */
const coord = (max: number) => fc.integer({ min: -max * 100, max: max * 100 }).map((v) => v / 100);

const unit = (v: number[]) => {
  const l = Math.hypot(v[0]!, v[1]!, v[2]!) || 1;
  return v.map((x) => x / l);
};

describe('PickIndex', () => {
  it('finds exactly the points a linear scan finds, for random clouds and rays', () => {
    fc.assert(fc.property(
      fc.integer({ min: 0, max: 400 }),
      fc.array(coord(60), { minLength: 1200, maxLength: 1200 }),
      fc.tuple(coord(80), coord(80), coord(80)),
      fc.tuple(coord(1), coord(1), coord(1)),
      fc.constantFrom(0, 1.4),
      fc.constantFrom(0, 0.01, 0.2),
      (n, coords, origin, dir, radius, tan) => {
        fc.pre(Math.hypot(...dir) > 0.1); // a ray has a direction
        fc.pre(radius > 0 || tan > 0); // picking always has a size or a pixel tolerance
        const points = Float64Array.from(coords.slice(0, n * 3));
        const index = new PickIndex();
        index.build(points, 3, n, radius);
        const d = unit(dir);
        // Exactly on the boundary rounding may decide either way, so the scan is run a hair inside
        // and a hair outside: the index finds everything inside and nothing outside.
        const found = new Set(query(index, origin, d, tan));
        for (const i of bruteForce(points, n, radius * (1 - 1e-9), origin, d, tan * (1 - 1e-9))) expect(found.has(i)).toBe(true);
        const outer = new Set(bruteForce(points, n, radius + 1e-9, origin, d, tan + 1e-9));
        for (const i of found) expect(outer.has(i)).toBe(true);
      },
    ), { numRuns: 300 });
  });

  it('after the points move, a refit finds them where they are now', () => {
    const n = 2000;
    const stride = 7; // the pose array's layout: xyz then a quaternion
    const poses = new Float32Array(n * stride);
    for (let i = 0; i < n; i++) { poses[i * stride] = (i % 50) * 2; poses[i * stride + 1] = 0; poses[i * stride + 2] = Math.floor(i / 50) * 2; }
    const index = new PickIndex();
    index.build(poses, stride, n, 1);
    const down = [0, -1, 0];
    expect(query(index, [20, 10, 20], down, 0)).toEqual([10 * 50 + 10]);
    // Every object moves 100 units along x: the old place is empty, the new one hit.
    for (let i = 0; i < n; i++) poses[i * stride] = (poses[i * stride] as number) + 100;
    index.refit(poses, stride);
    expect(query(index, [20, 10, 20], down, 0)).toEqual([]);
    expect(query(index, [120, 10, 20], down, 0)).toEqual([10 * 50 + 10]);
  });

  it('handles every point in one place, and an empty index', () => {
    const index = new PickIndex();
    index.build(new Float64Array(300), 3, 100, 0.5);
    expect(query(index, [0, 5, 0], [0, -1, 0], 0)).toHaveLength(100);
    index.build(new Float64Array(0), 3, 0, 0.5);
    expect(query(index, [0, 5, 0], [0, -1, 0], 0)).toEqual([]);
  });
});

describe('PickIndex.splice', () => {
  it('after adds and deletes (and a refit) finds exactly what a linear scan of the new list finds', () => {
    fc.assert(fc.property(
      fc.array(coord(40), { minLength: 600, maxLength: 600 }),
      fc.array(fc.tuple(fc.nat(199), fc.integer({ min: 0, max: 3 }), fc.integer({ min: 0, max: 3 }), coord(40), coord(40)), { minLength: 1, maxLength: 12 }),
      fc.tuple(coord(60), coord(60), coord(60)),
      fc.tuple(coord(1), coord(1), coord(1)),
      (raw, splices, origin, dir) => {
        let points = Array.from({ length: 200 }, (_, i) => [raw[i * 3]!, raw[i * 3 + 1]!, raw[i * 3 + 2]!]);
        const index = new PickIndex();
        index.build(Float64Array.from(points.flat()), 3, points.length, 1.4);
        for (const [at, removed, inserted, x, z] of splices) {
          const head = Math.min(at, points.length);
          const gone = Math.min(removed, points.length - head);
          const added = Array.from({ length: inserted }, (_, k) => [x + k, 0, z]);
          points = [...points.slice(0, head), ...added, ...points.slice(head + gone)];
          expect(index.splice(head, gone, inserted)).toBe(true);
          const flat = Float64Array.from(points.flat());
          index.refit(flat, 3);
          const d = unit(dir);
          expect(query(index, origin, d, 0.05)).toEqual(bruteForce(flat, points.length, 1.4, origin, d, 0.05));
        }
        expect(index.itemCount).toBe(points.length);
      },
    ), { numRuns: 100 });
  });
});
