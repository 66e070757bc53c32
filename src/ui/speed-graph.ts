// The speed graph: for the selected object, its speed (units/s) and the distance it has travelled
// (units) over time, on the dope sheet's time axis, with a marker where each key is reached and the
// holds shaded, so the user sees the acceleration and braking their speed values make. The curves
// are resampled only when the object's motion or the selection changes; the playhead, a dot on each
// curve and the values there are on a second canvas on top.
import { TIMING_STRIDE, distanceAtSec, keyArrivalSec, sampleTiming, speedAtSec } from '../core/motion/query.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { begin, context2d, fitText, frameScheduler, localPoint, middleDragPans, readPalette, sizeCanvas, timeGridLines, wheelPixels } from './canvas.ts';
import { GUTTER_W } from './dope-sheet.ts';
import { nameElement, visibleText } from './display-text.ts';
import { formatNumber, h, uniqueId } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { TimeView, niceCeil, rulerStep } from './time-view.ts';

const FONT = '11px system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif';
/** Above the plot: the key numbers. Below: room under the zero line. */
const TOP_PAD = 18, BOTTOM_PAD = 8;
export const SPEED_COLOR = '#ff8c3a';
export const DISTANCE_COLOR = '#5aa0ff';
const SAMPLES_PER_SEGMENT = 24;
const ZOOM_PER_PX = 0.0025;

interface Curves {
  readonly m: PreparedMotion;
  readonly samples: Float64Array;
  readonly maxSpeed: number;
  readonly maxDistance: number;
  readonly arrivals: Float64Array;
}

