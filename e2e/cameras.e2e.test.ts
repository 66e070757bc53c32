// Issue 12 §2 in the page: Add camera (toolbar and Object menu), the camera drawn as a frustum
// that a click selects, View ▸ Look through camera (Numpad 0) with the look-at target at the
// picture's centre while the player runs, a video export through the camera (ffprobe, and the
// target at the centre of decoded frames), and `inbetween render --camera NAME`.
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PerspectiveCamera, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { ROW_H, RULER_H } from '../src/ui/dope-sheet.ts';
import { launch, type Browser } from './browser.ts';
import { frames, openEditor, openSceneFile, options, scene, state, time } from './helpers.ts';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'inbetween-cameras-'));
const FPS = 10;
// A red cube sliding 4 units in 2 s, and a camera flying 20 units past it in the same 2 s,
// looking at it all the way. Nothing else is red in a picture (no grid, no axes in exports).
const SCENE = {
  format: 'inbetween.scene', version: 2, fps: FPS,
  objects: [
    {
      id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [{ position: [-2, 1, -6], speed: 2 }, { position: [2, 1, -6], speed: 2 }],
    },
    {
      id: 'camera-1', name: 'Cam', type: 'camera', interpolation: { path: 'linear', rotation: 'euler' },
      orientation: { mode: 'look-at', target: 'cube-1', bank: 0 },
      keyframes: [{ position: [-10, 4, 10], speed: 10, fov: 40 }, { position: [10, 4, 10], speed: 10, fov: 40 }],
    },
  ],
};
const file = join(dir, 'cameras.inbetween.json');
let b: Browser;

beforeAll(async () => {
  writeFileSync(file, JSON.stringify(SCENE));
  b = await launch({ width: 900, height: 640 });
  const errors = await openEditor(b.page, inject('baseUrl'));
  expect(errors).toEqual([]);
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

/** File ▸ Open… of the test scene, past the question about unsaved edits when a test before made some. */
async function openScene(): Promise<void> {
  await openSceneFile(b.page, file);
}

/** Red pixels (the cube) of an RGB(A) picture: their centre as fractions of width and height, and how many. */
function redCentre(px: ArrayLike<number>, w: number, h: number, stride: number, x0 = 0, y0 = 0, cw = w, ch = h): { x: number; y: number; count: number } {
  let [sx, sy, count] = [0, 0, 0];
  for (let y = y0; y < y0 + ch; y++) {
    for (let x = x0; x < x0 + cw; x++) {
      const i = (y * w + x) * stride;
      const [r, g, bl] = [px[i]!, px[i + 1]!, px[i + 2]!];
      if (r > 90 && r - Math.max(g, bl) > 40) { sx += x - x0; sy += y - y0; count++; }
    }
  }
  return { x: sx / count / cw, y: sy / count / ch, count };
}

/** The 3D view's canvas as RGBA at its CSS size. */
async function viewRgba(): Promise<{ data: number[]; w: number; h: number }> {
  await frames(b.page);
  return b.page.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
    const r = gl.getBoundingClientRect();
    const c = document.createElement('canvas');
    c.width = Math.round(r.width);
    c.height = Math.round(r.height);
    const ctx = c.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(gl, 0, 0, c.width, c.height);
    return { data: Array.from(ctx.getImageData(0, 0, c.width, c.height).data), w: c.width, h: c.height };
  });
}

/** Where the picture of `aspect` (16:9 unless an export size was chosen) sits in a w × h view while looking through (black bars around it). */
function letterboxOf(w: number, h: number, aspect = 16 / 9): { x: number; y: number; width: number; height: number } {
  if (w / h > aspect) return { x: Math.round((w - h * aspect) / 2), y: 0, width: Math.round(h * aspect), height: h };
  return { x: 0, y: Math.round((h - w / aspect) / 2), width: w, height: Math.round(w / aspect) };
}

/** File ▸ Export ▸ Video…: the dialog. */
async function openVideoDialog() {
  const p = b.page;
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Export/ }).click();
  await p.getByRole('menuitem', { name: /^Video/ }).click();
  return p.getByRole('dialog', { name: 'Export video' });
}

