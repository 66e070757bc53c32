// exceedsUtf8Bytes (validate.ts) counts a text's UTF-8 bytes without encoding it: against Node's
// own count (Buffer.byteLength, which writes a lone surrogate as U+FFFD, 3 bytes, as the file
// would be written) at every limit around the true size, for text of any Unicode.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { exceedsUtf8Bytes } from './validate.ts';

/** ASCII with runs of 2-, 3- and 4-byte characters and lone surrogates, so both branches are taken. */
const unit = fc.oneof(
  fc.constantFrom('a', '"', '{', '\n', 'é', 'ß', '€', '中', '😀', '\ud800', '\udfff', '\u0080', '\u07ff', '\u0800', '\uffff'),
  fc.string({ unit: 'binary', maxLength: 4 }),
);

describe('exceedsUtf8Bytes', () => {
  it('is true exactly when the text takes more UTF-8 bytes than the limit', () => {
    fc.assert(fc.property(fc.array(unit, { maxLength: 60 }), fc.integer({ min: -3, max: 3 }), (parts, off) => {
      const text = parts.join('');
      const bytes = Buffer.byteLength(text, 'utf8');
      for (const limit of [bytes + off, bytes - 1, bytes, text.length, Math.floor(text.length * 2.5)]) {
        if (limit < 0) continue;
        expect(exceedsUtf8Bytes(text, limit)).toBe(bytes > limit);
      }
    }), { numRuns: 3000 });
  });

  it('counts a pair of surrogates split across the end of a run, and runs between ASCII', () => {
    const text = `${'x'.repeat(10)}é😀${'y'.repeat(5)}\ud83d`;
    const bytes = Buffer.byteLength(text, 'utf8'); // 10 + 2 + 4 + 5 + 3
    expect(bytes).toBe(24);
    expect(exceedsUtf8Bytes(text, 23)).toBe(true);
    expect(exceedsUtf8Bytes(text, 24)).toBe(false);
  });
});
