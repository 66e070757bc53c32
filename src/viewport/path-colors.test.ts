// View ▸ Colour paths by: the ramp, and the path buffer's colours from the engine's values
// (the slowest point blue, the fastest red, every edit followed, off again in one colour).
import type { BufferAttribute, LineBasicMaterial } from 'three';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import type { ObjectId, SceneObject } from '../core/model/types.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { OverlayLayer } from './overlays.ts';
import { RAMP, rampColor, rampPosition } from './path-colors.ts';

const rgb = (t: number) => {
  const out = new Float32Array(3);
  rampColor(t, out, 0);
  return Array.from(out);
};
const close = (a: readonly number[], b: readonly number[]) => a.forEach((v, i) => expect(v).toBeCloseTo(b[i]!, 5));

describe('the colour ramp', () => {
  it('runs from its first stop to its last, clamped, and NaN is the first', () => {
    close(rgb(0), RAMP[0]!);
    close(rgb(1), RAMP[RAMP.length - 1]!);
    close(rgb(-3), RAMP[0]!);
    close(rgb(7), RAMP[RAMP.length - 1]!);
    close(rgb(Number.NaN), RAMP[0]!);
    close(rgb(0.25), RAMP[1]!);
  });

  it('places a value in its range; an empty range is the start', () => {
    expect(rampPosition(3, 1, 5)).toBe(0.5);
    expect(rampPosition(2, 2, 2)).toBe(0);
  });
});

// Straight, so the speed along each path is known: 1 → 4 units/s over the first, 2 on the second.
const objects = (): SceneObject[] => [
  { ...makeObject([key([0, 0, 0], { speed: 1 }), key([10, 0, 0], { speed: 4 })], 'linear'), id: 'a' as ObjectId },
  { ...makeObject([key([0, 0, 5], { speed: 2 }), key([6, 0, 5], { speed: 2 })], 'linear'), id: 'b' as ObjectId },
];
const colors = (layer: OverlayLayer) => (layer.paths.geometry.getAttribute('color') as BufferAttribute | undefined)?.array as Float32Array | undefined;
const point = (c: Float32Array, p: number) => Array.from(c.slice(p * 3, p * 3 + 3));

describe('OverlayLayer: Colour paths by', () => {
  it('speed: the slowest point is the ramp\'s start, the fastest its end, the range for the legend', () => {
    const motion = new SceneMotion(objects());
    const layer = new OverlayLayer();
    layer.rebuildPaths(motion);
    expect(colors(layer)).toBeUndefined();
    layer.setColoring(motion, 'speed');
    expect((layer.paths.material as LineBasicMaterial).vertexColors).toBe(true);
    expect(layer.colorRange.min).toBeCloseTo(1, 9);
    expect(layer.colorRange.max).toBeCloseTo(4, 9);
    const c = colors(layer)!;
    const s = 24; // samples per segment for a small scene: a's points 0 … 24, b's 25 … 49
    close(point(c, 0), RAMP[0]!);
    close(point(c, s), RAMP[RAMP.length - 1]!);
    close(point(c, s + 1), rgb(1 / 3)); // b at a steady 2 units/s
    close(point(c, 2 * s + 1), rgb(1 / 3));
  });

  it('follows an edit of one object, and the range it moves; none turns it off', () => {
    const first = objects();
    const layer = new OverlayLayer();
    const motion = new SceneMotion(first);
    layer.rebuildPaths(motion);
    layer.setColoring(motion, 'speed');
    const faster = first.slice();
    faster[1] = { ...first[1]!, keyframes: first[1]!.keyframes.map((k) => ({ ...k, speed: 8 })) };
    motion.sync(faster);
    expect(layer.updatePaths(motion, [1])).toBe(true);
    expect(layer.colorRange.max).toBeCloseTo(8, 9);
    const c = colors(layer)!;
    close(point(c, 25), RAMP[RAMP.length - 1]!);
    close(point(c, 24), rgb(3 / 7)); // a's fastest, 4 of 1 … 8, recoloured by the new range
    layer.setColoring(motion, 'none');
    expect((layer.paths.material as LineBasicMaterial).vertexColors).toBe(false);
  });

  it('an edit within the range recolours the edited path only', () => {
    const first = objects();
    const layer = new OverlayLayer();
    const motion = new SceneMotion(first);
    layer.rebuildPaths(motion);
    layer.setColoring(motion, 'speed');
    const before = Array.from(colors(layer)!.slice(0, 25 * 3));
    const edited = first.slice();
    edited[1] = { ...first[1]!, keyframes: first[1]!.keyframes.map((k) => ({ ...k, speed: 3 })) };
    motion.sync(edited);
    expect(layer.updatePaths(motion, [1])).toBe(true);
    expect(layer.colorRange).toEqual({ min: 1, max: 4 });
    close(point(colors(layer)!, 30), rgb(2 / 3));
    expect(Array.from(colors(layer)!.slice(0, 25 * 3))).toEqual(before);
  });

  it('acceleration: a steady path has none', () => {
    const motion = new SceneMotion(objects());
    const layer = new OverlayLayer();
    layer.rebuildPaths(motion);
    layer.setColoring(motion, 'acceleration');
    expect(layer.colorRange.min).toBe(0);
    expect(layer.colorRange.max).toBeCloseTo(0.75, 9); // 3 units/s more in 4 s
  });
});
