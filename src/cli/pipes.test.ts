// The real command line in pipes and redirects (issue 11, item 4): a slow reader gets every byte,
// in order, exactly as a redirect to a file does; a reader that quits early ends the command
// quietly; a write that fails is reported.
import { copyFileSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { ROOT, sceneJson, sh, shell, writeScene } from '../../test-support/cli-scenes.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-pipes-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const SLOW_READER = join(ROOT, 'test-support', 'slow-reader.mjs');
// Short relative names, so that 3000 of them fit on one command line (run in `dir`).
const demo = 'd.json';
copyFileSync(join(ROOT, 'src', 'cli', 'fixtures', 'demo.inbetween.json'), join(dir, demo));

// 200 objects at 50 fps: about 5 MB of CSV and 9 MB of JSON, far beyond a 64 KB pipe buffer.
const big = writeScene(dir, 'big.inbetween.json', sceneJson(200));
const broken = writeScene(dir, 'broken.inbetween.json', JSON.stringify({
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: Array.from({ length: 5000 }, () => ({ id: '', type: 'cube', keyframes: [{ position: [0, 0, 0] }] })),
}));

let n = 0;
/** What a reader taking 4 KB per millisecond receives, next to what `> file` receives. */
function throughSlowReader(args: string[], stream: 'stdout' | 'stderr') {
  const id = n++;
  const piped = join(dir, `piped-${id}`);
  const redirected = join(dir, `redirected-${id}`);
  const into = stream === 'stdout' ? '2>/dev/null' : '2>&1 >/dev/null';
  const slow = shell(args, `${into} | ${sh(process.execPath)} ${sh(SLOW_READER)} ${sh(piped)} 1`, dir);
  const file = shell(args, stream === 'stdout' ? `> ${sh(redirected)} 2>/dev/null` : `2> ${sh(redirected)} >/dev/null`, dir);
  return { slow, file, piped: readFileSync(piped), redirected: readFileSync(redirected) };
}

describe('output in a pipe with a slow reader', () => {
  it.each([
    ['bake csv', ['bake', big, '--fps', '50'], 'stdout', 4_000_000],
    ['bake json', ['bake', big, '--format', 'json', '--fps', '50'], 'stdout', 4_000_000],
    ['validate, many files', ['validate', ...Array<string>(3000).fill(demo)], 'stdout', 100_000],
    ['validate, many errors', ['validate', broken], 'stderr', 50_000],
  ] as const)('%s: every byte arrives, as with a redirect to a file', (_name, args, stream, atLeast) => {
    const r = throughSlowReader([...args], stream);
    expect(r.redirected.byteLength).toBeGreaterThan(atLeast);
    expect(r.piped.byteLength).toBe(r.redirected.byteLength);
    expect(r.piped.equals(r.redirected)).toBe(true);
    expect(r.slow.status).toBe(r.file.status);
  });

  it('ends quietly with exit 0 when the reader quits early (| head -c 100)', () => {
    for (const args of [['bake', big, '--fps', '50'], ['bake', big, '--format', 'json'], ['validate', ...Array<string>(3000).fill(demo)]]) {
      const r = shell(args, '| head -c 100 > /dev/null', dir);
      expect(r.stderr, args[0]).toBe('');
      expect(r.status, args[0]).toBe(0);
    }
  });

  it('exits 1 with a message when the output cannot be written (a full disk)', () => {
    const r = shell(['bake', big, '--fps', '50'], '> /dev/full');
    expect(r.status).toBe(1);
    expect(r.stderr.trim()).toBe('inbetween: cannot write the output: ENOSPC: no space left on device, write');
  });
});
