// Finds where JSON text first breaks the grammar (RFC 8259), so a bad file gets the same
// "line 3, column 5" message in every engine (V8, SpiderMonkey and JavaScriptCore word
// JSON.parse errors differently, and V8 often gives no position at all). Iterative, so deeply
// nested input cannot overflow the stack. It only locates; JSON.parse still builds the value.

export interface JsonSyntaxError {
  readonly offset: number;
  readonly line: number;
  readonly column: number;
  readonly message: string;
}

type State = 'value' | 'firstValue' | 'key' | 'firstKey' | 'after';

const isWs = (c: string | undefined): boolean => c === ' ' || c === '\t' || c === '\n' || c === '\r';
const isDigit = (c: string | undefined): boolean => c !== undefined && c >= '0' && c <= '9';

/** The first syntax error in `text`, or null when `text` is valid JSON. */
export function locateJsonError(text: string): JsonSyntaxError | null {
  const stack: ('{' | '[')[] = [];
  let state: State = 'value';
  let i = 0;
  let afterComma = false;
  const fail = (at: number, message: string): JsonSyntaxError => located(text, at, message);
  for (;;) {
    while (isWs(text[i])) i++;
    const c = text[i];
    const commaBefore = afterComma;
    afterComma = false;
    if (state === 'after') {
      const top = stack[stack.length - 1];
      if (top === undefined) return c === undefined ? null : fail(i, `unexpected ${shown(text, i)} after the end of the value`);
      const close = top === '{' ? '}' : ']';
      if (c === ',') { i++; state = top === '{' ? 'key' : 'value'; afterComma = true; continue; }
      if (c === close) { stack.pop(); i++; continue; }
      if (c === undefined) return fail(i, `unexpected end of text; "${close}" is missing`);
      const hint = /["{[\dtfn-]/.test(c) ? ' (a missing comma?)' : '';
      return fail(i, `expected "," or "${close}" but found ${shown(text, i)}${hint}`);
    }
    if (state === 'key' || state === 'firstKey') {
      if (state === 'firstKey' && c === '}') { stack.pop(); i++; state = 'after'; continue; }
      if (c === undefined) return fail(i, 'unexpected end of text; a property name is missing');
      if (c !== '"') {
        const hint = c === '}' && commaBefore ? ' (a trailing comma?)' : c === "'" ? ' (JSON needs double quotes)' : '';
        return fail(i, `expected a property name in double quotes but found ${shown(text, i)}${hint}`);
      }
      const end = scanString(text, i);
      if (typeof end !== 'number') return end;
      i = end;
      while (isWs(text[i])) i++;
      if (text[i] !== ':') return fail(i, `expected ":" after the property name but found ${shown(text, i)}`);
      i++;
      state = 'value';
      continue;
    }
    // a value
    if (state === 'firstValue' && c === ']') { stack.pop(); i++; state = 'after'; continue; }
    if (c === undefined) return fail(i, i === 0 ? 'the text is empty' : 'unexpected end of text; a value is missing');
    if (c === '{' || c === '[') { stack.push(c); i++; state = c === '{' ? 'firstKey' : 'firstValue'; continue; }
    state = 'after';
    if (c === '"') {
      const end = scanString(text, i);
      if (typeof end !== 'number') return end;
      i = end;
    } else if (c === '-' || isDigit(c)) {
      const end = scanNumber(text, i);
      if (typeof end !== 'number') return end;
      i = end;
    } else if (text.startsWith('true', i)) i += 4;
    else if (text.startsWith('false', i)) i += 5;
    else if (text.startsWith('null', i)) i += 4;
    else {
      if (c === ']' || c === '}') {
        return fail(i, `unexpected ${shown(text, i)}: a value is missing${commaBefore ? ' (a trailing comma?)' : ''}`);
      }
      return fail(i, `unexpected ${shown(text, i)}${c === "'" ? ' (JSON needs double quotes)' : ''}`);
    }
  }
}

function scanString(text: string, start: number): number | JsonSyntaxError {
  let i = start + 1;
  for (;;) {
    const c = text[i];
    if (c === undefined) return located(text, start, 'this string is never closed');
    if (c === '"') return i + 1;
    if (c < ' ') return located(text, i, 'control character in a string (write it as an escape such as \\n)');
    if (c === '\\') {
      const e = text[i + 1];
      if (e === 'u') {
        if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) return located(text, i, 'bad \\u escape: needs 4 hex digits');
        i += 6;
        continue;
      }
      if (e === undefined || !'"\\/bfnrt'.includes(e)) {
        const what = e === undefined || e < ' ' ? 'a backslash before a control character' : `"\\${e}"`;
        return located(text, i, `bad escape ${what}`);
      }
      i += 2;
      continue;
    }
    i++;
  }
}

function scanNumber(text: string, start: number): number | JsonSyntaxError {
  const m = /-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?/y;
  m.lastIndex = start;
  const r = m.exec(text);
  if (r === null) return located(text, start, `bad number ${shown(text, start)}`);
  const end = start + r[0].length;
  const next = text[end];
  if (next !== undefined && /[\w.+-]/.test(next)) return located(text, start, `bad number ${shown(text, start)}`);
  return end;
}

/** The token at `i` for messages: a word or number as a whole, else one character. */
function shown(text: string, i: number): string {
  if (text[i] === '"') return 'a string';
  const word = /[\w.+-]+/y;
  word.lastIndex = i;
  const w = word.exec(text)?.[0] ?? text.slice(i, i + 1);
  return w === '' ? 'the end of the text' : JSON.stringify(w.length > 20 ? `${w.slice(0, 20)}…` : w);
}

function located(text: string, offset: number, message: string): JsonSyntaxError {
  let line = 1;
  let lineStart = 0;
  for (let k = text.indexOf('\n'); k !== -1 && k < offset; k = text.indexOf('\n', k + 1)) {
    line++;
    lineStart = k + 1;
  }
  return { offset, line, column: offset - lineStart + 1, message };
}
