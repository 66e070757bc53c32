// The manual's pictures show in Help ▸ Manual: every picture docs/manual.md names is one Vite
// bundles (the docs/manual-*.png glob of markdown.ts), on a line of its own where the renderer
// takes it as a picture (an indented one would be read as part of a list item, as text).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PICTURE, pictureUrl } from './markdown.ts';

const manual = readFileSync(new URL('../../docs/manual.md', import.meta.url), 'utf8').split('\n');

describe('the manual\'s pictures', () => {
  const lines = manual.map((text, i) => ({ text, line: i + 1 })).filter((l) => l.text.includes(']('));
  const pictures = lines.filter((l) => /!\[/.test(l.text));

  it('are each on a line of their own, not indented', () => {
    expect(pictures.length).toBeGreaterThanOrEqual(4);
    for (const p of pictures) expect(PICTURE.test(p.text), `docs/manual.md:${p.line}: ${p.text.slice(0, 60)}`).toBe(true);
  });

  it('are all bundled, so none shows as its description only', () => {
    for (const p of pictures) {
      const file = PICTURE.exec(p.text.trim())?.[2] ?? '';
      expect(pictureUrl(file), `docs/manual.md:${p.line}: ${file} is not bundled (the glob takes docs/manual-*.png)`).toBeDefined();
    }
  });
});
