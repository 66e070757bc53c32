// Issue 13 in the editor, driven as a user does: a key's speed point dragged up and down on the
// speed graph (live, one undo step, Escape cancels), the keyframe window's Ease, Arrive at and Pin
// arrival (a solved speed shown as derived, a refused pin's message beside the field, the pin in
// the dope sheet), Edit ▸ Fit to duration… and View ▸ Colour paths by ▸ speed, read back from the
// scene and from the pixels.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { GUTTER_W, ROW_H, RULER_H } from '../src/ui/dope-sheet.ts';
import { SPEED_COLOR } from '../src/ui/speed-graph.ts';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, field, frames, openEditor, openSceneFile, scene, typeValue } from './helpers.ts';

let b: Browser;
let errors: string[];

// Straight paths with known times: segment i takes 2 L / (v_i + v_{i+1}).
const key = (x: number, z: number, speed: number) => ({ position: [x, 0, z], speed, hold: 0 });
const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: [
    // 10 units from 1 to 4 units/s: 4 s a segment; keys reached at 0, 4, 8 and 12 s.
    { id: 'alpha', name: 'Alpha', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 0, 1), key(10, 0, 4), key(20, 0, 1), key(30, 0, 4)] },
    // 12 units at 2 units/s: 6 s.
    { id: 'beta', name: 'Beta', type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 6, 2), key(12, 6, 2)] },
  ],
};

interface V2Scene { objects: { keyframes: { speed: number; ease?: string; time?: number }[] }[] }
const v2 = (p: Page) => scene(p) as unknown as Promise<V2Scene>;
const speeds = async (p: Page, object: number) => (await v2(p)).objects[object]!.keyframes.map((k) => k.speed);

beforeAll(async () => {
  b = await launch({ width: 1280, height: 800 });
  errors = await openEditor(b.page, inject('baseUrl'));
  const p = b.page;
  await openSceneFile(p, { name: 'timing-ui.inbetween.json', contents: JSON.stringify(SCENE) });
  await frames(p, 3);
});
afterAll(async () => {
  expectNoErrors(errors);
  await b?.close();
});

const dopeSheet = (p: Page) => p.getByRole('application', { name: 'Dope sheet' });
const graph = (p: Page) => p.getByRole('img', { name: 'Speed graph' });

async function boxOf(p: Page, what: 'dope' | 'graph'): Promise<{ x: number; y: number; width: number; height: number }> {
  const box = await (what === 'dope' ? dopeSheet(p) : graph(p)).boundingBox();
  if (!box) throw new Error(`${what} not on screen`);
  return box;
}

/** Centres (CSS px from the dope sheet's left edge) of the runs of light pixels on row `row`'s centre line: its diamonds. */
async function diamondXs(p: Page, row: number): Promise<number[]> {
  await frames(p);
  return p.evaluate(({ row, rulerH, rowH, gutter }) => {
    const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base');
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error('no dope sheet canvas');
    const dpr = c.width / c.clientWidth;
    const d = ctx.getImageData(0, Math.floor((rulerH + row * rowH + rowH / 2) * dpr), c.width, 1).data;
    const light = (i: number) => Math.min(d[4 * i]!, d[4 * i + 1]!) > 185;
    const out: number[] = [];
    for (let i = Math.ceil(gutter * dpr); i < c.width; i++) {
      if (!light(i)) continue;
      let j = i;
      while (j + 1 < c.width && light(j + 1)) j++;
      out.push((i + j + 1) / 2 / dpr);
      i = j;
    }
    return out;
  }, { row, rulerH: RULER_H, rowH: ROW_H, gutter: GUTTER_W });
}

/** Pixels of a canvas (selector) within 60 of `hex`, in CSS px: how many, and their mean y in column x (NaN: none). */
async function colorIn(p: Page, selector: string, hex: string, column?: number): Promise<{ count: number; columnY: number }> {
  await frames(p);
  return p.evaluate(({ selector, hex, column }) => {
    const c = document.querySelector<HTMLCanvasElement>(selector);
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error(`no ${selector}`);
    const dpr = c.width / c.clientWidth;
    const want = [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16));
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const xi = column === undefined ? -1 : Math.round(column * dpr);
    let count = 0, sum = 0, n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i]! - want[0]!) + Math.abs(d[i + 1]! - want[1]!) + Math.abs(d[i + 2]! - want[2]!) >= 60) continue;
      count++;
      const px = (i / 4) % c.width;
      if (px === xi) { sum += Math.floor(i / 4 / c.width); n++; }
    }
    return { count, columnY: n ? sum / n / dpr : NaN };
  }, { selector, hex, column });
}

