import { describe, expect, it } from 'vitest';
import { formatTime, frameAt, nextTimeDisplay } from './time-format.ts';

describe('time display', () => {
  it('shows seconds, frames of the scene\'s fps, or timecode HH:MM:SS:FF', () => {
    expect(formatTime(1.25, 'seconds', 25)).toBe('1.25 s');
    expect(formatTime(1.25, 'frames', 25)).toBe('31 f');
    expect(formatTime(1.25, 'timecode', 25)).toBe('00:00:01:06');
    expect(formatTime(3723.5, 'timecode', 30)).toBe('01:02:03:15');
    expect(formatTime(0, 'frames', 240)).toBe('0 f');
  });

  it('puts t = f / fps on frame f despite rounding, and never shows NaN', () => {
    for (const fps of [24, 25, 30, 29.97, 60, 240]) for (let f = 0; f < 500; f++) expect(frameAt(f / fps, fps)).toBe(f);
    expect(formatTime(Number.NaN, 'frames', 25)).toBe('0 f');
    expect(formatTime(-1, 'timecode', 25)).toBe('00:00:00:00');
  });

  it('cycles seconds → frames → timecode → seconds', () => {
    expect(nextTimeDisplay('seconds')).toBe('frames');
    expect(nextTimeDisplay('frames')).toBe('timecode');
    expect(nextTimeDisplay('timecode')).toBe('seconds');
  });
});
