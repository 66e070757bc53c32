import { execFileSync, spawnSync } from 'node:child_process';
import { linkSync, mkdtempSync, readFileSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { sceneJson, shell } from '../../test-support/cli-scenes.ts';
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
    const json = JSON.parse(res.stdout) as { fps: number; frameCount: number; frames: { poses: { object: string }[] }[] };
    expect(json.fps).toBe(4);
    expect(json.frames.length).toBe(json.frameCount);
    expect(json.frames[0]!.poses.map((p) => p.object)).toEqual(demo().objects.map((o) => o.id));
  });

  it('refuses bad files and bad options with a message and exit 1, no stack trace', () => {
    for (const args of [
      ['bake', fixture('negative-speed.inbetween.json')],
      ['bake', fixture('zero-speed-segment.inbetween.json')],
      ['bake', fixture('closed-standstill.inbetween.json')],
      ['bake', fixture('closed-too-long.inbetween.json')],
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
    // Refused as the validator words it, not as an internal error from the engine.
    expect(cli('bake', fixture('closed-standstill.inbetween.json')).stderr).toMatch(/objects\[0\]\.keyframes\[0\]\.speed: keys 3 and 0 both have speed 0/);
  });
});

describe('inbetween bake -o and --max-frames', () => {
  const dir = mkdtempSync(join(tmpdir(), 'inbetween-bake-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('-o FILE writes the same bytes as stdout, replacing the file, with a summary line', () => {
    const target = join(dir, 'poses.csv');
    writeFileSync(target, 'old');
    const res = cli('bake', fixture('demo.inbetween.json'), '--fps', '10', '-o', target);
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    const stdout = cli('bake', fixture('demo.inbetween.json'), '--fps', '10').stdout;
    expect(readFileSync(target, 'utf8')).toBe(stdout);
    expect(res.stdout).toBe(`${target}: 189 frames of 3 objects at 10 fps (csv), ${Buffer.byteLength(stdout)} bytes\n`);
    expect(readdirSync(dir).filter((n) => n.includes('poses'))).toEqual(['poses.csv']);
  });

  it('refuses an -o that is the input file, by name, symbolic link or hard link, leaving it as it was', () => {
    const input = join(dir, 'scene.inbetween.json');
    const text = readFileSync(fixture('demo.inbetween.json'), 'utf8');
    writeFileSync(input, text);
    symlinkSync(input, join(dir, 'sym.csv'));
    linkSync(input, join(dir, 'hard.csv'));
    for (const out of [input, join(dir, 'sym.csv'), join(dir, 'hard.csv'), join(dir, '.', 'scene.inbetween.json')]) {
      const res = cli('bake', input, '-o', out);
      expect(res.status, out).toBe(1);
      expect(res.stderr.trim()).toBe(`inbetween bake: the output ${JSON.stringify(out)} is the input file ${JSON.stringify(input)} (the same file on disk); nothing baked, choose another output name`);
      expect(readFileSync(input, 'utf8')).toBe(text);
    }
  });

  // 20 keys with a 3600 s hold each: 20 h, 1.8 million frames at the file's 25 fps.
  const longHolds = join(dir, 'long-holds.inbetween.json');
  writeFileSync(longHolds, sceneJson(1, 20, 3600));
  const duration = (() => {
    const r = parseScene(readFileSync(longHolds, 'utf8'));
    if (!r.ok) throw new Error('long-holds must be valid');
    return new SceneMotion(r.scene.objects).durationSec;
  })();
  const frames = frameCount(duration, 25);

  it('refuses more than 1,000,000 frames with the numbers and how to go past them', () => {
    expect(frames).toBeGreaterThan(1_000_000);
    const res = cli('bake', longHolds);
    expect(res.status).toBe(1);
    expect(res.stdout).toBe('');
    expect(res.stderr.trim().split('\n')).toEqual([
      `inbetween bake: ${longHolds} would write ${frames} frames (${duration} s at 25 fps), more than the cap of 1000000 frames; nothing baked`,
      `give --max-frames ${frames} to bake them all, or a lower --fps`,
    ]);
    expect(cli('bake', fixture('demo.inbetween.json'), '--max-frames', '100').stderr).toMatch(/would write 469 frames .*more than the cap of 100 frames/);
    expect(cli('bake', fixture('demo.inbetween.json'), '--max-frames', '0x10').stderr).toMatch(/^inbetween bake: --max-frames: must be a whole number of at least 1/);
  });

  it('bakes past the cap with --max-frames N', () => {
    const res = shell(['bake', longHolds, '--max-frames', String(frames)], '| head -c 1000');
    expect(res.status).toBe(0);
    expect(res.stdout.startsWith('frame,time,object,x,y,z,qx,qy,qz,qw\n0,0,cube-0,')).toBe(true);
    expect(cli('bake', fixture('demo.inbetween.json'), '--max-frames', '469').status).toBe(0);
  });
});
