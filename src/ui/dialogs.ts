// Help dialogs: the user manual (bundled from docs/manual.md), the shortcut list and About.
import manual from '../../docs/manual.md?raw';
import { COMMANDS } from './commands.ts';
import { visibleLines, visibleText } from './display-text.ts';
import { h } from './dom.ts';
import { renderMarkdown } from './markdown.ts';

function showDialog(title: string, body: Node, cls = ''): void {
  const close = h('button', { type: 'button', class: 'dialog-close', 'aria-label': 'Close' }, '×');
  const dialog = h('dialog', { class: `dialog ${cls}`, 'aria-label': title },
    h('header', { class: 'dialog-head' }, h('h2', {}, title), close),
    h('div', { class: 'dialog-body' }, body));
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
}

export function showManual(): void {
  showDialog('User manual', renderMarkdown(manual), 'manual');
}

/** The menu bar's keys (menu-keyboard.ts), for the shortcut sheet. */
const MENU_KEYS: readonly (readonly [string, string])[] = [
  ['Go to the menu bar', 'Tab (to File)'],
  ['Open a menu', 'Enter, Space or ↓ (↑: at its last item)'],
  ['Next or previous item', '↓ ↑'],
  ['First or last item', 'Home End'],
  ['Next item starting with a letter', 'the letter'],
  ['Open a submenu (Export ▸, Show keyframes ▸, Camera ▸, Colour paths by ▸)', '→, Enter or Space'],
  ['Close a submenu', '← or Escape'],
  ['Next or previous menu', '→ ←'],
  ['Choose an item (focus goes back where it was)', 'Enter or Space'],
  ['Close the menu', 'Escape or Tab'],
];

export function showShortcuts(): void {
  const table = h('table', { class: 'shortcuts' }, h('tr', {}, h('th', {}, 'Command'), h('th', {}, 'Key'), h('th', {}, 'Where')));
  for (const c of COMMANDS) {
    if (!c.shortcut) continue;
    table.append(h('tr', {}, h('td', {}, c.label), h('td', {}, h('kbd', {}, c.shortcut)), h('td', {}, c.where ?? (c.viewOnly ? '3D view has focus' : 'anywhere but text fields'))));
  }
  const menus = h('table', { class: 'shortcuts', 'aria-label': 'Keys in menus' }, h('tr', {}, h('th', {}, 'In a menu'), h('th', {}, 'Key')));
  for (const [what, keys] of MENU_KEYS) menus.append(h('tr', {}, h('td', {}, what), h('td', {}, h('kbd', {}, keys))));
  showDialog('Keyboard shortcuts', h('div', {}, table, h('h3', {}, 'Menus'), menus));
}

export function showAbout(): void {
  showDialog('About Inbetween', h('div', {},
    h('p', {}, 'Inbetween is a keyframe path-animation editor for the browser.'),
    h('p', {}, 'It brings "The Animator" (a diploma thesis on keyframe animation along Hermite paths with arc-length timing) to today\'s standards.'),
    h('p', {}, 'Built with TypeScript and three.js. MIT licence.')));
}

/** Titles and texts quote file names, object names and ids: their hidden characters are shown (display-text.ts). */
export function showMessage(title: string, text: string): void {
  const p = h('pre', { class: 'message' });
  p.textContent = visibleLines(text);
  showDialog(visibleText(title), p);
}

/**
 * Our own confirm (not window.confirm: it blocks the page and tests cannot click it). The choice
 * runs inside the button's click, so what it starts (a file picker) has the user's activation.
 */
export function showConfirm(shownTitle: string, shownText: string, confirmLabel: string, onConfirm: () => void): void {
  const title = visibleText(shownTitle), text = visibleLines(shownText);
  const ok = h('button', { type: 'button', class: 'dialog-button primary' }, confirmLabel);
  const cancel = h('button', { type: 'button', class: 'dialog-button' }, 'Cancel');
  const dialog = h('dialog', { class: 'dialog confirm', 'aria-label': title, role: 'alertdialog' },
    h('header', { class: 'dialog-head' }, h('h2', {}, title)),
    h('div', { class: 'dialog-body' }, h('p', {}, text), h('div', { class: 'dialog-buttons' }, cancel, ok)));
  ok.addEventListener('click', () => { dialog.close(); onConfirm(); });
  cancel.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
  cancel.focus();
}
