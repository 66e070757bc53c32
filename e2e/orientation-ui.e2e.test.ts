// Issue 12 §3 in the real page: the keyframe window's orientation controls. Follow path with Bank
// on a curve changes what the view draws in the bend; look-at offers the other objects or a point;
// the Rotation fields are read-only while unused; refused values get a message beside the field.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { Vector3 } from 'three';
import { button, changedPixels, expectNoErrors, field, frames, openEditor, openSceneFile, typeValue, viewPixels } from './helpers.ts';
import { toScreen, viewCamera } from './view-camera.ts';
import { BANK_COLOR } from '../src/ui/speed-graph.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-orient-'));
let b: Browser;
let errors: string[];

// A long flat plane (a scaled cube would be round; a cube shows its tilt well enough up close) on a
// bend, fast enough to bank hard, and a ball to look at.
const SCENE = {
  format: 'inbetween.scene', version: 2, fps: 25,
  objects: [
    {
      id: 'plane', name: 'Plane', type: 'cube', interpolation: { path: 'catmull-rom', rotation: 'euler' },
      keyframes: [
        { position: [-6, 1, 0], rotation: [0, 30, 0], speed: 8, scale: 2 },
        { position: [0, 1, 0], rotation: [0, 60, 0], speed: 8, scale: 2 },
        { position: [0, 1, 6], speed: 8, scale: 2 },
      ],
    },
    { id: 'ball', name: 'Ball', type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' }, keyframes: [{ position: [0, 1, -8] }] },
  ],
};

interface Orientation { mode: string; target?: string | number[]; forward?: string; up?: string; bank?: number }
interface Scene { objects: { orientation?: Orientation; interpolation: { path: string; closed?: boolean }; keyframes: { rotation?: number[]; roll?: number }[] }[] }
const getScene = (p: Page) => p.evaluate(() => window.inbetween.getScene() as unknown as Scene);
const plane = async (p: Page) => (await getScene(p)).objects[0]!;
const choice = (p: Page, name: string) => p.getByRole('combobox', { name, exact: true });

async function openScene(p: Page, json: unknown): Promise<void> {
  const file = join(dir, 'scene.inbetween.json');
  writeFileSync(file, JSON.stringify(json));
  await openSceneFile(p, file);
  await frames(p, 3);
}

/** Pixels of the speed graph's canvas within a tolerance of one colour. */
async function graphPixels(p: Page, color: string): Promise<number> {
  await frames(p);
  return p.evaluate((hex) => {
    const c = document.querySelector<HTMLCanvasElement>('#timeline .graph-base');
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error('no speed graph canvas');
    const want = [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16));
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let count = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - want[0]!) + Math.abs(d[i + 1]! - want[1]!) + Math.abs(d[i + 2]! - want[2]!) < 40) count++;
    return count;
  }, color);
}

async function undo(p: Page): Promise<void> {
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Control+z');
  await frames(p);
}

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
  await openScene(b.page, SCENE);
  await b.page.getByRole('option', { name: 'Plane' }).click();
});
afterAll(async () => {
  await b?.close();
});

