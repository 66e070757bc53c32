// The geometry the dope sheet and the speed graph share, and the pure parts of their input: the
// name column, the rows, a value axis, what a wheel turn does, hit-testing in time and row
// coordinates. No DOM, so it is unit-tested; time-panel.ts puts it on the canvases.
import type { TimeView } from './time-view.ts';

/** The name column of the dope sheet and the axis column of the speed graph: one width, so their times line up. */
export const GUTTER_W = 168;
/** The dope sheet's ruler and rows. */
export const RULER_H = 24;
export const ROW_H = 22;
/** Zoom per pixel of wheel travel. */
export const ZOOM_PER_PX = 0.0025;
/** The zoom step of the + and - keys. */
export const KEY_ZOOM = 1.5;
/** How far the pointer must move before a press on a mark becomes a drag of it. */
export const DRAG_PX = 4;
/** The ruler's labelled ticks stand at least this far apart. */
export const RULER_LABEL_PX = 64;

const FONT_FAMILY = 'system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif';
/** The canvas font at `px` pixels: the page's own font stack. */
export const canvasFont = (px: number): string => `${px}px ${FONT_FAMILY}`;

/** Fixed-height rows under a header of `top` px, scrolled by `scrollTop`. */
export class RowAxis {
  constructor(readonly top: number, readonly rowH: number) {}

  /** The y of a row's top edge on the canvas. */
  rowTop(row: number, scrollTop: number): number { return this.top + row * this.rowH - scrollTop; }

  /** The row under y, or -1 over the header or below the last of `count` rows. */
  rowAt(y: number, scrollTop: number, count: number): number {
    if (y < this.top) return -1;
    const r = Math.floor((y - this.top + scrollTop) / this.rowH);
    return r >= 0 && r < count ? r : -1;
  }

  /** The rows at least partly in a canvas `heightPx` tall (last < first when there are none). */
  visible(scrollTop: number, heightPx: number, count: number): { first: number; last: number } {
    return {
      first: Math.max(0, Math.floor(scrollTop / this.rowH)),
      last: Math.min(count - 1, Math.floor((scrollTop + heightPx - this.top) / this.rowH)),
    };
  }

  /** The rows a box from y0 to y1 (either order) touches, clamped to the rows that exist. */
  rowsBetween(y0: number, y1: number, scrollTop: number, count: number): { first: number; last: number } {
    const a = Math.min(y0, y1), b = Math.max(y0, y1);
    return {
      first: Math.max(0, Math.floor((Math.max(a, this.top) - this.top + scrollTop) / this.rowH)),
      last: Math.min(count - 1, Math.floor((b - this.top + scrollTop) / this.rowH)),
    };
  }

  /** The scroll offset that shows `row` whole, moving as little as it can. */
  revealScroll(row: number, scrollTop: number, heightPx: number): number {
    const y = row * this.rowH, visible = heightPx - this.top;
    if (y < scrollTop) return y;
    if (y + this.rowH > scrollTop + visible) return y + this.rowH - visible;
    return scrollTop;
  }

  /** The height of the content under the header, for the scroll spacer. */
  spacerHeight(count: number, heightPx: number): number {
    return Math.max(0, this.top + count * this.rowH - heightPx);
  }
}

/** Values from 0 (at `bottom`) to `max` (at `top`), upwards: the speed graph's two scales. */
export function valueToY(value: number, max: number, top: number, bottom: number): number {
  return bottom - (value / max) * (bottom - top);
}

/** The value at y on that axis, for dragging a point up and down. */
export function yToValue(y: number, max: number, top: number, bottom: number): number {
  return bottom === top ? 0 : ((bottom - y) / (bottom - top)) * max;
}

/** The second under x, clamped to the scene (0 … durationSec): where a click or a scrub seeks. */
export function seekTime(view: TimeView, x: number, durationSec: number): number {
  return Math.min(durationSec, Math.max(0, view.xToTime(x)));
}

/** The seconds a box from x0 to x1 (either order) covers, for selecting keys by a box. */
export function timeSpan(view: TimeView, x0: number, x1: number): { fromSec: number; toSec: number } {
  return { fromSec: view.xToTime(Math.min(x0, x1)), toSec: view.xToTime(Math.max(x0, x1)) };
}

/**
 * The index of the time in `timesSec` drawn nearest x, within radiusPx; on a tie the later one
 * (it is drawn on top). -1 when none is that close.
 */
export function nearestTime(view: TimeView, x: number, timesSec: ArrayLike<number>, radiusPx: number): number {
  let best = -1, bestD = radiusPx;
  for (let i = 0; i < timesSec.length; i++) {
    const d = Math.abs(view.timeToX(timesSec[i]!) - x);
    if (d <= bestD) { best = i; bestD = d; }
  }
  return best;
}

/** A time dragged to a whole number of steps per second (frames, or ms with `fine`), never NaN. */
export function snapSeconds(sec: number, perSec: number): number {
  return Number.isFinite(sec) && perSec > 0 ? Math.round(sec * perSec) / perSec : 0;
}

/** Which way a drag counts: a time drag sideways, a value drag up and down, a box both. */
export type DragAxis = 'x' | 'y' | 'both';

/** Whether the pointer has gone at least px from `from` along `axis`, so a press becomes a drag. */
export function pastThreshold(from: { x: number; y: number }, p: { x: number; y: number }, px: number, axis: DragAxis): boolean {
  const dx = Math.abs(p.x - from.x), dy = Math.abs(p.y - from.y);
  return (axis === 'x' ? dx : axis === 'y' ? dy : Math.hypot(dx, dy)) >= px;
}

/** A wheel turn, in pixels, with its modifiers. */
export interface WheelInput {
  readonly x: number;
  readonly y: number;
  readonly dx: number;
  readonly dy: number;
  /** Ctrl or Cmd. */
  readonly zoomKey: boolean;
  readonly shift: boolean;
}

/** Zoom by `factor` around x, pan by dx px, or leave the wheel to the browser (scrolling rows). */
export type WheelAction =
  | { readonly kind: 'zoom'; readonly x: number; readonly factor: number }
  | { readonly kind: 'pan'; readonly dx: number }
  | { readonly kind: 'scroll' };

/**
 * What a wheel turn does. 'rows' (the dope sheet): Ctrl+wheel or the wheel over the header zooms,
 * Shift or a sideways wheel pans, a plain wheel scrolls the rows. 'plot' (the speed graph, which
 * does not scroll): Shift or sideways pans, anything else zooms.
 */
export function wheelAction(w: WheelInput, mode: 'rows' | 'plot', headerH: number): WheelAction {
  const sideways = w.shift || Math.abs(w.dx) > Math.abs(w.dy);
  const zoom = mode === 'rows' ? w.zoomKey || w.y < headerH : !sideways;
  if (zoom) return { kind: 'zoom', x: Math.max(GUTTER_W, w.x), factor: Math.exp(-w.dy * ZOOM_PER_PX) };
  if (sideways) return { kind: 'pan', dx: -(w.shift && w.dx === 0 ? w.dy : w.dx) };
  return { kind: 'scroll' };
}