/** Where key `k` of the selected object (row `row`) has its speed point, in page coordinates. */
async function speedPoint(p: Page, row: number, k: number): Promise<{ x: number; y: number }> {
  const xs = await diamondXs(p, row);
  const dope = await boxOf(p, 'dope'), g = await boxOf(p, 'graph');
  const x = dope.x + xs[k]!;
  const { columnY } = await colorIn(p, '#timeline .graph-base', SPEED_COLOR, x - g.x);
  expect(columnY).not.toBeNaN();
  return { x, y: g.y + columnY };
}

const blur = (p: Page) => p.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

describe('the speed graph: dragging a key\'s speed point', () => {
  it('changes the speed live (curve, timing and dope sheet follow), as one undo step', async () => {
    const p = b.page;
    const before = await diamondXs(p, 0);
    const curveBefore = await colorIn(p, '#timeline .graph-base', SPEED_COLOR);
    const pt = await speedPoint(p, 0, 1);
    await p.mouse.move(pt.x, pt.y);
    await p.mouse.down();
    await p.mouse.move(pt.x, pt.y + 10, { steps: 2 });
    await p.mouse.move(pt.x, pt.y + 40, { steps: 4 });
    // During the drag: the key is slower, so the keys after it are reached later.
    const during = await speeds(p, 0);
    expect(during[1]).toBeLessThan(4);
    expect(during[1]).toBeGreaterThan(0);
    expect([during[0], during[2], during[3]]).toEqual([1, 1, 4]);
    const movedXs = await diamondXs(p, 0);
    expect(movedXs[2]!).toBeGreaterThan(before[2]! + 3);
    const curveDuring = await colorIn(p, '#timeline .graph-base', SPEED_COLOR);
    expect(curveDuring.count).not.toBe(curveBefore.count);
    await p.mouse.up();
    expect((await speeds(p, 0))[1]).toBe(during[1]);
    // The Speed field shows the dragged key's new speed.
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('2');
    await expect(field(p, 'Speed').inputValue()).resolves.toBe(String(during[1]));
    await button(p, 'Undo').click();
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
    (await diamondXs(p, 0)).forEach((x, i) => expect(Math.abs(x - before[i]!)).toBeLessThanOrEqual(1));
  });

  it('Escape during the drag puts the speed back and leaves no undo step', async () => {
    const p = b.page;
    const pt = await speedPoint(p, 0, 2);
    await p.mouse.move(pt.x, pt.y);
    await p.mouse.down();
    await p.mouse.move(pt.x, pt.y - 30, { steps: 4 });
    expect((await speeds(p, 0))[2]).toBeGreaterThan(1);
    await p.keyboard.press('Escape');
    await p.mouse.up();
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
    await button(p, 'Undo').click();
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
    await button(p, 'Redo').click(); // the first test's drag, undone there, comes back: nothing else was recorded
    expect((await speeds(p, 0))[1]).toBeLessThan(4);
    await button(p, 'Undo').click();
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
  });
});

