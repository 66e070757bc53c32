// Issue 10, items 9 and 13, in the real page: per-key Scale and Color typed in the keyframe window
// change the drawn object (pixels); the time display in seconds, frames and timecode; File ▸
// Scene settings… sets fps and background (one undo step); exports leave out grid and axes unless
// "Show helpers in export" is on (pixels of an exported PNG, decoded by ffmpeg), and a video's
// frames show the keys' colours.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, field, frames, openEditor, openSceneFile } from './helpers.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-v2-'));
let b: Browser;
let errors: string[];

// One cube at the origin, 10 units to +x at speed 5: it arrives at key 2 after 2 s.
const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: [{
    id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
    keyframes: [{ position: [0, 0, 0], speed: 5 }, { position: [10, 0, 0], speed: 5 }],
  }],
};

interface Scene { fps: number; background?: string; exportHelpers?: boolean; objects: { keyframes: { scale?: number; color?: string }[] }[] }
const getScene = (p: Page) => p.evaluate(() => window.inbetween.getScene() as unknown as Scene);

async function openScene(p: Page, json: unknown): Promise<void> {
  const file = join(dir, 'scene.inbetween.json');
  writeFileSync(file, JSON.stringify(json));
  await openSceneFile(p, file);
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  await frames(p, 3);
}

type Rgb = [number, number, number];

/** The 3D view's pixels as RGB, shrunk to 240×160. */
async function viewRgb(p: Page): Promise<Rgb[]> {
  await frames(p, 3);
  return p.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
    const c = document.createElement('canvas');
    c.width = 240;
    c.height = 160;
    const ctx = c.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(gl, 0, 0, 240, 160);
    const d = ctx.getImageData(0, 0, 240, 160).data;
    const out: [number, number, number][] = [];
    for (let i = 0; i < d.length; i += 4) out.push([d[i]!, d[i + 1]!, d[i + 2]!]);
    return out;
  });
}

const count = (px: readonly Rgb[], test: (c: Rgb) => boolean) => px.filter(test).length;
const reddish = ([r, g, bl]: Rgb) => r > 90 && r - Math.max(g, bl) > 50;
// Shaded faces of a pure green or blue cube are darker than a red one's: lower bars for them.
const greenish = ([r, g, bl]: Rgb) => g > 60 && g - Math.max(r, bl) > 40;
const bluish = ([r, g, bl]: Rgb) => bl > 60 && bl - Math.max(r, g) > 40;

/** An RGB image decoded by ffmpeg from a file (PNG, or frame n of a video). */
function decode(file: string, width: number, height: number, frame = 0): Rgb[] {
  const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-vf', `select=eq(n\\,${frame})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-'], { maxBuffer: 256 * 1024 * 1024 });
  const out: Rgb[] = [];
  for (let i = 0; i < width * height; i++) out.push([raw[i * 3]!, raw[i * 3 + 1]!, raw[i * 3 + 2]!]);
  return out;
}

async function exportPng(p: Page): Promise<{ file: string; width: number; height: number }> {
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Export/ }).click();
  const [download] = await Promise.all([p.waitForEvent('download'), p.getByRole('menuitem', { name: /^Image \(PNG\)/ }).click()]);
  const file = join(dir, `view-${Date.now()}.png`);
  await download.saveAs(file);
  const bytes = readFileSync(file);
  return { file, width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

async function sceneSettings(p: Page) {
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: 'Scene settings…' }).click();
  return p.getByRole('dialog', { name: 'Scene settings' });
}