/** While looking through: black bars outside the picture of `aspect`, the picture (not black) just inside its edges, the red cube in its middle. */
async function expectLetterbox(aspect: number): Promise<void> {
  const { data, w, h } = await viewRgba();
  const r = letterboxOf(w, h, aspect);
  const px = (x: number, y: number) => data.slice((y * w + x) * 4, (y * w + x) * 4 + 3);
  const sides = r.y > r.x;
  expect(Math.max(r.x, r.y), 'bars').toBeGreaterThan(10);
  // Halfway into each bar, and 4 px inside the picture's edge, at the middle of the edge.
  const bars = sides ? [[Math.round(w / 2), Math.round(r.y / 2)], [Math.round(w / 2), h - 1 - Math.round(r.y / 2)]]
    : [[Math.round(r.x / 2), Math.round(h / 2)], [w - 1 - Math.round(r.x / 2), Math.round(h / 2)]];
  const inside = sides ? [[Math.round(w / 2), r.y + 4], [Math.round(w / 2), r.y + r.height - 5]]
    : [[r.x + 4, Math.round(h / 2)], [r.x + r.width - 5, Math.round(h / 2)]];
  for (const [x, y] of bars as [number, number][]) expect(px(x, y), `bar ${x}, ${y}`).toEqual([0, 0, 0]);
  for (const [x, y] of inside as [number, number][]) expect(px(x, y), `picture ${x}, ${y}`).not.toEqual([0, 0, 0]);
  const red = redCentre(data, w, h, 4, r.x + 2, r.y + 2, r.width - 4, r.height - 4);
  expect(red.count).toBeGreaterThan(30);
  expect(Math.abs(red.x - 0.5), `x ${red.x.toFixed(3)}`).toBeLessThan(0.06);
  expect(Math.abs(red.y - 0.5), `y ${red.y.toFixed(3)}`).toBeLessThan(0.06);
}

