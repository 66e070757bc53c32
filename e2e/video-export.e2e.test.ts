// File ▸ Export ▸ Video… in each format for a 1 s scene at a small size: ffprobe checks codec,
// size, frame count and duration, the red in the first and last frames moves right as the engine
// moves the cube, and Cancel stops an export.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { openEditor } from './helpers.ts';

const W = 160;
const H = 96;
const FPS = 10;
const dir = mkdtempSync(join(tmpdir(), 'inbetween-video-'));
let b: Browser;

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
  await p.getByRole('menuitem', { name: 'File' }).click();
  const [chooser] = await Promise.all([p.waitForEvent('filechooser'), p.getByRole('menuitem', { name: /^Open/ }).click()]);
  await chooser.setFiles(file);
  await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
  // Straight from the front, so the cube's x is the picture's x.
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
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

/** x of the red pixels' centre in frame `n`, as a fraction of the width. */
function redCentreX(file: string, n: number): number {
  const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);
  let sum = 0;
  let count = 0;
  for (let i = 0; i < W * H; i++) {
    const [r, g, bl] = [raw[i * 3]!, raw[i * 3 + 1]!, raw[i * 3 + 2]!];
    if (r > 120 && r > 2 * g && r > 2 * bl) { sum += i % W; count++; }
  }
  expect(count).toBeGreaterThan(2);
  return sum / count / W;
}

describe('File ▸ Export ▸ Video…', () => {
  for (const [format, codec] of [['mp4', 'h264'], ['webm', 'vp9'], ['avi', 'mjpeg']] as const) {
    it(`${format}: ${codec}, ${W}×${H}, ceil(D·fps)+1 frames, the cube moves left to right`, async () => {
      const dialog = await openDialog(format);
      const [download] = await Promise.all([b.page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
      const file = join(process.env.KEEP_VIDEO ?? dir, `out.${format}`);
      await download.saveAs(file);
      await dialog.getByRole('button', { name: 'Cancel' }).click();
      const info = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-show_streams', '-show_format', '-count_frames', '-of', 'json', file], { encoding: 'utf8' }));
      const s = info.streams[0];
      expect(s.codec_name).toBe(codec);
      expect([s.width, s.height]).toEqual([W, H]);
      expect(Number(s.nb_read_frames)).toBe(11); // D = 1 s at 10 fps
      expect(Number(info.format.duration)).toBeCloseTo(1.1, 1);
      // The red x axis stays put; the red cube moves from x = −9 to x = 9.
      expect(redCentreX(file, 10) - redCentreX(file, 0)).toBeGreaterThan(0.1);
    });
  }

  it('Cancel stops an export and offers nothing', async () => {
    const dialog = await openDialog('avi');
    await dialog.getByLabel('Frames per second').fill('240');
    let downloads = 0;
    b.page.on('download', () => downloads++);
    await dialog.getByRole('button', { name: 'Export' }).click();
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => dialog.getByRole('status').textContent()).toBe('Cancelled.');
    await b.page.waitForTimeout(300);
    expect(downloads).toBe(0);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
  });
});
