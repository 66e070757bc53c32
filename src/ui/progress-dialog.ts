// "Opening big.inbetween.json… 40 %" with Cancel: shown while a scene loads, so the page stays
// usable to look at and nothing can be edited into the scene that is about to be replaced. It
// appears only when the work takes longer than a moment (small files open without a flash).
import { visibleText } from './display-text.ts';
import { h } from './dom.ts';

export interface ProgressDialog {
  /** 0 … 1. */
  set: (fraction: number) => void;
  close(): void;
  /** The dialog element once it is shown (tests, focus). */
  readonly element: HTMLDialogElement;
}

export const SHOW_AFTER_MS = 150;
const SHOW_EVERY_MS = 100;

/** `title`: "Opening big.inbetween.json". Without `onCancel` there is no Cancel (and Escape does nothing). */
export function showProgress(shownTitle: string, onCancel?: () => void): ProgressDialog {
  const title = visibleText(shownTitle); // it quotes the file name
  const progress = h('progress', { max: 1, value: 0, 'aria-label': title });
  progress.style.width = '100%';
  const text = h('p', { class: 'progress-text' }, `${title}…`);
  const cancel = onCancel ? h('button', { type: 'button', class: 'dialog-button' }, 'Cancel') : undefined;
  const dialog = h('dialog', { class: 'dialog progress-dialog', 'aria-label': title },
    h('header', { class: 'dialog-head' }, h('h2', {}, title)),
    h('div', { class: 'dialog-body' }, text, progress, cancel ? h('div', { class: 'dialog-buttons' }, cancel) : undefined));
  let open = true;
  const close = () => {
    if (!open) return;
    open = false;
    clearTimeout(timer);
    clearTimeout(shownLater);
    if (dialog.open) dialog.close();
    dialog.remove();
  };
  cancel?.addEventListener('click', () => { close(); onCancel?.(); });
  // Escape on a modal dialog: Cancel where there is one, otherwise nothing.
  dialog.addEventListener('cancel', (e) => {
    e.preventDefault();
    if (cancel) cancel.click();
  });
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  const timer = setTimeout(() => {
    if (!open) return;
    document.body.append(dialog);
    dialog.showModal();
    cancel?.focus();
  }, SHOW_AFTER_MS);
  let shownPercent = -1;
  let wanted = 0, shownLater: ReturnType<typeof setTimeout> | undefined;
  // Written at most every SHOW_EVERY_MS, however many chunks arrive meanwhile: each write to the
  // bar costs the page a few milliseconds (style, accessibility), 100 times in a big open.
  const show = () => {
    shownLater = undefined;
    progress.value = wanted;
    const percent = Math.floor(wanted * 100);
    if (percent !== shownPercent) {
      shownPercent = percent;
      text.textContent = `${title}… ${percent} %`;
    }
  };
  return {
    element: dialog,
    set: (fraction) => {
      wanted = Math.max(0, Math.min(1, fraction));
      if (shownPercent < 0) show(); // the first at once: the dialog never shows without a figure
      else if (shownLater === undefined && open) shownLater = setTimeout(show, SHOW_EVERY_MS);
    },
    close,
  };
}