describe('the keyframe window: Ease, Arrive at and the pin', () => {
  it('sets a key\'s ease; Undo takes it back', async () => {
    const p = b.page;
    await typeValue(p, 'Keyframe number', '2');
    await p.getByRole('combobox', { name: 'Ease' }).selectOption('smooth');
    expect((await v2(p)).objects[0]!.keyframes[1]!.ease).toBe('smooth');
    await blur(p);
    await p.keyboard.press('Control+z');
    expect((await v2(p)).objects[0]!.keyframes[1]!.ease).toBeUndefined();
    await expect(p.getByRole('combobox', { name: 'Ease' }).inputValue()).resolves.toBe('linear');
  });

  it('Arrive at pins the key (pin in the dope sheet); the speeds before it are solved and shown as derived', async () => {
    const p = b.page;
    const pin = '#ff5a7a';
    expect((await colorIn(p, '#timeline .dope-base', pin)).count).toBe(0);
    const was = await diamondXs(p, 0);
    const x = (t: number) => was[0]! + ((was[3]! - was[0]!) * t) / 12;
    await typeValue(p, 'Keyframe number', '3');
    await expect(field(p, 'Arrive at').inputValue()).resolves.toBe('8');
    await expect(p.getByRole('checkbox', { name: 'Pin arrival' }).isChecked()).resolves.toBe(false);
    await typeValue(p, 'Arrive at', '4');
    expect((await v2(p)).objects[0]!.keyframes[2]!.time).toBe(4);
    await expect(p.getByRole('checkbox', { name: 'Pin arrival' }).isChecked()).resolves.toBe(true);
    // Key 3 is now reached at 4 s instead of 8 (the time axis may follow the shorter scene: no
    // zoom or pan was made, so it is read again from the first and the last key).
    const xs = await diamondXs(p, 0);
    const last = 4 + 20 / 6; // key 4 after the pin: from the solved 2 units/s to the typed 4
    expect(Math.abs((xs[2]! - xs[0]!) / (xs[3]! - xs[0]!) - 4 / last)).toBeLessThan(0.02);
    expect(x(8)).toBeGreaterThan(xs[2]! + 20);
    expect((await colorIn(p, '#timeline .dope-base', pin)).count).toBeGreaterThan(5);
    // Key 2's speed is solved (twice the typed 4, as the run takes half the time): shown, marked, not typed.
    await typeValue(p, 'Keyframe number', '2');
    const speed = field(p, 'Speed');
    await expect(speed.inputValue()).resolves.toBe('8');
    await expect(speed.evaluate((e) => (e as HTMLInputElement).readOnly)).resolves.toBe(true);
    await expect(p.locator('.speed-field .field-hint').textContent()).resolves.toMatch(/^derived: solved/);
    expect((await v2(p)).objects[0]!.keyframes[1]!.speed).toBe(4); // the typed shape is kept
  });

  it('a pin that cannot be reached is refused with the message beside the field', async () => {
    const p = b.page;
    await typeValue(p, 'Keyframe number', '4');
    await typeValue(p, 'Arrive at', '1');
    const message = p.locator('.field', { has: field(p, 'Arrive at') }).locator('.field-error');
    await expect(message.textContent()).resolves.toMatch(/^Key 4 of Alpha cannot be reached by 1\.00 s, the earliest possible is/);
    expect((await v2(p)).objects[0]!.keyframes[3]!.time).toBeUndefined();
  });

  it('the toggle takes the pin away; Undo puts it back', async () => {
    const p = b.page;
    await typeValue(p, 'Keyframe number', '3');
    await p.getByRole('checkbox', { name: 'Pin arrival' }).uncheck();
    expect((await v2(p)).objects[0]!.keyframes[2]!.time).toBeUndefined();
    await expect(field(p, 'Arrive at').inputValue()).resolves.toBe('8');
    expect((await colorIn(p, '#timeline .dope-base', '#ff5a7a')).count).toBe(0);
    await button(p, 'Undo').click();
    expect((await v2(p)).objects[0]!.keyframes[2]!.time).toBe(4);
    await button(p, 'Undo').click();
    expect((await v2(p)).objects[0]!.keyframes[2]!.time).toBeUndefined();
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('1');
  });
});

describe('Edit ▸ Fit to duration…', () => {
  const open = async (p: Page) => {
    await p.getByRole('menuitem', { name: 'Edit' }).click();
    await p.getByRole('menuitem', { name: 'Fit to duration…' }).click();
    return p.getByRole('dialog', { name: 'Fit to duration' });
  };

  it('scales every speed so that the animation lasts the seconds typed, one undo step', async () => {
    const p = b.page;
    const dialog = await open(p);
    await expect(dialog.getByRole('textbox', { name: 'Duration' }).inputValue()).resolves.toBe('12');
    await dialog.getByRole('textbox', { name: 'Duration' }).fill('24');
    await dialog.getByRole('button', { name: 'Fit' }).click();
    await expect(dialog.isVisible()).resolves.toBe(false);
    // Written as the field shows them: 0.5, not 0.49999999999999994.
    expect(await speeds(p, 0)).toEqual([0.5, 2, 0.5, 2]);
    expect(await speeds(p, 1)).toEqual([1, 1]);
    await button(p, 'Undo').click();
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
    expect(await speeds(p, 1)).toEqual([2, 2]);
  });

  it('shows a refusal in the dialog and changes nothing; Escape closes it', async () => {
    const p = b.page;
    const dialog = await open(p);
    await dialog.getByRole('textbox', { name: 'Duration' }).fill('0.001');
    await dialog.getByRole('button', { name: 'Fit' }).click();
    await expect(dialog.getByRole('status').textContent()).resolves.toMatch(/would need a speed of .*above 1000/);
    await dialog.getByRole('textbox', { name: 'Duration' }).fill('soon');
    await dialog.getByRole('textbox', { name: 'Duration' }).press('Enter');
    await expect(dialog.getByRole('status').textContent()).resolves.toMatch(/^The duration must be a number of seconds above 0 .*\(got soon\)/);
    await p.keyboard.press('Escape');
    await expect(dialog.count()).resolves.toBe(0);
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
  });

  it('the selected objects only', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Beta' }).click();
    const dialog = await open(p);
    await dialog.getByRole('radio', { name: 'Selected objects' }).check();
    await dialog.getByRole('textbox', { name: 'Duration' }).fill('12');
    await dialog.getByRole('button', { name: 'Fit' }).click();
    expect(await speeds(p, 1)).toEqual([1, 1]);
    expect(await speeds(p, 0)).toEqual([1, 4, 1, 4]);
    await button(p, 'Undo').click();
    expect(await speeds(p, 1)).toEqual([2, 2]);
  });
});

