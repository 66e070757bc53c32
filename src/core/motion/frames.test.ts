import { describe, expect, it } from 'vitest';
import { createObject } from '../model/factory.ts';
import { LIMITS } from '../model/schema.ts';
import type { Keyframe, SceneObject } from '../model/types.ts';
import { FrameSampler, POSE_STRIDE, SceneMotion, forEachFrame, frameCount, planFrames } from './index.ts';

const key = (position: [number, number, number], hold = 0): Keyframe => ({ position, rotation: [0, 0, 0], speed: 2, tangent: 1, hold });
const object = (id: string, keyframes: Keyframe[]): SceneObject => ({ ...createObject('cube', id), keyframes });

describe('frame sampling', () => {
  const objects = [object('a', [key([0, 0, 0]), key([4, 0, 0], 0.5)]), object('b', [key([0, 1, 0]), key([0, 1, 3])])];
  const motion = new SceneMotion(objects);

  it('forEachFrame visits t = f / fps for f = 0 … ceil(D · fps) once each, with every object\'s pose at that time', () => {
    const fps = 24;
    const frames = frameCount(motion.durationSec, fps);
    const pose = new Float64Array(objects.length * POSE_STRIDE);
    const expected = new Float64Array(objects.length * POSE_STRIDE);
    const seen: number[] = [];
    forEachFrame(motion, fps, frames, pose, (f, t) => {
      seen.push(f);
      expect(t).toBe(f / fps);
      motion.evaluate(f / fps, expected);
      expect([...pose]).toEqual([...expected]);
    });
    expect(seen).toEqual(Array.from({ length: frames }, (_, f) => f));
    expect((frames - 1) / fps).toBeGreaterThanOrEqual(motion.durationSec - 1e-9);
    expect((frames - 2) / fps).toBeLessThan(motion.durationSec);
  });

  it('FrameSampler.next() steps frame by frame and stops after the last', () => {
    const pose = new Float32Array(objects.length * POSE_STRIDE);
    const sampler = new FrameSampler(motion, 10, 3, pose);
    const times: number[] = [];
    while (sampler.next()) times.push(sampler.timeSec);
    expect(times).toEqual([0, 0.1, 0.2]);
    expect(sampler.next()).toBe(false);
    expect(sampler.frame).toBe(2);
  });

  it('refuses a pose buffer too small for the scene', () => {
    expect(() => new FrameSampler(motion, 10, 3, new Float32Array(POSE_STRIDE))).toThrow(/pose buffer of 7 numbers for 2 objects/);
  });
});

describe('planFrames', () => {
  it(`lets ${LIMITS.maxFrames.toLocaleString('en-US')} frames through and refuses one more, with the numbers and an fps that fits`, () => {
    expect(planFrames((LIMITS.maxFrames - 1) / 25, 25)).toEqual({ ok: true, frames: LIMITS.maxFrames });
    const day = planFrames(86_400, 25, LIMITS.maxFrames, 'samples');
    expect(day.ok).toBe(false);
    expect(day.frames).toBe(2_160_001);
    if (day.ok) return;
    expect(day.message).toBe('the export would have 2,160,001 samples (86,400 s at 25 fps); the limit is 1,000,000 samples per export: use at most 11.5 fps, or shorten the scene');
    // The suggested rate really fits.
    expect(planFrames(86_400, 11.5).ok).toBe(true);
  });

  it('asks for a shorter scene where no fps of 1 or more fits', () => {
    const r = planFrames(2_000_000, 1);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/2,000,001 frames \(2,000,000 s at 1 fps\).*shorten the scene/);
  });
});
