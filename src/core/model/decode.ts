// The bytes of a scene file as text, with one rule for the editor and the command line: UTF-8,
// with or without a byte order mark. UTF-16 and UTF-32 (recognised by their byte order marks) and
// byte sequences that are not UTF-8 are refused with a message that names the encoding or the
// byte, never decoded into replacement characters that then fail as "not valid JSON".
import { ROOT, SceneError } from './errors.ts';

export type DecodeResult = { readonly ok: true; readonly text: string } | { readonly ok: false; readonly error: SceneError };

const BOMS: readonly (readonly [readonly number[], string])[] = [
  [[0x00, 0x00, 0xfe, 0xff], 'UTF-32 (big-endian)'],
  [[0xff, 0xfe, 0x00, 0x00], 'UTF-32 (little-endian)'],
  [[0xfe, 0xff], 'UTF-16 (big-endian)'],
  [[0xff, 0xfe], 'UTF-16 (little-endian)'],
];

export function decodeSceneBytes(bytes: Uint8Array): DecodeResult {
  for (const [mark, name] of BOMS) {
    if (mark.every((b, i) => bytes[i] === b)) {
      return refuse(`the file is ${name} text; scene files are UTF-8: save it as UTF-8 and open it again`);
    }
  }
  try {
    // fatal: a broken sequence throws instead of turning into U+FFFD; ignoreBOM false drops a UTF-8 BOM.
    return { ok: true, text: new TextDecoder('utf-8', { fatal: true }).decode(bytes) };
  } catch {
    return refuse(`the file is not UTF-8 text (first bad byte at offset ${firstBadUtf8Byte(bytes)})`);
  }
}

const refuse = (message: string): DecodeResult => ({ ok: false, error: new SceneError(ROOT, message) });

/** Where UTF-8 decoding first fails: the offset of the sequence that cannot be read. */
function firstBadUtf8Byte(bytes: Uint8Array): number {
  let i = 0;
  while (i < bytes.length) {
    const b = bytes[i]!;
    const need = b < 0x80 ? 0 : b >= 0xc2 && b < 0xe0 ? 1 : b >= 0xe0 && b < 0xf0 ? 2 : b >= 0xf0 && b < 0xf5 ? 3 : -1;
    if (need < 0 || i + need >= bytes.length + (need === 0 ? 1 : 0)) return i;
    for (let k = 1; k <= need; k++) if ((bytes[i + k]! & 0xc0) !== 0x80) return i;
    i += need + 1;
  }
  return i;
}
