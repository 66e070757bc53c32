// The user's text (object names, file names, messages that quote them) as the page shows it.
// A right-to-left override makes "\u202Egnp.exe" read "exe.png", and control or invisible
// characters hide what a name really is; so every place that shows such text shows them as
// visible marks, and isolates the name from the text around it (<bdi>, dir="auto"). The stored
// text never changes: this is only how it is drawn.

/**
 * Controls (C0, DEL, C1), the bidirectional formatting characters (marks, embeddings, overrides,
 * isolates), line and paragraph separators and the invisible characters that carry no shaping
 * (zero-width space, word joiner, invisible operators, byte order mark). Zero-width (non-)joiners
 * stay: emoji sequences and several scripts need them.
 */
// eslint-disable-next-line no-control-regex -- matching control characters is what it is for
const HIDDEN = /[\u0000-\u001f\u007f-\u009f\u061c\u200b\u200e\u200f\u2028-\u202e\u2060-\u2064\u2066-\u206f\ufeff]/g;
/** The same without the line feed: a message of several lines keeps them. */
// eslint-disable-next-line no-control-regex -- as above
const HIDDEN_IN_LINES = /[\u0000-\u0009\u000b-\u001f\u007f-\u009f\u061c\u200b\u200e\u200f\u2028-\u202e\u2060-\u2064\u2066-\u206f\ufeff]/g;

/** C0 controls and DEL have their own pictures (U+2400…U+2421); the others are written ⟨U+202E⟩. */
function mark(c: string): string {
  const code = c.charCodeAt(0);
  if (code < 0x20) return String.fromCharCode(0x2400 + code);
  if (code === 0x7f) return '\u2421';
  return `⟨U+${code.toString(16).toUpperCase().padStart(4, '0')}⟩`;
}

/** `text` with every hidden character replaced by a visible mark: "\u202Egnp.exe" → "⟨U+202E⟩gnp.exe". */
export function visibleText(text: string): string {
  HIDDEN.lastIndex = 0;
  return HIDDEN.test(text) ? text.replace(HIDDEN, mark) : text;
}

/** For messages (which quote names and ids): the same, but line feeds stay line breaks. */
export function visibleLines(text: string): string {
  HIDDEN_IN_LINES.lastIndex = 0;
  return HIDDEN_IN_LINES.test(text) ? text.replace(HIDDEN_IN_LINES, mark) : text;
}

/** A name for the DOM: visible marks, isolated from its neighbours and laid out in its own direction. */
export function nameElement(name: string, className?: string): HTMLElement {
  const el = document.createElement('bdi');
  if (className !== undefined) el.className = className;
  el.textContent = visibleText(name);
  return el;
}