describe('View ▸ Colour paths by', () => {
  /**
   * The 3D view's pixels against the ones kept by the last `keep` call: how many changed, and of
   * those how many are now bluish, cyan or green (the slow half of the ramp), which the grey paths
   * and the yellow selected path never are. Counted in the page: the pixels stay there.
   */
  const recoloured = async (p: Page, keep = false): Promise<{ changed: number; cool: number }> => {
    await frames(p, 3);
    return p.evaluate((keep) => {
      const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas');
      if (!gl) throw new Error('no canvas');
      const c = document.createElement('canvas');
      c.width = gl.width;
      c.height = gl.height;
      const ctx = c.getContext('2d', { willReadFrequently: true });
      if (!ctx) throw new Error('no 2d context');
      ctx.drawImage(gl, 0, 0);
      const b = ctx.getImageData(0, 0, c.width, c.height).data;
      const w = window as unknown as { keptPixels?: Uint8ClampedArray };
      if (keep) w.keptPixels = b;
      const a = w.keptPixels ?? b;
      let changed = 0, cool = 0;
      for (let i = 0; i < a.length; i += 4) {
        if (Math.abs(a[i]! - b[i]!) + Math.abs(a[i + 1]! - b[i + 1]!) + Math.abs(a[i + 2]! - b[i + 2]!) < 60) continue;
        changed++;
        if (b[i + 1]! > b[i]! + 40 || b[i + 2]! > b[i]! + 60) cool++;
      }
      return { changed, cool };
    }, keep);
  };
  /** Waits until the camera stands still (View ▸ Frame all flies it there). */
  const cameraSettled = async (p: Page) => {
    let last = '';
    for (let i = 0; i < 50; i++) {
      const now = JSON.stringify(await p.evaluate(() => window.inbetween.getCamera()));
      if (now === last) return;
      last = now;
      await p.waitForTimeout(150);
    }
    throw new Error('the camera did not settle');
  };
  const choose = async (p: Page, label: string) => {
    await p.getByRole('menuitem', { name: 'View' }).click();
    await p.getByRole('menuitem', { name: 'Colour paths by' }).click();
    await p.getByRole('menuitemcheckbox', { name: label }).click();
  };

  it('speed: each path coloured from the engine\'s speeds, with a legend; None takes it away', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'View' }).click();
    await p.getByRole('menuitem', { name: 'Frame all' }).click();
    await cameraSettled(p);
    await recoloured(p, true);
    await choose(p, 'Speed');
    const legend = p.getByRole('img', { name: 'Path colours: speed from 1 to 4 units/s, blue to red' });
    await expect(legend.isVisible()).resolves.toBe(true);
    const coloured = await recoloured(p);
    expect(coloured.changed).toBeGreaterThan(100);
    expect(coloured.cool).toBeGreaterThan(50);
    await choose(p, 'Acceleration');
    // 3 units/s over 4 s on every segment of Alpha, none on Beta.
    await expect(p.getByRole('img', { name: 'Path colours: acceleration from 0 to 0.75 units/s², blue to red' }).isVisible()).resolves.toBe(true);
    await choose(p, 'None');
    await expect(p.locator('.path-legend').isHidden()).resolves.toBe(true);
    expect((await recoloured(p)).changed).toBeLessThan(10);
  });
});

describe('the manual', () => {
  it('shows the picture of a pinned dope sheet and a smooth speed graph', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'Help' }).click();
    await p.getByRole('menuitem', { name: 'User manual' }).click();
    const picture = p.getByRole('dialog', { name: 'User manual' }).getByRole('img', { name: /^The timeline with a pinned key/ });
    await picture.scrollIntoViewIfNeeded();
    await p.waitForFunction(() => [...document.querySelectorAll<HTMLImageElement>('.manual-picture img')].every((i) => i.complete));
    await expect(picture.evaluate((i) => (i as HTMLImageElement).naturalWidth)).resolves.toBeGreaterThan(600);
    await p.keyboard.press('Escape');
  });
});
