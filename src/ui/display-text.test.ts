import { describe, expect, it } from 'vitest';
import { visibleLines, visibleText } from './display-text.ts';

describe('visibleText', () => {
  it('shows a right-to-left override and the other bidirectional controls as marks', () => {
    expect(visibleText('\u202Egnp.exe')).toBe('⟨U+202E⟩gnp.exe');
    expect(visibleText('a\u200Eb\u200Fc\u2066d\u2069\u061C')).toBe('a⟨U+200E⟩b⟨U+200F⟩c⟨U+2066⟩d⟨U+2069⟩⟨U+061C⟩');
  });

  it('shows control characters as their pictures and invisible ones as marks', () => {
    expect(visibleText('a\tb\nc\u0000\u007f')).toBe('a␉b␊c␀␡');
    expect(visibleText('\u0085\u200B\uFEFF\u2028')).toBe('⟨U+0085⟩⟨U+200B⟩⟨U+FEFF⟩⟨U+2028⟩');
  });

  it('leaves ordinary text alone, right-to-left scripts and emoji sequences (zero-width joiners) included', () => {
    for (const s of ['Cube 1', 'שלום', 'مرحبا', '👩‍👩‍👧', 'नमस्‍ते', '']) expect(visibleText(s)).toBe(s);
  });

  it('keeps the line breaks of a message, and marks the rest', () => {
    expect(visibleLines('objects[0].id: "\u202Eab"\nobjects[1]: bad\t')).toBe('objects[0].id: "⟨U+202E⟩ab"\nobjects[1]: bad␉');
  });
});
