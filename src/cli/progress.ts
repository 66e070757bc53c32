// Render progress on stderr: frames done, frames per second and the time left. On a terminal a
// bar redrawn in place (at most ten times a second); otherwise, for logs, one plain line every few
// seconds and one at the end.

export interface Progress {
  update(done: number, total: number): void;
  /** Ends the bar's line. */
  end(): void;
}

const BAR = 30;

export function formatSeconds(s: number): string {
  if (!Number.isFinite(s)) return '?';
  const whole = Math.ceil(s);
  return whole >= 60 ? `${Math.floor(whole / 60)} min ${String(whole % 60).padStart(2, '0')} s` : `${whole} s`;
}

/** `rate` from the frames done since the first report, so the browser's start-up does not count. */
export function progressText(done: number, total: number, rate: number): string {
  const left = rate > 0 ? (total - done) / rate : Infinity;
  return `${done}/${total} frames, ${rate.toFixed(1)} frames/s, ${done === total ? 'done' : `${formatSeconds(left)} left`}`;
}

export function createProgress(out: { line(text: string): void; raw(text: string): void }, tty: boolean, now: () => number = () => performance.now()): Progress {
  let start: { t: number; done: number } | undefined;
  let shown = -Infinity;
  let drawn = false;
  return {
    update(done, total) {
      const t = now();
      start ??= { t, done };
      if (done < total && t - shown < (tty ? 100 : 2000)) return;
      shown = t;
      const seconds = (t - start.t) / 1000;
      const text = progressText(done, total, seconds > 0 ? (done - start.done) / seconds : 0);
      if (!tty) return out.line(`render: ${text}`);
      const filled = Math.round((BAR * done) / Math.max(1, total));
      out.raw(`\r[${'#'.repeat(filled)}${'-'.repeat(BAR - filled)}] ${text}\x1b[K`);
      drawn = true;
    },
    end() {
      if (drawn) out.raw('\n');
      drawn = false;
    },
  };
}
