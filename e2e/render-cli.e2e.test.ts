// `inbetween render` and `inbetween concat` as a user runs them: real processes, the system
// Chromium, ffprobe/ffmpeg to check what they wrote. Scenes are two seconds at 320×180 so the suite
// stays short; no timing is asserted.
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { launch } from './browser.ts';
import { openEditor, openSceneFile } from './helpers.ts';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const BIN = join(ROOT, 'bin', 'inbetween.mjs');
const SCENE = join(ROOT, 'e2e', 'fixtures', 'short.inbetween.json'); // 25 fps, frames 0-50
const dir = mkdtempSync(join(tmpdir(), 'inbetween-render-'));
const at = (name: string) => join(dir, name);
const SMALL = ['--size', '320x180'];

afterAll(() => rmSync(dir, { recursive: true, force: true }));

interface Run { code: number | null; signal: NodeJS.Signals | null; stdout: string; stderr: string }

function inbetween(args: readonly string[], options: { env?: Record<string, string>; onStderr?: (text: string, child: ReturnType<typeof spawn>) => void } = {}): Promise<Run> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [BIN, ...args], { cwd: ROOT, env: { ...process.env, ...options.env } });
    let stdout = '';
    let stderr = '';
    child.stdout.setEncoding('utf8');
    child.stderr.setEncoding('utf8');
    child.stdout.on('data', (d: string) => { stdout += d; });
    child.stderr.on('data', (d: string) => {
      stderr += d;
      options.onStderr?.(stderr, child);
    });
    child.on('error', reject);
    child.on('close', (code, signal) => resolve({ code, signal, stdout, stderr }));
  });
}

async function render(args: readonly string[]): Promise<Run> {
  const r = await inbetween(['render', SCENE, ...args]);
  expect(r.stderr).not.toMatch(/failed|internal error/);
  expect(r.code).toBe(0);
  return r;
}

/** Renders `file` unless an earlier test already did (so that one test can run alone with -t). */
async function ensure(file: string, args: readonly string[]): Promise<void> {
  if (!existsSync(at(file))) await render([...args, '-o', at(file)]);
}

interface Probe { codec: string; width: number; height: number; frames: number; pts: number[]; duration: number }

function probe(file: string): Probe {
  const s = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-count_frames',
    '-show_entries', 'stream=codec_name,width,height,nb_read_frames', '-show_entries', 'format=duration', '-of', 'json', file], { encoding: 'utf8' })) as
    { streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[]; format: { duration: string } };
  const pts = execFileSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-show_entries', 'packet=pts_time', '-of', 'csv=p=0', file], { encoding: 'utf8' })
    .trim().split('\n').map(Number).sort((a, b) => a - b);
  const v = s.streams[0]!;
  return { codec: v.codec_name, width: v.width, height: v.height, frames: Number(v.nb_read_frames), pts, duration: Number(s.format.duration) };
}

/** Every decoded frame as 8-bit grey, one after another. */
const decodeGray = (file: string): Buffer => execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'rawvideo', '-pix_fmt', 'gray', '-'], { maxBuffer: 1 << 28 });

function meanDifference(a: Buffer, b: Buffer): number {
  expect(a.length).toBe(b.length);
  let sum = 0;
  for (let i = 0; i < a.length; i++) sum += Math.abs(a[i]! - b[i]!);
  return sum / a.length;
}

function expectFrames(p: Probe, first: number, count: number, fps: number): void {
  expect(p.frames).toBe(count);
  expect(p.pts).toHaveLength(count);
  p.pts.forEach((t, i) => expect(t).toBeCloseTo((first + i) / fps, 3));
}

