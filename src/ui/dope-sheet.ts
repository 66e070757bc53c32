// The dope sheet: a row per object in list order, a diamond at the moment each key is reached,
// holds as bars, a ruler in seconds and the playhead. Drawn on canvases and virtualised: only the
// rows in view are drawn, and only when the document, the selection, the view or the scroll
// changes. The canvases, the axis, the playhead, zoom, pan and seeking are time-panel.ts'.
import { LIMITS } from '../core/model/schema.ts';
import { keyArrivalSec } from '../core/motion/query.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { fitText } from './canvas.ts';
import { visibleText } from './display-text.ts';
import { formatSeconds, h, uniqueId } from './dom.ts';
import type { EditorApi, KeyAt } from './editor-api.ts';
import { DRAG_PX, GUTTER_W, KEY_ZOOM, ROW_H, RULER_H, RowAxis, canvasFont, snapSeconds } from './time-layout.ts';
import { beginTimeGrid, clipToPlot, createTimePanel, drawRuler, gridStep, gutterEdge, shadeOutside, type Point } from './time-panel.ts';
import type { TimeView } from './time-view.ts';
import { drawTypeMarker } from './type-marker.ts';

// The browser tests measure the dope sheet by these.
export { GUTTER_W, ROW_H, RULER_H };
const DIAMOND_R = 5;
/** How far from a diamond's centre a click still takes it. */
const HIT_PX = DIAMOND_R + 3;
const FONT_PX = 12;
const MAX_HOLD_SEC = LIMITS.maxHoldSec;
const rows = new RowAxis(RULER_H, ROW_H);

/** A diamond, or (end) the right end of its hold bar. */
interface Hit { readonly row: number; readonly key: number; readonly end: boolean }

