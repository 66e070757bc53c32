// Numeric options are plain decimals in the file's own ranges, the same for every command
// (issue 11, item 11): "0x10" is not 16, and export-gltf takes the fps that bake and the file take.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { BIN, ROOT } from '../../test-support/cli-scenes.ts';
import { commandOptions, parseCount, parseFps, parseOptions } from './options.ts';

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

describe('the grammar on node:util parseArgs', () => {
  const names = { '-o': 'out', '--output': 'out', '--fps': 'fps' } as const;

  it('takes a value that starts with "-" for the option before it, so the option refuses it by its own rule', () => {
    expect(parseOptions(['--fps', '-5', 'a'], names)).toEqual({ values: { fps: '-5' }, positionals: ['a'] });
    expect(parseFps('-5')).toBe('--fps: must be a number from 1 to 240 (got "-5")');
    expect(parseOptions(['-o', '-'], names)).toEqual({ values: { out: '-' }, positionals: [] });
  });

  it('names an unknown option as it was typed: a short name glued to its value or to others is not ours', () => {
    expect(parseOptions(['-ofile.glb'], names)).toBe('unknown option -ofile.glb');
    expect(parseOptions(['-abc'], names)).toBe('unknown option -abc');
    expect(parseOptions(['-o=x.glb'], names)).toBe('unknown option -o=x.glb');
    expect(parseOptions(['--loop=3'], names)).toBe('unknown option --loop');
    expect(parseOptions(['-5'], names)).toBe('unknown option -5');
  });

  it('reads everything after -- as positional, a file named "-x.json" included', () => {
    expect(parseOptions(['-o', 'x.glb', '--', '-x.json', '--fps'], names)).toEqual({ values: { out: 'x.glb' }, positionals: ['-x.json', '--fps'] });
  });

  it('prints the usage for --help before --, and not for a file named --help after it', () => {
    const lines: string[] = [];
    const io = { stdout: (l: string) => lines.push(`out ${l}`), stderr: (l: string) => lines.push(`err ${l}`) };
    const parse = (args: readonly string[]) => parseOptions(args, names);
    expect(commandOptions('bake', 'usage: inbetween bake', ['a', '--help'], io, parse)).toBe(0);
    expect(commandOptions('bake', 'usage: inbetween bake', ['--', '--help'], io, parse)).toEqual({ values: {}, positionals: ['--help'] });
    expect(commandOptions('bake', 'usage: inbetween bake', ['--loop'], io, parse)).toBe(1);
    expect(lines).toEqual(['out usage: inbetween bake', 'err inbetween bake: unknown option --loop', 'err usage: inbetween bake']);
  });
});
