// The scaffold of a panel on the shared time axis (the dope sheet, the speed graph): two canvases
// (what changes with the document below, the playhead above, so playback redraws one line), their
// size, redraws once per frame, the wheel's zoom and pan, middle-drag pan, seeking by a click or a
// scrub, pointer drags that Escape cancels, and what both draw the same way: the playhead, the
// shade outside the scene, the seconds grid and the ruler. Each panel draws only its own content.
import { begin, context2d, frameScheduler, localPoint, middleDragPans, sizeCanvas, timeGridLines, wheelPixels } from './canvas.ts';
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { GUTTER_W, RULER_LABEL_PX, canvasFont, pastThreshold, seekTime, wheelAction, type DragAxis } from './time-layout.ts';
import { readPalette, type Palette } from './time-palette.ts';
import { formatTick, rulerStep, type RulerStep, type TimeView } from './time-view.ts';

export interface Point { readonly x: number; readonly y: number }

/** A drag in progress. */
export interface DragHandlers {
  /** Each move, once the pointer has gone past the drag's threshold. */
  move(p: Point, e: PointerEvent): void;
  /** Release; cancelled by Escape or a lost pointer; moved: whether any move was passed on. */
  end(cancelled: boolean, moved: boolean): void;
}

/** Where a drag began and how far the pointer must go (along `axis`) before it moves anything. */
export interface DragStart {
  readonly from: Point;
  readonly thresholdPx?: number;
  readonly axis?: DragAxis;
}

export interface TimePanelOptions {
  /** Class names of the two canvases. */
  readonly baseClass: string;
  readonly topClass: string;
  /** What the top canvas is to assistive technology (role, label, description). */
  readonly topAttrs: Record<string, string | number>;
  /** Where the canvases go (the panel's root unless it wraps them for scrolling). */
  readonly host: HTMLElement;
  /** 'rows': the panel scrolls rows and a plain wheel is the browser's; 'plot': the wheel zooms. */
  readonly wheel: 'rows' | 'plot';
  /** The header's height: the wheel over it zooms, the playhead's head sits on its lower edge. */
  readonly headerH: number;
  /** This panel's width sets the time axis' width (one panel does; they are equally wide). */
  readonly setsAxisWidth: boolean;
  /** A hidden panel (0 px) keeps its drawing instead of being laid out at 0. */
  readonly keepWhenHidden: boolean;
  /** Where on the panel a middle-drag pan may begin. */
  readonly panFrom?: (x: number) => boolean;
  /** A user-timing measure of each redraw of the lower canvas, under this name. */
  readonly measure?: string;
  drawBase(c: CanvasRenderingContext2D): void;
  /** Above the playhead line, at x (the line is drawn). */
  drawOverPlayhead?(c: CanvasRenderingContext2D, x: number): void;
  /** After each layout (a resize, or the root's own call). */
  laidOut?(widthPx: number, heightPx: number): void;
}

export interface TimePanel {
  /** The upper canvas: it takes the pointer and the keys. */
  readonly top: HTMLCanvasElement;
  readonly colors: Palette;
  readonly view: TimeView;
  /** CSS px. */
  readonly width: number;
  readonly height: number;
  /** Redraw soon: the whole panel (`all`) or only the playhead layer. */
  invalidate(all: boolean): void;
  /** The playhead moved: drawn at once when the rest is up to date (this runs in the frame loop). */
  timeChanged(): void;
  /** The pointer in the panel's CSS px. */
  local(e: MouseEvent): Point;
  /** Seeks to the second under x, within the scene. */
  seekAt(x: number): void;
  /**
   * Starts a drag that gets the pointer's moves (captured) until release: a click on a mark that
   * becomes a drag of it (a hold's end, a key's time, a speed point's value) or a box.
   */
  beginDrag(e: PointerEvent, handlers: DragHandlers, start?: DragStart): void;
  /** Starts scrubbing: the playhead follows the pointer. */
  beginScrub(e: PointerEvent, x: number): void;
  /** Ends the drag as cancelled (Escape); false when there was none. */
  cancelDrag(): boolean;
  readonly dragging: boolean;
}

