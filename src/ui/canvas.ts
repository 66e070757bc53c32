// What the timeline's canvases share: sizing to the element at the device's pixel ratio, redraws
// once per frame, text that fits, the wheel and the pointer. (Their colours: time-palette.ts.)
import type { TimeView } from './time-view.ts';

/**
 * Sizes the canvas' backing store to widthPx × heightPx CSS pixels at the device pixel ratio, which
 * it returns (the scale for begin()). Resizing clears the canvas.
 */
export function sizeCanvas(canvas: HTMLCanvasElement, widthPx: number, heightPx: number): number {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(widthPx * dpr)), h = Math.max(1, Math.round(heightPx * dpr));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  canvas.style.width = `${widthPx}px`;
  canvas.style.height = `${heightPx}px`;
  return dpr;
}

export function context2d(canvas: HTMLCanvasElement): CanvasRenderingContext2D {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D canvas context');
  return ctx;
}

/** Starts a drawing in CSS pixels. */
export function begin(ctx: CanvasRenderingContext2D, dpr: number): void {
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
}

/** Collects redraw requests and runs the drawing once, in the next animation frame. */
export function frameScheduler(draw: () => void): () => void {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      draw();
    });
  };
}

/** The longest head of text, with an ellipsis, that fits maxWidth. */
export function fitText(ctx: CanvasRenderingContext2D, text: string, maxWidth: number): string {
  if (ctx.measureText(text).width <= maxWidth) return text;
  let lo = 0, hi = text.length;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (ctx.measureText(`${text.slice(0, mid)}…`).width <= maxWidth) lo = mid;
    else hi = mid - 1;
  }
  return lo > 0 ? `${text.slice(0, lo)}…` : '';
}

/** Wheel distance in pixels, whatever unit the device reports. */
export function wheelPixels(e: WheelEvent, delta: number): number {
  if (e.deltaMode === 1) return delta * 16;
  if (e.deltaMode === 2) return delta * 400;
  return delta;
}

/** The pointer in CSS pixels from the element's top left corner. */
export function localPoint(el: Element, e: MouseEvent): { x: number; y: number } {
  const r = el.getBoundingClientRect();
  return { x: e.clientX - r.left, y: e.clientY - r.top };
}

/**
 * A middle-button drag on `el` pans the time axis by the pixels moved (the dope sheet and the
 * speed graph share it); `canStart` says where on the element a pan may begin.
 */
export function middleDragPans(el: HTMLElement, panBy: (dxPx: number) => void, canStart: (x: number) => boolean = () => true): void {
  let lastX: number | undefined;
  el.addEventListener('pointerdown', (e) => {
    if (e.button !== 1) return;
    const { x } = localPoint(el, e);
    if (!canStart(x)) return;
    e.preventDefault();
    lastX = x;
    el.setPointerCapture(e.pointerId);
  });
  el.addEventListener('pointermove', (e) => {
    if (lastX === undefined) return;
    const { x } = localPoint(el, e);
    panBy(x - lastX);
    lastX = x;
  });
  const end = () => { lastX = undefined; };
  el.addEventListener('pointerup', end);
  el.addEventListener('pointercancel', end);
  // No autoscroll on middle-click: the middle button pans.
  el.addEventListener('mousedown', (e) => { if (e.button === 1) e.preventDefault(); });
}

/**
 * Adds a vertical line at every whole `stepSec` in view to the current path, from y `top` to
 * `bottom` (on pixel centres, so they stay sharp): the seconds grid both time panels draw.
 */
export function timeGridLines(c: CanvasRenderingContext2D, view: TimeView, stepSec: number, top: number, bottom: number): void {
  for (let i = Math.ceil(view.startSec / stepSec); i * stepSec <= view.endSec; i++) {
    const x = Math.round(view.timeToX(i * stepSec)) + 0.5;
    c.moveTo(x, top);
    c.lineTo(x, bottom);
  }
}
