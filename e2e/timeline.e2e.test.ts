// The dope sheet and the speed graph, driven with the mouse as a user does: diamonds where the keys
// are reached (read from the canvas' pixels and compared with the arrival times of a scene whose
// times are known exactly), clicking a diamond, scrubbing on the ruler, zoom and pan, the speed graph
// following a speed edit, the layout, and the cost of a redraw at 10,000 objects.
import type { Locator, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { GUTTER_W, ROW_H, RULER_H } from '../src/ui/dope-sheet.ts';
import { DISTANCE_COLOR, SPEED_COLOR } from '../src/ui/speed-graph.ts';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, field, frames, openEditor, openSceneFile, options, scene, time, typeValue } from './helpers.ts';

let b: Browser;
let errors: string[];

// Straight paths, so every arrival time is known: segment i takes 2 L / (v_i + v_{i+1}).
const key = (x: number, speed: number, hold = 0) => ({ position: [x, 0, 0], speed, hold });
const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: [
    // 0 → 5 (L 10 at 2), hold 1, → 11 (L 10 at 2), → 21 (L 20 at 2)
    { id: 'alpha', name: 'Alpha', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 2), key(10, 2, 1), key(20, 2), key(40, 2)] },
    // 0 → 4 (L 12 from 4 to 2: brakes), → 8 (L 12 from 2 to 4: speeds up)
    { id: 'beta', name: 'Beta', type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [key(0, 4), key(12, 2), key(24, 4)] },
    // One key: it stands; its row has one diamond at 0 and nothing is NaN.
    { id: 'gamma', name: '<b>Gamma</b> with a name far too long for the column', type: 'cone',
      interpolation: { path: 'linear', rotation: 'euler' }, keyframes: [key(5, 1)] },
  ],
};
const ALPHA = [0, 5, 11, 21];
const BETA = [0, 4, 8];

beforeAll(async () => {
  b = await launch({ width: 1280, height: 800 });
  errors = await openEditor(b.page, inject('baseUrl'));
  const p = b.page;
  await openSceneFile(p, { name: 'timing.inbetween.json', contents: JSON.stringify(SCENE) });
  await frames(p, 3);
});
afterAll(async () => {
  await b?.close();
});

const dopeSheet = (p: Page) => p.getByRole('application', { name: 'Dope sheet' });
async function boxOf(l: Locator): Promise<{ x: number; y: number; width: number; height: number }> {
  const box = await l.boundingBox();
  if (!box) throw new Error('not on screen');
  return box;
}
const rowY = (row: number) => RULER_H + row * ROW_H + ROW_H / 2;

interface Diamond { x: number; current: boolean }

/**
 * The diamonds drawn in the first `rows` rows, read from the dope sheet's row canvas: runs of
 * light grey, white or (the current key) yellow pixels along each row's centre line, right of the
 * name column. Centres in CSS pixels from the canvas' left edge.
 */
async function diamonds(p: Page, rows: number): Promise<Diamond[][]> {
  await frames(p);
  return p.evaluate(({ rows, rulerH, rowH, gutter }) => {
    const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base');
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error('no dope sheet canvas');
    const dpr = c.width / c.clientWidth;
    const out: { x: number; current: boolean }[][] = [];
    for (let r = 0; r < rows; r++) {
      const y = Math.floor((rulerH + r * rowH + rowH / 2) * dpr);
      const d = ctx.getImageData(0, y, c.width, 1).data;
      const kind = (i: number) => {
        const R = d[4 * i]!, G = d[4 * i + 1]!, B = d[4 * i + 2]!;
        if (R > 230 && G > 160 && G < 220 && B < 90) return 2; // current key
        return Math.min(R, G, B) > 185 ? 1 : 0;
      };
      const row: { x: number; current: boolean }[] = [];
      for (let i = Math.ceil(gutter * dpr); i < c.width; i++) {
        const k = kind(i);
        if (!k) continue;
        let j = i;
        while (j + 1 < c.width && kind(j + 1) === k) j++;
        row.push({ x: (i + j + 1) / 2 / dpr, current: k === 2 });
        i = j;
      }
      out.push(row);
    }
    return out;
  }, { rows, rulerH: RULER_H, rowH: ROW_H, gutter: GUTTER_W });
}

