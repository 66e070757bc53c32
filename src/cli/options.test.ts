// Numeric options are plain decimals in the file's own ranges, the same for every command
// (issue 11, item 11): "0x10" is not 16, and export-gltf takes the fps that bake and the file take.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { BIN, ROOT } from '../../test-support/cli-scenes.ts';
import { parseCount, parseFps, parseOptions } from './options.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-options-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const demo = join(ROOT, 'src', 'cli', 'fixtures', 'demo.inbetween.json');
const cli = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });

const NOT_DECIMAL = ['0x10', '0b101', '0o17', '1e1', '2.5e1', 'Infinity', ' 25', '25 ', '+25', '', '.5', '25.', '1_0', '٢٥'];

describe('--fps', () => {
  it('accepts plain decimals from 1 to 240', () => {
    expect([parseFps('25'), parseFps('29.97'), parseFps('1'), parseFps('240'), parseFps('060')]).toEqual([25, 29.97, 1, 240, 60]);
  });

  it.each(NOT_DECIMAL)('refuses %j, which Number() would read', (text) => {
    expect(parseFps(text)).toBe(`--fps: must be a number from 1 to 240 (got ${JSON.stringify(text)})`);
  });

  it('refuses values outside the file\'s range and a missing value', () => {
    for (const text of ['0', '0.5', '240.01', '241', '1000']) expect(parseFps(text)).toMatch(/^--fps: must be a number from 1 to 240/);
    expect(parseFps(undefined)).toBe('--fps: must be a number from 1 to 240 (got nothing)');
  });

  it.each([
    ['bake', demo],
    ['export-gltf', demo, '-o', join(dir, 'out.glb')],
  ])('%s --fps=0x10 and --fps 1000: exit 1 with the message, nothing written', (...command) => {
    for (const fps of ['--fps=0x10', '--fps=1000', '--fps=1e1']) {
      const r = cli(...command, fps);
      expect(r.status, fps).toBe(1);
      expect(r.stderr.split('\n')[0]).toBe(`inbetween ${command[0]}: --fps: must be a number from 1 to 240 (got ${JSON.stringify(fps.slice(6))})`);
      expect(r.stdout).toBe('');
    }
  });
});

describe('--max-frames and the option grammar', () => {
  it('takes positive whole numbers in decimal digits only', () => {
    expect(parseCount('--max-frames', '5000000')).toBe(5_000_000);
    for (const text of ['0', '-1', '1.5', '0x10', '1e6', '010', ' 5', '99999999999999999999', undefined]) {
      expect(parseCount('--max-frames', text), String(text)).toMatch(/^--max-frames: must be a whole number of at least 1, in decimal digits \(got /);
    }
  });

  it('reads --name value, --name=value, short names, positionals and a lone "-"', () => {
    const names = { '-o': 'out', '--fps': 'fps' } as const;
    expect(parseOptions(['a', '--fps=25', '-o', 'x.glb', '-'], names)).toEqual({ values: { fps: '25', out: 'x.glb' }, positionals: ['a', '-'] });
    expect(parseOptions(['a', '--fps'], names)).toEqual({ values: { fps: undefined }, positionals: ['a'] });
    expect(parseOptions(['--loop'], names)).toBe('unknown option --loop');
    expect(parseOptions(['--toString'], names)).toBe('unknown option --toString');
  });
});
