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
  let shownTime = NaN;
  let shownDuration = NaN;
  const refresh = (c: { doc?: boolean; selection?: boolean }) => {
    const d = api.durationSec;
    const t = api.timeSec;
    const playing = api.playState === 'playing' || api.playState === 'playing-backward';
    // Text changes only when what it shows changes (centiseconds), so playback makes few strings.
    if (Math.round(t * 100) !== Math.round(shownTime * 100)) time.textContent = formatSeconds(t);
    if (d !== shownDuration) duration.textContent = formatSeconds(d);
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
  api.onChange((c) => { if (c.time || c.doc || c.player || c.selection) refresh(c); });
  refresh({ doc: true, selection: true });
}
