import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../../test-support/records.ts';
import type { SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { prepareMotion } from '../core/motion/prepare.ts';
import { samplePath } from '../core/motion/query.ts';
import { placeNewKey } from './key-placement.ts';

const object = (path: 'linear' | 'catmull-rom', ...points: Vec3Tuple[]): SceneObject => ({
  ...createObject('cube', 'c', 'c', points.map((p, i) => ({ ...defaultKeyframe(p), speed: 2 + i, rotation: [0, i * 90, 0] }))),
  interpolation: { path, rotation: 'euler' },
});

describe('placeNewKey', () => {
  it('puts a key between two keys on the path, at the middle of the segment', () => {
    const o = object('catmull-rom', [0, 0, 0], [10, 5, 0], [20, 0, 10]);
    const m = prepareMotion(o);
    const k = placeNewKey(o, m, 0);
    const pts = new Float64Array(3 * 3);
    samplePath(m, 2, pts, 0); // u = 0, 1/2 of segment 0, then segment 1 ...
    expect(k.position[0]).toBeCloseTo(pts[3] ?? NaN, 2);
    expect(k.position[1]).toBeCloseTo(pts[4] ?? NaN, 2);
    expect(k.position[2]).toBeCloseTo(pts[5] ?? NaN, 2);
    expect(k.speed).toBe(2.5);
    expect(k.rotation).toEqual([0, 45, 0]);
    expect(k.hold).toBe(0);
  });

  it('on a straight path, between two keys is the midpoint', () => {
    const o = object('linear', [0, 0, 0], [10, 0, 0]);
    expect(placeNewKey(o, prepareMotion(o), 0).position).toEqual([5, 0, 0]);
  });

  it('after the last key it continues in the direction of travel', () => {
    const o = object('linear', [0, 0, 0], [8, 0, 0]);
    const k = placeNewKey(o, prepareMotion(o), 1);
    expect(k.position).toEqual([16, 0, 0]);
    expect(k.speed).toBe(3);
    expect(k.rotation).toEqual([0, 90, 0]);
  });

  it('a single key gets a neighbour 6 units along +x', () => {
    const o = object('catmull-rom', [1, 2, 3]);
    expect(placeNewKey(o, prepareMotion(o), 0).position).toEqual([7, 2, 3]);
  });

  it('keeps the new segment between 3 and 12 units long', () => {
    const near = object('linear', [0, 0, 0], [0, 0, 1]);
    expect(placeNewKey(near, prepareMotion(near), 1).position).toEqual([0, 0, 4]);
    const far = object('linear', [0, 0, 0], [0, 100, 0]);
    expect(placeNewKey(far, prepareMotion(far), 1).position).toEqual([0, 112, 0]);
  });
});
