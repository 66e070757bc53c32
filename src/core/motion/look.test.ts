import { describe, expect, it } from 'vitest';
import { linearToHex, srgbToLinear } from '../model/colors.ts';
import { createObject, defaultKeyframe } from '../model/factory.ts';
import type { Keyframe } from '../model/types.ts';
import { LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE } from './look.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';

const key = (x: number, more: Partial<Keyframe> = {}): Keyframe => ({ ...defaultKeyframe([x, 0, 0]), ...more });

/** Scale and linear colour of object `i` at tSec. */
function lookAt(motion: SceneMotion, i: number, tSec: number): number[] {
  const out = new Float64Array(motion.count * LOOK_STRIDE);
  motion.evaluateLooks(tSec, out);
  return Array.from(out.subarray(i * LOOK_STRIDE, (i + 1) * LOOK_STRIDE));
}

describe('scale and colour over time (version 2)', () => {
  // Linear path of length 2 at speed 1 → 2 s of travel, then a hold of 1 s, then a 1 s segment.
  const object = createObject('cube', 'a', 'a', [
    key(0, { scale: 1, color: '#000000' }),
    key(2, { scale: 3, color: '#ffffff', hold: 1 }),
    key(3, { scale: 0.5 }),
  ]);
  const motion = new SceneMotion([{ ...object, interpolation: { path: 'linear', rotation: 'euler' } }]);

  it('is linear in the segment\'s time fraction, the colour in linear RGB', () => {
    expect(lookAt(motion, 0, 0)).toEqual([1, 0, 0, 0]);
    expect(lookAt(motion, 0, 0.5)[0]).toBeCloseTo(1.5, 12);
    const mid = lookAt(motion, 0, 1);
    expect(mid[0]).toBeCloseTo(2, 12);
    // Halfway in linear light: 0.5 linear, which is sRGB #bcbcbc, not #808080.
    for (const c of mid.slice(1)) expect(c).toBeCloseTo(0.5, 12);
    expect(linearToHex(mid[1]!, mid[2]!, mid[3]!)).toBe('#bcbcbc');
  });

  it('holds the key\'s values during its hold, and the last key\'s after the end', () => {
    expect(lookAt(motion, 0, 2.01)).toEqual([3, 1, 1, 1]);
    expect(lookAt(motion, 0, 2.9)).toEqual([3, 1, 1, 1]);
    // A key without colour takes its type's: the last segment runs from white to the cube's red.
    const red = [0xd9, 0x45, 0x3b].map((c) => srgbToLinear(c / 255));
    const half = lookAt(motion, 0, 3.5);
    expect(half[0]).toBeCloseTo(1.75, 12);
    half.slice(1).forEach((c, i) => expect(c).toBeCloseTo((1 + red[i]!) / 2, 12));
    expect(lookAt(motion, 0, 4.01)).toEqual([0.5, ...red]);
    expect(lookAt(motion, 0, 1e6)).toEqual([0.5, ...red]);
    expect(lookAt(motion, 0, -5)).toEqual([1, 0, 0, 0]);
    expect(lookAt(motion, 0, Number.NaN)).toEqual([1, 0, 0, 0]);
  });

  it('objects without scale or colour keys cost nothing and show scale 1 in their type\'s colour', () => {
    const plain = new SceneMotion([createObject('sphere', 's', 's', [key(0), key(4)])]);
    expect(plain.hasLooks).toBe(false);
    expect(plain.lookKinds(0)).toBe(0);
    const blue = [0x3b, 0x6f, 0xd9].map((c) => srgbToLinear(c / 255));
    expect(lookAt(plain, 0, 1)).toEqual([1, ...blue]);
    expect(motion.hasLooks).toBe(true);
    expect(motion.lookKinds(0)).toBe(LOOK_SCALE | LOOK_COLOR);
  });

  it('follows edits: sync re-prepares the edited object\'s table', () => {
    const m = new SceneMotion([createObject('cone', 'c', 'c', [key(0), key(1)])]);
    expect(m.hasLooks).toBe(false);
    m.sync([createObject('cone', 'c', 'c', [key(0), key(1, { scale: 2 })])]);
    expect(m.hasLooks).toBe(true);
    expect(m.lookKinds(0)).toBe(LOOK_SCALE);
    expect(lookAt(m, 0, 0.5)[0]).toBeCloseTo(1.5, 12);
  });

  it('leaves the poses exactly as they were without scale and colour', () => {
    const withLook = new SceneMotion([createObject('cube', 'a', 'a', [key(0, { scale: 5, color: '#123456' }), key(3, { hold: 1 }), key(1)])]);
    const without = new SceneMotion([createObject('cube', 'a', 'a', [key(0), key(3, { hold: 1 }), key(1)])]);
    const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
    for (let t = -1; t < 8; t += 0.37) {
      withLook.evaluate(t, a);
      without.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });
});
