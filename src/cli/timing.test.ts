import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { shell } from '../../test-support/cli-scenes.ts';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => join(root, 'src', 'cli', 'fixtures', name);
const cli = (...args: string[]) => spawnSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), ...args], { encoding: 'utf8' });

describe('inbetween timing', () => {
  it('prints per key arrival, departure (after the hold), the speed used and whether it was typed or solved, as JSON', () => {
    const res = cli('timing', fixture('pinned.inbetween.json'), '--format', 'json');
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    const rows = JSON.parse(res.stdout) as { object: string; key: number; arrival: number; departure: number; speed: number; speedFrom: string }[];
    expect(rows.map((r) => Object.keys(r))).toEqual(rows.map(() => ['object', 'key', 'arrival', 'departure', 'speed', 'speedFrom']));
    expect(rows.map((r) => [r.object, r.key, r.speedFrom])).toEqual([
      ['runner', 0, 'solved'], ['runner', 1, 'solved'], ['runner', 2, 'solved'], ['runner', 3, 'typed'],
      ['plain, "quoted"', 0, 'typed'], ['plain, "quoted"', 1, 'typed'],
    ]);
    // 20 units in 12 − 2 (hold) = 10 s: every speed of the run doubles; the pin holds to 1e-9 s.
    const [r0, r1, r2, r3, p0, p1] = rows;
    expect(r0!.arrival).toBe(0);
    expect(r1!.arrival).toBeCloseTo(5, 12);
    expect(r1!.departure - r1!.arrival).toBeCloseTo(2, 12);
    expect(Math.abs(r2!.arrival - 12)).toBeLessThanOrEqual(1e-9);
    for (const r of [r0, r1, r2]) expect(r!.speed).toBeCloseTo(2, 12);
    expect(r3!.speed).toBe(3);
    expect(r3!.arrival).toBeCloseTo(12 + 12 / 5, 9); // 6 units at speeds 2 → 3
    expect([p0!.arrival, p0!.departure, p1!.speed]).toEqual([0, 0, 2]);
    expect(p1!.arrival).toBeCloseTo(2, 12);
    expect(p1!.departure).toBeCloseTo(2.5, 12);
  });

  it('prints the same rows as CSV by default, ids quoted where needed', () => {
    const csv = cli('timing', fixture('pinned.inbetween.json'));
    expect(csv.status).toBe(0);
    const json = JSON.parse(cli('timing', fixture('pinned.inbetween.json'), '--format=json').stdout) as Record<string, unknown>[];
    const lines = csv.stdout.trimEnd().split('\n');
    expect(lines[0]).toBe('object,key,arrival,departure,speed,speedFrom');
    expect(lines.slice(1)).toEqual(json.map((r) => [
      String(r['object']).includes(',') ? `"${String(r['object']).replaceAll('"', '""')}"` : r['object'],
      r['key'], r['arrival'], r['departure'], r['speed'], r['speedFrom'],
    ].join(',')));
  });

  it('refuses bad options and bad files with a message and exit 1, no stack trace', () => {
    const bad = cli('timing', fixture('pinned.inbetween.json'), '--format', 'xml');
    expect(bad.status).toBe(1);
    expect(bad.stderr.split('\n').slice(0, 2)).toEqual([
      'inbetween timing: --format: must be json or csv (got "xml")', 'usage: inbetween timing FILE [--format json|csv]',
    ]);
    expect(cli('timing').stderr.split('\n')[0]).toBe('inbetween timing: no file given');
    expect(cli('timing', fixture('pinned.inbetween.json'), '--fps', '3').stderr.split('\n')[0]).toBe('inbetween timing: unknown option --fps');
    const file = cli('timing', fixture('negative-speed.inbetween.json'));
    expect(file.status).toBe(1);
    expect(file.stderr).toContain('.speed: must be a number from 0 to 1000');
    expect(file.stderr).not.toMatch(/\n\s+at /);
    const help = cli('timing', '--help');
    expect([help.status, help.stdout.trim()]).toEqual([0, 'usage: inbetween timing FILE [--format json|csv]']);
  });

  it('stops quietly when the reader quits (| head -1)', () => {
    const res = shell(['timing', fixture('pinned.inbetween.json')], '| head -1');
    expect([res.status, res.stdout, res.stderr]).toEqual([0, 'object,key,arrival,departure,speed,speedFrom\n', '']);
  });
});