export function createDopeSheet(root: HTMLElement, api: EditorApi, view: TimeView): void {
  const hintId = uniqueId('dope-hint');
  const hint = h('p', { id: hintId, class: 'visually-hidden' },
    'One row per object, a diamond where each key is reached, bars for holds. Click a diamond to choose its key; '
    + 'Shift-click adds keys to the selection or takes them out, Shift-drag on empty space boxes keys in, across objects. '
    + 'Drag a diamond sideways to pin its key to a new time (with Alt, every later key moves with it; with Shift, '
    + 'whole frames); drag the end of its hold bar to change how long the key holds (whole frames; with Shift, '
    + 'finer). Hold S and drag to scale the selected keys in time around the first of them. Escape cancels a drag. '
    + 'Click or drag elsewhere to move the playhead. Wheel scrolls the rows; Ctrl+wheel, or the wheel over the ruler, '
    + 'zooms the time; Shift+wheel or middle-drag pans. Keys: left and right arrows step a frame, up and down choose '
    + 'the object, plus and minus zoom, Home fits the whole scene.');
  const stack = h('div', { class: 'dope-stack' });
  const spacer = h('div', { class: 'dope-spacer', 'aria-hidden': 'true' });
  root.append(stack, spacer, hint);

  let shownSel = -2;
  /** The selected objects and keys by id, made again when the selection changes (drawRow reads them). */
  let selectedObjects = new Set<string>();
  let selectedKeys = new Map<string, Set<number>>();
  let shownSelection: unknown;
  const readSelection = () => {
    const sel = api.selection;
    if (sel === shownSelection) return;
    shownSelection = sel;
    selectedObjects = new Set(sel.objects);
    selectedKeys = new Map();
    for (const r of sel.keys) {
      let set = selectedKeys.get(r.object);
      if (!set) selectedKeys.set(r.object, set = new Set());
      set.add(r.key);
    }
  };
  const rowSelected = (r: number) => r === api.selectedIndex || (selectedObjects.size > 1 && selectedObjects.has(api.doc.objects[r]?.id ?? ''));
  const names = new Map<string, string>();
  const rowCount = () => api.doc.objects.length;
  const scrollTop = () => root.scrollTop;
  const rowTop = (row: number) => rows.rowTop(row, scrollTop());
  const updateSpacer = (heightPx: number) => { spacer.style.height = `${rows.spacerHeight(rowCount(), heightPx)}px`; };

  const panel = createTimePanel(root, api, view, {
    baseClass: 'dope-base', topClass: 'dope-top', host: stack,
    topAttrs: { tabindex: 0, role: 'application', 'aria-label': 'Dope sheet', 'aria-roledescription': 'dope sheet', 'aria-describedby': hintId },
    wheel: 'rows', headerH: RULER_H, setsAxisWidth: true, keepWhenHidden: false, measure: 'dope-sheet draw',
    drawBase,
    laidOut: (_w, hgt) => {
      stack.style.height = `${hgt}px`;
      updateSpacer(hgt);
    },
  });
  const { top, colors } = panel;

  function drawBase(c: CanvasRenderingContext2D): void {
    const { width, height } = panel;
    c.fillStyle = colors.bg;
    c.fillRect(0, 0, width, height);
    const { first, last } = rows.visible(scrollTop(), height, rowCount());
    const step = gridStep(view);
    readSelection();
    // Row backgrounds, then the grid, then what each row holds.
    for (let r = first; r <= last; r++) {
      c.fillStyle = rowSelected(r) ? colors.selection : r % 2 === 1 ? colors.rowAlt : colors.bg;
      c.fillRect(0, rowTop(r), width, ROW_H);
    }
    clipToPlot(c, RULER_H, width, height - RULER_H);
    // Before 0 and after the scene's end nothing moves: shaded.
    shadeOutside(c, panel, RULER_H, height, api.durationSec);
    beginTimeGrid(c, view, step, colors.grid, RULER_H, height);
    c.stroke();
    for (let r = first; r <= last; r++) drawRow(c, r, rowTop(r) + ROW_H / 2);
    c.restore();
    drawGutter(c, first, last);
    const n = rowCount();
    drawRuler(c, panel, step, RULER_H, n === 1 ? '1 object' : `${n.toLocaleString('en')} objects`, FONT_PX);
  }

  function drawRow(c: CanvasRenderingContext2D, row: number, cy: number): void {
    if (row >= api.motion.count) return;
    const m = api.motion.motion(row);
    const selected = rowSelected(row);
    const current = row === api.selectedIndex;
    const picked = selectedKeys.get(api.doc.objects[row]?.id ?? '');
    const many = picked !== undefined && api.selection.keys.length > 1;
    const width = panel.width;
    const t0 = view.xToTime(GUTTER_W - HIT_PX), t1 = view.xToTime(width + HIT_PX);
    // The travel: a thin line from the start to the object's end.
    const xa = Math.max(GUTTER_W - 1, view.timeToX(0)), xb = Math.min(width + 1, view.timeToX(m.durationSec));
    if (xb > xa) {
      c.fillStyle = selected ? colors.travelSelected : colors.travel;
      c.fillRect(xa, cy - 1, xb - xa, 2);
    }
    const keys = m.source.keyframes;
    const firstKey = firstKeyEndingAfter(m, t0);
    // Holds first, so the diamonds sit on top of them.
    c.fillStyle = selected ? colors.holdSelected : colors.hold;
    for (let k = firstKey; k < m.keyCount; k++) {
      const a = keyArrivalSec(m, k);
      if (a > t1) break;
      const hold = keys[k]?.hold ?? 0; // a closed path's repeated key 0 at the end has none
      if (hold > 0) {
        const x = view.timeToX(a), w = Math.max(1, hold * view.pxPerSec);
        c.fillRect(x, cy - 4, w, 8);
      }
    }
    // All diamonds of the row in one path; keys that land on one pixel are drawn once.
    c.fillStyle = selected ? colors.keySelected : colors.key;
    c.beginPath();
    let lastX = -Infinity, currentX = NaN;
    const chosen: number[] = [];
    for (let k = firstKey; k < m.keyCount; k++) {
      const a = keyArrivalSec(m, k);
      if (a > t1) break;
      const x = Math.round(view.timeToX(a));
      if (current && k === api.currentKey) { currentX = x; continue; }
      if (many && picked.has(k)) { chosen.push(x); continue; }
      if (x === lastX) continue;
      lastX = x;
      diamond(c, x, cy, DIAMOND_R);
    }
    c.fill();
    // The other selected keys: the accent, with a ring so they read apart from the current key.
    if (chosen.length > 0) {
      c.fillStyle = colors.accent;
      c.strokeStyle = colors.keySelected;
      c.lineWidth = 1;
      c.beginPath();
      for (const x of chosen) diamond(c, x, cy, DIAMOND_R);
      c.fill();
      c.stroke();
    }
    if (!Number.isNaN(currentX)) {
      c.fillStyle = colors.accent;
      c.beginPath();
      diamond(c, currentX, cy, DIAMOND_R + 1);
      c.fill();
    }
    drawPins(c, m, firstKey, t1, cy);
  }

  /** A pin over each key pinned to a time: its arrival is fixed, the speeds before it are solved. */
  function drawPins(c: CanvasRenderingContext2D, m: PreparedMotion, firstKey: number, t1: number, cy: number): void {
    const keys = m.keys; // the motion's keys: a closed path ends in key 0 again
    c.strokeStyle = c.fillStyle = colors.pin;
    c.lineWidth = 1.5;
    for (let k = firstKey; k < m.keyCount; k++) {
      if (keys[k]!.time === undefined) continue;
      const a = keyArrivalSec(m, k);
      if (a > t1) break;
      const x = Math.round(view.timeToX(a)) + 0.5;
      pin(c, x, cy);
    }
  }

  function drawGutter(c: CanvasRenderingContext2D, first: number, last: number): void {
    const height = panel.height;
    c.fillStyle = colors.panel;
    c.fillRect(0, RULER_H, GUTTER_W, height - RULER_H);
    c.font = canvasFont(FONT_PX);
    c.textBaseline = 'middle';
    const objects = api.doc.objects;
    for (let r = first; r <= last; r++) {
      const o = objects[r];
      if (!o) continue;
      const y = rowTop(r), cy = y + ROW_H / 2;
      if (rowSelected(r)) {
        c.fillStyle = colors.selection;
        c.fillRect(0, y, GUTTER_W, ROW_H);
      }
      drawTypeMarker(c, o.type, 15, cy, colors);
      c.fillStyle = colors.text;
      // Names are the user's text: drawn as text, never parsed.
      c.fillText(shortName(c, o.name), 28, cy + 0.5);
    }
    gutterEdge(c, panel, height);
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

  // --- input ---
  const rowAt = (y: number): number => rows.rowAt(y, scrollTop(), rowCount());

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
      const hold = keys[k]?.hold ?? 0; // a closed path's repeated key 0 at the end has none
      if (hold > 0) {
        const de = Math.abs(view.timeToX(a + hold) - x);
        // The diamond wins a tie: a short hold's end sits on it.
        if (de < bestD && de <= DRAG_PX) { best = { row, key: k, end: true }; bestD = de; }
      }
    }
    return best;
  };

  /** While a hold is dragged the view stands still, so the bar's end stays under the pointer. */
  let holding = false;
  /** Dragging a diamond or its hold bar's end sideways sets the hold: one undo step, none when cancelled. */
  const beginHoldDrag = (e: PointerEvent, start: Point, hit: Hit) => {
    const startHold = api.doc.objects[hit.row]?.keyframes[hit.key]?.hold ?? 0;
    holding = true;
    panel.beginDrag(e, {
      move: (p, ev) => {
        // Whole frames (or ms): dividing gives 0.12, not 0.12000000000000001.
        const raw = startHold + (p.x - start.x) / view.pxPerSec;
        api.previewKeyField('hold', Math.min(MAX_HOLD_SEC, Math.max(0, snapSeconds(raw, ev.shiftKey ? 1000 : api.doc.fps))));
      },
      end: (cancelled, moved) => {
        holding = false;
        if (moved) {
          if (cancelled) api.previewKeyField('hold', startHold);
          api.commitKeyField();
        }
        view.setDuration(api.durationSec);
      },
    }, { from: start, thresholdPx: DRAG_PX, axis: 'x' });
  };

  /**
   * Dragging a diamond sideways pins its key to the time under the pointer (Alt: the later keys
   * move with it; Shift: whole frames). One undo step; a time the pins cannot meet is not stored
   * and the status line says why.
   */
  const beginTimeDrag = (e: PointerEvent, start: Point, hit: Hit) => {
    const from = keyArrivalSec(api.motion.motion(hit.row), hit.key);
    // Shift-click (no drag) adds the key to the selection or takes it out; Shift-drag snaps.
    const toggle = e.shiftKey;
    let chosen = !toggle;
    holding = true;
    panel.beginDrag(e, {
      move: (p, ev) => {
        if (!chosen) { chosen = true; choose(hit); }
        const raw = from + (p.x - start.x) / view.pxPerSec;
        api.previewKeyTime(hit.row, hit.key, ev.shiftKey ? snapSeconds(raw, api.doc.fps) : raw, ev.altKey);
      },
      end: (cancelled, moved) => {
        holding = false;
        if (!moved && toggle && !cancelled) api.toggleKey(hit.row, hit.key);
        api.endTimeDrag(cancelled);
        view.setDuration(api.durationSec);
      },
    }, { from: start, thresholdPx: DRAG_PX, axis: 'x' });
  };

  /** The key alone becomes the selection, current, with its object. */
  const choose = (hit: Hit) => {
    // selectObject also ends a multi-selection on the same object.
    api.selectObject(hit.row);
    api.selectKey(hit.key);
  };

  /** With S held: the selected keys' times scale around the first of them as the pointer moves from where it was pressed. */
  const beginScaleDrag = (e: PointerEvent, start: Point) => {
    const anchor = firstSelectedArrival();
    const startSec = view.xToTime(start.x);
    if (anchor === undefined || Math.abs(startSec - anchor) * view.pxPerSec < DRAG_PX) {
      panel.beginDrag(e, { move: () => {}, end: () => {} });
      return;
    }
    holding = true;
    panel.beginDrag(e, {
      move: (p) => { api.previewScaleKeys((view.xToTime(p.x) - anchor) / (startSec - anchor)); },
      end: (cancelled) => {
        holding = false;
        api.endTimeDrag(cancelled);
        view.setDuration(api.durationSec);
      },
    }, { from: start, thresholdPx: DRAG_PX, axis: 'x' });
  };

  const firstSelectedArrival = (): number | undefined => {
    const objects = api.doc.objects;
    let best: number | undefined;
    const index = new Map<string, number>();
    for (const r of api.selection.keys) {
      let i = index.get(r.object);
      if (i === undefined) {
        i = objects[api.selectedIndex]?.id === r.object ? api.selectedIndex : objects.findIndex((o) => o.id === r.object);
        index.set(r.object, i);
      }
      if (i < 0 || i >= api.motion.count) continue;
      const a = keyArrivalSec(api.motion.motion(i), r.key);
      if (best === undefined || a < best) best = a;
    }
    return best;
  };

  /** Shift-drag on empty space: a box; the keys inside it join the selection, across objects. */
  const box = h('div', { class: 'dope-box', hidden: true, 'aria-hidden': 'true' });
  stack.append(box);
  const beginBox = (e: PointerEvent, start: Point) => {
    const show = (p: Point) => {
      box.hidden = false;
      const x0 = Math.min(start.x, p.x), y0 = Math.min(start.y, p.y);
      box.style.left = `${x0}px`;
      box.style.top = `${y0}px`;
      box.style.width = `${Math.abs(p.x - start.x)}px`;
      box.style.height = `${Math.abs(p.y - start.y)}px`;
    };
    let last = start;
    panel.beginDrag(e, {
      move: (p) => { last = p; show(p); },
      end: (cancelled, moved) => {
        box.hidden = true;
        if (!cancelled && moved) api.selectKeysIn(keysInBox(start, last), true);
      },
    }, { from: start, thresholdPx: DRAG_PX });
  };

  const keysInBox = (a: Point, b: Point): KeyAt[] => {
    const x0 = Math.min(a.x, b.x), x1 = Math.max(a.x, b.x);
    const r0 = rowAt(Math.max(RULER_H, Math.min(a.y, b.y))), r1 = rowAt(Math.max(a.y, b.y));
    const last = r1 < 0 ? rowCount() - 1 : r1;
    const out: KeyAt[] = [];
    if (r0 < 0) return out;
    const t0 = view.xToTime(x0 - DIAMOND_R);
    for (let row = r0; row <= last && row < api.motion.count; row++) {
      const m = api.motion.motion(row);
      for (let k = firstKeyEndingAfter(m, t0); k < m.keyCount; k++) {
        const x = view.timeToX(keyArrivalSec(m, k));
        if (x > x1 + DIAMOND_R) break;
        if (x >= x0 - DIAMOND_R) out.push({ object: row, key: k });
      }
    }
    return out;
  };

  /** S held down over the dope sheet while several keys are selected: a drag scales them in time. */
  let scaling = false;
  top.addEventListener('keydown', (e) => {
    if (e.key.toLowerCase() !== 's' || e.ctrlKey || e.metaKey || e.altKey || api.selection.keys.length < 2) return;
    scaling = true;
    e.preventDefault(); // not Stop (the S key's command elsewhere)
  });
  top.addEventListener('keyup', (e) => { if (e.key.toLowerCase() === 's') scaling = false; });
  top.addEventListener('blur', () => { scaling = false; });
  // Escape cancels a drag of this panel wherever the focus is; taken before the app's handler.
  window.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || !panel.dragging) return;
    e.preventDefault();
    e.stopPropagation();
    panel.cancelDrag();
  }, { capture: true });

  top.addEventListener('pointerdown', (e) => {
    const p = panel.local(e);
    if (e.button !== 0) return;
    if (scaling && p.x >= GUTTER_W) { beginScaleDrag(e, p); return; }
    const hit = hitAt(p.x, p.y);
    if (hit) {
      if (!(e.shiftKey && !hit.end)) choose(hit);
      if (hit.end) beginHoldDrag(e, p, hit);
      else beginTimeDrag(e, p, hit);
      return;
    }
    if (e.shiftKey && p.x >= GUTTER_W && p.y >= RULER_H) { beginBox(e, p); return; }
    if (p.x < GUTTER_W) {
      const row = rowAt(p.y);
      if (row >= 0 && row !== api.selectedIndex) api.selectObject(row);
      return;
    }
    panel.beginScrub(e, p.x);
  });
  top.addEventListener('pointermove', (e) => {
    if (panel.dragging) return;
    const { x, y } = panel.local(e);
    const hit = hitAt(x, y);
    top.style.cursor = hit?.end || (hit && !e.shiftKey) ? 'ew-resize' : hit || (x < GUTTER_W && rowAt(y) >= 0) ? 'pointer' : 'default';
    top.title = hit ? keyTitle(hit) : '';
  });

  const keyTitle = (hit: Hit): string => {
    const o = api.doc.objects[hit.row];
    const k = o?.keyframes[hit.key];
    if (!o || !k) return '';
    const at = formatSeconds(keyArrivalSec(api.motion.motion(hit.row), hit.key));
    return `${visibleText(o.name)}: key ${hit.key + 1} at ${at}, speed ${k.speed}${k.hold > 0 ? `, hold ${k.hold} s` : ''}`;
  };

  top.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || (e.shiftKey && e.key !== '+')) return;
    const frame = 1 / api.doc.fps;
    const px = view.timeToX(api.timeSec);
    const around = px >= GUTTER_W && px <= panel.width ? px : GUTTER_W + view.plotWidth / 2;
    let handled = true;
    switch (e.key) {
      case 'ArrowLeft': api.seek(Math.max(0, api.timeSec - frame)); break;
      case 'ArrowRight': api.seek(api.timeSec + frame); break;
      case 'ArrowUp': if (api.selectedIndex > 0) api.selectObject(api.selectedIndex - 1); break;
      case 'ArrowDown': if (api.selectedIndex < rowCount() - 1) api.selectObject(api.selectedIndex + 1); break;
      case '+': case '=': view.zoomAt(around, KEY_ZOOM); break;
      case '-': view.zoomAt(around, 1 / KEY_ZOOM); break;
      case 'Home': view.fit(); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  });

  root.addEventListener('scroll', () => panel.invalidate(true), { passive: true });

  /** Brings the selected object's row into view. */
  const reveal = () => {
    const r = api.selectedIndex;
    if (r < 0 || panel.height <= 0) return;
    const to = rows.revealScroll(r, root.scrollTop, panel.height);
    if (to !== root.scrollTop) root.scrollTop = to;
  };

  api.onChange((c) => {
    if (c.doc) {
      if (!holding) view.setDuration(api.durationSec);
      updateSpacer(panel.height);
    }
    if (c.selection && api.selectedIndex !== shownSel) {
      shownSel = api.selectedIndex;
      reveal();
    }
    if (c.doc || c.selection) panel.invalidate(true);
    else if (c.time) panel.timeChanged();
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

/** A pin stuck in above the diamond at (x, cy): a needle down to the diamond's top, a round head. */
function pin(c: CanvasRenderingContext2D, x: number, cy: number): void {
  c.beginPath();
  c.moveTo(x + 1, cy - DIAMOND_R);
  c.lineTo(x + 4, cy - DIAMOND_R - 3);
  c.stroke();
  c.beginPath();
  c.arc(x + 5, cy - DIAMOND_R - 4, 2.5, 0, 2 * Math.PI);
  c.fill();
}

/** The first key whose hold ends at or after tSec (arrival + hold never decreases along the keys). */
function firstKeyEndingAfter(m: PreparedMotion, tSec: number): number {
  const keys = m.source.keyframes;
  let lo = 0, hi = m.keyCount - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (keyArrivalSec(m, mid) + (keys[mid]?.hold ?? 0) < tSec) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
