// File ▸ Export ▸ Video… in each format for a 1 s scene at a small size: ffprobe checks codec,
// size, frame count and duration; in decoded frames the cube's pixels sit where the engine's
// position projects through the export camera; and Cancel stops an export.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PerspectiveCamera, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { validateSceneJson } from '../src/core/model/index.ts';
import { POSE_STRIDE, SceneMotion } from '../src/core/motion/index.ts';
import { launch, type Browser } from './browser.ts';
import { openEditor, openSceneFile } from './helpers.ts';

const W = 160;
const H = 96;
const FPS = 10;
const dir = mkdtempSync(join(tmpdir(), 'inbetween-video-'));
let b: Browser;
let view: { position: number[]; target: number[] };

const SCENE = {
  format: 'inbetween.scene', version: 1, fps: FPS,
  objects: [{
    id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
    keyframes: [{ position: [-9, 0, 0], speed: 18 }, { position: [9, 0, 0], speed: 18 }],
  }],
};

beforeAll(async () => {
  b = await launch({ width: 900, height: 600 });
  await openEditor(b.page, inject('baseUrl'));
  const file = join(dir, 'move.inbetween.json');
  writeFileSync(file, JSON.stringify(SCENE));
  const p = b.page;
  await openSceneFile(p, file);
  // The home view zoomed in two steps (58 units away, about where the home view was before it
  // showed the whole demo; closer, the red x axis under the cube pulls the measured centre): the
  // camera the export copies (fov 45°, near 0.1, far 2000 as the viewport's).
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  for (let i = 0; i < 2; i++) await p.keyboard.press('ArrowUp');
  view = await p.evaluate(() => window.inbetween.getCamera());
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

async function openDialog(format: string) {
  const p = b.page;
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Export/ }).click();
  await p.getByRole('menuitem', { name: /^Video/ }).click();
  const dialog = p.getByRole('dialog', { name: 'Export video' });
  await dialog.getByLabel('Format').selectOption(format);
  await dialog.getByLabel('Size').selectOption('custom');
  await dialog.getByLabel('Width').fill(String(W));
  await dialog.getByLabel('Height').fill(String(H));
  return dialog;
}

/** Which pixels of frame `n` are red (the cube, and the x axis that stays put). */
function redPixels(file: string, n: number): boolean[] {
  const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);
  const red: boolean[] = [];
  for (let i = 0; i < W * H; i++) {
    const [r, g, bl] = [raw[i * 3]!, raw[i * 3 + 1]!, raw[i * 3 + 2]!];
    red.push(r > 90 && r - Math.max(g, bl) > 40); // H.264 at this size pales the small cube
  }
  return red;
}

/** Centre (fractions of width and height) of the pixels red in `a` and not in `b`: the cube of `a`. */
function centre(a: boolean[], b: boolean[]): [number, number] {
  let [sx, sy, count] = [0, 0, 0];
  for (let i = 0; i < W * H; i++) if (a[i] && !b[i]) { sx += i % W; sy += Math.floor(i / W); count++; }
  expect(count).toBeGreaterThan(2);
  return [sx / count / W, sy / count / H];
}

/** Where the engine puts the cube at time t, through the export camera, as fractions of the frame. */
function engineCentre(t: number): [number, number] {
  const r = validateSceneJson(SCENE);
  if (!r.ok) throw new Error('bad scene');
  const poses = new Float32Array(POSE_STRIDE);
  new SceneMotion(r.scene.objects).evaluate(t, poses);
  const camera = new PerspectiveCamera(45, W / H, 0.1, 2000);
  camera.position.fromArray(view.position);
  camera.lookAt(new Vector3(view.target[0], view.target[1], view.target[2]));
  camera.updateMatrixWorld();
  const p = new Vector3(poses[0], poses[1], poses[2]).project(camera);
  return [(p.x + 1) / 2, (1 - p.y) / 2];
}

/** What these tests read of `ffprobe -show_streams -show_format -count_frames -of json`. */
interface FfprobeInfo {
  streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[];
  format: { duration: string };
}

describe('File ▸ Export ▸ Video…', () => {
  for (const [format, codec] of [['mp4', 'h264'], ['webm', 'vp9'], ['avi', 'mjpeg']] as const) {
    it(`${format}: ${codec}, ${W}×${H}, ceil(D·fps)+1 frames, the cube moves left to right`, async () => {
      const dialog = await openDialog(format);
      const [download] = await Promise.all([b.page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
      const file = join(process.env.KEEP_VIDEO ?? dir, `out.${format}`);
      await download.saveAs(file);
      await dialog.getByRole('button', { name: 'Close' }).click(); // done: Cancel became Close
      const info = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-show_streams', '-show_format', '-count_frames', '-of', 'json', file], { encoding: 'utf8' })) as FfprobeInfo;
      const s = info.streams[0]!;
      expect(s.codec_name).toBe(codec);
      expect([s.width, s.height]).toEqual([W, H]);
      expect(Number(s.nb_read_frames)).toBe(11); // D = 1 s at 10 fps
      expect(Number(info.format.duration)).toBeCloseTo(1.1, 1);
      // The red x axis stays put; the red cube moves from x = −9 to x = 9. The cube's pixels in
      // frame n are those red in n and not in the other end's frame; their centre is where the
      // engine's position at t = n / fps projects through the camera, within 8% of the width.
      const [first, third, last] = [redPixels(file, 0), redPixels(file, 3), redPixels(file, 10)];
      expect(centre(last, first)[0] - centre(first, last)[0]).toBeGreaterThan(0.1);
      for (const [frame, other, n] of [[third, first, 3], [last, first, 10], [first, last, 0]] as const) {
        const [x, y] = centre(frame, other);
        const [ex, ey] = engineCentre(n / FPS);
        expect(Math.abs(x - ex), `frame ${n} x: ${x.toFixed(3)} vs ${ex.toFixed(3)}`).toBeLessThan(0.08);
        expect(Math.abs(y - ey) * H / W, `frame ${n} y: ${y.toFixed(3)} vs ${ey.toFixed(3)}`).toBeLessThan(0.08);
      }
    });
  }

  it('Cancel stops an export and offers nothing', async () => {
    // A long export: 240 fps, set where the frame rate lives (File ▸ Scene settings…).
    await b.page.getByRole('menuitem', { name: 'File' }).click();
    await b.page.getByRole('menuitem', { name: 'Scene settings…' }).click();
    const settings = b.page.getByRole('dialog', { name: 'Scene settings' });
    await settings.getByLabel('Frames per second').fill('240');
    await settings.getByRole('button', { name: 'OK' }).click();
    const dialog = await openDialog('avi');
    let downloads = 0;
    b.page.on('download', () => downloads++);
    await dialog.getByRole('button', { name: 'Export' }).click();
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => dialog.getByRole('status').textContent()).toBe('Cancelled.');
    await b.page.waitForTimeout(300);
    expect(downloads).toBe(0);
    await dialog.getByRole('button', { name: 'Close' }).click();
  });
});
