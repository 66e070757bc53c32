// The file choosers of File ▸ Open… and File ▸ Import model… deliver the files picked even when the
// page collects garbage while the chooser is up. Chrome collected the detached <input> behind the
// chooser when nothing else referred to it: the file picked never arrived, and a browser test saw
// no file chooser at all (Playwright finds the input gone and waits), as "Open refuses a bad file"
// did once in e2e/editing. The page runs with its collector exposed, and a full collection runs
// right after the key that opened the chooser.
import type { FileChooser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { sampleFile } from '../src/io/models/model-fixtures.ts';
import { launch, type Browser } from './browser.ts';
import { expectNoErrors, openEditor, scene } from './helpers.ts';

let b: Browser;
let errors: string[];

interface Collecting { collectAfterKey: boolean; collections: number; gc(): void }

beforeAll(async () => {
  b = await launch({ width: 1100, height: 700 }, ['--js-flags=--expose-gc']);
  errors = await openEditor(b.page, inject('baseUrl'));
  // On the window, in the bubble phase: after the app's own keydown listener (on the document)
  // has clicked the chooser's input.
  await b.page.evaluate(() => {
    const w = window as unknown as Collecting;
    w.collectAfterKey = false;
    w.collections = 0;
    window.addEventListener('keydown', (e) => {
      if (!w.collectAfterKey || e.key === 'Control') return;
      w.collectAfterKey = false;
      w.gc();
      w.collections++;
    });
  });
});
afterAll(async () => {
  await b?.close();
});

/** Presses `key` with a garbage collection right after it; the file chooser it opened. */
async function chooserWithCollection(p: Page, key: string): Promise<FileChooser> {
  const before = await p.evaluate(() => (window as unknown as Collecting).collections);
  await p.evaluate(() => { (window as unknown as Collecting).collectAfterKey = true; });
  const [chooser] = await Promise.all([p.waitForEvent('filechooser'), p.keyboard.press(key)]);
  await expect(p.evaluate(() => (window as unknown as Collecting).collections)).resolves.toBe(before + 1);
  return chooser;
}

describe('file choosers and garbage collection', () => {
  it('Ctrl+O opens the scene picked', async () => {
    const p = b.page;
    const objects = [{ id: 'a', name: 'Picked', type: 'cube', keyframes: [{ position: [0, 0, 0] }, { position: [4, 0, 0] }] }];
    const text = JSON.stringify({ format: 'inbetween.scene', version: 2, fps: 30, objects });
    const chooser = await chooserWithCollection(p, 'Control+o');
    // The demo scene is unsaved work only once edited: Open asks nothing here.
    await chooser.setFiles({ name: 'picked.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await p.waitForFunction(() => document.title.startsWith('picked.inbetween.json'));
    expect((await scene(p)).objects.map((o) => o.name)).toEqual(['Picked']);
  });

  it('Ctrl+I imports the model picked', async () => {
    const p = b.page;
    await p.locator('#viewport canvas').click({ position: { x: 5, y: 5 } });
    const chooser = await chooserWithCollection(p, 'Control+i');
    const f = sampleFile('Box');
    await chooser.setFiles({ name: f.name, mimeType: 'model/gltf+json', buffer: Buffer.from(f.bytes) });
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: { type: string }[] }).objects.some((o) => o.type === 'model'));
    expect((await scene(p)).objects.map((o) => o.name)).toEqual(['Picked', 'Box']);
    expectNoErrors(errors);
  });
});
