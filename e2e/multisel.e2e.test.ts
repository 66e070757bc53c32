// Issue 13, editor part B, driven as a user does: dragging diamonds in the dope sheet pins keys in
// time (Shift: frames, Alt: the later keys too, Escape, Undo, refused times said in the status
// bar); keys selected by Shift-click and Shift-box across objects and scaled in time with S or a
// typed factor; objects selected by Ctrl/Shift-click in the list and deleted together; the
// keyframe window's "—" for mixed values; window.inbetween.getSelection().
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { GUTTER_W, ROW_H, RULER_H } from '../src/ui/dope-sheet.ts';
import { Vector3 } from 'three';
import { launch, type Browser } from './browser.ts';
import { toScreen, viewCamera } from './view-camera.ts';
import { button, expectNoErrors, field, frames, openEditor, openSceneFile, options, typeValue } from './helpers.ts';

let b: Browser;
let errors: string[];

// Straight paths, so every arrival time is known: segment i takes 2 L / (v_i + v_{i+1}).
const key = (x: number, speed: number, hold = 0) => ({ position: [x, 0, 0], speed, hold });
const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: [
    // Arrivals 0, 5 (hold 1), 11, 21.
    { id: 'alpha', name: 'Alpha', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 2), key(10, 2, 1), key(20, 2), key(40, 2)] },
    // Arrivals 0, 4, 8.
    { id: 'beta', name: 'Beta', type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 4), key(12, 2), key(24, 4)] },
    { id: 'gamma', name: 'Gamma', type: 'cone', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 1), key(3, 1)] },
  ],
};

interface Key { position: number[]; speed: number; hold: number; time?: number; ease?: string }
interface Scene { objects: { id: string; keyframes: Key[] }[] }
const doc = (p: Page): Promise<Scene> => p.evaluate(() => window.inbetween.getScene() as unknown as Scene);
const selection = (p: Page) => p.evaluate(() => window.inbetween.getSelection());
const status = (p: Page) => p.locator('#status').textContent();

async function load(p: Page): Promise<void> {
  await openSceneFile(p, { name: 'multi.inbetween.json', contents: JSON.stringify(SCENE) });
  await frames(p, 3);
}

beforeAll(async () => {
  b = await launch({ width: 1280, height: 800 });
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

const dopeSheet = (p: Page) => p.getByRole('application', { name: 'Dope sheet' });
const rowY = (row: number) => RULER_H + row * ROW_H + ROW_H / 2;

/** Page coordinates of second t in row `row`, from the diamonds of Alpha's first and last keys (0 s and 21 s after a fit). */
async function at(p: Page): Promise<(t: number, row: number) => { x: number; y: number }> {
  await frames(p);
  const box = (await dopeSheet(p).boundingBox())!;
  const xs = await p.evaluate(({ rulerH, rowH, gutter }) => {
    const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base')!;
    const ctx = c.getContext('2d')!;
    const dpr = c.width / c.clientWidth;
    const d = ctx.getImageData(0, Math.floor((rulerH + rowH / 2) * dpr), c.width, 1).data;
    const out: number[] = [];
    for (let i = Math.ceil(gutter * dpr); i < c.width; i++) {
      const on = (j: number) => Math.min(d[4 * j]!, d[4 * j + 1]!, d[4 * j + 2]!) > 185 || (d[4 * j]! > 230 && d[4 * j + 2]! < 90);
      if (!on(i)) continue;
      let j = i;
      while (j + 1 < c.width && on(j + 1)) j++;
      out.push((i + j + 1) / 2 / dpr);
      i = j;
    }
    return out;
  }, { rulerH: RULER_H, rowH: ROW_H, gutter: GUTTER_W });
  const x0 = xs[0]!, x21 = xs.at(-1)!;
  return (t, row) => ({ x: box.x + x0 + ((x21 - x0) * t) / 21, y: box.y + rowY(row) });
}

/** Pixels of the view in the selection outline's colour (#ffd54a). */
async function outlinePixels(p: Page): Promise<number> {
  await frames(p, 3);
  return p.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(gl, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - 0xff) + Math.abs(d[i + 1]! - 0xd5) + Math.abs(d[i + 2]! - 0x4a) < 40) n++;
    return n;
  });
}

async function drag(p: Page, from: { x: number; y: number }, to: { x: number; y: number }, end = true): Promise<void> {
  await p.mouse.move(from.x, from.y);
  await p.mouse.down();
  await p.mouse.move((from.x + to.x) / 2, to.y, { steps: 3 });
  await p.mouse.move(to.x, to.y, { steps: 3 });
  if (end) await p.mouse.up();
}

