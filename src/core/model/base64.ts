// Standard base64 (RFC 4648 §4, with padding) for the asset bytes in a scene file. Strict: any
// character outside the alphabet, a wrong length or a bad padding is refused (atob would skip
// white space and is not typed in core). Works the same in the browser, Node and workers.
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const VALUE = new Int16Array(128).fill(-1);
for (let i = 0; i < ALPHABET.length; i++) VALUE[ALPHABET.charCodeAt(i)] = i;

/** The decoded length of `text`, without decoding it (the limit is checked first). */
export function base64Length(text: string): number {
  const pad = text.endsWith('==') ? 2 : text.endsWith('=') ? 1 : 0;
  return (text.length / 4) * 3 - pad;
}

/** The bytes, or a sentence saying what is wrong with the text. */
export function decodeBase64(text: string): Uint8Array | string {
  if (text.length % 4 !== 0) return `is not base64: its length (${text.length}) is not a multiple of 4`;
  const pad = text.endsWith('==') ? 2 : text.endsWith('=') ? 1 : 0;
  const out = new Uint8Array(base64Length(text));
  const n = text.length - pad;
  let o = 0;
  for (let i = 0; i < n; i += 4) {
    const a = value(text, i), b = value(text, i + 1);
    const c = i + 2 < n ? value(text, i + 2) : 0, d = i + 3 < n ? value(text, i + 3) : 0;
    if ((a | b | c | d) < 0) {
      const at = [a, b, c, d].findIndex((v) => v < 0) + i;
      return `is not base64: character ${at} is ${JSON.stringify(text[at])}`;
    }
    const bits = (a << 18) | (b << 12) | (c << 6) | d;
    out[o++] = bits >> 16;
    if (o < out.length) out[o++] = (bits >> 8) & 255;
    if (o < out.length) out[o++] = bits & 255;
  }
  return out;
}

const value = (text: string, i: number): number => {
  const c = text.charCodeAt(i);
  return c < 128 ? (VALUE[c] as number) : -1;
};

const CODES = Uint8Array.from(ALPHABET, (c) => c.charCodeAt(0));
const ASCII = new TextDecoder('latin1');

export function encodeBase64(bytes: Uint8Array): string {
  // ASCII codes first, then one decode: 30× faster than adding up 4-character strings (2.4 s for
  // a 20 MB model).
  const out = new Uint8Array(Math.ceil(bytes.length / 3) * 4);
  const whole = bytes.length - (bytes.length % 3);
  let o = 0;
  for (let i = 0; i < whole; i += 3) {
    const bits = ((bytes[i] as number) << 16) | ((bytes[i + 1] as number) << 8) | (bytes[i + 2] as number);
    out[o++] = CODES[bits >> 18] as number;
    out[o++] = CODES[(bits >> 12) & 63] as number;
    out[o++] = CODES[(bits >> 6) & 63] as number;
    out[o++] = CODES[bits & 63] as number;
  }
  const rest = bytes.length - whole;
  if (rest > 0) {
    const a = bytes[whole] as number, b = rest === 2 ? (bytes[whole + 1] as number) : 0;
    const bits = (a << 16) | (b << 8);
    out[o++] = CODES[bits >> 18] as number;
    out[o++] = CODES[(bits >> 12) & 63] as number;
    out[o++] = rest === 2 ? (CODES[(bits >> 6) & 63] as number) : 61; // '='
    out[o] = 61;
  }
  // Every code is ASCII, which windows-1252 ("latin1" in the Encoding standard) maps to itself.
  return ASCII.decode(out);
}
