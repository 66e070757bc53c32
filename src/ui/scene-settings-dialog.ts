// File ▸ Scene settings…: the scene's fps (the one source for playback ticks, bake, glTF and video),
// its background colour and whether grid, axes and axis letters appear in exports. These are part
// of the document (version 2), so OK applies them as one undo step.
import { COLOR_PATTERN } from '../core/model/check-fields.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import { h } from './dom.ts';
import type { EditorApi, SceneSettings } from './editor-api.ts';

export function showSceneSettings(api: EditorApi): HTMLDialogElement {
  const doc = api.doc;
  const row = (text: string, control: HTMLElement) => h('label', { class: 'video-row' }, h('span', {}, text), control);
  const fps = h('input', { type: 'number', min: 1, max: 240, step: 'any', value: doc.fps, 'aria-label': 'Frames per second' });
  const background = h('input', { type: 'color', value: doc.background ?? DEFAULTS.background, 'aria-label': 'Background' });
  const helpers = h('input', { type: 'checkbox', 'aria-label': 'Show helpers in export' });
  helpers.checked = doc.exportHelpers ?? DEFAULTS.exportHelpers;
  const status = h('p', { role: 'status', class: 'video-status' }, '');
  const ok = h('button', { type: 'button' }, 'OK');
  const cancel = h('button', { type: 'button' }, 'Cancel');
  const dialog = h('dialog', { class: 'dialog video-dialog', 'aria-label': 'Scene settings' },
    h('header', { class: 'dialog-head' }, h('h2', {}, 'Scene settings')),
    h('div', { class: 'dialog-body' },
      row('Frames per second', fps), row('Background', background),
      h('label', { class: 'video-row' }, helpers, h('span', {}, 'Show helpers in export (grid, axes, axis letters)')),
      status, h('div', { class: 'video-buttons' }, ok, cancel)));

  ok.addEventListener('click', () => {
    const rate = Number(fps.value);
    if (fps.value.trim() === '' || !(rate >= 1 && rate <= 240)) {
      status.textContent = `Frames per second must be a number from 1 to 240 (got ${fps.value.trim() === '' ? 'nothing' : fps.value}).`;
      fps.focus();
      return;
    }
    if (!COLOR_PATTERN.test(background.value)) {
      status.textContent = `Background must be a colour #rrggbb (got ${background.value}).`;
      return;
    }
    const settings: SceneSettings = { fps: rate, background: background.value.toLowerCase(), exportHelpers: helpers.checked };
    api.setSceneSettings(settings);
    dialog.close();
  });
  cancel.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
  return dialog;
}
