// The frame ticks' forward/up ticks show the engine's final orientation: follow path turns the
// forward tick along the path, and Bank tilts the up tick in a bend (before anything plays).
import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { FrameAxes, TICK_SPACING } from './frame-axes.ts';

const k = (position: Vec3Tuple): Keyframe => ({ ...defaultKeyframe(position), speed: 8 });
const curve = (bank?: number): SceneObject => ({
  ...createObject('cube', 'plane', 'Plane', [k([-6, 1, 0]), k([0, 1, 0]), k([0, 1, 6])]),
  interpolation: { path: 'catmull-rom', rotation: 'euler' },
  ...(bank !== undefined && { orientation: { mode: 'path', bank } }),
});

function ticksOf(object: SceneObject): FrameAxes {
  const motion = new SceneMotion();
  motion.sync([object]);
  const axes = new FrameAxes();
  axes.update(motion, 0, 25);
  return axes;
}

describe('frame ticks: forward and up in the final orientation', () => {
  it('one pair about every TICK_SPACING units of path, none without a motion', () => {
    const axes = ticksOf(curve(0));
    // About 12 units of path (a bit more for the curve's bulge); ticks land on frames, 8/25 units apart.
    expect(axes.ticks).toBeGreaterThanOrEqual(Math.floor(12 / (TICK_SPACING + 8 / 25)));
    expect(axes.ticks).toBeLessThanOrEqual(Math.ceil(14 / TICK_SPACING) + 1);
    axes.update(undefined, 0, 25);
    expect(axes.ticks).toBe(0);
  });

  it('keys mode: the typed rotation (none here), so up stays world +Y everywhere', () => {
    const axes = ticksOf(curve());
    for (let i = 0; i < axes.ticks; i++) expect(axes.upOf(i)[1]).toBeCloseTo(1, 6);
  });

  it('follow path without bank keeps up at world +Y on this flat bend; Bank 1 tilts it in the bend', () => {
    const flat = ticksOf(curve(0));
    const banked = ticksOf(curve(1));
    expect(banked.ticks).toBe(flat.ticks);
    let most = 1;
    for (let i = 0; i < flat.ticks; i++) {
      expect(flat.upOf(i)[1]).toBeCloseTo(1, 5);
      most = Math.min(most, banked.upOf(i)[1]);
    }
    // Speed 8 through a bend of radius about 3: φ = atan(v²κ/g) is far beyond 20°.
    expect(most).toBeLessThan(Math.cos((20 * Math.PI) / 180));
  });
});
