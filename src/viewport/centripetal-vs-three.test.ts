// The engine's centripetal Catmull-Rom against three.js' CatmullRomCurve3 (curveType
// 'centripetal'), the reference issue 12 names. It lives in viewport because core may not import three.
import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, Vector3 } from 'three';
import { cubicPoint } from '../core/path/hermite.ts';
import { prepareMotion } from '../core/motion/prepare.ts';
import { SEG_CUBIC, SEG_STRIDE } from '../core/motion/prepared-motion.ts';
import { createObject } from '../core/model/factory.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../core/model/types.ts';

const key = (position: Vec3Tuple): Keyframe => ({ position, rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 });
const object = (points: Vec3Tuple[], closed: boolean): SceneObject => ({
  ...createObject('cube', 'a'), interpolation: { path: 'centripetal', rotation: 'euler', closed }, keyframes: points.map(key),
});

// Unevenly spaced keys: uniform Catmull-Rom makes a loop between the close pair here.
const POINTS: Vec3Tuple[] = [[0, 0, 0], [10, 0, 0], [10.3, 0.4, 0], [10.2, 5, 1], [-3, 6, -2], [-4, 1, 0.5]];

function maxDeviation(points: Vec3Tuple[], closed: boolean, segments: number[]): number {
  const m = prepareMotion(object(points, closed));
  const curve = new CatmullRomCurve3(points.map((p) => new Vector3(...p)), closed, 'centripetal');
  const spans = closed ? points.length : points.length - 1;
  const ours = new Float64Array(3);
  let worst = 0;
  for (const i of segments) {
    for (let k = 0; k <= 64; k++) {
      const u = k / 64;
      cubicPoint(m.seg, i * SEG_STRIDE + SEG_CUBIC, u, ours, 0);
      // three maps t to segment floor(t · spans); at u = 1 take the segment's own end (t of the next one).
      const theirs = curve.getPoint(Math.min(1, (i + u) / spans));
      worst = Math.max(worst, Math.abs(ours[0]! - theirs.x), Math.abs(ours[1]! - theirs.y), Math.abs(ours[2]! - theirs.z));
    }
  }
  return worst;
}

describe('centripetal Catmull-Rom', () => {
  it('matches three.js CatmullRomCurve3 centripetal on the interior segments to rounding', () => {
    expect(maxDeviation(POINTS, false, [1, 2, 3])).toBeLessThan(1e-12);
  });

  it('follows the documented end rule (reflected end points, as three does) on the end segments', () => {
    expect(maxDeviation(POINTS, false, [0, POINTS.length - 2])).toBeLessThan(1e-12);
  });

  it('matches three.js on every segment of a closed path, the closing one included', () => {
    expect(maxDeviation(POINTS, true, [0, 1, 2, 3, 4, 5])).toBeLessThan(1e-12);
  });

  it('follows three\'s guard for nearly coincident keys (knot interval under 1e-4): the segments beside them match', () => {
    // Keys 2 and 3 are 1e-10 apart: dt = (1e-10)^0.5 = 1e-5 < 1e-4, replaced by the neighbouring interval.
    const near: Vec3Tuple[] = [[0, 0, 0], [5, 1, 0], [9, 0, 1], [9 + 1e-10, 0, 1], [12, 4, 0], [15, 0, -1]];
    expect(maxDeviation(near, false, [0, 1, 3, 4])).toBeLessThan(1e-9);
    expect(maxDeviation(near, true, [0, 1, 3, 4, 5])).toBeLessThan(1e-9);
  });

  it('keys at exactly one point make a point segment (SPEC §2) where three loops; the segments beside it match three', () => {
    const twin: Vec3Tuple[] = [[0, 0, 0], [5, 1, 0], [9, 0, 1], [9, 0, 1], [12, 4, 0], [15, 0, -1]];
    expect(maxDeviation(twin, false, [0, 1, 3, 4])).toBeLessThan(1e-9);
    const m = prepareMotion(object(twin, false));
    const p = new Float64Array(3);
    for (const u of [0.25, 0.5, 0.75]) {
      cubicPoint(m.seg, 2 * SEG_STRIDE + SEG_CUBIC, u, p, 0);
      expect(Array.from(p)).toEqual([9, 0, 1]);
    }
  });
});
