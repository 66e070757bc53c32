// Persistent notices under the toolbar (not modal: the user keeps working): autosave is not
// saving, another tab saved newer work, a copy of other work is kept. Each is announced once
// (role="alert"), stays until what it says is no longer true, and its buttons are in the Tab order.
import { h } from './dom.ts';

export interface NoticeAction {
  readonly label: string;
  readonly run: () => void;
}

export type NoticeId = 'autosave-off' | 'tab-conflict' | 'autosave-copy';

/** Below the toolbar, in the page's flow: a notice pushes the panels down and covers nothing. */
const host = (): HTMLElement => {
  let el = document.getElementById('notices');
  if (!el) {
    el = h('div', { id: 'notices', class: 'notices' });
    (document.querySelector('header.top') ?? document.body).append(el);
  }
  return el;
};

/** Shows (or replaces) the notice `id`: a title, a text and its buttons. */
export function showNotice(id: NoticeId, title: string, text: string, actions: readonly NoticeAction[]): HTMLElement {
  const buttons = actions.map((a) => {
    const b = h('button', { type: 'button', class: 'dialog-button' }, a.label);
    b.addEventListener('click', () => a.run());
    return b;
  });
  const notice = h('section', { class: `notice notice-${id}`, role: 'alert', 'aria-label': title, 'data-notice': id },
    h('p', { class: 'notice-text' }, h('strong', {}, `${title} `), text),
    h('div', { class: 'notice-buttons' }, ...buttons));
  // Keys typed here are for its buttons, not the editor's shortcuts.
  notice.addEventListener('keydown', (e) => e.stopPropagation());
  const old = document.querySelector(`[data-notice="${id}"]`);
  if (old) old.replaceWith(notice);
  else host().append(notice);
  return notice;
}

export function hideNotice(id: NoticeId): void {
  document.querySelector(`[data-notice="${id}"]`)?.remove();
}