/** Second → pixel, from the two diamonds of a row whose times are known. */
const mapping = (x0: number, t0: number, x1: number, t1: number) => (t: number) => x0 + ((x1 - x0) * (t - t0)) / (t1 - t0);

async function clickAt(p: Page, x: number, y: number): Promise<void> {
  const box = await dopeSheet(p).boundingBox();
  if (!box) throw new Error('no dope sheet');
  await p.mouse.click(box.x + x, box.y + y);
}

/** The graph canvas' pixels of one colour (within a tolerance), as a 0/1 mask, and their count. */
async function graphMask(p: Page, color: string): Promise<{ mask: number[]; count: number; width: number; height: number }> {
  await frames(p);
  return p.evaluate((hex) => {
    const c = document.querySelector<HTMLCanvasElement>('#timeline .graph-base');
    const ctx = c?.getContext('2d');
    if (!c || !ctx) throw new Error('no speed graph canvas');
    const want = [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16));
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const mask: number[] = [];
    let count = 0;
    for (let i = 0; i < d.length; i += 4) {
      const hit = Math.abs(d[i]! - want[0]!) + Math.abs(d[i + 1]! - want[1]!) + Math.abs(d[i + 2]! - want[2]!) < 60 ? 1 : 0;
      mask.push(hit);
      count += hit;
    }
    return { mask, count, width: c.width, height: c.height };
  }, color);
}

/** Mean height (pixel row) of the mask's pixels in column x (CSS px), or NaN. */
function columnY(m: { mask: number[]; width: number; height: number }, x: number): number {
  let sum = 0, n = 0;
  const xi = Math.round(x);
  for (let y = 0; y < m.height; y++) if (m.mask[y * m.width + xi]) { sum += y; n++; }
  return n ? sum / n : NaN;
}

