import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { browserProblem } from './chromium.ts';
import { checkParts, type PartFrames } from './concat.ts';
import { parseRenderArgs, parseSize } from './render.ts';

describe('render options', () => {
  it('defaults to 1280x720 and takes the format from the output name', () => {
    expect(parseRenderArgs(['s.json', '-o', 'out.webm', '--quiet'])).toMatchObject({ file: 's.json', out: 'out.webm', format: 'webm', width: 1280, height: 720, quiet: true, fps: undefined });
    expect(parseRenderArgs(['s.json', '-o', 'frames/'])).toMatchObject({ format: 'png' });
    expect(parseRenderArgs(['s.json', '-o', 'x', '--format', 'png', '--fps', '29.97', '--size', '320x180'])).toMatchObject({ format: 'png', fps: 29.97, width: 320, height: 180 });
  });

  it('refuses what it cannot do, saying which option and what it got', () => {
    expect(parseRenderArgs(['s.json', '-o', 'out.mov'])).toMatch(/^-o: cannot tell the format from "out.mov"/);
    expect(parseRenderArgs(['s.json'])).toMatch(/^no output given/);
    expect(parseRenderArgs(['-o', 'a.mp4'])).toBe('no scene file given');
    expect(parseRenderArgs(['s.json', '-o', 'a.mp4', '--frames', '0-3', '--part', '0/2'])).toMatch(/give one of them/);
    expect(parseRenderArgs(['s.json', '-o', 'a.mp4', '--camera'])).toBe('--camera: needs a value');
    expect(parseSize('1920x1080')).toEqual({ width: 1920, height: 1080 });
    for (const bad of ['1921x1080', '0x0', '1280*720', '08x10', '99999x2']) expect(parseSize(bad)).toMatch(/^--size: must be WIDTHxHEIGHT/);
  });
});

describe('concat checks', () => {
  const part = (path: string, first: number, end: number, more: Partial<PartFrames> = {}): PartFrames => ({
    path, codec: 'avc', codecString: 'avc1.640c0c', description: 'ab', width: 320, height: 180, fps: 25, first, end, ...more,
  });

  it('accepts parts that meet exactly', () => {
    expect(checkParts([part('a', 0, 17), part('b', 17, 34), part('c', 34, 51)])).toBeUndefined();
  });

  it('names the part that overlaps, leaves a gap or differs', () => {
    expect(checkParts([part('a', 0, 17), part('b', 16, 30)])).toBe("b: its frames 16-29 overlap a's frames 0-16");
    expect(checkParts([part('a', 0, 17), part('b', 19, 30)])).toMatch(/^b: a gap before it: frames 17-18 are in no part/);
    expect(checkParts([part('a', 0, 17), part('b', 17, 30, { width: 256 })])).toMatch(/^b: its size 256x180 differs/);
    expect(checkParts([part('a', 0, 17), part('b', 17, 30, { fps: 30 })])).toMatch(/^b: its frame rate 30 fps differs/);
    expect(checkParts([part('a', 0, 17), part('b', 17, 30, { codec: 'vp9', codecString: 'vp09.00.10.08' })])).toMatch(/^b: its codec vp9/);
    expect(checkParts([part('a', 0, 17), part('b', 17, 30, { description: 'cd' })])).toMatch(/^b: its encoder settings/);
  });
});

describe('finding Chromium', () => {
  it('says how to install one when the default is missing, and which --browser path failed', () => {
    expect(browserProblem('/no/such/chromium', false)).toMatch(/^inbetween render: no Chromium found at \/no\/such\/chromium\. Install one \(Debian\/Ubuntu: `sudo apt-get install chromium`.*--browser PATH$/);
    expect(browserProblem('/etc', true)).toMatch(/^inbetween render: --browser: no Chromium at "\/etc" \(not an executable file\)/);
    const plain = join(mkdtempSync(join(tmpdir(), 'inbetween-browser-')), 'chromium');
    writeFileSync(plain, 'not a program', { mode: 0o644 });
    expect(browserProblem(plain, true)).toMatch(/not an executable file/);
    expect(browserProblem(process.execPath, true)).toBeUndefined();
  });
});
