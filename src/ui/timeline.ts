// The timeline under the 3D view: a strip with the current time, the scrubber (ticks where the
// selected object reaches its keys), the player state, Fit and the speed-graph switch; under it the
// dope sheet and the speed graph on one shared time axis, in an area whose height the user drags.
import { createDopeSheet } from './dope-sheet.ts';
import { formatSeconds, h } from './dom.ts';
import { formatTime, nextTimeDisplay } from './time-format.ts';
import type { EditorApi } from './editor-api.ts';
import { createSpeedGraph } from './speed-graph.ts';
import { GUTTER_W } from './time-layout.ts';
import { TimeView } from './time-view.ts';

const STEPS = 10000;
const MIN_PANELS_PX = 72;
/** What the 3D view keeps at least when the timeline is dragged up. */
const MIN_VIEW_PX = 160;

export function createTimeline(root: HTMLElement, api: EditorApi): void {
  const time = h('output', { class: 'time', 'aria-label': 'Current time' });
  const duration = h('span', { class: 'duration', 'aria-label': 'Duration' });
  const scrubber = h('input', { type: 'range', class: 'scrubber', min: 0, max: STEPS, step: 1, value: 0, 'aria-label': 'Playhead' });
  const ticks = h('div', { class: 'ticks', 'aria-hidden': 'true' });
  const track = h('div', { class: 'track' }, ticks, scrubber);
  const state = h('span', { class: 'play-state', 'aria-live': 'polite' });
  const fit = h('button', { type: 'button', class: 'timeline-button', title: 'Show the whole scene (Home in the dope sheet)' }, 'Fit');
  fit.setAttribute('aria-label', 'Fit timeline');
  const graphToggle = h('button', { type: 'button', class: 'timeline-button', 'aria-pressed': 'true' }, 'Speed graph');
  graphToggle.setAttribute('aria-label', 'Show speed graph');
  // A click on the time switches seconds → frames → timecode (also in View ▸ Time display).
  const timeBox = h('span', { class: 'time-box', title: 'Click to show the time in seconds, frames or timecode' },
    time, h('span', { class: 'sep' }, ' / '), duration);
  timeBox.addEventListener('click', () => api.setTimeDisplay(nextTimeDisplay(api.timeDisplay)));
  const bar = h('div', { class: 'timeline-bar' }, timeBox, track, state, fit, graphToggle);

  const resizer = h('div', {
    class: 'timeline-resize', role: 'separator', tabindex: 0, 'aria-orientation': 'horizontal',
    'aria-label': 'Timeline height', title: 'Drag to resize the timeline',
  });
  const dope = h('div', { class: 'dope-sheet' });
  const graph = h('div', { class: 'speed-graph' });
  const panels = h('div', { class: 'timeline-panels' }, dope, graph);
  root.append(resizer, bar, panels);

  const view = new TimeView(GUTTER_W);
  createDopeSheet(dope, api, view);
  createSpeedGraph(graph, api, view);
  fit.addEventListener('click', () => view.fit());
  graphToggle.addEventListener('click', () => {
    const show = graph.hidden;
    graph.hidden = !show;
    graphToggle.setAttribute('aria-pressed', String(show));
  });
  makeResizable(resizer, panels);

  const toSec = () => (Number(scrubber.value) / STEPS) * api.durationSec;
  scrubber.addEventListener('input', () => api.seek(toSec()));

  let tickDoc: unknown;
  let tickSel = '';
  let shownTime = NaN;
  let shownDuration = NaN;
  let shownFormat = '';
  const refresh = (c: { doc?: boolean; selection?: boolean }) => {
    const d = api.durationSec;
    const t = api.timeSec;
    const playing = api.playState === 'playing' || api.playState === 'playing-backward';
    const display = api.timeDisplay, fps = api.doc.fps;
    const formatKey = `${display}@${fps}`;
    const reformat = formatKey !== shownFormat;
    shownFormat = formatKey;
    // Text changes only when what it shows changes (centiseconds), so playback makes few strings.
    if (reformat || Math.round(t * 100) !== Math.round(shownTime * 100)) time.textContent = formatTime(t, display, fps);
    if (reformat || d !== shownDuration) duration.textContent = formatTime(d, display, fps);
    shownTime = t;
    shownDuration = d;
    if (document.activeElement !== scrubber || playing) {
      scrubber.valueAsNumber = d > 0 ? Math.round((Math.min(t, d) / d) * STEPS) : 0;
    }
    // For screen readers: not sixty times a second while playing.
    if (!playing) scrubber.setAttribute('aria-valuetext', `${formatSeconds(t)} of ${formatSeconds(d)}`);
    if (state.textContent !== api.playState) state.textContent = api.playState;
    if (!c.doc && !c.selection) return;
    const sel = `${api.selectedIndex}:${api.currentKey}`;
    if (tickDoc !== api.doc || tickSel !== sel) {
      tickDoc = api.doc;
      tickSel = sel;
      ticks.replaceChildren(...api.keyTimes().map((kt, i) => {
        const tick = h('span', { class: `tick${i === api.currentKey ? ' current' : ''}` });
        tick.style.left = `${d > 0 ? (kt / d) * 100 : 0}%`;
        return tick;
      }));
    }
  };
  api.onChange((c) => { if (c.time || c.doc || c.player || c.selection || c.view) refresh(c); });
  refresh({ doc: true, selection: true });
}

/** Dragging the separator (or its arrow keys) sets the height of the dope sheet and graph area. */
function makeResizable(handle: HTMLElement, panels: HTMLElement): void {
  const limits = () => {
    const area = panels.parentElement?.parentElement;
    const max = area ? Math.max(MIN_PANELS_PX, area.clientHeight - MIN_VIEW_PX - (panels.parentElement.clientHeight - panels.clientHeight)) : 600;
    return { min: MIN_PANELS_PX, max };
  };
  const set = (px: number) => {
    const { min, max } = limits();
    const v = Math.round(Math.min(max, Math.max(min, px)));
    panels.style.height = `${v}px`;
    handle.setAttribute('aria-valuenow', String(v));
    handle.setAttribute('aria-valuemin', String(min));
    handle.setAttribute('aria-valuemax', String(max));
  };
  let startY = 0, startH = 0, dragging = false;
  handle.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    dragging = true;
    startY = e.clientY;
    startH = panels.clientHeight;
    handle.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  handle.addEventListener('pointermove', (e) => { if (dragging) set(startH - (e.clientY - startY)); });
  const end = () => { dragging = false; };
  handle.addEventListener('pointerup', end);
  handle.addEventListener('pointercancel', end);
  handle.addEventListener('keydown', (e) => {
    const step = e.key === 'ArrowUp' ? 24 : e.key === 'ArrowDown' ? -24 : 0;
    if (step === 0 || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    set(panels.clientHeight + step);
  });
  requestAnimationFrame(() => set(panels.clientHeight));
}