export function createTimePanel(root: HTMLElement, api: EditorApi, view: TimeView, o: TimePanelOptions): TimePanel {
  const colors = readPalette();
  const base = h('canvas', { class: o.baseClass, 'aria-hidden': 'true' });
  const top = h('canvas', { class: o.topClass, ...o.topAttrs });
  o.host.append(base, top);
  const bctx = context2d(base), tctx = context2d(top);

  let width = 0, height = 0, dpr = 1;
  let baseDirty = true, topDirty = true;
  let drag: DragHandlers | undefined, dragStart: DragStart | undefined, dragMoved = false;

  const draw = () => {
    if (width <= 0 || height <= 0) return;
    if (baseDirty) {
      const t0 = performance.now();
      begin(bctx, dpr);
      o.drawBase(bctx);
      baseDirty = false;
      if (o.measure) {
        // One user-timing entry (DevTools, and the browser test's measurement), not a growing list.
        performance.clearMeasures(o.measure);
        performance.measure(o.measure, { start: t0, end: performance.now() });
      }
    }
    if (topDirty) { drawTop(); topDirty = false; }
  };
  const schedule = frameScheduler(draw);

  function drawTop(): void {
    const c = tctx;
    begin(c, dpr);
    c.clearRect(0, 0, width, height);
    const x = Math.round(view.timeToX(api.timeSec)) + 0.5;
    if (x < GUTTER_W || x > width) return;
    c.strokeStyle = colors.accent;
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(x, o.headerH > 0 ? o.headerH - 6 : 0);
    c.lineTo(x, height);
    c.stroke();
    if (o.headerH > 0) {
      // The head: a small triangle on the ruler's lower edge.
      c.fillStyle = colors.accent;
      c.beginPath();
      c.moveTo(x - 5, o.headerH - 9);
      c.lineTo(x + 5, o.headerH - 9);
      c.lineTo(x, o.headerH - 3);
      c.closePath();
      c.fill();
    }
    o.drawOverPlayhead?.(c, x);
  }

  const layout = () => {
    const w = root.clientWidth, hgt = root.clientHeight;
    const resized = w !== width || hgt !== height;
    if (resized && !(o.keepWhenHidden && (w === 0 || hgt === 0))) {
      width = w;
      height = hgt;
      dpr = sizeCanvas(base, w, hgt);
      sizeCanvas(top, w, hgt);
      if (o.setsAxisWidth) view.setWidth(w);
    } else if (o.keepWhenHidden) return; // unchanged, or hidden: keep the drawing
    o.laidOut?.(w, hgt);
    panel.invalidate(true);
  };

  const local = (e: MouseEvent) => localPoint(top, e);
  const endDrag = (cancelled: boolean) => {
    const d = drag;
    drag = undefined;
    d?.end(cancelled, dragMoved);
    return d !== undefined;
  };
  const dragMove = (e: PointerEvent) => {
    if (!drag) return;
    const p = local(e);
    const s = dragStart;
    if (!dragMoved && s && !pastThreshold(s.from, p, s.thresholdPx ?? 0, s.axis ?? 'both')) return;
    dragMoved = true;
    drag.move(p, e);
  };

  const panel: TimePanel = {
    top, colors, view,
    get width() { return width; },
    get height() { return height; },
    get dragging() { return drag !== undefined; },
    invalidate(all) {
      if (all) baseDirty = true;
      topDirty = true;
      schedule();
    },
    timeChanged() {
      if (baseDirty) { topDirty = true; schedule(); }
      else if (width > 0) { drawTop(); topDirty = false; }
    },
    local,
    seekAt: (x) => api.seek(seekTime(view, x, api.durationSec)),
    beginDrag(e, handlers, start) {
      drag = handlers;
      dragStart = start;
      dragMoved = false;
      top.setPointerCapture(e.pointerId);
    },
    beginScrub(e, x) {
      panel.beginDrag(e, { move: (p) => panel.seekAt(p.x), end: () => {} });
      panel.seekAt(x);
    },
    cancelDrag: () => endDrag(true),
  };

  // Registered before the panel's own listeners, so a drag gets its moves first.
  top.addEventListener('pointermove', dragMove);
  top.addEventListener('pointerup', () => { endDrag(false); });
  top.addEventListener('pointercancel', () => { endDrag(true); });
  middleDragPans(top, (dx) => view.panBy(dx), o.panFrom);
  top.addEventListener('wheel', (e) => {
    const { x, y } = local(e);
    const a = wheelAction({ x, y, dx: wheelPixels(e, e.deltaX), dy: wheelPixels(e, e.deltaY), zoomKey: e.ctrlKey || e.metaKey, shift: e.shiftKey }, o.wheel, o.headerH);
    if (a.kind === 'scroll') return; // the browser scrolls the rows
    e.preventDefault();
    if (a.kind === 'zoom') view.zoomAt(a.x, a.factor);
    else view.panBy(a.dx);
  }, { passive: false });

  new ResizeObserver(layout).observe(root);
  view.onChange(() => panel.invalidate(true));
  return panel;
}