describe('orientation in the keyframe window (issue 12 §3)', () => {
  it('keys mode shows only the Orientation choice; follow path shows axes, Bank and Roll', async () => {
    const p = b.page;
    await expect(choice(p, 'Orientation').inputValue()).resolves.toBe('keys');
    for (const name of ['Forward axis', 'Up axis', 'Target']) await expect(choice(p, name).isVisible()).resolves.toBe(false);
    for (const name of ['Bank', 'Roll', 'Field of view']) await expect(field(p, name).isVisible()).resolves.toBe(false);
    await choice(p, 'Orientation').selectOption({ label: 'follow path' });
    expect((await plane(p)).orientation).toEqual({ mode: 'path', bank: 0 });
    for (const name of ['Forward axis', 'Up axis']) await expect(choice(p, name).isVisible()).resolves.toBe(true);
    for (const name of ['Bank', 'Roll']) await expect(field(p, name).isVisible()).resolves.toBe(true);
    await expect(choice(p, 'Target').isVisible()).resolves.toBe(false);
    await expect(field(p, 'Field of view').isVisible()).resolves.toBe(false);
  });

  it('the Rotation fields say they are unused and are read-only; back in keys they hold the typed values', async () => {
    const p = b.page;
    await expect(p.getByText('Not used while Orientation is follow path or look at').isVisible()).resolves.toBe(true);
    const ry = field(p, 'Rotation Y');
    await expect(ry.getAttribute('readonly')).resolves.not.toBeNull();
    await ry.focus();
    await p.keyboard.press('ArrowUp');
    expect((await plane(p)).keyframes[0]!.rotation).toEqual([0, 30, 0]);
    await choice(p, 'Orientation').selectOption({ label: 'keys' });
    await expect(ry.getAttribute('readonly')).resolves.toBeNull();
    await expect(ry.inputValue()).resolves.toBe('30');
    await choice(p, 'Orientation').selectOption({ label: 'follow path' });
  });

  it('Bank rolls the plane into the bend: the view changes there, and Undo takes it back', async () => {
    const p = b.page;
    await typeValue(p, 'Keyframe number', '2'); // the playhead goes to key 2, in the bend
    await p.getByRole('application', { name: '3D view' }).focus();
    await p.keyboard.press('f'); // View ▸ Frame selected: the plane's path fills the view
    await frames(p, 30);
    const flat = await viewPixels(p);
    await typeValue(p, 'Bank', '1');
    expect((await plane(p)).orientation?.bank).toBe(1);
    const banked = await viewPixels(p);
    expect(changedPixels(flat, banked)).toBeGreaterThan(20);
    await undo(p);
    expect((await plane(p)).orientation?.bank).toBe(0);
    expect(changedPixels(flat, await viewPixels(p))).toBeLessThan(changedPixels(flat, banked));
  });

  it('the speed graph draws the bank angle on request, for a banking object only', async () => {
    const p = b.page;
    const toggle = button(p, 'Bank angle');
    await expect(toggle.isVisible()).resolves.toBe(false); // bank 0: nothing to draw
    await typeValue(p, 'Bank', '1');
    await expect(toggle.isVisible()).resolves.toBe(true);
    const off = await graphPixels(p, BANK_COLOR);
    await toggle.click();
    await expect(toggle.getAttribute('aria-pressed')).resolves.toBe('true');
    expect(await graphPixels(p, BANK_COLOR)).toBeGreaterThan(off + 100);
    await toggle.click();
    expect(await graphPixels(p, BANK_COLOR)).toBe(off);
    await undo(p);
    await expect(toggle.isVisible()).resolves.toBe(false);
  });

  it('refuses a Bank above 1 and an up axis along the forward axis, with a message beside the field', async () => {
    const p = b.page;
    await typeValue(p, 'Bank', '2');
    await expect(p.getByText('Must be a number from 0 to 1').isVisible()).resolves.toBe(true);
    expect((await plane(p)).orientation?.bank).toBe(0);
    await choice(p, 'Up axis').selectOption('-x');
    await expect(p.getByText(/up axis must not lie along the forward axis/).isVisible()).resolves.toBe(true);
    await expect(choice(p, 'Up axis').inputValue()).resolves.toBe('+y');
    expect((await plane(p)).orientation?.up).toBeUndefined();
  });

  it('Roll at the current key is one undo step', async () => {
    const p = b.page;
    await typeValue(p, 'Roll', '45');
    expect((await plane(p)).keyframes[1]!.roll).toBe(45);
    await undo(p);
    expect((await plane(p)).keyframes[1]!.roll).toBeUndefined();
  });

  it('the rotate gizmo edits Roll at the key (the Rotation stays), one undo step; Escape cancels', async () => {
    const p = b.page;
    await typeValue(p, 'Keyframe number', '1');
    // On a straight first segment the plane faces exactly +x at key 1.
    await choice(p, 'Path').selectOption('linear');
    await button(p, 'Rotate').click();
    await frames(p, 3);
    // Key 1 faces +x (the path's direction) with +y up: the forward ring lies in the y–z
    // plane, radius 0.5 of the gizmo's scale. Press half-way between y and z and pull along it.
    const at = new Vector3(-6, 1, 0);
    const { camera } = await viewCamera(p);
    const scale = (at.distanceTo(camera.position) * Math.min(1.9 * Math.tan((Math.PI * camera.fov) / 360), 7) * 0.8) / 4;
    const r = 0.5 * scale * Math.SQRT1_2;
    const [x, y] = await toScreen(p, [at.x, at.y + r, at.z + r]);
    const [x2, y2] = await toScreen(p, [at.x, at.y + r - 3, at.z + r + 3]);
    const drag = async (release: boolean) => {
      await p.mouse.move(x, y);
      await frames(p);
      await p.mouse.down();
      for (let i = 1; i <= 10; i++) await p.mouse.move(x + ((x2 - x) * i) / 10, y + ((y2 - y) * i) / 10);
      if (release) await p.mouse.up();
    };
    await drag(true);
    const key = (await plane(p)).keyframes[0]!;
    expect(Math.abs(key.roll ?? 0)).toBeGreaterThan(5);
    expect(key.rotation).toEqual([0, 30, 0]);
    await expect(field(p, 'Roll').inputValue()).resolves.toBe(String(key.roll));
    await button(p, 'Undo').click();
    expect((await plane(p)).keyframes[0]!.roll).toBeUndefined();
    await drag(false);
    expect(Math.abs((await plane(p)).keyframes[0]!.roll ?? 0)).toBeGreaterThan(5);
    await p.keyboard.press('Escape');
    await p.mouse.up();
    expect((await plane(p)).keyframes[0]!.roll).toBeUndefined();
    await button(p, 'Translate').click();
    await button(p, 'Undo').click(); // back to catmull-rom
    expect((await plane(p)).interpolation.path).toBe('catmull-rom');
  });

  it('look at offers the other objects, then a point with X, Y and Z', async () => {
    const p = b.page;
    await choice(p, 'Orientation').selectOption({ label: 'look at' });
    expect((await plane(p)).orientation).toMatchObject({ mode: 'look-at', target: 'ball' });
    const target = choice(p, 'Target');
    await expect(target.isVisible()).resolves.toBe(true);
    await expect(target.inputValue()).resolves.toBe('Ball');
    await expect(field(p, 'Bank').isVisible()).resolves.toBe(false);
    // ↓ opens the list (every other object, then the point), ↓ again moves to the point, Enter takes it.
    await target.click();
    await p.keyboard.press('ArrowDown');
    await expect(p.getByRole('listbox', { name: 'Target' }).getByRole('option').allTextContents()).resolves.toEqual(['Ball', 'Point (X, Y, Z)']);
    await p.keyboard.press('ArrowDown');
    await p.keyboard.press('Enter');
    expect((await plane(p)).orientation?.target).toEqual([0, 1, -8]); // where the ball stood
    await expect(target.inputValue()).resolves.toBe('Point (X, Y, Z)');
    await typeValue(p, 'Target X', '3');
    expect((await plane(p)).orientation?.target).toEqual([3, 1, -8]);
    // The point chosen again is the same point: nothing starts over.
    await target.click();
    for (const key of ['ArrowDown', 'ArrowDown', 'Enter']) await p.keyboard.press(key);
    expect((await plane(p)).orientation?.target).toEqual([3, 1, -8]);
    await undo(p);
    expect((await plane(p)).orientation?.target).toEqual([0, 1, -8]);
  });

  it('View ▸ Show frame ticks shows the banking along the path before anything plays', async () => {
    const p = b.page;
    await choice(p, 'Orientation').selectOption({ label: 'follow path' });
    await typeValue(p, 'Keyframe number', '1');
    const bankChange = async () => {
      const flat = await viewPixels(p);
      await typeValue(p, 'Bank', '1');
      const banked = await viewPixels(p);
      await undo(p);
      return changedPixels(flat, banked);
    };
    const without = await bankChange();
    const menu = async () => {
      await p.getByRole('menuitem', { name: 'View' }).click();
      await p.getByRole('menuitemcheckbox', { name: /Show frame ticks/ }).click();
      await frames(p, 3);
    };
    await menu();
    // The up ticks in the bend lean over: more of the picture changes than the plane alone.
    expect(await bankChange()).toBeGreaterThan(without + 10);
    await menu();
  });

  it('Closed path and the centripetal Path', async () => {
    const p = b.page;
    await p.getByRole('checkbox', { name: 'Closed path' }).check();
    expect((await plane(p)).interpolation.closed).toBe(true);
    await choice(p, 'Path').selectOption('centripetal');
    expect((await plane(p)).interpolation.path).toBe('centripetal');
    await undo(p);
    expect((await plane(p)).interpolation).toMatchObject({ path: 'catmull-rom', closed: true });
    expectNoErrors(errors);
  });

  it('Closed path is refused where the last and first keys both stand still apart: the box stays unticked, the status line says why', async () => {
    const p = b.page;
    const [plane0, ...rest] = SCENE.objects;
    const stopped = { ...SCENE, objects: [{ ...plane0!, keyframes: plane0!.keyframes.map((k, i) => (i === 1 ? k : { ...k, speed: 0 })) }, ...rest] };
    await openScene(p, stopped);
    const box = p.getByRole('checkbox', { name: 'Closed path' });
    await box.click();
    await expect(box.isChecked()).resolves.toBe(false);
    expect((await plane(p)).interpolation.closed).toBeUndefined();
    await expect(p.locator('#status').textContent()).resolves.toBe(
      'Keys 3 and 1 of Plane would lie apart with speeds 0 and 0: the object would never arrive (its closed path runs on from the last key back to the first). Give one of them a speed above 0.',
    );
    expectNoErrors(errors);
  });
});