describe('inbetween render', () => {
  it('renders the whole scene as MP4, WebM and AVI with the frame rule’s frames', async () => {
    for (const format of ['mp4', 'webm', 'avi'] as const) {
      const r = await render([...SMALL, '-o', at(`full.${format}`)]);
      expect(r.stderr).toContain('frames 0-50 (51)');
      const p = probe(at(`full.${format}`));
      expect(p.codec).toBe({ mp4: 'h264', webm: 'vp9', avi: 'mjpeg' }[format]);
      expect([p.width, p.height]).toEqual([320, 180]);
      expect(p.frames).toBe(51);
      expect(p.duration).toBeCloseTo(51 / 25, 1);
    }
    expectFrames(probe(at('full.mp4')), 0, 51, 25);
    // Not only black: the objects are drawn (the cube is lit, the background is dark).
    const frame0 = decodeGray(at('full.mp4')).subarray(0, 320 * 180);
    expect(Math.max(...frame0)).toBeGreaterThan(100);
  });

  it('PNG frames 0-99 in one process are byte-identical to 0-49 and 50-99 in two', async () => {
    // At 50 fps the scene has frames 0-100.
    await render([...SMALL, '--fps', '50', '--frames', '0-99', '--format', 'png', '-o', at('png-one/')]);
    await render([...SMALL, '--fps', '50', '--frames', '0-49', '--format', 'png', '-o', at('png-two')]);
    await render([...SMALL, '--fps', '50', '--frames', '50-99', '--format', 'png', '-o', at('png-two')]);
    const one = readdirSync(at('png-one')).sort();
    expect(one).toHaveLength(100);
    expect(one[0]).toBe('frame-0000.png');
    expect(one[99]).toBe('frame-0099.png');
    expect(readdirSync(at('png-two')).sort()).toEqual(one);
    for (const name of one) expect(readFileSync(join(at('png-two'), name)).equals(readFileSync(join(at('png-one'), name))), name).toBe(true);
    // Frames differ over time: the animation is in them.
    expect(readFileSync(join(at('png-one'), one[0]!)).equals(readFileSync(join(at('png-one'), one[99]!)))).toBe(false);
  });

  it('refuses a bad scene with the validator’s located errors and writes nothing', async () => {
    const bad = at('bad.inbetween.json');
    writeFileSync(bad, JSON.stringify({ format: 'inbetween.scene', version: 1, objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [0, 0, 0], speed: -2 }] }] }));
    const r = await inbetween(['render', bad, '-o', at('bad.mp4')]);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('objects[0].keyframes[0].speed: must be a number from 0 to');
    expect(r.stderr).toContain('invalid (1 error), nothing rendered');
    expect(existsSync(at('bad.mp4'))).toBe(false);
  });

  it('refuses bad options, an unknown camera, an unwritable output and a missing browser, each with a message', async () => {
    const cases: [string[], RegExp][] = [
      [['--size', '321x180'], /--size: must be WIDTHxHEIGHT in even whole pixels .*got "321x180"/],
      [['--fps', '0x19'], /--fps: must be a number from/],
      [['--frames', '40-60'], /--frames: the scene has frames 0-50 at this frame rate \(got "40-60"\)/],
      [['--frames', '9-3'], /--frames: the first frame comes after the last/],
      [['--part', '3/3'], /--part: must be INDEX\/COUNT/],
      [['--format', 'gif'], /--format: must be one of mp4, webm, avi, png \(got "gif"\)/],
      [['--speed', '2'], /unknown option --speed/],
      [['--camera', 'Main'], /--camera: the scene has no camera named "Main"/],
      [['--browser', at('no-such-chromium')], /--browser: no Chromium at .*no-such-chromium.*apt-get install chromium.*--browser PATH/],
    ];
    for (const [args, message] of cases) {
      const r = await inbetween(['render', SCENE, '-o', at('opt.mp4'), ...args]);
      expect(r.code, args.join(' ')).toBe(1);
      expect(r.stderr).toMatch(message);
    }
    const r = await inbetween(['render', SCENE, '-o', join(dir, 'missing-folder', 'x.mp4')]);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/missing-folder\/x\.mp4: cannot write the output: no such folder; nothing rendered/);
    mkdirSync(at('a-folder.mp4'));
    const folder = await inbetween(['render', SCENE, '-o', at('a-folder.mp4')]);
    expect(folder.code).toBe(1);
    expect(folder.stderr).toMatch(/a-folder\.mp4: cannot write the output: it is a folder/);
    expect(existsSync(at('opt.mp4'))).toBe(false);
  });

  it('Ctrl+C stops the render and leaves no file under the final name, nor a temporary one', async () => {
    mkdirSync(at('stop'));
    for (const signal of ['SIGINT', 'SIGTERM'] as const) {
      let sent = false;
      // At 100 fps the scene has 201 frames: the signal comes while frames are being drawn.
      const r = await inbetween(['render', SCENE, ...SMALL, '--fps', '100', '-o', at('stop/out.mp4')], {
        onStderr: (text, child) => {
          if (!sent && /render: \d+\/201 frames/.test(text)) {
            sent = true;
            child.kill(signal);
          }
        },
      });
      expect(sent).toBe(true);
      expect(r.code).toBe(signal === 'SIGINT' ? 130 : 143);
      expect(r.stderr).toContain(`stopped by ${signal}; nothing written to`);
      expect(readdirSync(at('stop'))).toEqual([]);
    }
    // PNG: the frames that are there are whole (each decodes), and no temporary file is left.
    let sent = false;
    const r = await inbetween(['render', SCENE, ...SMALL, '--fps', '100', '--format', 'png', '-o', at('stop/png')], {
      onStderr: (text, child) => {
        if (!sent && /render: \d+\/201 frames/.test(text)) {
          sent = true;
          child.kill('SIGINT');
        }
      },
    });
    expect(r.code).toBe(130);
    const left = readdirSync(at('stop/png'));
    expect(left.length).toBeLessThan(201);
    for (const name of left) {
      expect(name).toMatch(/^frame-\d{4}\.png$/);
      execFileSync('ffmpeg', ['-v', 'error', '-i', join(at('stop/png'), name), '-f', 'null', '-']);
    }
  });
});

