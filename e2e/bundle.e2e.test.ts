// The product ships no benchmark code: the chunks a visitor's browser loads for the editor (the
// entry scripts of index.html and export.html, their preloads and their static imports) carry
// nothing of bench/page-hooks.ts, which only `?bench` loads, from a chunk of its own.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const dist = fileURLToPath(new URL('../dist/', import.meta.url));
/** A name only the bench hooks use: the global they install. */
const MARKER = 'inbetweenBench';

/** Paths (relative to dist) of the chunks a page loads before anything is imported dynamically. */
function loadedChunks(page: string): string[] {
  const html = readFileSync(dist + page, 'utf8');
  const queue = [...html.matchAll(/<(?:script[^>]*\ssrc|link[^>]*rel="modulepreload"[^>]*\shref)="\/?([^"]+\.js)"/g)].map((m) => m[1] as string);
  const seen = new Set<string>();
  while (queue.length > 0) {
    const chunk = queue.pop() as string;
    if (seen.has(chunk)) continue;
    seen.add(chunk);
    const code = readFileSync(dist + chunk, 'utf8');
    const dir = chunk.slice(0, chunk.lastIndexOf('/') + 1);
    // Static imports only (`import ... from"./x.js"`, `import"./x.js"`); `import("./x.js")` is lazy.
    for (const m of code.matchAll(/(?:\bfrom|\bimport)\s*["']\.\/([^"']+\.js)["']/g)) queue.push(dir + (m[1] as string));
  }
  return [...seen];
}

describe('the production bundle', () => {
  it('loads no benchmark code on the editor page or the export page', () => {
    const chunks = [...loadedChunks('index.html'), ...loadedChunks('export.html')];
    expect(chunks.length).toBeGreaterThan(0);
    for (const chunk of chunks) {
      expect(readFileSync(dist + chunk, 'utf8').includes(MARKER), `${chunk} contains bench code`).toBe(false);
    }
  });

  it('keeps the bench hooks in a chunk of their own, for ?bench', () => {
    expect(existsSync(dist + 'assets')).toBe(true);
    const loaded = new Set(loadedChunks('index.html'));
    const withMarker = readdirSync(dist + 'assets').filter((f) => f.endsWith('.js') && readFileSync(`${dist}assets/${f}`, 'utf8').includes(MARKER));
    expect(withMarker.length).toBe(1);
    expect(loaded.has(`assets/${withMarker[0]}`)).toBe(false);
  });
});
