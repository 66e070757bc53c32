// Files without ease or time bake byte for byte as before version 2's timing fields (issue 13): the
// hashes were taken with the code of main at 24a679d (before them), by the same commands.
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => join(root, 'src', 'cli', 'fixtures', name);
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
];

describe('files without the timing fields', () => {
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
