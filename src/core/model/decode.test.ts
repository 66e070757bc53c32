import { describe, expect, it } from 'vitest';
import { decodeSceneBytes } from './decode.ts';

const utf8 = (s: string) => new TextEncoder().encode(s);

describe('decodeSceneBytes', () => {
  it('reads UTF-8 with and without a byte order mark', () => {
    expect(decodeSceneBytes(utf8('{"a":"é"}'))).toEqual({ ok: true, text: '{"a":"é"}' });
    expect(decodeSceneBytes(new Uint8Array([0xef, 0xbb, 0xbf, ...utf8('{}')]))).toEqual({ ok: true, text: '{}' });
  });

  it('refuses UTF-16 and UTF-32 naming the encoding', () => {
    const le = new Uint8Array([0xff, 0xfe, 0x7b, 0x00, 0x7d, 0x00]);
    const be = new Uint8Array([0xfe, 0xff, 0x00, 0x7b, 0x00, 0x7d]);
    const r1 = decodeSceneBytes(le), r2 = decodeSceneBytes(be);
    expect(r1.ok || String(r1.error)).toBe('(root): the file is UTF-16 (little-endian) text; scene files are UTF-8: save it as UTF-8 and open it again');
    expect(r2.ok || String(r2.error)).toMatch(/UTF-16 \(big-endian\)/);
    const r3 = decodeSceneBytes(new Uint8Array([0xff, 0xfe, 0, 0, 0x7b, 0, 0, 0]));
    expect(r3.ok || String(r3.error)).toMatch(/UTF-32 \(little-endian\)/);
  });

  it('refuses bytes that are not UTF-8, naming the first bad one', () => {
    const r = decodeSceneBytes(new Uint8Array([0x7b, 0x22, 0xe9, 0x22, 0x7d]));
    expect(r.ok || String(r.error)).toBe('(root): the file is not UTF-8 text (first bad byte at offset 2)');
    const cut = decodeSceneBytes(new Uint8Array([0x41, 0xe2, 0x82]));
    expect(cut.ok || String(cut.error)).toMatch(/offset 1\)/);
  });
});