describe('frame ranges and inbetween concat', () => {
  it('two MP4 parts join into the single render’s frames, times and duration', async () => {
    await ensure('full.mp4', SMALL);
    await render([...SMALL, '--frames', '0-24', '-o', at('part-1.mp4')]);
    await render([...SMALL, '--frames', '25-50', '-o', at('part-2.mp4')]);
    expectFrames(probe(at('part-2.mp4')), 25, 26, 25); // a part keeps its frames' times in the scene
    // Given out of order: concat orders the parts by their frames.
    const r = await inbetween(['concat', at('part-2.mp4'), at('part-1.mp4'), '-o', at('joined.mp4')]);
    expect(r.stderr).toContain('frames 0-50 (51) from 2 parts');
    expect(r.code).toBe(0);
    const joined = probe(at('joined.mp4'));
    expectFrames(joined, 0, 51, 25);
    expect(joined.duration).toBeCloseTo(probe(at('full.mp4')).duration, 3);
    // Each part is encoded on its own (its own key frame), so the pixels differ by compression
    // noise only: a mean difference under 2 of 255 grey levels against the single render.
    expect(meanDifference(decodeGray(at('joined.mp4')), decodeGray(at('full.mp4')))).toBeLessThan(2);
  });

  it('refuses parts that overlap, leave a gap, or differ in codec, size or frame rate, naming the part', async () => {
    await ensure('part-1.mp4', [...SMALL, '--frames', '0-24']);
    await ensure('full.webm', SMALL);
    await render([...SMALL, '--frames', '20-30', '-o', at('overlap.mp4')]);
    await render([...SMALL, '--frames', '27-30', '-o', at('gap.mp4')]);
    await render(['--size', '256x144', '--frames', '25-30', '-o', at('small.mp4')]);
    await render([...SMALL, '--fps', '30', '--frames', '30-36', '-o', at('fps30.mp4')]);
    const cases: [string, RegExp][] = [
      ['overlap.mp4', /overlap\.mp4: its frames 20-30 overlap .*part-1\.mp4's frames 0-24; nothing joined/],
      ['gap.mp4', /gap\.mp4: a gap before it: frames 25-26 are in no part/],
      ['full.webm', /full\.webm: its codec vp9 \(vp09[^)]*\) differs from .*part-1\.mp4's avc \(avc1/],
      ['small.mp4', /small\.mp4: its size 256x144 differs from .*part-1\.mp4's 320x180/],
      ['fps30.mp4', /fps30\.mp4: its frame rate 30 fps differs from .*part-1\.mp4's 25 fps/],
    ];
    for (const [other, message] of cases) {
      const r = await inbetween(['concat', at('part-1.mp4'), at(other), '-o', at('refused.mp4')]);
      expect(r.code, other).toBe(1);
      expect(r.stderr).toMatch(message);
    }
    expect(existsSync(at('refused.mp4'))).toBe(false);
  });
});

describe('render farm', () => {
  it('a local Kubernetes Indexed Job: N pods with JOB_COMPLETION_INDEX 0…N−1 in parallel, then concat', async () => {
    await ensure('full.mp4', SMALL);
    const parts = at('farm');
    mkdirSync(parts);
    const N = 3;
    // The pods' own entry point (deploy/render-job.yaml runs deploy/render-part.sh), all at once.
    const pods = Array.from({ length: N }, (_, index) => new Promise<number | null>((resolve, reject) => {
      const pod = spawn('sh', [join(ROOT, 'deploy', 'render-part.sh')], {
        cwd: ROOT,
        env: {
          ...process.env, JOB_COMPLETION_INDEX: String(index), PARTS: String(N), SCENE, OUT_DIR: parts,
          RENDER_ARGS: SMALL.join(' '), INBETWEEN: `${process.execPath} ${BIN}`,
        },
        stdio: ['ignore', 'inherit', 'inherit'],
      });
      pod.on('error', reject);
      pod.on('close', resolve);
    }));
    expect(await Promise.all(pods)).toEqual([0, 0, 0]);
    const names = readdirSync(parts).sort();
    expect(names).toEqual(['part-0000.mp4', 'part-0001.mp4', 'part-0002.mp4']);
    // 51 frames in 3 parts: floor(i·51/3) … floor((i+1)·51/3) − 1.
    expectFrames(probe(join(parts, 'part-0000.mp4')), 0, 17, 25);
    expectFrames(probe(join(parts, 'part-0001.mp4')), 17, 17, 25);
    expectFrames(probe(join(parts, 'part-0002.mp4')), 34, 17, 25);
    const r = await inbetween(['concat', ...names.map((n) => join(parts, n)), '-o', at('farm.mp4')]);
    expect(r.code).toBe(0);
    const joined = probe(at('farm.mp4'));
    expectFrames(joined, 0, 51, 25);
    expect(joined.duration).toBeCloseTo(probe(at('full.mp4')).duration, 3);
    expect(meanDifference(decodeGray(at('farm.mp4')), decodeGray(at('full.mp4')))).toBeLessThan(2);
  });
});

describe('the same frames as the editor', () => {
  it('render gives the frames File ▸ Export ▸ Video… gives for the same scene, size and home view', async () => {
    await ensure('full.avi', SMALL);
    const b = await launch({ width: 900, height: 600 });
    try {
      const p = b.page;
      await openEditor(p, inject('baseUrl'));
      await openSceneFile(p, SCENE);
      await p.getByRole('application', { name: '3D view' }).focus();
      await p.keyboard.press('Home');
      await p.getByRole('menuitem', { name: 'File' }).click();
      await p.getByRole('menuitem', { name: /^Export/ }).click();
      await p.getByRole('menuitem', { name: /^Video/ }).click();
      const dialog = p.getByRole('dialog', { name: 'Export video' });
      await dialog.getByLabel('Format').selectOption('avi');
      await dialog.getByLabel('Size').selectOption('custom');
      await dialog.getByLabel('Width').fill('320');
      await dialog.getByLabel('Height').fill('180');
      const [download] = await Promise.all([p.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
      await download.saveAs(at('editor.avi'));
    } finally {
      await b.close();
    }
    // MJPEG: every frame is one JPEG of the canvas, so the same drawing gives the same pixels.
    expect(probe(at('editor.avi')).frames).toBe(51);
    expect(meanDifference(decodeGray(at('full.avi')), decodeGray(at('editor.avi')))).toBe(0);
  });
});
