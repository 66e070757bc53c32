// How the timeline shows a time (issue 10, item 9): seconds, frames of the scene's fps, or
// timecode HH:MM:SS:FF. A preference of the user (kept in localStorage), not part of the file.

export type TimeDisplay = 'seconds' | 'frames' | 'timecode';

export const TIME_DISPLAYS: readonly TimeDisplay[] = ['seconds', 'frames', 'timecode'];

/**
 * The frame shown at tSec: frame f spans [f / fps, (f + 1) / fps). The 1e-9 keeps t = f / fps,
 * computed in floating point (0.1 · 30 = 2.9999999999999996), on frame f, as bake samples it.
 */
export function frameAt(tSec: number, fps: number): number {
  return Math.max(0, Math.floor(tSec * fps + 1e-9));
}

const two = (n: number) => String(n).padStart(2, '0');

export function formatTime(tSec: number, display: TimeDisplay, fps: number): string {
  const t = Number.isFinite(tSec) ? Math.max(0, tSec) : 0;
  switch (display) {
    case 'seconds': return `${t.toFixed(2)} s`;
    case 'frames': return `${frameAt(t, fps)} f`;
    case 'timecode': {
      // Non-drop timecode: whole seconds, then the frame within the second.
      const whole = Math.floor(t + 1e-9);
      const ff = Math.min(Math.ceil(fps) - 1, frameAt(t - whole, fps));
      return `${two(Math.floor(whole / 3600))}:${two(Math.floor(whole / 60) % 60)}:${two(whole % 60)}:${two(ff)}`;
    }
  }
}

export function nextTimeDisplay(d: TimeDisplay): TimeDisplay {
  return TIME_DISPLAYS[(TIME_DISPLAYS.indexOf(d) + 1) % TIME_DISPLAYS.length] as TimeDisplay;
}

const KEY = 'inbetween.timeDisplay';

export function loadTimeDisplay(): TimeDisplay {
  try {
    const v = localStorage.getItem(KEY);
    return TIME_DISPLAYS.includes(v as TimeDisplay) ? (v as TimeDisplay) : 'seconds';
  } catch {
    return 'seconds'; // storage switched off: the default, every time
  }
}

export function saveTimeDisplay(d: TimeDisplay): void {
  try {
    localStorage.setItem(KEY, d);
  } catch {
    // storage switched off: the choice lasts for this page only
  }
}
