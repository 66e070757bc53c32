// Object ▸ Scale key times…: the selected keys' times scaled by a typed factor around the first
// selected key (they get pins; docs/manual.md). One undo step; a refusal stays in the dialog.
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';

export function showScaleKeysDialog(api: EditorApi): HTMLDialogElement {
  const factor = h('input', { type: 'text', inputmode: 'decimal', value: '1', 'aria-label': 'Time scale factor' });
  const status = h('p', { role: 'status', class: 'video-status' }, '');
  const ok = h('button', { type: 'button' }, 'OK');
  const cancel = h('button', { type: 'button' }, 'Cancel');
  const n = api.selection.keys.length;
  const dialog = h('dialog', { class: 'dialog video-dialog', 'aria-label': 'Scale key times' },
    h('header', { class: 'dialog-head' }, h('h2', {}, 'Scale key times')),
    h('div', { class: 'dialog-body' },
      h('p', {}, `${n} selected key${n === 1 ? '' : 's'}: each arrives at first + (arrival − first) × factor, as a pin.`),
      h('label', { class: 'video-row' }, h('span', {}, 'Factor'), factor),
      status, h('div', { class: 'video-buttons' }, ok, cancel)));

  const apply = () => {
    const text = factor.value.trim();
    const value = Number(text);
    if (text === '' || !Number.isFinite(value)) {
      status.textContent = `Factor must be a number above 0 (got ${text === '' ? 'nothing' : text}).`;
      factor.focus();
      return;
    }
    const refusal = api.scaleSelectedKeys(value);
    if (refusal !== undefined) { status.textContent = refusal; return; }
    dialog.close();
  };
  ok.addEventListener('click', apply);
  factor.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); apply(); } });
  cancel.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
  factor.select();
  return dialog;
}
