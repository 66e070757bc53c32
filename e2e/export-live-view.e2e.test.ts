// A video or PNG export draws off the screen (viewport/offscreen.ts): while it runs and after it,
// the live view shows what it showed before (the same pixels: poses at the playhead, grid,
// selection outline), with the same camera, playhead, selection and scene.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { expectNoErrors, frames, openEditor, openSceneFile, options } from './helpers.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-live-'));
let b: Browser;
let errors: string[];

// Two objects that cross the view in 2 s; at 240 fps the export has 481 frames, long enough to
// look at the view while it runs.
const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 240,
  objects: [
    {
      id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [{ position: [-10, 0, 0], speed: 10 }, { position: [10, 0, 0], rotation: [0, 180, 0], speed: 10 }],
    },
    {
      id: 'sphere-1', name: 'Sphere 1', type: 'sphere', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [{ position: [0, 0, -10], speed: 10 }, { position: [0, 4, 10], speed: 10 }],
    },
  ],
};

beforeAll(async () => {
  b = await launch({ width: 900, height: 600 });
  errors = await openEditor(b.page, inject('baseUrl'));
  const p = b.page;
  const file = join(dir, 'cross.inbetween.json');
  writeFileSync(file, JSON.stringify(SCENE));
  await openSceneFile(p, file);
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  // The playhead in the middle, the sphere selected (its outline and key markers drawn).
  await p.getByRole('slider', { name: 'Playhead' }).fill('3700');
  await options(p).filter({ hasText: 'Sphere 1' }).click();
  await frames(p, 3);
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

/**
 * Every pixel of the 3D view's canvas as it was last drawn, as a PNG data URL (the canvas keeps
 * its drawing buffer), and the status line at that moment. Read through toDataURL, not drawImage
 * into a 2D canvas, whose copy of a WebGL canvas is not exact while another WebGL context (the
 * export's) is drawing.
 */
function viewPixels(p: Page): Promise<{ pixels: string; status: string }> {
  return p.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas');
    if (!gl) throw new Error('no canvas');
    return { pixels: gl.toDataURL('image/png'), status: document.getElementById('status')?.textContent ?? '' };
  });
}

/**
 * Waits until the status line is empty again: a message in it makes the view a pixel shorter
 * (the view is drawn again at its new size), so pixels are compared with the same layout.
 */
async function quietStatus(p: Page): Promise<void> {
  await p.waitForFunction(() => document.getElementById('status')?.textContent === '', undefined, { timeout: 30_000 });
  await frames(p, 3);
}

/** Everything of the live view a user can see or an export could have changed. */
async function liveState(p: Page) {
  return {
    camera: await p.evaluate(() => window.inbetween.getCamera()),
    time: await p.evaluate(() => window.inbetween.getTime()),
    scene: await p.evaluate(() => window.inbetween.getScene()),
    selected: await options(p).evaluateAll((list) => list.map((o) => o.getAttribute('aria-selected'))),
  };
}

/** The view drawn again from its own state: a resize and back makes it render. */
async function redraw(p: Page): Promise<void> {
  await p.setViewportSize({ width: 901, height: 600 });
  await frames(p, 2);
  await p.setViewportSize({ width: 900, height: 600 });
  await frames(p, 3);
}

describe('the live view during and after an export', () => {
  it('a video export leaves the view exactly as it was: pixels while it runs and after, camera, playhead, selection', async () => {
    const p = b.page;
    await quietStatus(p);
    await redraw(p);
    const before = { state: await liveState(p), pixels: (await viewPixels(p)).pixels };
    expect(before.state.selected).toEqual(['false', 'true']);

    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const dialog = p.getByRole('dialog', { name: 'Export video' });
    await dialog.getByLabel('Format').selectOption('avi');
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill('160');
    await dialog.getByLabel('Height').fill('96');
    let done = false;
    const download = p.waitForEvent('download', { timeout: 120_000 }).finally(() => { done = true; });
    await dialog.getByRole('button', { name: 'Export' }).click();
    // The view as drawn while the export runs (until it says it is done): on the old code it
    // played the export's frames.
    const during: string[] = [];
    while (!done) {
      await frames(p, 1);
      const now = await viewPixels(p);
      if (now.status === '') during.push(now.pixels);
    }
    await (await download).saveAs(join(dir, 'out.avi'));
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(during.length, 'looked at the view while the export ran').toBeGreaterThan(2);
    expect(during.filter((h) => h !== before.pixels).length, 'frames unlike the view before').toBe(0);

    await quietStatus(p);
    await redraw(p);
    expect(await liveState(p)).toEqual(before.state);
    expect((await viewPixels(p)).pixels === before.pixels, 'the view as before').toBe(true);
    expectNoErrors(errors);
  });

  it('a PNG export leaves the view as it was', async () => {
    const p = b.page;
    await quietStatus(p);
    const before = { state: await liveState(p), pixels: (await viewPixels(p)).pixels };
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    const [download] = await Promise.all([p.waitForEvent('download'), p.getByRole('menuitem', { name: /^Image/ }).click()]);
    await download.saveAs(join(dir, 'out.png'));
    await quietStatus(p);
    await redraw(p);
    expect(await liveState(p)).toEqual(before.state);
    expect((await viewPixels(p)).pixels === before.pixels, 'the view as before').toBe(true);
    expectNoErrors(errors);
  });
});
