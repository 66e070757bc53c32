// Frame sampling for every export (bake, glTF, video): which frames there are, whether a caller
// may produce that many, and an iterator that evaluates them one after the other into a
// caller-owned pose buffer. One rule, so the three exports agree frame for frame.
import { LIMITS } from '../model/schema.ts';
import type { PoseArray } from './evaluate.ts';
import { POSE_STRIDE, type SceneMotion } from './scene-motion.ts';

/**
 * Frames sampled at t = f / fps for f = 0 … ceil(duration · fps) (SPEC §3, and the exports):
 * ceil(D · fps) + 1. The 1e-9 keeps rounding noise (10.000000000000002 s at 25 fps) from adding a frame.
 */
export function frameCount(durationSec: number, fps: number): number {
  return Math.ceil(durationSec * fps - 1e-9) + 1;
}

/** The time of frame f: f / fps, computed the same way everywhere (not by adding 1 / fps up). */
export function frameTimeSec(frame: number, fps: number): number {
  return frame / fps;
}

export type FramePlan =
  | { readonly ok: true; readonly frames: number }
  | { readonly ok: false; readonly frames: number; readonly message: string };

const count = (n: number): string => n.toLocaleString('en-US');

/**
 * The frames an export of `durationSec` at `fps` makes, or why it may not: more than `maxFrames`.
 * The message gives the numbers and the highest fps that fits, e.g. "the export would have
 * 2,160,001 frames (86,400 s at 25 fps); the limit is 1,000,000 frames per export: use at most 11 fps".
 */
export function planFrames(durationSec: number, fps: number, maxFrames: number = LIMITS.maxFrames, unit = 'frames'): FramePlan {
  const frames = frameCount(durationSec, fps);
  if (frames <= maxFrames) return { ok: true, frames };
  // The largest fps with ceil(D · fps) + 1 ≤ maxFrames, to one decimal, rounded down.
  const fitting = Math.floor(((maxFrames - 1) / durationSec) * 10) / 10;
  const advice = fitting >= 1 ? `use at most ${fitting} fps, or shorten the scene` : 'shorten the scene (its holds and slow keys)';
  return {
    ok: false,
    frames,
    message: `the export would have ${count(frames)} ${unit} (${count(Math.round(durationSec * 1000) / 1000)} s at ${fps} fps); `
      + `the limit is ${count(maxFrames)} ${unit} per export: ${advice}`,
  };
}

/**
 * Walks the frames of a scene in order: next() evaluates the next frame into the pose buffer it
 * was given (POSE_STRIDE numbers per object) and says whether there was one. Nothing is allocated
 * per frame, and it works in async loops (the video export awaits the encoder between frames).
 */
export class FrameSampler {
  /** The frame last evaluated; -1 before the first next(). */
  frame = -1;

  constructor(
    private readonly motion: SceneMotion,
    readonly fps: number,
    readonly frames: number,
    private readonly pose: PoseArray,
  ) {
    if (pose.length < motion.count * POSE_STRIDE) throw new RangeError(`a pose buffer of ${pose.length} numbers for ${motion.count} objects`);
  }

  /** The time of the frame last evaluated. */
  get timeSec(): number {
    return frameTimeSec(this.frame, this.fps);
  }

  next(): boolean {
    if (this.frame + 1 >= this.frames) return false;
    this.frame++;
    this.motion.evaluate(frameTimeSec(this.frame, this.fps), this.pose);
    return true;
  }
}

/** Calls fn(frame, tSec) after writing each frame's poses into `pose`, for frame = 0 … frames − 1. */
export function forEachFrame(motion: SceneMotion, fps: number, frames: number, pose: PoseArray, fn: (frame: number, tSec: number) => void): void {
  const sampler = new FrameSampler(motion, fps, frames, pose);
  while (sampler.next()) fn(sampler.frame, sampler.timeSec);
}
