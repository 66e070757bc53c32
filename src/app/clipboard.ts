// Copy and paste of objects through the system clipboard, as scene file text (text/plain), so
// they go between tabs and into a text editor. Pasted text is read like a file: the same parser,
// migrations and checks, with every error and where it is.
import { formatSceneError } from '../core/model/errors.ts';
import { parseScene } from '../core/model/validate.ts';
import { serializeScene } from '../core/model/write.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { isTyping } from '../ui/dom.ts';
import type { Editor } from './editor.ts';

/** Errors listed in the message before "and N more". */
const SHOWN_ERRORS = 8;

/** A scene file holding just `objects` (with the scene's fps and version). */
export function clipText(doc: SceneDocument, objects: readonly SceneObject[]): string {
  return serializeScene({ ...doc, objects });
}

export type Clip = { readonly ok: true; readonly objects: readonly SceneObject[] } | { readonly ok: false; readonly message: string };

export function readClip(text: string): Clip {
  const r = parseScene(text);
  if (r.ok) return { ok: true, objects: r.scene.objects };
  const lines = r.errors.slice(0, SHOWN_ERRORS).map(formatSceneError);
  if (r.errors.length > SHOWN_ERRORS) lines.push(`… and ${r.errors.length - SHOWN_ERRORS} more`);
  return { ok: false, message: `Nothing pasted: the clipboard text is not an Inbetween scene.\n${lines.join('\n')}` };
}

/**
 * Ctrl+C / Ctrl+V outside text fields: the browser's own copy and paste events, which carry the
 * clipboard without asking for permission. Text selected on the page, fields and open dialogs
 * keep the browser's behaviour. Only a paste that a paste key started counts: on Linux a
 * middle-button press (which pans the dope sheet and zooms the view) pastes the primary selection.
 */
export function installClipboard(editor: Editor, refused: (message: string) => void): void {
  const ours = () => !isTyping(document.activeElement) && !document.querySelector('dialog[open]')
    && (document.getSelection()?.isCollapsed ?? true);
  let pasteKey = false;
  document.addEventListener('keydown', (e) => {
    const k = e.key.toLowerCase();
    pasteKey = ((e.ctrlKey || e.metaKey) && !e.altKey && !e.shiftKey && k === 'v') || (e.shiftKey && !e.ctrlKey && k === 'insert');
  }, true);
  document.addEventListener('pointerdown', () => { pasteKey = false; }, true);
  document.addEventListener('copy', (e) => {
    if (!ours() || !e.clipboardData) return;
    const text = editor.copyText();
    if (text === undefined) return;
    e.clipboardData.setData('text/plain', text);
    e.preventDefault();
  });
  document.addEventListener('paste', (e) => {
    const fromKey = pasteKey;
    pasteKey = false;
    if (!fromKey || !ours() || !e.clipboardData) return;
    e.preventDefault();
    const message = editor.pasteText(e.clipboardData.getData('text/plain'));
    if (message !== undefined) refused(message);
  });
}

/** Edit ▸ Copy from the menu: no copy event there, so the asynchronous clipboard API. */
export function copyToClipboard(editor: Editor, failed: (message: string) => void): void {
  const text = editor.copyText();
  if (text === undefined) return;
  navigator.clipboard.writeText(text).catch((e: unknown) => failed(`Could not copy: ${e instanceof Error ? e.message : String(e)}`));
}

/** Edit ▸ Paste from the menu (the browser may ask the user to allow reading the clipboard). */
export function pasteFromClipboard(editor: Editor, refused: (message: string) => void): void {
  navigator.clipboard.readText().then((text) => {
    const message = editor.pasteText(text);
    if (message !== undefined) refused(message);
  }, (e: unknown) => refused(`Nothing pasted: the clipboard could not be read (${e instanceof Error ? e.message : String(e)}). Ctrl+V pastes without asking.`));
}