describe('the dope sheet', () => {
  it('sits under the 3D view with the speed graph, inside the window at 1280×800', async () => {
    const p = b.page;
    const view = await boxOf(p.getByRole('application', { name: '3D view' }));
    const slider = await boxOf(p.getByRole('slider', { name: 'Playhead' }));
    const dope = await boxOf(dopeSheet(p));
    const graph = await boxOf(p.getByRole('img', { name: 'Speed graph' }));
    const status = await boxOf(p.locator('#status'));
    expect(view.height).toBeGreaterThan(350);
    // Top to bottom, none over another: view, strip, dope sheet, graph, status bar.
    expect(slider.y).toBeGreaterThanOrEqual(view.y + view.height - 1);
    expect(dope.y).toBeGreaterThanOrEqual(slider.y + slider.height);
    expect(graph.y).toBeGreaterThanOrEqual(dope.y + dope.height - 1);
    expect(status.y).toBeGreaterThanOrEqual(graph.y + graph.height - 1);
    expect(status.y + status.height).toBeLessThanOrEqual(800);
    expect(dope.x).toBe(graph.x);
    expect(dope.height).toBeGreaterThanOrEqual(RULER_H + 3 * ROW_H);
    await p.screenshot({ path: 'test-results/timeline-1280x800.png' });
  });

  it('draws a row per object with a diamond where each key is reached', async () => {
    const p = b.page;
    const rows = await diamonds(p, 3);
    expect(rows.map((r) => r.length)).toEqual([4, 3, 1]);
    const [alpha, beta, gamma] = rows as [Diamond[], Diamond[], Diamond[]];
    const x = mapping(alpha[0]!.x, 0, alpha[3]!.x, 21);
    alpha.forEach((d, k) => expect(Math.abs(d.x - x(ALPHA[k]!))).toBeLessThan(1.5));
    beta.forEach((d, k) => expect(Math.abs(d.x - x(BETA[k]!))).toBeLessThan(1.5));
    expect(Math.abs(gamma[0]!.x - x(0))).toBeLessThan(1.5);
    // The first object is selected at its first key: that diamond is the yellow one.
    expect(alpha.map((d) => d.current)).toEqual([true, false, false, false]);
    // Alpha holds 1 s at key 2: a bar from 5 s to 6 s, none between 6 s and 11 s.
    const bar = await p.evaluate(({ y, xs }) => {
      const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base')!;
      const d = c.getContext('2d')!.getImageData(0, Math.floor(y), c.width, 1).data;
      return xs.map((x) => { const i = 4 * Math.round(x); return d[i + 2]! > 150 && d[i + 2]! > d[i]! + 60; });
    }, { y: rowY(0) + 3, xs: [(x(5) + x(6)) / 2 + 3, (x(6) + x(11)) / 2] });
    expect(bar).toEqual([true, false]);
    await expect(p.locator('#timeline .duration').textContent()).resolves.toBe('21.00 s');
    await expect(p.locator('#timeline').textContent()).resolves.not.toMatch(/NaN/);
  });

  it('clicking a diamond of another object selects that object and that key, and moves the playhead there', async () => {
    const p = b.page;
    const [alpha] = (await diamonds(p, 1)) as [Diamond[]];
    const x = mapping(alpha[0]!.x, 0, alpha[3]!.x, 21);
    // Beta's second key, at the pixel its arrival time gives (not where a diamond was found).
    await clickAt(p, x(4) + 2, rowY(1) - 2);
    await expect(p.getByRole('option', { name: 'Beta' }).getAttribute('aria-selected')).resolves.toBe('true');
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('2');
    expect(await time(p)).toBeCloseTo(4, 9);
    const rows = await diamonds(p, 2);
    expect(rows[1]!.map((d) => d.current)).toEqual([false, true, false]);
    expect(rows[0]!.some((d) => d.current)).toBe(false);
    // Back to Alpha by its third key (11 s).
    await clickAt(p, x(11) - 3, rowY(0) + 2);
    await expect(p.getByRole('option', { name: 'Alpha' }).getAttribute('aria-selected')).resolves.toBe('true');
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('3');
    expect(await time(p)).toBeCloseTo(11, 9);
    // A click between keys is no key: it moves the playhead there and keeps the selection.
    await clickAt(p, x(8.5), rowY(0));
    expect(Math.abs((await time(p)) - 8.5)).toBeLessThan(0.05);
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('3');
  });

  it('a key\'s new speed moves the diamonds after it, and Undo moves them back', async () => {
    const p = b.page;
    const before = (await diamonds(p, 2)) as [Diamond[], Diamond[]];
    const x = mapping(before[0][0]!.x, 0, before[0][3]!.x, 21);
    await clickAt(p, x(5), rowY(0));
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('2');
    await typeValue(p, 'Speed', '4');
    // Alpha now: 0 → 10/3 (L 10 from 2 to 4), hold 1, → 23/3 (L 10 from 4 to 2), → 53/3 (L 20 at 2).
    const times = [0, 10 / 3, 23 / 3, 53 / 3];
    await expect(p.locator('#timeline .duration').textContent()).resolves.toBe(`${(53 / 3).toFixed(2)} s`);
    const after = (await diamonds(p, 2)) as [Diamond[], Diamond[]];
    // The view is fitted, so it follows the new duration; the first key stays at the start.
    const x2 = mapping(after[0][0]!.x, 0, after[0][3]!.x, 53 / 3);
    expect(Math.abs(after[0][0]!.x - before[0][0]!.x)).toBeLessThan(1);
    after[0].forEach((d, k) => expect(Math.abs(d.x - x2(times[k]!))).toBeLessThan(1.5));
    after[1].forEach((d, k) => expect(Math.abs(d.x - x2(BETA[k]!))).toBeLessThan(1.5));
    expect(after[0][1]!.x).toBeLessThan(before[0][1]!.x - 20);
    await p.getByRole('button', { name: 'Undo', exact: true }).click();
    const undone = (await diamonds(p, 1)) as [Diamond[]];
    undone[0].forEach((d, k) => expect(Math.abs(d.x - before[0][k]!.x)).toBeLessThan(1));
  });

  it('dragging on the ruler scrubs the playhead', async () => {
    const p = b.page;
    const [alpha] = (await diamonds(p, 1)) as [Diamond[]];
    const x = mapping(alpha[0]!.x, 0, alpha[3]!.x, 21);
    const box = (await dopeSheet(p).boundingBox())!;
    const y = box.y + RULER_H / 2;
    await p.mouse.move(box.x + x(2), y);
    await p.mouse.down();
    expect(Math.abs((await time(p)) - 2)).toBeLessThan(0.06);
    for (const t of [6, 12, 17.5]) {
      await p.mouse.move(box.x + x(t), y, { steps: 3 });
      expect(Math.abs((await time(p)) - t)).toBeLessThan(0.06);
    }
    // Past the end the playhead stops at the end.
    await p.mouse.move(box.x + box.width - 2, y, { steps: 2 });
    await p.mouse.up();
    expect(await time(p)).toBeCloseTo(21, 9);
    await expect(p.locator('#timeline .time').textContent()).resolves.toBe('21.00 s');
  });

  it('zooms around the pointer (Ctrl+wheel, wheel over the ruler), pans (Shift+wheel, middle-drag) and fits', async () => {
    const p = b.page;
    const box = (await dopeSheet(p).boundingBox())!;
    const fitted = ((await diamonds(p, 1)) as [Diamond[]])[0];
    const [k0, k1, k2] = fitted as [Diamond, Diamond, Diamond];
    await p.mouse.move(box.x + k1.x, box.y + rowY(2));
    await p.keyboard.down('Control');
    await p.mouse.wheel(0, -300);
    await p.keyboard.up('Control');
    const zoomed = ((await diamonds(p, 1)) as [Diamond[]])[0];
    // The key under the pointer stays put; the others move away from it by the zoom factor.
    const z1 = zoomed.find((d) => Math.abs(d.x - k1.x) < 2);
    expect(z1).toBeDefined();
    const z2 = zoomed.find((d) => d.x > z1!.x + 10)!;
    const factor = (z2.x - z1!.x) / (k2.x - k1.x);
    expect(factor).toBeGreaterThan(1.8);
    expect(factor).toBeLessThan(2.5);
    // The wheel over the ruler zooms too: out again, around the same point.
    await p.mouse.move(box.x + z1!.x, box.y + RULER_H / 2);
    await p.mouse.wheel(0, 300);
    const back = ((await diamonds(p, 1)) as [Diamond[]])[0];
    back.forEach((d, k) => expect(Math.abs(d.x - fitted[k]!.x)).toBeLessThan(1.5));
    // Shift+wheel pans: every diamond moves by the same distance.
    await p.mouse.move(box.x + k1.x, box.y + rowY(1));
    await p.keyboard.down('Shift');
    await p.mouse.wheel(0, 80);
    await p.keyboard.up('Shift');
    const panned = ((await diamonds(p, 1)) as [Diamond[]])[0];
    // The first key has left the plot on the left; the others moved with it.
    expect(panned.length).toBe(3);
    const shift = panned[0]!.x - k1.x;
    expect(shift).toBeLessThan(-40);
    panned.forEach((d, k) => expect(Math.abs(d.x - fitted[k + 1]!.x - shift)).toBeLessThan(1.5));
    // Middle-drag pans back by what the pointer moves.
    await p.mouse.move(box.x + 600, box.y + rowY(1));
    await p.mouse.down({ button: 'middle' });
    await p.mouse.move(box.x + 600 - shift, box.y + rowY(1), { steps: 4 });
    await p.mouse.up({ button: 'middle' });
    const dragged = ((await diamonds(p, 1)) as [Diamond[]])[0];
    dragged.forEach((d, k) => expect(Math.abs(d.x - fitted[k]!.x)).toBeLessThan(1.5));
    // Zoom in with the keyboard, then Home fits the whole scene again.
    await dopeSheet(p).focus();
    await p.keyboard.press('+');
    await p.keyboard.press('+');
    expect(((await diamonds(p, 1)) as [Diamond[]])[0][0]!.x).not.toBeCloseTo(k0.x, 0);
    await p.keyboard.press('Home');
    const home = ((await diamonds(p, 1)) as [Diamond[]])[0];
    home.forEach((d, k) => expect(Math.abs(d.x - fitted[k]!.x)).toBeLessThan(1));
    // Fit (the button) does the same after a zoom.
    await p.mouse.move(box.x + k2.x, box.y + RULER_H / 2);
    await p.mouse.wheel(0, -500);
    await p.getByRole('button', { name: 'Fit timeline' }).click();
    const fitAgain = ((await diamonds(p, 1)) as [Diamond[]])[0];
    fitAgain.forEach((d, k) => expect(Math.abs(d.x - fitted[k]!.x)).toBeLessThan(1));
  });

  it('arrows step a frame and choose the object from the keyboard', async () => {
    const p = b.page;
    await clickAt(p, 5, rowY(0)); // the name column: selects Alpha, the playhead stays
    const t = await time(p);
    await dopeSheet(p).focus();
    await p.keyboard.press('ArrowLeft');
    expect(await time(p)).toBeCloseTo(Math.max(0, t - 1 / 25), 9);
    await p.keyboard.press('ArrowDown');
    await expect(p.getByRole('option', { name: 'Beta' }).getAttribute('aria-selected')).resolves.toBe('true');
    await p.keyboard.press('ArrowUp');
    await expect(p.getByRole('option', { name: 'Alpha' }).getAttribute('aria-selected')).resolves.toBe('true');
  });

  it('dragging a hold bar\'s end changes the hold as one undo step; Escape cancels; a diamond\'s drag pins its key instead', async () => {
    const p = b.page;
    const [alpha] = (await diamonds(p, 1)) as [Diamond[]];
    const x = mapping(alpha[0]!.x, 0, alpha[3]!.x, 21);
    const box = await boxOf(dopeSheet(p));
    const hold = async (o: number, k: number) => (await scene(p)).objects[o]!.keyframes[k]!.hold;
    const undo = button(p, 'Undo');
    // Alpha's second key holds from 5 s to 6 s: its bar's end goes to 8 s.
    await p.mouse.move(box.x + x(6), box.y + rowY(0));
    await p.mouse.down();
    await p.mouse.move(box.x + x(7), box.y + rowY(0), { steps: 3 });
    await p.mouse.move(box.x + x(8), box.y + rowY(0), { steps: 2 });
    // While dragging the view stands still: the next diamond follows, from 11 s to 13 s.
    const during = ((await diamonds(p, 1)) as [Diamond[]])[0];
    expect(Math.abs(during[2]!.x - x(13))).toBeLessThan(1.5);
    await p.mouse.up();
    expect(await hold(0, 1)).toBe(3); // whole frames: the pointer's 3 ± 0.02 s is 75 frames
    await expect(field(p, 'Hold').inputValue()).resolves.toBe('3');
    await expect(p.locator('#timeline .duration').textContent()).resolves.toBe('23.00 s');
    await undo.click();
    expect(await hold(0, 1)).toBe(1);
    await expect(p.locator('#timeline .duration').textContent()).resolves.toBe('21.00 s');
    // Escape during the drag puts the hold back and leaves nothing to undo.
    const canUndo = await undo.isEnabled();
    await p.mouse.move(box.x + x(6), box.y + rowY(0));
    await p.mouse.down();
    await p.mouse.move(box.x + x(9), box.y + rowY(0), { steps: 3 });
    expect(await hold(0, 1)).toBeGreaterThan(3.5);
    await p.keyboard.press('Escape');
    await p.mouse.up();
    expect(await hold(0, 1)).toBe(1);
    expect(await undo.isEnabled()).toBe(canUndo);
    // Beta's second key (4 s) has no hold: dragging its diamond to the right retimes it (a pin,
    // e2e/multisel.e2e.test.ts) and gives it no hold.
    await p.mouse.move(box.x + x(4), box.y + rowY(1));
    await p.mouse.down();
    await p.mouse.move(box.x + x(5), box.y + rowY(1), { steps: 4 });
    await p.mouse.up();
    expect(await hold(1, 1)).toBe(0);
    const pinned = (await scene(p)).objects[1]!.keyframes[1] as { time?: number };
    expect(Math.abs(pinned.time! - 5)).toBeLessThan(0.05);
    await undo.click();
    expect(((await scene(p)).objects[1]!.keyframes[1] as { time?: number }).time).toBeUndefined();
  });

  it('while playing, only the playhead layer is redrawn', async () => {
    const p = b.page;
    await p.getByRole('button', { name: 'Rewind', exact: true }).click();
    await frames(p, 3);
    const lastDraw = () => p.evaluate(() => performance.getEntriesByName('dope-sheet draw').at(-1)?.startTime ?? -1);
    const playhead = () => p.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-top')!;
      const d = c.getContext('2d')!.getImageData(0, c.height - 2, c.width, 1).data;
      for (let i = 0; i < c.width; i++) if (d[4 * i + 3]! > 100) return i;
      return -1;
    });
    const drawn = await lastDraw();
    const x0 = await playhead();
    expect(drawn).toBeGreaterThan(0);
    await p.getByRole('button', { name: 'Play', exact: true }).click();
    await p.waitForTimeout(600);
    const x1 = await playhead();
    await p.getByRole('button', { name: 'Pause', exact: true }).click();
    expect(x1).toBeGreaterThan(x0 + 5);
    expect(await lastDraw()).toBe(drawn);
  });
});

