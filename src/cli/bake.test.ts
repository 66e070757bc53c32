import { execFileSync, spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseScene } from '../core/model/validate.ts';
import { SceneMotion } from '../core/motion/index.ts';
import { frameCount } from '../core/motion/index.ts';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => join(root, 'src', 'cli', 'fixtures', name);
const cli = (...args: string[]) => spawnSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), ...args], { encoding: 'utf8' });

function demo() {
  const result = parseScene(readFileSync(fixture('demo.inbetween.json'), 'utf8'));
  if (!result.ok) throw new Error('demo fixture must be valid');
  return result.scene;
}

describe('inbetween bake', () => {
  it('writes one CSV row per object per frame, f = 0 … ceil(duration · fps), objects in file order', () => {
    const scene = demo();
    const duration = new SceneMotion(scene.objects).durationSec;
    const out = execFileSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', fixture('demo.inbetween.json'), '--fps', '10'], { encoding: 'utf8' });
    const lines = out.trimEnd().split('\n');
    expect(lines[0]).toBe('frame,time,object,x,y,z,qx,qy,qz,qw');
    const frames = Math.ceil(duration * 10) + 1;
    expect(frameCount(duration, 10)).toBe(frames);
    expect(lines.length - 1).toBe(frames * scene.objects.length);
    const rows = lines.slice(1).map((l) => l.split(','));
    expect(rows.slice(0, scene.objects.length).map((r) => r[2])).toEqual(scene.objects.map((o) => o.id));
    for (const r of rows) {
      const n = r.slice(3).map(Number);
      expect(n.every(Number.isFinite)).toBe(true);
      expect(Math.hypot(n[3]!, n[4]!, n[5]!, n[6]!)).toBeCloseTo(1, 9);
    }
    // Frame 0 at the first keys, the last frame at the last keys.
    scene.objects.forEach((o, i) => {
      expect(rows[i]!.slice(3, 6).map(Number)).toEqual([...o.keyframes[0]!.position]);
      const last = rows[rows.length - scene.objects.length + i]!;
      expect(Number(last[1])).toBeCloseTo((frames - 1) / 10, 12);
      last.slice(3, 6).map(Number).forEach((v, a) => expect(v).toBeCloseTo(o.keyframes.at(-1)!.position[a]!, 9));
    });
  });

  it('writes JSON with the same samples', () => {
    const res = cli('bake', fixture('demo.inbetween.json'), '--format', 'json', '--fps', '4');
    expect(res.status).toBe(0);
    const json = JSON.parse(res.stdout);
    expect(json.fps).toBe(4);
    expect(json.frames.length).toBe(json.frameCount);
    expect(json.frames[0].poses.map((p: { object: string }) => p.object)).toEqual(demo().objects.map((o) => o.id));
  });

  it('refuses bad files and bad options with a message and exit 1, no stack trace', () => {
    for (const args of [
      ['bake', fixture('negative-speed.inbetween.json')],
      ['bake', fixture('zero-speed-segment.inbetween.json')],
      ['bake', fixture('demo.inbetween.json'), '--fps', 'fast'],
      ['bake', fixture('demo.inbetween.json'), '--format', 'xml'],
      ['bake', 'no-such-file.json'],
      ['bake'],
      ['explode'],
    ]) {
      const res = cli(...args);
      expect(res.status, args.join(' ')).toBe(1);
      expect(res.stderr.length).toBeGreaterThan(0);
      expect(res.stderr).not.toMatch(/\n\s+at /);
      expect(res.stdout).toBe('');
    }
    expect(cli('bake', fixture('negative-speed.inbetween.json')).stderr).toMatch(/keyframes\[\d+\]\.speed: must be a number from 0 to 1000/);
  });
});