describe('cameras in the editor', () => {
  it('Add camera (toolbar and Object menu) adds a selected camera; its frustum is clicked to select it', async () => {
    const p = b.page;
    await openScene();
    await p.getByRole('button', { name: 'Add camera', exact: true }).click();
    await p.getByRole('menuitem', { name: 'Object' }).click();
    await p.getByRole('menuitem', { name: 'Add camera' }).click();
    const s = await scene(p);
    expect(s.objects.map((o) => [o.id, o.type])).toEqual([['cube-1', 'cube'], ['camera-1', 'camera'], ['camera-2', 'camera'], ['camera-3', 'camera']]);
    expect(s.objects[2]!.keyframes[0]!.position).toEqual([0, 1, 0]);
    await expect.poll(() => options(p).nth(3).getAttribute('aria-selected')).toBe('true');
    // Camera 3 away (one undo), Cube 1 selected (the gizmo goes to its key), the view zoomed in.
    await p.keyboard.press('Control+z');
    await options(p).nth(0).click();
    await p.getByRole('application', { name: '3D view' }).focus();
    for (let i = 0; i < 4; i++) await p.keyboard.press('ArrowUp');
    // A click on the frustum's middle (it opens down −z from the camera at [0, 1, 0]) selects Camera 2.
    const cam = await p.evaluate(() => window.inbetween.getCamera());
    const box = (await p.locator('#viewport canvas').boundingBox())!;
    const c = new PerspectiveCamera(cam.fov, box.width / box.height, cam.near, cam.far);
    c.position.fromArray(cam.position);
    c.lookAt(new Vector3().fromArray(cam.target));
    c.updateMatrixWorld();
    const q = new Vector3(0, 1, -0.55).project(c);
    await p.mouse.click(box.x + (q.x + 1) / 2 * box.width, box.y + (1 - q.y) / 2 * box.height);
    await expect.poll(() => options(p).nth(2).getAttribute('aria-selected')).toBe('true');
  });

  it('Numpad 0 looks through the camera: letterboxed, named, the look-at target at the centre, also while playing; a view key leaves', async () => {
    const p = b.page;
    await openScene();
    const view = p.getByRole('application', { name: '3D view' });
    await view.focus();
    await p.keyboard.press('Numpad0');
    const label = p.locator('.look-through-name');
    await expect.poll(() => label.isVisible()).toBe(true);
    expect(await label.textContent()).toBe('Cam');
    const check = async () => {
      const { data, w, h } = await viewRgba();
      const r = letterboxOf(w, h);
      // Black bars where the picture is not: above and below it, or at its sides.
      expect(Math.max(r.x, r.y)).toBeGreaterThan(10);
      const bar = r.y > r.x ? [[5, 2], [Math.round(w / 2), 2], [w - 5, h - 3]] : [[2, 5], [2, Math.round(h / 2)], [w - 3, h - 5]];
      for (const [x, y] of bar as [number, number][]) expect(data.slice((y * w + x) * 4, (y * w + x) * 4 + 3), `${x}, ${y}`).toEqual([0, 0, 0]);
      const red = redCentre(data, w, h, 4, r.x + 2, r.y + 2, r.width - 4, r.height - 4);
      expect(red.count).toBeGreaterThan(30);
      expect(Math.abs(red.x - 0.5), `x ${red.x.toFixed(3)}`).toBeLessThan(0.06);
      expect(Math.abs(red.y - 0.5), `y ${red.y.toFixed(3)}`).toBeLessThan(0.06);
    };
    await check();
    // The player runs while looking through; the camera flies and keeps the cube in the middle.
    await p.keyboard.press('l');
    await expect.poll(() => time(p), { timeout: 20_000 }).toBeGreaterThan(0.6);
    await p.keyboard.press('k');
    expect(await state(p)).toBe('paused');
    expect(await label.isVisible()).toBe(true);
    await check();
    // A view key returns to the free view: no bars, no name.
    await p.keyboard.press('1');
    await expect.poll(() => label.isVisible()).toBe(false);
    const { data, w, h } = await viewRgba();
    const y = Math.round(h / 2);
    expect(data.slice((y * w + 2) * 4, (y * w + 2) * 4 + 3)).not.toEqual([0, 0, 0]);
    expect(data.slice((2 * w + 5) * 4, (2 * w + 5) * 4 + 3)).not.toEqual([0, 0, 0]);
  });

  it("the letterbox is the video export's size: a square export, then 4:3, then 720p again, changed while looking through", async () => {
    const p = b.page;
    await openScene();
    const view = p.getByRole('application', { name: '3D view' });
    await view.focus();
    await p.keyboard.press('Numpad0');
    await expect.poll(() => p.locator('.look-through-name').isVisible()).toBe(true);
    await expectLetterbox(16 / 9);
    let dialog = await openVideoDialog();
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill('480');
    await dialog.getByLabel('Height').fill('480');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => p.locator('.look-through-name').isVisible()).toBe(true);
    await expectLetterbox(1);
    // Opened again, the dialog shows the size kept; 4:3 typed there.
    dialog = await openVideoDialog();
    expect(await dialog.getByLabel('Size').inputValue()).toBe('custom');
    expect([await dialog.getByLabel('Width').inputValue(), await dialog.getByLabel('Height').inputValue()]).toEqual(['480', '480']);
    await dialog.getByLabel('Width').fill('640');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expectLetterbox(4 / 3);
    dialog = await openVideoDialog();
    await dialog.getByLabel('Size').selectOption('720p');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expectLetterbox(16 / 9);
  });

  it("the dope sheet marks the camera's row as the object list does: its own triangle in the frustum's colour, not the cone's", async () => {
    const p = b.page;
    await openScene();
    await frames(p, 3);
    // Pixels of each row's mark (12 × 12 CSS px, centred 15 px from the left), by colour.
    const marks = await p.evaluate(({ rulerH, rowH }) => {
      const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base')!;
      const dpr = c.width / c.clientWidth;
      const ctx = c.getContext('2d')!;
      const near = (d: Uint8ClampedArray, i: number, hex: string) => [1, 3, 5].every((k, j) => Math.abs(d[i + j]! - Number.parseInt(hex.slice(k, k + 2), 16)) < 24);
      return [0, 1].map((row) => {
        const cy = rulerH + row * rowH + rowH / 2;
        const [x0, y0, size] = [Math.floor(9 * dpr), Math.floor((cy - 6) * dpr), Math.ceil(12 * dpr)];
        const d = ctx.getImageData(x0, y0, size, size).data;
        const count = { camera: 0, cone: 0, cube: 0 };
        for (let i = 0; i < d.length; i += 4) {
          if (near(d, i, '#e0c060')) count.camera++;
          if (near(d, i, '#3fae4a')) count.cone++;
          if (near(d, i, '#d9453b')) count.cube++;
        }
        return count;
      });
    }, { rulerH: RULER_H, rowH: ROW_H });
    expect(marks[0]!.cube).toBeGreaterThan(30);
    expect(marks[1]!.camera).toBeGreaterThan(20);
    expect(marks[1]!.cone).toBe(0);
  });

  it('Export ▸ Video through the camera: the dialog lists it and remembers it; the target stays at the centre of the frames', async () => {
    const p = b.page;
    await openScene();
    let dialog = await openVideoDialog();
    const camera = dialog.getByLabel('Camera');
    expect(await camera.locator('option').allTextContents()).toEqual(['Current view', 'Cam']);
    expect(await camera.inputValue()).toBe('');
    await dialog.getByLabel('Format').selectOption('mp4');
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill('160');
    await dialog.getByLabel('Height').fill('90');
    await camera.selectOption({ label: 'Cam' });
    const [download] = await Promise.all([p.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
    const out = join(dir, 'through.mp4');
    await download.saveAs(out);
    await dialog.getByRole('button', { name: 'Close' }).click();
    const info = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-show_streams', '-of', 'json', out], { encoding: 'utf8' })) as
      { streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[] };
    expect(info.streams[0]).toMatchObject({ codec_name: 'h264', width: 160, height: 90, nb_read_frames: '21' });
    expectCentred(out, 160, 90, [0, 10, 20]);
    // Opened again, the dialog has the camera chosen.
    dialog = await openVideoDialog();
    expect(await dialog.getByLabel('Camera').inputValue()).toBe('camera-1');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
  });

  it("Export ▸ glTF writes the camera node with the video export's aspect (4:3 chosen in the dialog)", async () => {
    const p = b.page;
    const dialog = await openVideoDialog();
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill('400');
    await dialog.getByLabel('Height').fill('300');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    const [download] = await Promise.all([p.waitForEvent('download'), p.getByRole('menuitem', { name: /^glTF as JSON/ }).click()]);
    const json = JSON.parse(readFileSync(await download.path(), 'utf8')) as { cameras: { perspective: { aspectRatio: number } }[] };
    expect(json.cameras).toHaveLength(1);
    expect(json.cameras[0]!.perspective.aspectRatio).toBeCloseTo(4 / 3, 9);
  });
});

/** In decoded frames `ns` of `video`, the red cube's centre is within 6% of the frame's centre. */
function expectCentred(video: string, w: number, h: number, ns: readonly number[]): void {
  for (const n of ns) {
    const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', video, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);
    const red = redCentre(raw, w, h, 3);
    expect(red.count, `frame ${n}`).toBeGreaterThan(10);
    expect(Math.abs(red.x - 0.5), `frame ${n} x ${red.x.toFixed(3)}`).toBeLessThan(0.06);
    expect(Math.abs(red.y - 0.5), `frame ${n} y ${red.y.toFixed(3)}`).toBeLessThan(0.06);
  }
}

describe('inbetween render --camera', () => {
  const run = (args: readonly string[]) => new Promise<{ code: number | null; stderr: string }>((resolve, reject) => {
    const child = spawn(process.execPath, [join(ROOT, 'bin', 'inbetween.mjs'), 'render', file, ...args], { cwd: ROOT });
    let stderr = '';
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (d: string) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (code) => resolve({ code, stderr }));
  });

  it('renders through the camera named NAME (the target at the centre); an unknown name lists the cameras', async () => {
    writeFileSync(file, JSON.stringify(SCENE));
    const out = join(dir, 'cli.mp4');
    const r = await run(['--camera', 'Cam', '--size', '160x90', '-o', out]);
    expect(r.stderr).not.toMatch(/failed/);
    expect(r.code).toBe(0);
    expectCentred(out, 160, 90, [0, 10, 20]);
    const bad = await run(['--camera', 'Main', '-o', join(dir, 'no.mp4')]);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toContain('--camera: the scene has no camera named "Main"; its cameras: "Cam" (id camera-1); nothing rendered');
  });
});