describe('the speed graph', () => {
  it('draws the selected object\'s speed and distance, with its braking and speeding up', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Beta' }).click();
    const [alpha] = (await diamonds(p, 1)) as [Diamond[]];
    const x = mapping(alpha[0]!.x, 0, alpha[3]!.x, 21);
    const speed = await graphMask(p, SPEED_COLOR);
    const distance = await graphMask(p, DISTANCE_COLOR);
    expect(speed.count).toBeGreaterThan(150);
    expect(distance.count).toBeGreaterThan(150);
    // Beta brakes from 4 to 2 units/s until 4 s, then speeds up to 4 again at 8 s: the curve is
    // lowest at 4 s (canvas y grows downward), equally high at 1 s and 7 s.
    const [y1, y4, y7] = [1, 4, 7].map((t) => columnY(speed, x(t)));
    expect(y4).toBeGreaterThan(y1! + 5);
    expect(Math.abs(y1! - y7!)).toBeLessThan(2);
    // Distance only grows while moving: higher on screen (smaller y) later.
    const [d1, d4, d7] = [1, 4, 7].map((t) => columnY(distance, x(t)));
    expect(d4).toBeLessThan(d1!);
    expect(d7).toBeLessThan(d4!);
    await expect(p.locator('#timeline').getByRole('img', { name: 'Speed graph' })
      .evaluate((e) => document.getElementById(e.getAttribute('aria-describedby') ?? '')?.textContent)).resolves
      .toBe('Beta: 3 keys over 8 s, key speeds from 2 to 4 units/s, path 24 units long.');
  });

  it('changes when a speed changes', async () => {
    const p = b.page;
    const before = await graphMask(p, SPEED_COLOR);
    await typeValue(p, 'Keyframe number', '2');
    await typeValue(p, 'Speed', '6');
    const after = await graphMask(p, SPEED_COLOR);
    let changed = 0;
    for (let i = 0; i < before.mask.length; i++) if (before.mask[i] !== after.mask[i]) changed++;
    expect(changed).toBeGreaterThan(200);
    await p.getByRole('button', { name: 'Undo', exact: true }).click();
    const undone = await graphMask(p, SPEED_COLOR);
    let left = 0;
    for (let i = 0; i < before.mask.length; i++) if (before.mask[i] !== undone.mask[i]) left++;
    expect(left).toBeLessThan(10); // the edge of the line over the current key's marker blends differently
  });

  it('hides and shows; the timeline\'s height can be dragged', async () => {
    const p = b.page;
    const toggle = p.getByRole('button', { name: 'Show speed graph' });
    const graph = p.getByRole('img', { name: 'Speed graph' });
    const dopeBefore = (await dopeSheet(p).boundingBox())!.height;
    await toggle.click();
    await expect(toggle.getAttribute('aria-pressed')).resolves.toBe('false');
    expect(await graph.isVisible()).toBe(false);
    expect((await dopeSheet(p).boundingBox())!.height).toBeGreaterThan(dopeBefore + 50);
    await toggle.click();
    await frames(p);
    expect(await graph.isVisible()).toBe(true);
    const view = p.getByRole('application', { name: '3D view' });
    const viewBefore = (await view.boundingBox())!.height;
    const handle = (await p.getByRole('separator', { name: 'Timeline height' }).boundingBox())!;
    await p.mouse.move(handle.x + 200, handle.y + handle.height / 2);
    await p.mouse.down();
    await p.mouse.move(handle.x + 200, handle.y - 80, { steps: 4 });
    await p.mouse.up();
    await frames(p);
    expect((await view.boundingBox())!.height).toBeCloseTo(viewBefore - 80, -1);
    expect((await dopeSheet(p).boundingBox())!.height).toBeGreaterThan(dopeBefore + 30);
    // The diamonds are still where the times say after the resize.
    const rows = await diamonds(p, 2);
    const x = mapping(rows[0]![0]!.x, 0, rows[0]![3]!.x, 21);
    rows[1]!.forEach((d, k) => expect(Math.abs(d.x - x(BETA[k]!))).toBeLessThan(1.5));
    expect(await options(p).count()).toBe(3);
    expectNoErrors(errors);
  });

});

