// The speed graph: for the selected object, its speed (units/s) and the distance it has travelled
// (units) over time, on the dope sheet's time axis, with a marker where each key is reached and the
// holds shaded, so the user sees the acceleration and braking their speed values make. The curves
// are resampled only when the object's motion or the selection changes; the playhead, a dot on each
// curve and the values there are on a second canvas on top. Each key's speed is a point on the
// speed curve: dragging it up or down sets that speed, live (one undo step; Escape cancels). A
// speed solved for a pin is drawn hollow and is not dragged: the pin decides it.
import { LIMITS } from '../core/model/schema.ts';
import { TIMING_STRIDE, distanceAtSec, keyArrivalSec, keySpeed, keySpeedFrom, sampleTiming, speedAtSec } from '../core/motion/query.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { bankAngles } from '../core/motion/bank-curve.ts';
import { fitText } from './canvas.ts';
import { nameElement, visibleText } from './display-text.ts';
import { formatNumber, h, uniqueId } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { DRAG_PX, GUTTER_W, canvasFont, nearestTime, valueToY, yToValue } from './time-layout.ts';
import { beginTimeGrid, clipToPlot, createTimePanel, gridStep, gutterEdge, shadeOutside } from './time-panel.ts';
import { DISTANCE_COLOR, SPEED_COLOR } from './time-palette.ts';
import { niceCeil, type TimeView } from './time-view.ts';

// The browser tests find the curves by these.
export { DISTANCE_COLOR, SPEED_COLOR };
/** Version 2: the optional bank-angle curve (follow path with Bank above 0), on a ±90° scale. */
export const BANK_COLOR = '#c792ea';
const FONT = canvasFont(11);
/** Above the plot: the key numbers. Below: room under the zero line. */
const TOP_PAD = 18, BOTTOM_PAD = 8;
const SAMPLES_PER_SEGMENT = 24;
/** How near a key's number a click still takes it. */
const LABEL_HIT_PX = 7;
/** A key's speed point: its radius, and how near it a press still takes it. */
const POINT_R = 4;
const POINT_HIT_PX = 8;

interface Curves {
  readonly m: PreparedMotion;
  readonly samples: Float64Array;
  readonly maxSpeed: number;
  readonly maxDistance: number;
  readonly arrivals: Float64Array;
  /** The speed the engine uses at each key (typed, or solved for a pin), and which are solved. */
  readonly speeds: Float64Array;
  readonly solved: Uint8Array;
}

