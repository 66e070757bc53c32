// The dope sheet: a row per object in list order, a diamond at the moment each key is reached,
// holds as bars, a ruler in seconds and the playhead. Drawn on canvases and virtualised: only the
// rows in view are drawn, and only when the document, the selection, the view or the scroll
// changes. The playhead lives on a second canvas layered on top, so playback redraws one line.
import { LIMITS } from '../core/model/schema.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { begin, context2d, fitText, frameScheduler, localPoint, middleDragPans, readPalette, sizeCanvas, timeGridLines, wheelPixels } from './canvas.ts';
import { visibleText } from './display-text.ts';
import { formatSeconds, h, uniqueId } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { TimeView, formatTick, rulerStep } from './time-view.ts';

export const RULER_H = 24;
export const ROW_H = 22;
/** The name column; the speed graph's axis column has the same width so their times line up. */
export const GUTTER_W = 168;
const DIAMOND_R = 5;
/** How far from a diamond's centre a click still takes it. */
const HIT_PX = DIAMOND_R + 3;
const FONT = '12px system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif';
const ZOOM_PER_PX = 0.0025;

/** A diamond, or (end) the right end of its hold bar. */
interface Hit { readonly row: number; readonly key: number; readonly end: boolean }
/** How far the pointer must move before a press on a diamond becomes a hold drag. */
const DRAG_PX = 4;
const MAX_HOLD_SEC = LIMITS.maxHoldSec;