describe('at 10,000 objects', () => {
  it('draws only the rows in view, fast', async () => {
    const page = await b.context.newPage();
    try {
      await page.goto(`${inject('baseUrl')}?bench`);
      await page.waitForFunction(() => window.inbetweenBench !== undefined);
      await page.evaluate(() => window.inbetweenBench?.load(10000));
      await frames(page, 3);
      const box = (await dopeSheet(page).boundingBox())!;
      const ms: number[] = [];
      const measure = async (act: () => Promise<void>) => {
        await act();
        await frames(page, 2);
        ms.push(await page.evaluate(() => performance.getEntriesByName('dope-sheet draw').at(-1)?.duration ?? NaN));
      };
      await page.mouse.move(box.x + 400, box.y + 60);
      for (let i = 0; i < 6; i++) await measure(() => page.mouse.wheel(0, 2000));
      for (let i = 0; i < 3; i++) await measure(async () => { await page.keyboard.down('Control'); await page.mouse.wheel(0, -100); await page.keyboard.up('Control'); });
      // To the end of the list: the last rows are drawn, with their diamonds.
      await page.locator('#timeline .dope-sheet').evaluate((e) => { e.scrollTop = e.scrollHeight; });
      await page.getByRole('button', { name: 'Fit timeline' }).click();
      await frames(page, 3);
      const lastRow = await page.evaluate(({ rowH }) => {
        const c = document.querySelector<HTMLCanvasElement>('#timeline .dope-base')!;
        const y = c.height - Math.round(rowH / 2);
        const d = c.getContext('2d')!.getImageData(0, y, c.width, 1).data;
        let bright = 0;
        for (let i = 0; i < d.length; i += 4) if (Math.min(d[i]!, d[i + 1]!, d[i + 2]!) > 185) bright++;
        return bright;
      }, { rowH: ROW_H });
      expect(lastRow).toBeGreaterThan(20);
      ms.sort((a, c) => a - c);
      const median = ms[Math.floor(ms.length / 2)]!;
      console.log(`dope sheet redraw at 10,000 objects: median ${median.toFixed(2)} ms, worst ${ms.at(-1)!.toFixed(2)} ms (${ms.length} redraws)`);
      expect(median).toBeLessThan(16);
    } finally {
      await page.close();
    }
  });
});