describe('the Target choice in a scene of 5,000 objects', () => {
  const BALLS = 5000;
  const big = {
    ...SCENE,
    objects: [
      { ...SCENE.objects[0], orientation: { mode: 'look-at', target: 'ball-1' } },
      ...Array.from({ length: BALLS }, (_, i) => ({
        id: `ball-${i + 1}`, name: `Ball ${i + 1}`, type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' },
        keyframes: [{ position: [(i % 100) - 50, 1, -10 - Math.floor(i / 100)] }],
      })),
    ],
  };
  const listed = (p: Page) => p.getByRole('listbox', { name: 'Target' }).getByRole('option');

  it('typing part of a name lists the matches (never more than 200) and Enter or a click sets the target', async () => {
    const p = b.page;
    await openScene(p, big);
    await p.waitForFunction((n) => (window.inbetween.getScene().objects as unknown[]).length === n, BALLS + 1);
    await p.getByRole('option', { name: 'Plane' }).click();
    const target = choice(p, 'Target');
    await expect(target.inputValue()).resolves.toBe('Ball 1');
    await target.click();
    await p.keyboard.type('ball');
    // Every ball matches: the first 200 are listed, and the point; the rest are found by typing more.
    await expect(listed(p).count()).resolves.toBe(201);
    await expect(p.locator('.target-more').textContent()).resolves.toBe('200 of 5000 objects listed: type more of the name');
    await p.keyboard.type(' 4321');
    await expect(listed(p).allTextContents()).resolves.toEqual(['Ball 4321', 'Point (X, Y, Z)']);
    await p.keyboard.press('Enter');
    expect((await plane(p)).orientation?.target).toBe('ball-4321');
    await expect(target.inputValue()).resolves.toBe('Ball 4321');
    // Still in the field (the name chosen is selected): Ball 77 and Ball 770 … 779; a click on one takes it.
    await p.keyboard.type('ball 77');
    await expect(listed(p).count()).resolves.toBe(12);
    await listed(p).getByText('Ball 775', { exact: true }).click();
    expect((await plane(p)).orientation?.target).toBe('ball-775');
    // Escape closes the list and changes nothing; nothing found says so. (Focused from elsewhere, the field selects its text.)
    await p.getByRole('application', { name: '3D view' }).focus();
    await target.click();
    await p.keyboard.type('no such ball');
    await expect(listed(p).allTextContents()).resolves.toEqual(['Point (X, Y, Z)']);
    await expect(p.locator('.target-more').textContent()).resolves.toBe('No object\'s name holds "no such ball"');
    await p.keyboard.press('Escape');
    await expect(p.getByRole('listbox', { name: 'Target' }).isVisible()).resolves.toBe(false);
    await expect(target.inputValue()).resolves.toBe('Ball 775');
    expect((await plane(p)).orientation?.target).toBe('ball-775');
    expectNoErrors(errors);
  });
});
