// The player: Play runs from the playhead in real time, Play backward toward 0, Pause keeps the
// playhead, Stop returns to 0, Rewind and Forward jump to the ends. Pure logic; the app's frame
// loop calls tick() with the real time that passed.
import type { PlayState } from '../ui/editor-api.ts';

export class Player {
  state: PlayState = 'stopped';
  timeSec = 0;
  loop = false;

  constructor(private readonly durationSec: () => number) {}

  get playing(): boolean {
    return this.state === 'playing' || this.state === 'playing-backward';
  }

  play(): void {
    const d = this.durationSec();
    if (this.timeSec >= d) this.timeSec = 0;
    this.state = 'playing';
  }

  playBackward(): void {
    const d = this.durationSec();
    if (this.timeSec <= 0 || this.timeSec > d) this.timeSec = d;
    this.state = 'playing-backward';
  }

  pause(): void {
    if (this.playing) this.state = 'paused';
  }

  stop(): void {
    this.state = 'stopped';
    this.timeSec = 0;
  }

  rewind(): void {
    this.timeSec = 0;
    if (this.state === 'playing-backward') this.state = 'paused';
  }

  forward(): void {
    this.timeSec = this.durationSec();
    if (this.state === 'playing') this.state = 'paused';
  }

  /**
   * Moves the playhead (scrubbing, choosing a key); playback goes on from there. A stopped player
   * stays stopped: only Pause (or reaching an end) pauses, so the Pause button is lit only then.
   */
  seek(tSec: number): void {
    const d = this.durationSec();
    this.timeSec = Math.min(Math.max(0, tSec), Math.max(0, d));
  }

  /** Advances the playhead by dtSec of real time; returns whether it moved. */
  tick(dtSec: number): boolean {
    if (!this.playing || dtSec <= 0) return false;
    const d = this.durationSec();
    if (this.state === 'playing') {
      this.timeSec += dtSec;
      if (this.timeSec >= d) {
        if (this.loop && d > 0) this.timeSec %= d;
        else {
          this.timeSec = d;
          this.state = 'paused';
        }
      }
    } else {
      this.timeSec -= dtSec;
      if (this.timeSec <= 0) {
        if (this.loop && d > 0) this.timeSec = d + (this.timeSec % d);
        else {
          this.timeSec = 0;
          this.state = 'paused';
        }
      }
    }
    return true;
  }
}