export function createSpeedGraph(root: HTMLElement, api: EditorApi, view: TimeView): void {
  const colors = readPalette();
  const base = h('canvas', { class: 'graph-base', 'aria-hidden': 'true' });
  const summaryId = uniqueId('graph-summary');
  const top = h('canvas', { class: 'graph-top', role: 'img', 'aria-label': 'Speed graph', 'aria-describedby': summaryId });
  const summary = h('p', { id: summaryId, class: 'visually-hidden' });
  root.append(base, top, summary);
  const bctx = context2d(base), tctx = context2d(top);

  let width = 0, height = 0, dpr = 1;
  let baseDirty = true;
  let curves: Curves | undefined;
  let curvesKey = -1;

  const plotTop = TOP_PAD, plotBottom = () => height - BOTTOM_PAD;
  const ySpeed = (v: number, c: Curves) => plotBottom() - (v / c.maxSpeed) * (plotBottom() - plotTop);
  const yDistance = (s: number, c: Curves) => plotBottom() - (s / c.maxDistance) * (plotBottom() - plotTop);

  /** The curves of the selected object, made again only when its prepared motion changed. */
  const resample = () => {
    const i = api.selectedIndex;
    const m = i >= 0 && i < api.motion.count ? api.motion.motion(i) : undefined;
    if (m === curves?.m && i === curvesKey) return;
    curvesKey = i;
    if (!m) {
      curves = undefined;
      summary.textContent = 'No object selected.';
      return;
    }
    const samples = sampleTiming(m, SAMPLES_PER_SEGMENT);
    let top = 0;
    for (let o = 1; o < samples.length; o += TIMING_STRIDE) top = Math.max(top, samples[o]!);
    const arrivals = new Float64Array(m.keyCount);
    for (let k = 0; k < m.keyCount; k++) arrivals[k] = keyArrivalSec(m, k);
    curves = { m, samples, maxSpeed: niceCeil(top * 1.05), maxDistance: niceCeil(m.pathLength * 1.05), arrivals };
    let slowest = Infinity, fastest = 0;
    for (const k of m.source.keyframes) { slowest = Math.min(slowest, k.speed); fastest = Math.max(fastest, k.speed); }
    summary.replaceChildren(nameElement(m.source.name), `: ${m.keyCount} ${m.keyCount === 1 ? 'key' : 'keys'} over ${formatNumber(m.durationSec)} s, `
      + `key speeds from ${formatNumber(slowest)} to ${formatNumber(fastest)} units/s, `
      + `path ${formatNumber(m.pathLength)} units long.`);
  };

  const draw = () => {
    if (width <= 0 || height <= 0) return;
    if (baseDirty) { drawBase(); baseDirty = false; }
    drawTop();
  };
  const schedule = frameScheduler(draw);

  function drawBase(): void {
    const c = bctx;
    begin(c, dpr);
    c.fillStyle = colors.bg;
    c.fillRect(0, 0, width, height);
    c.font = FONT;
    c.textBaseline = 'middle';
    const cv = curves;
    if (!cv) {
      drawGutter(c, undefined);
      c.fillStyle = colors.muted;
      c.textAlign = 'center';
      c.fillText('Select an object to see its speed and distance over time.', GUTTER_W + (width - GUTTER_W) / 2, height / 2);
      c.textAlign = 'left';
      return;
    }
    c.save();
    c.beginPath();
    c.rect(GUTTER_W, 0, width - GUTTER_W, height);
    c.clip();
    const x0 = view.timeToX(0), xEnd = view.timeToX(cv.m.durationSec);
    c.fillStyle = '#0008';
    if (x0 > GUTTER_W) c.fillRect(GUTTER_W, 0, x0 - GUTTER_W, height);
    // Holds: the object stands, its speed is 0.
    const keys = cv.m.source.keyframes;
    c.fillStyle = '#4c8dff22';
    for (let k = 0; k < cv.m.keyCount; k++) {
      const hold = keys[k]!.hold;
      if (hold > 0) c.fillRect(view.timeToX(cv.arrivals[k]!), plotTop, hold * view.pxPerSec, plotBottom() - plotTop);
    }
    drawGrid(c, cv);
    drawKeyMarkers(c, cv);
    // Distance under speed: speed is what the user sets, so it is on top.
    drawCurve(c, cv, 2, DISTANCE_COLOR, 1.5, (s) => yDistance(s, cv));
    drawCurve(c, cv, 1, SPEED_COLOR, 2, (v) => ySpeed(v, cv));
    // After its end the object stands at its last key.
    if (xEnd < width) {
      c.setLineDash([4, 4]);
      c.lineWidth = 1.5;
      c.strokeStyle = DISTANCE_COLOR;
      c.beginPath();
      c.moveTo(Math.max(GUTTER_W, xEnd), yDistance(cv.m.pathLength, cv));
      c.lineTo(width, yDistance(cv.m.pathLength, cv));
      c.stroke();
      c.setLineDash([]);
    }
    c.restore();
    drawGutter(c, cv);
  }

  function drawGrid(c: CanvasRenderingContext2D, cv: Curves): void {
    const step = rulerStep(view.pxPerSec, 64);
    c.strokeStyle = '#ffffff10';
    c.lineWidth = 1;
    c.beginPath();
    timeGridLines(c, view, step.major, plotTop, plotBottom());
    for (let j = 0; j <= 4; j++) {
      const y = Math.round(ySpeed((cv.maxSpeed * j) / 4, cv)) + 0.5;
      c.moveTo(GUTTER_W, y);
      c.lineTo(width, y);
    }
    c.stroke();
    // Distance scale at the right edge, in the distance colour, on a backing so curves under it
    // do not hide it.
    for (let j = 1; j <= 4; j++) {
      const label = formatNumber((cv.maxDistance * j) / 4);
      const w = c.measureText(label).width + 6;
      const y = ySpeed((cv.maxSpeed * j) / 4, cv) + 7;
      c.fillStyle = '#15181dc0';
      c.fillRect(width - 4 - w, y - 6, w + 4, 12);
      c.fillStyle = DISTANCE_COLOR;
      c.fillText(label, width - 1 - w, y);
    }
  }

  function drawKeyMarkers(c: CanvasRenderingContext2D, cv: Curves): void {
    const current = api.currentKey;
    let lastLabel = -Infinity;
    for (let k = 0; k < cv.m.keyCount; k++) {
      const x = Math.round(view.timeToX(cv.arrivals[k]!)) + 0.5;
      if (x < GUTTER_W - 20) continue;
      if (x > width + 20) break;
      const isCurrent = k === current;
      c.strokeStyle = isCurrent ? colors.accent : '#9aa3b266';
      c.setLineDash(isCurrent ? [] : [3, 3]);
      c.beginPath();
      c.moveTo(x, plotTop - 2);
      c.lineTo(x, plotBottom());
      c.stroke();
      const label = String(k + 1);
      const w = c.measureText(label).width;
      if (x - w / 2 > lastLabel + 3 || isCurrent) {
        c.fillStyle = isCurrent ? colors.accent : colors.muted;
        c.fillText(label, x - w / 2, TOP_PAD / 2);
        lastLabel = x + w / 2;
      }
    }
    c.setLineDash([]);
  }

  function drawCurve(c: CanvasRenderingContext2D, cv: Curves, field: 1 | 2, color: string, lineWidth: number, y: (v: number) => number): void {
    const s = cv.samples;
    c.strokeStyle = color;
    c.lineWidth = lineWidth;
    c.lineJoin = 'round';
    c.beginPath();
    const tMin = view.startSec - 1 / view.pxPerSec, tMax = view.endSec + 1 / view.pxPerSec;
    let started = false, lastX = NaN, lastY = NaN;
    for (let o = 0; o < s.length; o += TIMING_STRIDE) {
      const t = s[o]!;
      const next = o + TIMING_STRIDE < s.length ? s[o + TIMING_STRIDE]! : t;
      const prev = o > 0 ? s[o - TIMING_STRIDE]! : t;
      if (next < tMin || prev > tMax) continue; // off screen, and so is the line to it
      const px = view.timeToX(t), py = y(s[o + field]!);
      if (!started) { c.moveTo(px, py); started = true; }
      else if (Math.abs(px - lastX) >= 0.5 || Math.abs(py - lastY) >= 0.5) c.lineTo(px, py);
      else continue;
      lastX = px;
      lastY = py;
    }
    c.stroke();
  }

  function drawGutter(c: CanvasRenderingContext2D, cv: Curves | undefined): void {
    c.fillStyle = colors.panel;
    c.fillRect(0, 0, GUTTER_W, height);
    c.fillStyle = colors.line;
    c.fillRect(GUTTER_W - 1, 0, 1, height);
    c.font = FONT;
    c.textBaseline = 'middle';
    c.fillStyle = colors.text;
    c.fillText(fitText(c, cv ? visibleText(cv.m.source.name) : 'Speed graph', GUTTER_W - 20), 10, 10);
    c.fillStyle = SPEED_COLOR;
    c.fillRect(10, 26, 10, 2);
    c.fillText('speed, units/s', 26, 27);
    c.fillStyle = DISTANCE_COLOR;
    c.fillRect(10, 42, 10, 2);
    c.fillText('distance, units', 26, 43);
    if (!cv) return;
    c.fillStyle = SPEED_COLOR;
    c.textAlign = 'right';
    for (let j = 0; j <= 4; j++) {
      const y = ySpeed((cv.maxSpeed * j) / 4, cv);
      if (y < 52 && j < 4) continue; // leave the legend readable in a short graph
      c.fillText(formatNumber((cv.maxSpeed * j) / 4), GUTTER_W - 6, Math.max(plotTop, Math.min(plotBottom() - 4, y)));
    }
    c.textAlign = 'left';
  }

  function drawTop(): void {
    const c = tctx;
    begin(c, dpr);
    c.clearRect(0, 0, width, height);
    const t = api.timeSec;
    const x = Math.round(view.timeToX(t)) + 0.5;
    if (x < GUTTER_W || x > width) return;
    c.strokeStyle = colors.accent;
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(x, 0);
    c.lineTo(x, height);
    c.stroke();
    const cv = curves;
    if (!cv) return;
    const v = speedAtSec(cv.m, t), s = distanceAtSec(cv.m, t);
    c.fillStyle = DISTANCE_COLOR;
    c.beginPath();
    c.arc(x, yDistance(s, cv), 3.5, 0, 2 * Math.PI);
    c.fill();
    c.fillStyle = SPEED_COLOR;
    c.beginPath();
    c.arc(x, ySpeed(v, cv), 3.5, 0, 2 * Math.PI);
    c.fill();
    c.font = FONT;
    c.textBaseline = 'middle';
    const text = `${v.toFixed(2)} units/s · ${s.toFixed(2)} units`;
    const w = c.measureText(text).width + 10;
    const bx = x + 8 + w > width ? x - 8 - w : x + 8;
    c.fillStyle = '#15181dd0';
    c.fillRect(bx, plotTop, w, 16);
    c.fillStyle = colors.text;
    c.fillText(text, bx + 5, plotTop + 8.5);
  }

  // --- input: drag scrubs, a key number chooses that key, wheel zooms, Shift+wheel or middle-drag pans ---
  const local = (e: MouseEvent) => localPoint(top, e);
  const seekAt = (x: number) => api.seek(Math.min(api.durationSec, Math.max(0, view.xToTime(x))));
  const keyLabelAt = (x: number, y: number): number => {
    if (!curves || y > TOP_PAD) return -1;
    let best = -1, bestD = 7;
    for (let k = 0; k < curves.m.keyCount; k++) {
      const d = Math.abs(view.timeToX(curves.arrivals[k]!) - x);
      if (d <= bestD) { best = k; bestD = d; }
    }
    return best;
  };
  let drag: 'scrub' | undefined;
  middleDragPans(top, (dx) => view.panBy(dx), (x) => x >= GUTTER_W);
  top.addEventListener('pointerdown', (e) => {
    const { x, y } = local(e);
    if (x < GUTTER_W || e.button !== 0) return;
    const k = keyLabelAt(x, y);
    if (k >= 0) { api.selectKey(k); return; }
    drag = 'scrub';
    top.setPointerCapture(e.pointerId);
    seekAt(x);
  });
  top.addEventListener('pointermove', (e) => {
    const { x, y } = local(e);
    if (drag === 'scrub') seekAt(x);
    else top.style.cursor = keyLabelAt(x, y) >= 0 ? 'pointer' : 'default';
  });
  const endDrag = () => { drag = undefined; };
  top.addEventListener('pointerup', endDrag);
  top.addEventListener('pointercancel', endDrag);
  top.addEventListener('wheel', (e) => {
    const { x } = local(e);
    e.preventDefault();
    const dy = wheelPixels(e, e.deltaY), dx = wheelPixels(e, e.deltaX);
    if (e.shiftKey || Math.abs(dx) > Math.abs(dy)) view.panBy(-(e.shiftKey && dx === 0 ? dy : dx));
    else view.zoomAt(Math.max(GUTTER_W, x), Math.exp(-dy * ZOOM_PER_PX));
  }, { passive: false });

  const layout = () => {
    const w = root.clientWidth, hgt = root.clientHeight;
    if ((w === width && hgt === height) || w === 0 || hgt === 0) return; // hidden: keep the drawing
    width = w;
    height = hgt;
    dpr = sizeCanvas(base, w, hgt);
    sizeCanvas(top, w, hgt);
    baseDirty = true;
    schedule();
  };
  new ResizeObserver(layout).observe(root);

  view.onChange(() => { baseDirty = true; schedule(); });
  api.onChange((c) => {
    if (c.doc || c.selection) {
      resample();
      baseDirty = true;
      schedule();
    } else if (c.time) {
      if (baseDirty) schedule();
      else if (width > 0) drawTop();
    }
  });
  resample();
}
