// Helpers of the browser tests on models (models, models-editor): the scene as the tests read it,
// dropping files onto the view, and opening a scene by dropping its file.
import type { Page } from 'playwright-core';

export interface ModelScene {
  objects: { id: string; name: string; type: string; asset?: string; scale?: number; keyframes: { position: number[] }[] }[];
  assets?: { id: string; name: string; hash: string; bytes: string }[];
}

export const modelScene = (p: Page) => p.evaluate(() => window.inbetween.getScene() as unknown as ModelScene);
export const objectCount = (p: Page) => p.evaluate(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length);
export const modelsReady = (p: Page) => p.waitForFunction(() => window.inbetween.getView().modelsReady);

/** Drops `files` onto the 3D view, as a user drags them from the file manager. */
export async function dropFiles(p: Page, files: { name: string; bytes: Uint8Array }[]): Promise<void> {
  await p.evaluate((list) => {
    const dt = new DataTransfer();
    for (const f of list) dt.items.add(new File([new Uint8Array(f.bytes)], f.name));
    const target = document.querySelector('#viewport canvas') ?? document.body;
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files.map((f) => ({ name: f.name, bytes: [...f.bytes] })));
}

/** Opens `objects` (and `assets`) as a scene by dropping its file, discarding unsaved work when asked. */
export async function openScene(p: Page, objects: unknown[], assets?: unknown[]): Promise<void> {
  const text = JSON.stringify({ format: 'inbetween.scene', version: 2, fps: 30, objects, ...(assets ? { assets } : {}) });
  await dropFiles(p, [{ name: 'models.inbetween.json', bytes: new TextEncoder().encode(text) }]);
  const discard = p.getByRole('button', { name: 'Discard changes' });
  for (let i = 0; i < 600; i++) {
    if (await discard.isVisible()) await discard.click();
    if (await p.evaluate(() => document.title.startsWith('models.inbetween.json')) && (await objectCount(p)) === objects.length) return;
    await p.waitForTimeout(100);
  }
  throw new Error('the scene did not open');
}
