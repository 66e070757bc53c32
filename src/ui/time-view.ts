// The time axis that the dope sheet and the speed graph share: which second sits at which pixel,
// zoom around a point, pan, Fit, and the ruler's tick steps. Pure (no DOM), so it is unit-tested.

/** Pixels kept free at both ends after Fit, so the first and the last diamond show whole. */
export const FIT_PAD_PX = 12;
/** Closest zoom: one 240 fps frame is about 80 px. */
export const MAX_PX_PER_SEC = 20000;

export class TimeView {
  /** The second at the plot's left edge. */
  startSec = -FIT_PAD_PX / 100;
  pxPerSec = 100;
  /** True until the user zooms or pans; a fitted view follows the scene's duration. */
  fitted = true;
  private plotWidthPx = 0;
  private spanSec = 1;
  private readonly listeners: (() => void)[] = [];

  /** `left`: where the plot begins (CSS px from the canvas' left edge: the name column). */
  constructor(readonly left: number) {}

  get plotWidth(): number { return this.plotWidthPx; }
  /** The second at the plot's right edge. */
  get endSec(): number { return this.startSec + this.plotWidthPx / this.pxPerSec; }

  timeToX(tSec: number): number { return this.left + (tSec - this.startSec) * this.pxPerSec; }
  xToTime(x: number): number { return this.startSec + (x - this.left) / this.pxPerSec; }

  onChange(listener: () => void): void { this.listeners.push(listener); }

  /** The canvas' whole width in CSS px. */
  setWidth(widthPx: number): void {
    const w = Math.max(0, widthPx - this.left);
    if (w === this.plotWidthPx) return;
    this.plotWidthPx = w;
    this.settle();
  }

  /** What Fit shows: the scene's duration (1 s for a scene that does not move). */
  setDuration(durationSec: number): void {
    const span = durationSec > 0 && Number.isFinite(durationSec) ? durationSec : 1;
    if (span === this.spanSec) return;
    this.spanSec = span;
    this.settle();
  }

  fit(): void {
    this.fitted = true;
    this.settle();
  }

  /** Zoom by `factor` (> 1 closer) keeping the second under x where it is. */
  zoomAt(x: number, factor: number): void {
    if (!(factor > 0) || !Number.isFinite(factor)) return;
    const t = this.xToTime(x);
    this.pxPerSec = Math.min(MAX_PX_PER_SEC, Math.max(this.minPxPerSec(), this.pxPerSec * factor));
    this.startSec = t - (x - this.left) / this.pxPerSec;
    this.fitted = false;
    this.settle();
  }

  /** Move the content by dx pixels (positive: to the right, showing earlier seconds). */
  panBy(dxPx: number): void {
    if (dxPx === 0 || !Number.isFinite(dxPx)) return;
    this.startSec -= dxPx / this.pxPerSec;
    this.fitted = false;
    this.settle();
  }

  private minPxPerSec(): number {
    return Math.max(1e-6, Math.max(1, this.plotWidthPx) / (this.spanSec * 8));
  }

  private settle(): void {
    if (this.fitted) {
      const usable = Math.max(1, this.plotWidthPx - 2 * FIT_PAD_PX);
      this.pxPerSec = Math.min(MAX_PX_PER_SEC, usable / this.spanSec);
      this.startSec = -FIT_PAD_PX / this.pxPerSec;
    } else {
      this.pxPerSec = Math.min(MAX_PX_PER_SEC, Math.max(this.minPxPerSec(), this.pxPerSec));
      // Keep part of the scene in view: at most 90 % of the plot before 0 or after the end.
      const visible = this.plotWidthPx / this.pxPerSec;
      this.startSec = Math.min(this.spanSec - 0.1 * visible, Math.max(-0.9 * visible, this.startSec));
    }
    for (const l of this.listeners) l();
  }
}

export interface RulerStep {
  /** Seconds between labelled ticks: 1, 2 or 5 times a power of ten. */
  readonly major: number;
  /** Seconds between small ticks. */
  readonly minor: number;
  /** Decimals the labels need. */
  readonly decimals: number;
}

/** The smallest 1-2-5 step whose labels stand at least minPx apart. */
export function rulerStep(pxPerSec: number, minPx: number): RulerStep {
  const minSec = minPx / (pxPerSec > 0 ? pxPerSec : 1);
  const exp = Math.floor(Math.log10(minSec));
  const base = 10 ** exp;
  let mantissa = 10;
  for (const m of [1, 2, 5]) {
    if (m * base >= minSec * (1 - 1e-12)) { mantissa = m; break; }
  }
  const major = mantissa * base;
  const decimals = Math.max(0, Math.ceil(-Math.log10(major) - 1e-9));
  return { major, minor: major / (mantissa === 2 ? 4 : 5), decimals };
}

/** A ruler label: `2.5 s`. */
export function formatTick(tSec: number, decimals: number): string {
  const s = tSec.toFixed(Math.min(6, decimals));
  return `${s === '-0' ? '0' : s} s`;
}

/** 1, 2 or 5 times a power of ten, at least v (1 for anything not positive). */
export function niceCeil(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const base = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 5, 10]) if (m * base >= v * (1 - 1e-12)) return m * base;
  return 10 * base;
}