describe('the dope sheet: keys in time', () => {
  beforeAll(async () => { await load(b.page); });

  it('dragging a diamond pins its key to the new time (Shift: whole frames); one undo step', async () => {
    const p = b.page;
    const pos = await at(p);
    await p.keyboard.down('Shift');
    await drag(p, pos(11, 0), pos(13, 0));
    await p.keyboard.up('Shift');
    const k = (await doc(p)).objects[0]!.keyframes;
    // Whole frames at 25 fps, where the pointer let go (13 s give or take a pixel).
    expect(Math.abs(k[2]!.time! - 13)).toBeLessThan(0.05);
    expect(Math.abs(k[2]!.time! * 25 - Math.round(k[2]!.time! * 25))).toBeLessThan(1e-9);
    expect(k[1]!.time).toBeUndefined();
    await expect(status(p)).resolves.toBe('Retime keyframe');
    // The playhead followed the key being edited to its new arrival.
    expect(await p.evaluate(() => window.inbetween.getTime())).toBeCloseTo(k[2]!.time!, 6);
    await button(p, 'Undo').click();
    expect((await doc(p)).objects[0]!.keyframes[2]!.time).toBeUndefined();
  });

  it('Alt-drag moves the key and every later key together', async () => {
    const p = b.page;
    const pos = await at(p);
    await p.keyboard.down('Shift');
    await p.keyboard.down('Alt');
    await drag(p, pos(11, 0), pos(12, 0));
    await p.keyboard.up('Alt');
    await p.keyboard.up('Shift');
    const times = (await doc(p)).objects[0]!.keyframes.map((x) => x.time);
    expect(times.slice(0, 2)).toEqual([undefined, undefined]);
    expect(Math.abs(times[2]! - 12)).toBeLessThan(0.05);
    // The last key moved by just as much: 21 s + (t − 11 s).
    expect(times[3]).toBeCloseTo(times[2]! + 10, 6);
    await button(p, 'Undo').click();
    expect((await doc(p)).objects[0]!.keyframes.map((x) => x.time)).toEqual([undefined, undefined, undefined, undefined]);
  });

  it('Escape cancels the drag and leaves nothing new to undo; a time the pins cannot meet is refused and said', async () => {
    const p = b.page;
    const pos = await at(p);
    const undo = button(p, 'Undo');
    const canUndo = await undo.isEnabled();
    await drag(p, pos(11, 0), pos(15, 0), false);
    expect((await doc(p)).objects[0]!.keyframes[2]!.time).toBeGreaterThan(14);
    await p.keyboard.press('Escape');
    await p.mouse.up();
    expect((await doc(p)).objects[0]!.keyframes[2]!.time).toBeUndefined();
    expect(await undo.isEnabled()).toBe(canUndo);
    // Key 3 cannot arrive at 0.5 s: key 2 holds for 1 s on the way.
    await drag(p, pos(11, 0), pos(0.5, 0), false);
    await expect(status(p)).resolves.toMatch(/cannot be reached by/);
    await p.mouse.up();
    const t = (await doc(p)).objects[0]!.keyframes[2]!.time;
    expect(t === undefined || t > 1).toBe(true);
    if (t !== undefined) await undo.click();
  });
});

