// The status bar: the last action ("Add Cube 2", "Undo Move keyframe", "Exported scene.glb"),
// cleared a few seconds later so an old message is never taken for a new one. Messages quote
// names, so control and bidi characters are shown visibly (display-text.ts).
import { visibleLines } from './display-text.ts';

export const STATUS_CLEAR_MS = 4000;

export function createStatusLine(el: HTMLElement, clearAfterMs = STATUS_CLEAR_MS): (text: string) => void {
  let timer: ReturnType<typeof setTimeout> | undefined;
  return (text: string) => {
    el.textContent = visibleLines(text);
    if (timer !== undefined) clearTimeout(timer);
    timer = text === '' ? undefined : setTimeout(() => { el.textContent = ''; timer = undefined; }, clearAfterMs);
  };
}
