// The timeline strip under the 3D view: scrubber, current time, duration, and ticks where the
// selected object reaches its keys.
import { formatSeconds, h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';

const STEPS = 10000;

export function createTimeline(root: HTMLElement, api: EditorApi): void {
  const time = h('output', { class: 'time', 'aria-label': 'Current time' });
  const duration = h('span', { class: 'duration', 'aria-label': 'Duration' });
  const scrubber = h('input', { type: 'range', class: 'scrubber', min: 0, max: STEPS, step: 1, value: 0, 'aria-label': 'Playhead' });
  const ticks = h('div', { class: 'ticks', 'aria-hidden': 'true' });
  const track = h('div', { class: 'track' }, ticks, scrubber);
  const state = h('span', { class: 'play-state', 'aria-live': 'polite' });
  root.append(h('span', { class: 'time-box' }, time, h('span', { class: 'sep' }, ' / '), duration), track, state);

  const toSec = () => (Number(scrubber.value) / STEPS) * api.durationSec;
  scrubber.addEventListener('input', () => api.seek(toSec()));

  let tickDoc: unknown;
  let tickSel = '';
  const refresh = (c: { doc?: boolean; selection?: boolean }) => {
    const d = api.durationSec;
    time.textContent = formatSeconds(api.timeSec);
    duration.textContent = formatSeconds(d);
    if (document.activeElement !== scrubber || api.playState.startsWith('playing')) {
      scrubber.value = String(d > 0 ? Math.round((Math.min(api.timeSec, d) / d) * STEPS) : 0);
    }
    scrubber.setAttribute('aria-valuetext', `${formatSeconds(api.timeSec)} of ${formatSeconds(d)}`);
    state.textContent = api.playState;
    const sel = `${api.selectedIndex}:${api.currentKey}`;
    if ((c.doc || c.selection) && (tickDoc !== api.doc || tickSel !== sel)) {
      tickDoc = api.doc;
      tickSel = sel;
      ticks.replaceChildren(...api.keyTimes().map((t, i) => {
        const tick = h('span', { class: `tick${i === api.currentKey ? ' current' : ''}` });
        tick.style.left = `${d > 0 ? (t / d) * 100 : 0}%`;
        return tick;
      }));
    }
  };
  api.onChange((c) => { if (c.time || c.doc || c.player || c.selection) refresh(c); });
  refresh({ doc: true, selection: true });
}