describe('multi-selection', () => {
  beforeAll(async () => { await load(b.page); });

  it('Shift-click and a Shift-box select keys across objects; the keyframe window shows — and writes a typed speed to all', async () => {
    const p = b.page;
    const pos = await at(p);
    // Alpha's key at 5 s, then Shift-click Beta's at 4 s.
    await p.mouse.click(pos(5, 0).x, pos(5, 0).y);
    await p.keyboard.down('Shift');
    await p.mouse.click(pos(4, 1).x, pos(4, 1).y);
    await p.keyboard.up('Shift');
    expect(await selection(p)).toEqual({
      objects: ['beta', 'alpha'],
      keys: [{ object: 'beta', key: 1 }, { object: 'alpha', key: 1 }],
    });
    // Both have speed 2: shown; their holds differ (0 and 1): "—".
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('2');
    await expect(field(p, 'Hold').inputValue()).resolves.toBe('—');
    // A box over the keys at 8 s and 11 s of Beta and Alpha adds them.
    const a = pos(7.5, 0), z = pos(11.5, 1);
    await p.keyboard.down('Shift');
    await drag(p, { x: a.x, y: a.y - 8 }, { x: z.x, y: z.y + 8 });
    await p.keyboard.up('Shift');
    const keys = (await selection(p)).keys;
    expect(keys).toHaveLength(4);
    expect(keys).toEqual(expect.arrayContaining([{ object: 'alpha', key: 2 }, { object: 'beta', key: 2 }]));
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('—');
    await typeValue(p, 'Speed', '3');
    const o = (await doc(p)).objects;
    expect([o[0]!.keyframes[1]!.speed, o[0]!.keyframes[2]!.speed, o[1]!.keyframes[1]!.speed, o[1]!.keyframes[2]!.speed]).toEqual([3, 3, 3, 3]);
    expect([o[0]!.keyframes[0]!.speed, o[0]!.keyframes[3]!.speed, o[1]!.keyframes[0]!.speed]).toEqual([2, 2, 4]);
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('3');
    await button(p, 'Undo').click();
    expect((await doc(p)).objects[1]!.keyframes[2]!.speed).toBe(4);
  });

  it('Delete deletes the selected keys as one undo step', async () => {
    const p = b.page;
    await dopeSheet(p).focus();
    await p.keyboard.press('Delete');
    const o = (await doc(p)).objects;
    expect(o[0]!.keyframes.map((x) => x.position[0])).toEqual([0, 40]);
    expect(o[1]!.keyframes.map((x) => x.position[0])).toEqual([0]);
    await button(p, 'Undo').click();
    expect((await doc(p)).objects.map((x) => x.keyframes.length)).toEqual([4, 3, 2]);
  });

  it('Object ▸ Ease selected keys sets the ease of every selected key, one undo step', async () => {
    const p = b.page;
    const pos = await at(p);
    await p.mouse.click(pos(5, 0).x, pos(5, 0).y);
    const a = pos(3.5, 0), z = pos(11.5, 1);
    await p.keyboard.down('Shift');
    await drag(p, { x: a.x, y: a.y - 8 }, { x: z.x, y: z.y + 8 });
    await p.keyboard.up('Shift');
    expect((await selection(p)).keys).toHaveLength(4);
    await p.getByRole('menuitem', { name: 'Object' }).click();
    await p.getByRole('menuitem', { name: 'Ease selected keys: smooth' }).click();
    const o = (await doc(p)).objects;
    expect(o[0]!.keyframes.map((x) => x.ease)).toEqual([undefined, 'smooth', 'smooth', undefined]);
    expect(o[1]!.keyframes.map((x) => x.ease)).toEqual([undefined, 'smooth', 'smooth']);
    await expect(status(p)).resolves.toBe('Set ease of 4 keyframes');
    await button(p, 'Undo').click();
    expect((await doc(p)).objects[1]!.keyframes.map((x) => x.ease)).toEqual([undefined, undefined, undefined]);
  });

  it('holding S, a drag scales the selected keys in time around the first; Escape cancels; Undo', async () => {
    const p = b.page;
    const pos = await at(p);
    // Alpha's keys at 5 s and 11 s: dragged from 11 s to 9.5 s around 5 s, a factor 0.75 (key 3 at 9.5 s).
    await p.mouse.click(pos(5, 0).x, pos(5, 0).y);
    await p.keyboard.down('Shift');
    await p.mouse.click(pos(11, 0).x, pos(11, 0).y);
    await p.keyboard.up('Shift');
    await dopeSheet(p).focus();
    await p.keyboard.down('s');
    await drag(p, pos(11, 2), pos(9.5, 2), false);
    const during = (await doc(p)).objects[0]!.keyframes;
    expect(during[1]!.time).toBe(5);
    expect(Math.abs(during[2]!.time! - 9.5)).toBeLessThan(0.1);
    await p.keyboard.press('Escape');
    await p.mouse.up();
    expect((await doc(p)).objects[0]!.keyframes.map((x) => x.time)).toEqual([undefined, undefined, undefined, undefined]);
    await drag(p, pos(11, 2), pos(9.5, 2));
    expect(Math.abs((await doc(p)).objects[0]!.keyframes[2]!.time! - 9.5)).toBeLessThan(0.1);
    await expect(status(p)).resolves.toBe('Scale key times');
    // Longer than key 2's fixed speed allows (10 units at 2 u/s slowing to 0 take 10 s): refused and said.
    await drag(p, pos(11, 2), pos(21, 2));
    await p.keyboard.up('s');
    await expect(status(p)).resolves.toMatch(/^Key 3 of Alpha cannot be reached as late as [0-9.]+ s, the latest possible is 16.00 s/);
    expect((await doc(p)).objects[0]!.keyframes[2]!.time).toBeLessThanOrEqual(16);
    await button(p, 'Undo').click();
    await button(p, 'Undo').click();
    expect((await doc(p)).objects[0]!.keyframes[2]!.time).toBeUndefined();
    // A typed factor: Object ▸ Scale key times…
    await p.getByRole('menuitem', { name: 'Object' }).click();
    await p.getByRole('menuitem', { name: 'Scale key times…' }).click();
    const dialog = p.getByRole('dialog', { name: 'Scale key times' });
    await dialog.getByRole('textbox', { name: 'Time scale factor' }).fill('0');
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect(dialog.getByRole('status').textContent()).resolves.toBe('The time scale must be a number above 0 (got 0)');
    await dialog.getByRole('textbox', { name: 'Time scale factor' }).fill('1.5');
    await dialog.getByRole('button', { name: 'OK' }).click();
    expect((await doc(p)).objects[0]!.keyframes.map((x) => x.time)).toEqual([undefined, 5, 14, undefined]);
    await button(p, 'Undo').click();
  });

  it('Ctrl-click and Shift-click in the object list select several objects; Delete deletes them as one undo step', async () => {
    const p = b.page;
    const list = options(p);
    await list.nth(0).click();
    await list.nth(2).click({ modifiers: ['Control'] });
    expect((await selection(p)).objects).toEqual(['alpha', 'gamma']);
    await expect(list.nth(2).getAttribute('aria-selected')).resolves.toBe('true');
    await expect(list.nth(1).getAttribute('aria-selected')).resolves.toBe('false');
    await list.nth(1).click({ modifiers: ['Shift'] });
    expect((await selection(p)).objects).toEqual(['alpha', 'beta']);
    await p.getByRole('listbox', { name: 'Objects' }).focus();
    await p.keyboard.press('Delete');
    expect((await doc(p)).objects.map((o) => o.id)).toEqual(['gamma']);
    await button(p, 'Undo').click();
    expect((await doc(p)).objects.map((o) => o.id)).toEqual(['alpha', 'beta', 'gamma']);
  });

  it('a Shift-drag in the view boxes objects into the selection; a plain drag still orbits', async () => {
    const p = b.page;
    await options(p).nth(1).click();
    expect((await selection(p)).objects).toEqual(['beta']);
    const view = (await p.locator('#viewport').boundingBox())!;
    const camera = () => p.evaluate(() => window.inbetween.getCamera().position);
    const oneOutline = await outlinePixels(p);
    expect(oneOutline).toBeGreaterThan(0);
    // A box in the top-left corner holds no object (they all stand at the origin, in the middle).
    await p.keyboard.down('Shift');
    await drag(p, { x: view.x + 10, y: view.y + 10 }, { x: view.x + 60, y: view.y + 60 });
    expect((await selection(p)).objects).toEqual(['beta']);
    const before = await camera();
    // A box over the whole view takes all three, Beta staying first.
    await drag(p, { x: view.x + 5, y: view.y + 5 }, { x: view.x + view.width - 5, y: view.y + view.height - 5 });
    await p.keyboard.up('Shift');
    expect((await selection(p)).objects).toEqual(['beta', 'alpha', 'gamma']);
    expect(await camera()).toEqual(before);
    // The other selected objects are outlined too: more of the selection colour in the view.
    expect(await outlinePixels(p)).toBeGreaterThan(oneOutline * 1.2);
    await drag(p, { x: view.x + 100, y: view.y + 100 }, { x: view.x + 200, y: view.y + 120 });
    expect(await camera()).not.toEqual(before);
  });

  it('the gizmo moves the selected objects together, as one undo step', async () => {
    const p = b.page;
    await button(p, 'Stop').click();
    await options(p).nth(0).click();
    await options(p).nth(2).click({ modifiers: ['Control'] });
    await p.getByRole('application', { name: '3D view' }).focus();
    await p.keyboard.press('Home');
    await frames(p);
    // The gizmo's +x arrow at Alpha's first key (the origin): its pick zone is 0 … 0.6 of the
    // handle's size along x (TransformControls' size: proportional to the distance; ours is 0.8).
    const { camera } = await viewCamera(p);
    const size = (new Vector3(0, 0, 0).distanceTo(camera.position) * Math.min(1.9 * Math.tan((Math.PI * camera.fov) / 360), 7) * 0.8) / 4;
    const [x, y] = await toScreen(p, [0.45 * size, 0, 0]);
    const [x2, y2] = await toScreen(p, [0.45 * size + 3, 0, 0]);
    await p.mouse.move(x, y);
    await frames(p);
    await p.mouse.down();
    for (let i = 1; i <= 10; i++) await p.mouse.move(x + ((x2 - x) * i) / 10, y + ((y2 - y) * i) / 10);
    await p.mouse.up();
    const o = (await doc(p)).objects;
    const ax = o[0]!.keyframes[0]!.position;
    expect(ax[0]).toBeGreaterThan(2.5);
    expect(ax[0]).toBeLessThan(3.5);
    expect(o[2]!.keyframes[0]!.position).toEqual(ax);
    expect(o[1]!.keyframes[0]!.position).toEqual([0, 0, 0]);
    await button(p, 'Undo').click();
    const back = (await doc(p)).objects;
    expect([back[0]!.keyframes[0]!.position, back[2]!.keyframes[0]!.position]).toEqual([[0, 0, 0], [0, 0, 0]]);
    expectNoErrors(errors);
  });
});