export function createDopeSheet(root: HTMLElement, api: EditorApi, view: TimeView): void {
  const colors = readPalette();
  const base = h('canvas', { class: 'dope-base', 'aria-hidden': 'true' });
  const hintId = uniqueId('dope-hint');
  const top = h('canvas', {
    class: 'dope-top', tabindex: 0, role: 'application', 'aria-label': 'Dope sheet',
    'aria-roledescription': 'dope sheet', 'aria-describedby': hintId,
  });
  const hint = h('p', { id: hintId, class: 'visually-hidden' },
    'One row per object, a diamond where each key is reached, bars for holds. Click a diamond to choose its key; '
    + 'drag a diamond or the end of its hold bar sideways to change how long the key holds (whole frames; with Shift, '
    + 'finer; Escape cancels). Click or drag elsewhere to move the playhead. Wheel scrolls the rows; Ctrl+wheel, or the wheel over the ruler, '
    + 'zooms the time; Shift+wheel or middle-drag pans. Keys: left and right arrows step a frame, up and down choose '
    + 'the object, plus and minus zoom, Home fits the whole scene.');
  const stack = h('div', { class: 'dope-stack' }, base, top);
  const spacer = h('div', { class: 'dope-spacer', 'aria-hidden': 'true' });
  root.append(stack, spacer, hint);
  const bctx = context2d(base), tctx = context2d(top);

  let width = 0, height = 0, dpr = 1;
  let baseDirty = true, topDirty = true;
  let shownSel = -2;
  const names = new Map<string, string>();

  const rowCount = () => api.doc.objects.length;
  const scrollTop = () => root.scrollTop;
  const rowTop = (row: number) => RULER_H + row * ROW_H - scrollTop();

  const draw = () => {
    if (width <= 0 || height <= 0) return;
    if (baseDirty) {
      const t0 = performance.now();
      drawBase();
      baseDirty = false;
      // One user-timing entry (DevTools, and the browser test's measurement), not a growing list.
      performance.clearMeasures('dope-sheet draw');
      performance.measure('dope-sheet draw', { start: t0, end: performance.now() });
    }
    if (topDirty) { drawTop(); topDirty = false; }
  };
  const schedule = frameScheduler(draw);
  const dirty = (all: boolean) => {
    if (all) baseDirty = true;
    topDirty = true;
    schedule();
  };

  function drawBase(): void {
    const c = bctx;
    begin(c, dpr);
    c.fillStyle = colors.bg;
    c.fillRect(0, 0, width, height);
    const count = rowCount();
    const first = Math.max(0, Math.floor((scrollTop()) / ROW_H));
    const last = Math.min(count - 1, Math.floor((scrollTop() + height - RULER_H) / ROW_H));
    const right = width;
    const step = rulerStep(view.pxPerSec, 64);
    const duration = api.durationSec;
    // Row backgrounds, then the grid, then what each row holds.
    for (let r = first; r <= last; r++) {
      const y = rowTop(r);
      c.fillStyle = r === api.selectedIndex ? '#2f4a78' : r % 2 === 1 ? '#191d23' : colors.bg;
      c.fillRect(0, y, right, ROW_H);
    }
    c.save();
    c.beginPath();
    c.rect(GUTTER_W, RULER_H, right - GUTTER_W, height - RULER_H);
    c.clip();
    // Before 0 and after the scene's end nothing moves: shaded.
    c.fillStyle = '#0008';
    const x0 = view.timeToX(0), xEnd = view.timeToX(duration);
    if (x0 > GUTTER_W) c.fillRect(GUTTER_W, RULER_H, x0 - GUTTER_W, height);
    if (xEnd < right) c.fillRect(xEnd, RULER_H, right - xEnd, height);
    c.strokeStyle = '#ffffff12';
    c.lineWidth = 1;
    c.beginPath();
    timeGridLines(c, view, step.major, RULER_H, height);
    c.stroke();
    for (let r = first; r <= last; r++) drawRow(c, r, rowTop(r) + ROW_H / 2);
    c.restore();
    drawGutter(c, first, last);
    drawRuler(c, step);
  }

  function drawRow(c: CanvasRenderingContext2D, row: number, cy: number): void {
    if (row >= api.motion.count) return;
    const m = api.motion.motion(row);
    const selected = row === api.selectedIndex;
    const t0 = view.xToTime(GUTTER_W - HIT_PX), t1 = view.xToTime(width + HIT_PX);
    // The travel: a thin line from the start to the object's end.
    const xa = Math.max(GUTTER_W - 1, view.timeToX(0)), xb = Math.min(width + 1, view.timeToX(m.durationSec));
    if (xb > xa) {
      c.fillStyle = selected ? '#8d9ab0' : '#5a6373';
      c.fillRect(xa, cy - 1, xb - xa, 2);
    }
    const keys = m.source.keyframes;
    const firstKey = firstKeyEndingAfter(m, t0);
    // Holds first, so the diamonds sit on top of them.
    c.fillStyle = selected ? '#6f9dff' : '#4c6fae';
    for (let k = firstKey; k < m.keyCount; k++) {
      const a = keyArrivalSec(m, k);
      if (a > t1) break;
      const hold = keys[k]!.hold;
      if (hold > 0) {
        const x = view.timeToX(a), w = Math.max(1, hold * view.pxPerSec);
        c.fillRect(x, cy - 4, w, 8);
      }
    }
    // All diamonds of the row in one path; keys that land on one pixel are drawn once.
    c.fillStyle = selected ? '#ffffff' : '#c3cad6';
    c.beginPath();
    let lastX = -Infinity, currentX = NaN;
    for (let k = firstKey; k < m.keyCount; k++) {
      const a = keyArrivalSec(m, k);
      if (a > t1) break;
      const x = Math.round(view.timeToX(a));
      if (selected && k === api.currentKey) { currentX = x; continue; }
      if (x === lastX) continue;
      lastX = x;
      diamond(c, x, cy, DIAMOND_R);
    }
    c.fill();
    if (!Number.isNaN(currentX)) {
      c.fillStyle = colors.accent;
      c.beginPath();
      diamond(c, currentX, cy, DIAMOND_R + 1);
      c.fill();
    }
  }

  function drawGutter(c: CanvasRenderingContext2D, first: number, last: number): void {
    c.fillStyle = colors.panel;
    c.fillRect(0, RULER_H, GUTTER_W, height - RULER_H);
    c.font = FONT;
    c.textBaseline = 'middle';
    const objects = api.doc.objects;
    for (let r = first; r <= last; r++) {
      const o = objects[r];
      if (!o) continue;
      const y = rowTop(r), cy = y + ROW_H / 2;
      if (r === api.selectedIndex) {
        c.fillStyle = '#2f4a78';
        c.fillRect(0, y, GUTTER_W, ROW_H);
      }
      c.fillStyle = o.type === 'cube' ? colors.cube : o.type === 'sphere' ? colors.sphere : colors.cone;
      c.beginPath();
      if (o.type === 'cube') c.rect(10, cy - 5, 10, 10);
      else if (o.type === 'sphere') c.arc(15, cy, 5.5, 0, 2 * Math.PI);
      else { c.moveTo(15, cy - 6); c.lineTo(21, cy + 5); c.lineTo(9, cy + 5); c.closePath(); }
      c.fill();
      c.fillStyle = colors.text;
      // Names are the user's text: drawn as text, never parsed.
      c.fillText(shortName(c, o.name), 28, cy + 0.5);
    }
    c.fillStyle = colors.line;
    c.fillRect(GUTTER_W - 1, 0, 1, height);
  }

  function shortName(c: CanvasRenderingContext2D, name: string): string {
    let s = names.get(name);
    if (s === undefined) {
      if (names.size > 4096) names.clear();
      s = fitText(c, visibleText(name), GUTTER_W - 36);
      names.set(name, s);
    }
    return s;
  }

  function drawRuler(c: CanvasRenderingContext2D, step: ReturnType<typeof rulerStep>): void {
    c.fillStyle = colors.panel;
    c.fillRect(0, 0, width, RULER_H);
    c.fillStyle = colors.line;
    c.fillRect(0, RULER_H - 1, width, 1);
    c.font = FONT;
    c.textBaseline = 'middle';
    c.fillStyle = colors.muted;
    const n = rowCount();
    c.fillText(n === 1 ? '1 object' : `${n.toLocaleString('en')} objects`, 10, RULER_H / 2);
    c.save();
    c.beginPath();
    c.rect(GUTTER_W, 0, width - GUTTER_W, RULER_H);
    c.clip();
    c.strokeStyle = colors.muted;
    c.beginPath();
    if (step.minor * view.pxPerSec >= 6) {
      for (let i = Math.ceil(view.startSec / step.minor); i * step.minor <= view.endSec; i++) {
        const x = Math.round(view.timeToX(i * step.minor)) + 0.5;
        c.moveTo(x, RULER_H - 5);
        c.lineTo(x, RULER_H - 1);
      }
    }
    for (let i = Math.ceil(view.startSec / step.major); i * step.major <= view.endSec; i++) {
      const x = Math.round(view.timeToX(i * step.major)) + 0.5;
      c.moveTo(x, RULER_H - 10);
      c.lineTo(x, RULER_H - 1);
    }
    c.stroke();
    c.fillStyle = colors.text;
    for (let i = Math.ceil(view.startSec / step.major); i * step.major <= view.endSec; i++) {
      const t = i * step.major;
      if (t < 0) continue;
      c.fillText(formatTick(t, step.decimals), Math.round(view.timeToX(t)) + 3, 8);
    }
    c.restore();
    c.fillStyle = colors.line;
    c.fillRect(GUTTER_W - 1, 0, 1, RULER_H);
  }

  function drawTop(): void {
    const c = tctx;
    begin(c, dpr);
    c.clearRect(0, 0, width, height);
    const x = Math.round(view.timeToX(api.timeSec)) + 0.5;
    if (x < GUTTER_W || x > width) return;
    c.strokeStyle = colors.accent;
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(x, RULER_H - 6);
    c.lineTo(x, height);
    c.stroke();
    c.fillStyle = colors.accent;
    c.beginPath();
    c.moveTo(x - 5, RULER_H - 9);
    c.lineTo(x + 5, RULER_H - 9);
    c.lineTo(x, RULER_H - 3);
    c.closePath();
    c.fill();
  }

  // --- input ---
  const rowAt = (y: number): number => {
    if (y < RULER_H) return -1;
    const r = Math.floor((y - RULER_H + scrollTop()) / ROW_H);
    return r >= 0 && r < rowCount() ? r : -1;
  };

  /** The diamond or hold end nearest (x, y) within HIT_PX, if any. */
  const hitAt = (x: number, y: number): Hit | undefined => {
    const row = rowAt(y);
    if (row < 0 || x < GUTTER_W || row >= api.motion.count) return undefined;
    const m = api.motion.motion(row);
    const keys = m.source.keyframes;
    let best: Hit | undefined, bestD = HIT_PX + 0.5;
    for (let k = firstKeyEndingAfter(m, view.xToTime(x - HIT_PX)); k < m.keyCount; k++) {
      const a = keyArrivalSec(m, k);
      const kx = view.timeToX(a);
      if (kx > x + HIT_PX) break;
      const d = Math.abs(kx - x);
      if (d <= bestD) { best = { row, key: k, end: false }; bestD = d; }
      const hold = keys[k]!.hold;
      if (hold > 0) {
        const de = Math.abs(view.timeToX(a + hold) - x);
        // The diamond wins a tie: a short hold's end sits on it.
        if (de < bestD && de <= DRAG_PX) { best = { row, key: k, end: true }; bestD = de; }
      }
    }
    return best;
  };

  const local = (e: MouseEvent) => localPoint(top, e);
  const seekAt = (x: number) => api.seek(Math.min(api.durationSec, Math.max(0, view.xToTime(x))));

  let drag: 'scrub' | 'hold' | undefined;
  middleDragPans(top, (dx) => view.panBy(dx));
  // A hold drag: the key's hold when it began, and whether the pointer has moved far enough yet.
  let startX = 0, startHold = 0, holdMoved = false;
  const holdAt = (x: number, fine: boolean): number => {
    const raw = startHold + (x - startX) / view.pxPerSec;
    // Whole frames (or ms): dividing gives 0.12, not 0.12000000000000001.
    const perSec = fine ? 1000 : api.doc.fps;
    return Math.min(MAX_HOLD_SEC, Math.max(0, Math.round(raw * perSec) / perSec));
  };
  const endHoldDrag = (cancel: boolean) => {
    if (drag !== 'hold') return;
    drag = undefined;
    if (holdMoved) {
      if (cancel) api.previewKeyField('hold', startHold);
      api.commitKeyField(); // one undo step for the whole drag (none when cancelled)
    }
    holdMoved = false;
    view.setDuration(api.durationSec); // the view was held still during the drag
  };
  top.addEventListener('pointerdown', (e) => {
    const { x, y } = local(e);
    if (e.button !== 0) return;
    const hit = hitAt(x, y);
    if (hit) {
      if (hit.row !== api.selectedIndex) api.selectObject(hit.row);
      api.selectKey(hit.key);
      drag = 'hold';
      startX = x;
      startHold = api.doc.objects[hit.row]?.keyframes[hit.key]?.hold ?? 0;
      holdMoved = false;
      top.setPointerCapture(e.pointerId);
      return;
    }
    if (x < GUTTER_W) {
      const row = rowAt(y);
      if (row >= 0 && row !== api.selectedIndex) api.selectObject(row);
      return;
    }
    drag = 'scrub';
    top.setPointerCapture(e.pointerId);
    seekAt(x);
  });
  top.addEventListener('pointermove', (e) => {
    const { x, y } = local(e);
    if (drag === 'scrub') { seekAt(x); return; }
    if (drag === 'hold') {
      if (!holdMoved && Math.abs(x - startX) < DRAG_PX) return;
      holdMoved = true;
      api.previewKeyField('hold', holdAt(x, e.shiftKey));
      return;
    }
    const hit = hitAt(x, y);
    top.style.cursor = hit?.end ? 'ew-resize' : hit || (x < GUTTER_W && rowAt(y) >= 0) ? 'pointer' : 'default';
    top.title = hit ? keyTitle(hit) : '';
  });
  const endDrag = () => {
    if (drag === 'hold') endHoldDrag(false);
    drag = undefined;
  };
  top.addEventListener('pointerup', endDrag);
  top.addEventListener('pointercancel', () => { endHoldDrag(true); drag = undefined; });

  const keyTitle = (hit: Hit): string => {
    const o = api.doc.objects[hit.row];
    const k = o?.keyframes[hit.key];
    if (!o || !k) return '';
    const at = formatSeconds(keyArrivalSec(api.motion.motion(hit.row), hit.key));
    return `${visibleText(o.name)}: key ${hit.key + 1} at ${at}, speed ${k.speed}${k.hold > 0 ? `, hold ${k.hold} s` : ''}`;
  };

  top.addEventListener('wheel', (e) => {
    const { x, y } = local(e);
    const dy = wheelPixels(e, e.deltaY), dx = wheelPixels(e, e.deltaX);
    if (e.ctrlKey || e.metaKey || y < RULER_H) {
      e.preventDefault();
      view.zoomAt(Math.max(GUTTER_W, x), Math.exp(-dy * ZOOM_PER_PX));
    } else if (e.shiftKey || Math.abs(dx) > Math.abs(dy)) {
      e.preventDefault();
      view.panBy(-(e.shiftKey && dx === 0 ? dy : dx));
    }
    // A plain vertical wheel scrolls the rows (the browser's own scrolling).
  }, { passive: false });

  top.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && drag === 'hold') {
      e.preventDefault();
      endHoldDrag(true);
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey || (e.shiftKey && e.key !== '+')) return;
    const frame = 1 / api.doc.fps;
    const px = view.timeToX(api.timeSec);
    const around = px >= GUTTER_W && px <= width ? px : GUTTER_W + view.plotWidth / 2;
    let handled = true;
    switch (e.key) {
      case 'ArrowLeft': api.seek(Math.max(0, api.timeSec - frame)); break;
      case 'ArrowRight': api.seek(api.timeSec + frame); break;
      case 'ArrowUp': if (api.selectedIndex > 0) api.selectObject(api.selectedIndex - 1); break;
      case 'ArrowDown': if (api.selectedIndex < rowCount() - 1) api.selectObject(api.selectedIndex + 1); break;
      case '+': case '=': view.zoomAt(around, 1.5); break;
      case '-': view.zoomAt(around, 1 / 1.5); break;
      case 'Home': view.fit(); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  });

  root.addEventListener('scroll', () => dirty(true), { passive: true });

  const layout = () => {
    const w = root.clientWidth, hgt = root.clientHeight;
    if (w !== width || hgt !== height) {
      width = w;
      height = hgt;
      stack.style.height = `${hgt}px`;
      dpr = sizeCanvas(base, w, hgt);
      sizeCanvas(top, w, hgt);
      view.setWidth(w);
    }
    spacer.style.height = `${Math.max(0, RULER_H + rowCount() * ROW_H - hgt)}px`;
    dirty(true);
  };
  new ResizeObserver(layout).observe(root);

  /** Brings the selected object's row into view. */
  const reveal = () => {
    const r = api.selectedIndex;
    if (r < 0 || height <= 0) return;
    const y = r * ROW_H, visible = height - RULER_H;
    if (y < root.scrollTop) root.scrollTop = y;
    else if (y + ROW_H > root.scrollTop + visible) root.scrollTop = y + ROW_H - visible;
  };

  view.onChange(() => dirty(true));
  api.onChange((c) => {
    if (c.doc) {
      // During a hold drag the view stands still, so the bar's end stays under the pointer.
      if (drag !== 'hold') view.setDuration(api.durationSec);
      spacer.style.height = `${Math.max(0, RULER_H + rowCount() * ROW_H - height)}px`;
    }
    if (c.selection && api.selectedIndex !== shownSel) {
      shownSel = api.selectedIndex;
      reveal();
    }
    if (c.doc || c.selection) dirty(true);
    else if (c.time) {
      topDirty = true;
      // While playing, the line is drawn at once (this runs inside the frame loop).
      if (!baseDirty) { drawTop(); topDirty = false; } else schedule();
    }
  });
  view.setDuration(api.durationSec);
}

function diamond(c: CanvasRenderingContext2D, x: number, y: number, r: number): void {
  c.moveTo(x, y - r);
  c.lineTo(x + r, y);
  c.lineTo(x, y + r);
  c.lineTo(x - r, y);
  c.closePath();
}

/** The first key whose hold ends at or after tSec (arrival + hold never decreases along the keys). */
function firstKeyEndingAfter(m: PreparedMotion, tSec: number): number {
  const keys = m.source.keyframes;
  let lo = 0, hi = m.keyCount - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (keyArrivalSec(m, mid) + keys[mid]!.hold < tSec) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
