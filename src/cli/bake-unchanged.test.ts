// Files without ease or time bake byte for byte as before version 2's timing fields (issue 13): the
// hashes were taken with the code of main at 24a679d (before them), by the same commands. Every
// valid version-1 fixture is here (src/cli/fixtures and e2e/fixtures), so "a version-1 file migrates
// and plays exactly as before" (issue 12) is checked on the whole set.
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseScene } from '../core/model/validate.ts';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => (name.startsWith('e2e/') ? join(root, name) : join(root, 'src', 'cli', 'fixtures', name));
const bake = (file: string, format: string) =>
  spawnSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', file, '--format', format], { encoding: 'utf8', maxBuffer: 1 << 28 });
const sha256 = (text: string) => createHash('sha256').update(text).digest('hex');

const BEFORE: [string, string, string][] = [
  ['timing-golden.inbetween.json', 'csv', '3100e0d3e2481fcd6ec05b53014193b2c5949d9b3c0c221a42a77cf766a0593e'],
  ['timing-golden.inbetween.json', 'json', 'bddd01d129c79f08a73edd3a519683309d5f4c2a5c61e08b7db6417a46927054'],
  ['demo.inbetween.json', 'csv', '3f34af8dfd0bdc1bf94ed05fd24fd1061e099d80f3f0c5e7419dd6fdaaa7b566'],
  ['demo.inbetween.json', 'json', 'b1c6d24320df0310342294cb336f007b5f7a22b2c3da7a1981e6fbb02c5f9816'],
  ['scale-color.inbetween.json', 'csv', 'db7e3d11c36f7e013e73639210badcf3b30991f8507c368eb8a5203965d0ea57'],
  ['scale-color.inbetween.json', 'json', 'ce421a4bf9c22b034c40b21c8975e4f70ae1c80485bcd88fb51a6a948a5ebb8d'],
  // The other valid version-1 fixtures, baked at 24a679d the same way.
  ['minimal.inbetween.json', 'csv', '4e3083f860879b4a75f53ca22caa05333a89e8fd3c7b13486c913cbcf6bdd38c'],
  ['minimal.inbetween.json', 'json', '5b07b3d7472644cd4c5357c77e31f020be09c9a7b6ec4adfaca3326d71a93683'],
  ['extra-fields.inbetween.json', 'csv', '15c8b7b826b18a1116a8768c9c6d06bdd46d7347fb80dd02037cbe6ab5ef27d2'],
  ['extra-fields.inbetween.json', 'json', '5092e637db2e54d048f4d9b43ffa19892547e1893224b286dd34d707ddaeada9'],
  ['e2e/fixtures/short.inbetween.json', 'csv', '772fd2e6c5955aa22bccf16166f9c795e628c7fa1fccf7037c9e4945fc5927d8'],
  ['e2e/fixtures/short.inbetween.json', 'json', 'cae6c24240bbfbabe3bd9193e8357a37a7623363ab0b12ab6682d6e8c9fe1a25'],
];

describe('files without the timing fields', () => {
  it('pins every valid version-1 fixture', () => {
    const dirs = [join(root, 'src', 'cli', 'fixtures'), join(root, 'e2e', 'fixtures')];
    const v1 = dirs.flatMap((d) => readdirSync(d).filter((f) => f.endsWith('.inbetween.json')).map((f) => join(d, f)))
      .filter((path) => {
        const r = parseScene(readFileSync(path, 'utf8'));
        return r.ok && (JSON.parse(readFileSync(path, 'utf8')) as { version: unknown }).version === 1;
      });
    expect(v1.length).toBeGreaterThan(0);
    for (const path of v1) {
      for (const format of ['csv', 'json']) expect(BEFORE.some(([f, fm]) => fixture(f) === path && fm === format), `${path} ${format}`).toBe(true);
    }
  });

  it.each(BEFORE)('%s bakes (%s) byte-identical to before ease and pins', (file, format, hash) => {
    const res = bake(fixture(file), format);
    expect(res.status).toBe(0);
    expect(sha256(res.stdout)).toBe(hash);
  });

  it('the hash does see the timing fields: the same file with ease smooth or a pin bakes differently', () => {
    const json = JSON.parse(readFileSync(fixture('timing-golden.inbetween.json'), 'utf8')) as { objects: { interpolation: Record<string, unknown>; keyframes: Record<string, unknown>[] }[] };
    json.objects[0]!.interpolation['ease'] = 'smooth';
    json.objects[1]!.keyframes[1]!['time'] = 4;
    const dir = mkdtempSync(join(tmpdir(), 'inbetween-unchanged-'));
    try {
      const file = join(dir, 'changed.inbetween.json');
      writeFileSync(file, JSON.stringify({ ...json, version: 2 }));
      const res = bake(file, 'csv');
      expect(res.stderr).toBe('');
      expect(sha256(res.stdout)).not.toBe(BEFORE[0]![2]);
    } finally {
      rmSync(dir, { recursive: true });
    }
  });
});
