// Exports past the frame cap from the File menu (issue 11 item 9): a valid day-long scene (24 keys
// each holding an hour, 86,400 s) at 25 fps gives 2,160,001 frames, more than the 1,000,000 one
// export may have. The glTF export says so in a dialog and the video export in its dialog's status;
// neither downloads anything nor throws into the page.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { expectNoErrors, openEditor, openSceneFile } from './helpers.ts';

const SCENE = {
  format: 'inbetween.scene', version: 1, fps: 25,
  objects: [{
    id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
    keyframes: Array.from({ length: 24 }, () => ({ position: [0, 0, 0], speed: 1, hold: 3600 })),
  }],
};

const dir = mkdtempSync(join(tmpdir(), 'inbetween-limits-'));
let b: Browser;
let errors: string[];
const downloads: string[] = [];

beforeAll(async () => {
  b = await launch({ width: 900, height: 600 });
  errors = await openEditor(b.page, inject('baseUrl'));
  const p = b.page;
  p.on('download', (d) => downloads.push(d.suggestedFilename()));
  const file = join(dir, 'day.inbetween.json');
  writeFileSync(file, JSON.stringify(SCENE));
  await openSceneFile(p, file);
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

async function openExport(item: RegExp): Promise<void> {
  const p = b.page;
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Export/ }).click();
  await p.getByRole('menuitem', { name: item }).click();
}

describe('exports past the frame cap', () => {
  for (const [label, item] of [['glTF (.glb)', /^glTF \(\.glb\)/], ['glTF as JSON (.gltf)', /^glTF as JSON/]] as const) {
    it(`${label}: a dialog gives the samples, duration, fps, cap and an fps that fits; nothing is downloaded`, async () => {
      await openExport(item);
      const dialog = b.page.getByRole('dialog', { name: 'Export glTF' });
      await dialog.waitFor();
      expect(await dialog.textContent()).toContain('The glTF was not exported: the export would have 2,160,001 samples (86,400 s at 25 fps); '
        + 'the limit is 1,000,000 samples per export: use at most 11.5 fps, or shorten the scene.');
      await dialog.getByRole('button', { name: 'Close' }).click();
      await dialog.waitFor({ state: 'detached' });
      expect(downloads).toEqual([]);
    });
  }

  it('Video…: Export says in the dialog how many frames that would be and what fits; nothing is downloaded', async () => {
    await openExport(/^Video/);
    const dialog = b.page.getByRole('dialog', { name: 'Export video' });
    await dialog.getByRole('button', { name: 'Export' }).click();
    await expect.poll(() => dialog.getByRole('status').textContent(), { timeout: 20_000 }).toBe(
      'Export failed: the export would have 2,160,001 frames (86,400 s at 25 fps); the limit is 1,000,000 frames per export: use at most 11.5 fps, or shorten the scene');
    // A failed export leaves the dialog with Close (issue 10: the button says Close once it is over).
    await dialog.getByRole('button', { name: 'Close' }).click();
    await dialog.waitFor({ state: 'detached' });
    expect(downloads).toEqual([]);
    expectNoErrors(errors);
  });
});