/** Clips what follows to the plot: right of the name column, from y `top` down `h` px. */
export function clipToPlot(c: CanvasRenderingContext2D, top: number, width: number, h: number): void {
  c.save();
  c.beginPath();
  c.rect(GUTTER_W, top, width - GUTTER_W, h);
  c.clip();
}

/** Shades before 0 and (when endSec is given) after endSec, from y `top` down `h` px. */
export function shadeOutside(c: CanvasRenderingContext2D, p: TimePanel, top: number, h: number, endSec?: number): void {
  c.fillStyle = p.colors.shade;
  const x0 = p.view.timeToX(0);
  if (x0 > GUTTER_W) c.fillRect(GUTTER_W, top, x0 - GUTTER_W, h);
  if (endSec === undefined) return;
  const xEnd = p.view.timeToX(endSec);
  if (xEnd < p.width) c.fillRect(xEnd, top, p.width - xEnd, h);
}

/** The seconds grid's step at the current zoom. */
export const gridStep = (view: TimeView): RulerStep => rulerStep(view.pxPerSec, RULER_LABEL_PX);

/**
 * Begins a path of the vertical seconds grid from y `top` to `bottom`, to stroke in `color`: the
 * caller may add its own lines to it and strokes it once (crossings then are not painted twice).
 */
export function beginTimeGrid(c: CanvasRenderingContext2D, view: TimeView, step: RulerStep, color: string, top: number, bottom: number): void {
  c.strokeStyle = color;
  c.lineWidth = 1;
  c.beginPath();
  timeGridLines(c, view, step.major, top, bottom);
}

/** The ruler along the top, `h` px high: ticks and seconds over the plot, `label` over the name column. */
export function drawRuler(c: CanvasRenderingContext2D, p: TimePanel, step: RulerStep, h: number, label: string, fontPx: number): void {
  const { colors, view, width } = p;
  c.fillStyle = colors.panel;
  c.fillRect(0, 0, width, h);
  c.fillStyle = colors.line;
  c.fillRect(0, h - 1, width, 1);
  c.font = canvasFont(fontPx);
  c.textBaseline = 'middle';
  c.fillStyle = colors.muted;
  c.fillText(label, 10, h / 2);
  clipToPlot(c, 0, width, h);
  c.strokeStyle = colors.muted;
  c.beginPath();
  if (step.minor * view.pxPerSec >= 6) {
    for (let i = Math.ceil(view.startSec / step.minor); i * step.minor <= view.endSec; i++) {
      const x = Math.round(view.timeToX(i * step.minor)) + 0.5;
      c.moveTo(x, h - 5);
      c.lineTo(x, h - 1);
    }
  }
  for (let i = Math.ceil(view.startSec / step.major); i * step.major <= view.endSec; i++) {
    const x = Math.round(view.timeToX(i * step.major)) + 0.5;
    c.moveTo(x, h - 10);
    c.lineTo(x, h - 1);
  }
  c.stroke();
  c.fillStyle = colors.text;
  for (let i = Math.ceil(view.startSec / step.major); i * step.major <= view.endSec; i++) {
    const t = i * step.major;
    if (t < 0) continue;
    c.fillText(formatTick(t, step.decimals), Math.round(view.timeToX(t)) + 3, 8);
  }
  c.restore();
  gutterEdge(c, p, h);
}

/** The line between the name column and the plot, from the top down `h` px. */
export function gutterEdge(c: CanvasRenderingContext2D, p: TimePanel, h: number): void {
  c.fillStyle = p.colors.line;
  c.fillRect(GUTTER_W - 1, 0, 1, h);
}
