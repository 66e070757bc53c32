// Edit ▸ Fit to duration…: the seconds the animation should last, and whether all objects or only
// the selected ones are retimed. The editor scales their speeds by one factor (exact: every travel
// time goes as 1/c) as one undo step; a refusal (a hold longer than the target, a speed past
// 1000) stays in the dialog beside the field, and nothing changes.
import { LIMITS } from '../core/model/schema.ts';
import { formatNumber, h, uniqueId } from './dom.ts';
import type { EditorApi } from './editor-api.ts';

export function showFitToDuration(api: EditorApi): HTMLDialogElement {
  const seconds = h('input', {
    type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', 'aria-label': 'Duration',
    value: formatNumber(api.durationSec),
  });
  const statusId = uniqueId('fit-status');
  seconds.setAttribute('aria-describedby', statusId);
  const name = uniqueId('fit-scope');
  const radio = (value: 'all' | 'selected', label: string, checked: boolean, enabled: boolean) => {
    const id = uniqueId('fit');
    const r = h('input', { type: 'radio', name, id, value });
    r.checked = checked;
    r.disabled = !enabled;
    return { input: r, element: h('span', { class: 'radio' }, r, h('label', { for: id }, label)) };
  };
  const hasSelection = api.selectedIndex >= 0;
  const all = radio('all', 'All objects', true, true);
  const selected = radio('selected', 'Selected objects', false, hasSelection);
  const status = h('p', { role: 'status', class: 'video-status', id: statusId }, '');
  const ok = h('button', { type: 'button' }, 'Fit');
  const cancel = h('button', { type: 'button' }, 'Cancel');
  const dialog = h('dialog', { class: 'dialog video-dialog', 'aria-label': 'Fit to duration' },
    h('header', { class: 'dialog-head' }, h('h2', {}, 'Fit to duration')),
    h('div', { class: 'dialog-body' },
      h('label', { class: 'video-row' }, h('span', {}, 'Duration (seconds)'), seconds),
      h('div', { class: 'video-row', role: 'radiogroup', 'aria-label': 'Objects to fit' }, all.element, selected.element),
      h('p', { class: 'video-note' }, 'Scales the speeds by one factor, so the animation lasts exactly this long. Pinned keys move with it.'),
      status, h('div', { class: 'video-buttons' }, ok, cancel)));

  const apply = () => {
    const text = seconds.value.trim().replace(',', '.');
    const sec = Number(text);
    if (text === '' || !/^[+-]?(\d+\.?\d*|\.\d+)$/.test(text) || !(sec > 0 && sec <= LIMITS.maxDurationSec)) {
      status.textContent = `The duration must be a number of seconds above 0 and at most ${LIMITS.maxDurationSec} (got ${text === '' ? 'nothing' : text.slice(0, 40)}).`;
      seconds.focus();
      return;
    }
    const refusal = api.fitToDuration(sec, selected.input.checked ? 'selected' : 'all');
    if (refusal !== undefined) {
      status.textContent = refusal;
      seconds.focus();
      return;
    }
    dialog.close();
  };
  ok.addEventListener('click', apply);
  seconds.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); apply(); } });
  cancel.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
  seconds.select();
  return dialog;
}
