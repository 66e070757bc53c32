/**
 * Frames sampled at t = f / fps for f = 0 … ceil(duration · fps) (SPEC §3, and the exports):
 * ceil(D · fps) + 1. The 1e-9 keeps rounding noise (10.000000000000002 s at 25 fps) from adding a frame.
 */
export function frameCount(durationSec: number, fps: number): number {
  return Math.ceil(durationSec * fps - 1e-9) + 1;
}