beforeAll(async () => {
  b = await launch({ width: 1280, height: 800 });
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

describe('scale and colour per key (item 13)', () => {
  it('Scale and Color typed in the keyframe window change the drawn cube; bad values are refused with a message', async () => {
    const p = b.page;
    await openScene(p, SCENE);
    const before = await viewRgb(p);
    const redBefore = count(before, reddish);
    expect(redBefore).toBeGreaterThan(10);

    const scale = field(p, 'Scale');
    await expect.poll(() => scale.inputValue()).toBe('1');
    await scale.fill('2.5');
    await scale.press('Enter');
    await expect.poll(async () => (await getScene(p)).objects[0]!.keyframes[0]!.scale).toBe(2.5);
    const bigger = count(await viewRgb(p), reddish);
    // 2.5 times the size: about 6 times the cube's pixels (the red x axis, counted too, stays as it is).
    expect(bigger).toBeGreaterThan(redBefore * 2);

    const hex = p.getByRole('textbox', { name: 'Color hex' });
    await expect.poll(() => hex.inputValue()).toBe('#d9453b'); // the cube's own colour while unset
    await hex.fill('#00ff00');
    await hex.press('Enter');
    await expect.poll(async () => (await getScene(p)).objects[0]!.keyframes[0]!.color).toBe('#00ff00');
    const green = await viewRgb(p);
    expect(count(green, greenish)).toBeGreaterThan(redBefore * 1.5);
    expect(count(green, reddish)).toBeLessThan(bigger / 2); // what stays red is the x axis

    // The colour picker, found by its name.
    await p.getByLabel('Color', { exact: true }).fill('#0000ff');
    await expect.poll(async () => (await getScene(p)).objects[0]!.keyframes[0]!.color).toBe('#0000ff');
    expect(count(await viewRgb(p), bluish)).toBeGreaterThan(redBefore * 1.5);

    await scale.fill('0');
    await scale.press('Enter');
    await expect.poll(() => scale.locator('xpath=../..').getByRole('status').textContent()).toBe('Must be a number greater than 0 and at most 1000');
    await hex.fill('red');
    await hex.press('Enter');
    await expect.poll(() => hex.locator('xpath=../..').getByRole('status').textContent()).toMatch(/Not a colour: red/);
    const after = await getScene(p);
    expect(after.objects[0]!.keyframes[0]).toMatchObject({ scale: 2.5, color: '#0000ff' });

    // One undo step per change: back to blue's predecessor, green.
    await p.keyboard.press('Escape');
    await button(p, 'Undo').click();
    await expect.poll(async () => (await getScene(p)).objects[0]!.keyframes[0]!.color).toBe('#00ff00');
    expectNoErrors(errors);
  });
});

describe('time display and scene settings (item 9)', () => {
  it('the time shows seconds, frames or timecode: a click on it or View ▸ Time display, kept after a reload', async () => {
    const p = b.page;
    await openScene(p, SCENE);
    await button(p, 'Next keyframe').click(); // the playhead goes to the key's arrival, 2 s
    const time = p.getByLabel('Current time');
    await expect.poll(() => time.textContent()).toBe('2.00 s');
    await time.click();
    await expect.poll(() => time.textContent()).toBe('50 f');
    await expect.poll(() => p.getByLabel('Duration').textContent()).toBe('50 f');
    await time.click();
    await expect.poll(() => time.textContent()).toBe('00:00:02:00');
    await time.click();
    await expect.poll(() => time.textContent()).toBe('2.00 s');

    await p.getByRole('menuitem', { name: 'View' }).click();
    await p.getByRole('menuitem', { name: /^Time display/ }).click();
    await p.getByRole('menuitemcheckbox', { name: /^Frames/ }).or(p.getByRole('menuitem', { name: /^Frames/ })).first().click();
    await expect.poll(() => time.textContent()).toBe('50 f');
    // A preference, not part of the scene.
    expect(Object.keys(await getScene(p))).not.toContain('timeDisplay');
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    await expect.poll(() => p.getByLabel('Duration').textContent()).toMatch(/^\d+ f$/);
    await p.getByLabel('Current time').click(); // timecode
    await p.getByLabel('Current time').click(); // back to seconds for the tests after this one
    await expect.poll(() => p.getByLabel('Current time').textContent()).toMatch(/ s$/);
  });

  it('File ▸ Scene settings… sets fps and background as one undo step; bad fps is refused', async () => {
    const p = b.page;
    await openScene(p, SCENE);
    let dialog = await sceneSettings(p);
    await expect.poll(() => dialog.getByLabel('Frames per second').inputValue()).toBe('25');
    expect(await dialog.getByLabel('Show helpers in export').isChecked()).toBe(false);
    await dialog.getByLabel('Frames per second').fill('0');
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect.poll(() => dialog.getByRole('status').textContent()).toMatch(/from 1 to 240/);
    expect((await getScene(p)).fps).toBe(25);
    await dialog.getByLabel('Frames per second').fill('10');
    await dialog.getByLabel('Background').fill('#ffffff');
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect.poll(async () => (await getScene(p)).fps).toBe(10);
    expect((await getScene(p)).background).toBe('#ffffff');
    // The view's background is white now: its corners.
    const px = await viewRgb(p);
    for (const i of [0, 239, 160 * 240 - 1]) expect(Math.min(...px[i]!)).toBeGreaterThan(240);
    // The video dialog takes the scene's fps, no field of its own.
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const video = p.getByRole('dialog', { name: 'Export video' });
    await expect.poll(() => video.textContent()).toMatch(/10 frames per second/);
    expect(await video.getByLabel('Frames per second').count()).toBe(0);
    await video.getByRole('button', { name: 'Cancel' }).click();

    await button(p, 'Undo').click();
    await expect.poll(async () => (await getScene(p)).fps).toBe(25);
    expect((await getScene(p)).background).toBeUndefined();
    dialog = await sceneSettings(p);
    await expect.poll(() => dialog.getByLabel('Frames per second').inputValue()).toBe('25');
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    expectNoErrors(errors);
  });
});

describe('exports without helpers (item 9) and with the keys\' colours (item 13)', () => {
  it('a PNG export shows no grid and no axes by default; Show helpers in export brings them back', async () => {
    const p = b.page;
    // Nothing but the grid and the axes would be drawn: no object in the scene.
    await openScene(p, { ...SCENE, objects: [] });
    expect(count(await viewRgb(p), (c) => Math.max(...c) > 70)).toBeGreaterThan(20); // the view shows the grid
    const plain = await exportPng(p);
    const bg = [0x1d, 0x21, 0x28];
    const off = (c: Rgb) => Math.abs(c[0] - bg[0]!) + Math.abs(c[1] - bg[1]!) + Math.abs(c[2] - bg[2]!) > 12;
    expect(count(decode(plain.file, plain.width, plain.height), off)).toBe(0);

    const dialog = await sceneSettings(p);
    await dialog.getByLabel('Show helpers in export').check();
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect.poll(async () => (await getScene(p)).exportHelpers).toBe(true);
    const helpers = await exportPng(p);
    expect(count(decode(helpers.file, helpers.width, helpers.height), off)).toBeGreaterThan(200);
    expectNoErrors(errors);
  });

  it('a video export shows the cube in its keys\' colours and scale, without grid or axes', async () => {
    const p = b.page;
    const W = 320, H = 192;
    await openScene(p, {
      ...SCENE, fps: 10,
      objects: [{
        ...SCENE.objects[0]!,
        keyframes: [{ position: [0, 0, 0], speed: 10, scale: 1, color: '#ff0000' }, { position: [0, 0, 0.001], speed: 10, hold: 1, scale: 2, color: '#0000ff' }],
      }],
    });
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const dialog = p.getByRole('dialog', { name: 'Export video' });
    await dialog.getByLabel('Format').selectOption('avi');
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill(String(W));
    await dialog.getByLabel('Height').fill(String(H));
    const [download] = await Promise.all([p.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
    const file = join(dir, 'look.avi');
    await download.saveAs(file);
    await dialog.getByRole('button', { name: /^(Cancel|Close)$/ }).click();
    const first = decode(file, W, H, 0), last = decode(file, W, H, 10);
    const red0 = count(first, reddish), blue0 = count(first, bluish);
    const redN = count(last, reddish), blueN = count(last, bluish);
    expect(red0).toBeGreaterThan(20);
    expect(blue0).toBe(0);
    expect(redN).toBe(0);
    expect(blueN).toBeGreaterThan(red0 * 2.5); // twice the size: about four times the pixels
    expectNoErrors(errors);
  });
});