export function createSpeedGraph(root: HTMLElement, api: EditorApi, view: TimeView): void {
  const summaryId = uniqueId('graph-summary');
  const summary = h('p', { id: summaryId, class: 'visually-hidden' });
  const panel = createTimePanel(root, api, view, {
    baseClass: 'graph-base', topClass: 'graph-top', host: root,
    topAttrs: { role: 'img', 'aria-label': 'Speed graph', 'aria-describedby': summaryId },
    wheel: 'plot', headerH: 0, setsAxisWidth: false, keepWhenHidden: true, panFrom: (x) => x >= GUTTER_W,
    drawBase, drawOverPlayhead,
  });
  root.append(summary);
  const { top, colors } = panel;
  // Version 2: the bank-angle curve is off until asked for; the toggle shows only for a banking object.
  let showBank = false;
  /** Degrees at each of the curves' sample times, when the selected object banks (core/motion/bank-curve.ts). */
  let bank: Float64Array | undefined;
  const bankToggle = h('button', { type: 'button', class: 'graph-bank-toggle', 'aria-pressed': 'false', hidden: true }, 'Bank angle');
  bankToggle.addEventListener('click', () => {
    showBank = !showBank;
    bankToggle.setAttribute('aria-pressed', String(showBank));
    panel.invalidate(true);
  });
  root.append(bankToggle);
  let curves: Curves | undefined;
  let curvesKey = -1;

  /** While a speed point is dragged the speed axis stands still, so the point stays under the pointer. */
  let axisHeld: number | undefined;
  const plotTop = TOP_PAD, plotBottom = () => panel.height - BOTTOM_PAD;
  const speedMax = (c: Curves) => axisHeld ?? c.maxSpeed;
  const ySpeed = (v: number, c: Curves) => valueToY(v, speedMax(c), plotTop, plotBottom());
  const yDistance = (s: number, c: Curves) => valueToY(s, c.maxDistance, plotTop, plotBottom());

  /** The curves of the selected object, made again only when its prepared motion changed. */
  const resample = () => {
    const i = api.selectedIndex;
    const m = i >= 0 && i < api.motion.count ? api.motion.motion(i) : undefined;
    if (m === curves?.m && i === curvesKey) return;
    curvesKey = i;
    if (!m) {
      curves = undefined;
      bank = undefined;
      bankToggle.hidden = true;
      summary.textContent = 'No object selected.';
      return;
    }
    const samples = sampleTiming(m, SAMPLES_PER_SEGMENT);
    const times = new Float64Array(samples.length / TIMING_STRIDE);
    for (let j = 0; j < times.length; j++) times[j] = samples[j * TIMING_STRIDE]!;
    bank = bankAngles(m.source, times);
    bankToggle.hidden = bank === undefined;
    let top = 0;
    for (let o = 1; o < samples.length; o += TIMING_STRIDE) top = Math.max(top, samples[o]!);
    const arrivals = new Float64Array(m.keyCount);
    const speeds = new Float64Array(m.keyCount), solved = new Uint8Array(m.keyCount);
    for (let k = 0; k < m.keyCount; k++) {
      arrivals[k] = keyArrivalSec(m, k);
      speeds[k] = keySpeed(m, k);
      solved[k] = keySpeedFrom(m, k) === 'solved' ? 1 : 0;
      top = Math.max(top, speeds[k]!);
    }
    // The axis from the speeds the engine uses (solved ones included), not the typed ones.
    curves = { m, samples, maxSpeed: niceCeil(top * 1.05), maxDistance: niceCeil(m.pathLength * 1.05), arrivals, speeds, solved };
    let slowest = Infinity, fastest = 0;
    for (const v of speeds) { slowest = Math.min(slowest, v); fastest = Math.max(fastest, v); }
    summary.replaceChildren(nameElement(m.source.name), `: ${m.keyCount} ${m.keyCount === 1 ? 'key' : 'keys'} over ${formatNumber(m.durationSec)} s, `
      + `key speeds from ${formatNumber(slowest)} to ${formatNumber(fastest)} units/s, `
      + `path ${formatNumber(m.pathLength)} units long.`);
  };

  function drawBase(c: CanvasRenderingContext2D): void {
    const { width, height } = panel;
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
    clipToPlot(c, 0, width, height);
    shadeOutside(c, panel, 0, height);
    const xEnd = view.timeToX(cv.m.durationSec);
    // Holds: the object stands, its speed is 0.
    const keys = cv.m.source.keyframes;
    c.fillStyle = colors.holdShade;
    for (let k = 0; k < cv.m.keyCount; k++) {
      const hold = keys[k]?.hold ?? 0; // a closed path's repeated key 0 at the end has none
      if (hold > 0) c.fillRect(view.timeToX(cv.arrivals[k]!), plotTop, hold * view.pxPerSec, plotBottom() - plotTop);
    }
    drawGrid(c, cv);
    drawKeyMarkers(c, cv);
    // Distance under speed: speed is what the user sets, so it is on top.
    drawCurve(c, cv, 2, colors.distance, 1.5, (s) => yDistance(s, cv));
    drawCurve(c, cv, 1, colors.speed, 2, (v) => ySpeed(v, cv));
    drawSpeedPoints(c, cv);
    // After its end the object stands at its last key.
    if (xEnd < width) {
      c.setLineDash([4, 4]);
      c.lineWidth = 1.5;
      c.strokeStyle = colors.distance;
      c.beginPath();
      c.moveTo(Math.max(GUTTER_W, xEnd), yDistance(cv.m.pathLength, cv));
      c.lineTo(width, yDistance(cv.m.pathLength, cv));
      c.stroke();
      c.setLineDash([]);
    }
    if (showBank && bank) drawBank(c, cv, bank);
    c.restore();
    drawGutter(c, cv);
  }

  function drawGrid(c: CanvasRenderingContext2D, cv: Curves): void {
    const width = panel.width;
    beginTimeGrid(c, view, gridStep(view), colors.gridFaint, plotTop, plotBottom());
    for (let j = 0; j <= 4; j++) {
      const y = Math.round(ySpeed((speedMax(cv) * j) / 4, cv)) + 0.5;
      c.moveTo(GUTTER_W, y);
      c.lineTo(width, y);
    }
    c.stroke();
    // Distance scale at the right edge, in the distance colour, on a backing so curves under it
    // do not hide it.
    for (let j = 1; j <= 4; j++) {
      const label = formatNumber((cv.maxDistance * j) / 4);
      const w = c.measureText(label).width + 6;
      const y = ySpeed((speedMax(cv) * j) / 4, cv) + 7;
      c.fillStyle = colors.labelBacking;
      c.fillRect(width - 4 - w, y - 6, w + 4, 12);
      c.fillStyle = colors.distance;
      c.fillText(label, width - 1 - w, y);
    }
  }

  function drawKeyMarkers(c: CanvasRenderingContext2D, cv: Curves): void {
    const width = panel.width;
    const current = api.currentKey;
    let lastLabel = -Infinity;
    for (let k = 0; k < cv.m.keyCount; k++) {
      const x = Math.round(view.timeToX(cv.arrivals[k]!)) + 0.5;
      if (x < GUTTER_W - 20) continue;
      if (x > width + 20) break;
      const isCurrent = k === current;
      c.strokeStyle = isCurrent ? colors.accent : colors.keyLine;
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

  /**
   * A point at each key's speed: filled when typed (draggable), hollow when solved for a pin. The
   * same for the current key (its key line says which it is), so choosing a key redraws no point.
   */
  function drawSpeedPoints(c: CanvasRenderingContext2D, cv: Curves): void {
    c.lineWidth = 1.5;
    c.strokeStyle = colors.speed;
    for (let k = 0; k < cv.m.keyCount; k++) {
      const x = view.timeToX(cv.arrivals[k]!), y = ySpeed(cv.speeds[k]!, cv);
      if (x < GUTTER_W - POINT_R || x > panel.width + POINT_R) continue;
      c.beginPath();
      c.arc(x, y, POINT_R, 0, 2 * Math.PI);
      c.fillStyle = cv.solved[k] === 1 ? colors.bg : colors.speed;
      c.fill();
      c.stroke();
    }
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

  /** The bank angle, −90° at the bottom of the plot to +90° at the top, with its zero line. */
  function drawBank(c: CanvasRenderingContext2D, cv: Curves, bank: Float64Array): void {
    const yBank = (deg: number) => valueToY(deg + 90, 180, plotTop, plotBottom());
    c.strokeStyle = BANK_COLOR;
    c.lineWidth = 1;
    c.setLineDash([2, 4]);
    c.beginPath();
    c.moveTo(GUTTER_W, yBank(0));
    c.lineTo(panel.width, yBank(0));
    c.stroke();
    c.setLineDash([]);
    c.lineWidth = 1.5;
    c.beginPath();
    for (let j = 0; j < bank.length; j++) {
      const x = view.timeToX(cv.samples[j * TIMING_STRIDE]!), y = yBank(bank[j]!);
      if (j === 0) c.moveTo(x, y);
      else c.lineTo(x, y);
    }
    c.stroke();
  }

  function drawGutter(c: CanvasRenderingContext2D, cv: Curves | undefined): void {
    c.fillStyle = colors.panel;
    c.fillRect(0, 0, GUTTER_W, panel.height);
    gutterEdge(c, panel, panel.height);
    c.font = FONT;
    c.textBaseline = 'middle';
    c.fillStyle = colors.text;
    c.fillText(fitText(c, cv ? visibleText(cv.m.source.name) : 'Speed graph', GUTTER_W - 20), 10, 10);
    c.fillStyle = colors.speed;
    c.fillRect(10, 26, 10, 2);
    c.fillText('speed, units/s', 26, 27);
    c.fillStyle = colors.distance;
    c.fillRect(10, 42, 10, 2);
    c.fillText('distance, units', 26, 43);
    if (showBank && cv && bank) {
      c.fillStyle = BANK_COLOR;
      c.fillRect(10, 58, 10, 2);
      c.fillText('bank, ±90°', 26, 59);
    }
    if (!cv) return;
    c.fillStyle = colors.speed;
    c.textAlign = 'right';
    for (let j = 0; j <= 4; j++) {
      const max = speedMax(cv);
      const y = ySpeed((max * j) / 4, cv);
      if (y < 52 && j < 4) continue; // leave the legend readable in a short graph
      c.fillText(formatNumber((max * j) / 4), GUTTER_W - 6, Math.max(plotTop, Math.min(plotBottom() - 4, y)));
    }
    c.textAlign = 'left';
  }

  /** A dot on each curve at the playhead, and the values there. */
  function drawOverPlayhead(c: CanvasRenderingContext2D, x: number): void {
    const t = api.timeSec, width = panel.width;
    const cv = curves;
    if (!cv) return;
    const v = speedAtSec(cv.m, t), s = distanceAtSec(cv.m, t);
    c.fillStyle = colors.distance;
    c.beginPath();
    c.arc(x, yDistance(s, cv), 3.5, 0, 2 * Math.PI);
    c.fill();
    c.fillStyle = colors.speed;
    c.beginPath();
    c.arc(x, ySpeed(v, cv), 3.5, 0, 2 * Math.PI);
    c.fill();
    c.font = FONT;
    c.textBaseline = 'middle';
    const text = `${v.toFixed(2)} units/s · ${s.toFixed(2)} units`;
    const w = c.measureText(text).width + 10;
    const bx = x + 8 + w > width ? x - 8 - w : x + 8;
    c.fillStyle = colors.readoutBacking;
    c.fillRect(bx, plotTop, w, 16);
    c.fillStyle = colors.text;
    c.fillText(text, bx + 5, plotTop + 8.5);
  }

  // --- input: a speed point drags its speed, a key number chooses that key, elsewhere a drag
  // scrubs; the wheel and middle-drag are the panel's ---
  const keyLabelAt = (x: number, y: number): number =>
    !curves || y > TOP_PAD ? -1 : nearestTime(view, x, curves.arrivals, LABEL_HIT_PX);
  /** The key whose speed point is nearest (x, y) within POINT_HIT_PX; -1 when none (the later one on a tie). */
  const speedPointAt = (x: number, y: number): number => {
    const cv = curves;
    if (!cv) return -1;
    let best = -1, bestD = POINT_HIT_PX;
    for (let k = 0; k < cv.m.keyCount; k++) {
      const d = Math.hypot(view.timeToX(cv.arrivals[k]!) - x, ySpeed(cv.speeds[k]!, cv) - y);
      if (d <= bestD) { best = k; bestD = d; }
    }
    return best;
  };

  /** Up and down sets the key's speed (0.01 units/s, with Shift 0.001): one undo step, none when cancelled. */
  const beginSpeedDrag = (e: PointerEvent, from: { x: number; y: number }, key: number, max: number) => {
    api.selectKey(key);
    axisHeld = max;
    // Escape reaches the window wherever focus is; taken first, so nothing else acts on it.
    const onKey = (ev: KeyboardEvent) => {
      if (ev.key !== 'Escape') return;
      ev.preventDefault();
      ev.stopPropagation();
      panel.cancelDrag();
    };
    window.addEventListener('keydown', onKey, true);
    panel.beginDrag(e, {
      move: (p, ev) => {
        const per = ev.shiftKey ? 1000 : 100;
        const v = Math.round(yToValue(p.y, max, plotTop, plotBottom()) * per) / per;
        api.previewKeyField('speed', Math.min(LIMITS.maxSpeed, Math.max(0, v)));
      },
      end: (cancelled, moved) => {
        window.removeEventListener('keydown', onKey, true);
        axisHeld = undefined;
        if (moved) {
          if (cancelled) api.cancelKeyField();
          else api.commitKeyField();
        }
        panel.invalidate(true);
      },
    }, { from, thresholdPx: DRAG_PX, axis: 'y' });
  };

  top.addEventListener('pointerdown', (e) => {
    const { x, y } = panel.local(e);
    if (x < GUTTER_W || e.button !== 0) return;
    const k = keyLabelAt(x, y);
    if (k >= 0) { api.selectKey(k); return; }
    const point = speedPointAt(x, y);
    if (point >= 0 && curves) {
      if (curves.solved[point] === 1) api.selectKey(point);
      else beginSpeedDrag(e, { x, y }, point, curves.maxSpeed);
      return;
    }
    panel.beginScrub(e, x);
  });
  top.addEventListener('pointermove', (e) => {
    if (panel.dragging) return;
    const { x, y } = panel.local(e);
    const point = speedPointAt(x, y);
    top.style.cursor = point >= 0 ? (curves?.solved[point] === 1 ? 'not-allowed' : 'ns-resize') : keyLabelAt(x, y) >= 0 ? 'pointer' : 'default';
    top.title = point >= 0 && curves ? `Key ${point + 1}: ${formatNumber(curves.speeds[point]!)} units/s${curves.solved[point] === 1 ? ' (solved for a pin)' : ' — drag up or down to change'}` : '';
  });

  api.onChange((c) => {
    if (c.doc || c.selection) {
      resample();
      panel.invalidate(true);
    } else if (c.time) panel.timeChanged();
  });
  resample();
}
