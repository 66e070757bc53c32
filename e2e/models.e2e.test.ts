// Models in the editor (issue 15 §1, §3): File ▸ Import model… and dropping a model add a model
// object at the view's target (one undo step, the asset with it); a bad model is refused with the
// scene kept; the model is drawn (pixels), 1,000 copies stay within the draw-call bound, the
// autosave brings the models back after a reload. The test models are the Khronos samples of
// src/io/models/fixtures (licences in its README).
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readModel } from '../src/io/models/read-model.ts';
import { compressedSample, sampleFile } from '../src/io/models/model-fixtures.ts';
import { launch, type Browser } from './browser.ts';
import { dropFiles, modelScene, modelsReady, openScene } from './model-helpers.ts';
import { changedPixels, expectNoErrors, frames, openEditor, options, typeValue, viewPixels } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch({ width: 1100, height: 700 });
  b.page.on('dialog', (d) => void d.accept());
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

const view = (p: Page) => p.evaluate(() => window.inbetween.getView());

const selectedRow = (p: Page) => p.getByRole('listbox', { name: 'Objects' }).getByRole('option', { selected: true });

/**
 * A scene of no objects, the camera wheeled in on its target (where an import puts the model), so
 * a fitted model fills much of the view while the gizmo keeps its size on screen.
 */
async function emptyScene(p: Page): Promise<void> {
  await openScene(p, []);
  const box = (await p.locator('#viewport canvas').boundingBox())!;
  await p.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 8; i++) await p.mouse.wheel(0, -400);
  await frames(p, 4);
}

describe('models in the editor', () => {
  it('File ▸ Import model… adds the model at the view target, drawn; Undo takes it and its asset away', async () => {
    const p = b.page;
    await emptyScene(p);
    const empty = await viewPixels(p);
    const target = (await p.evaluate(() => window.inbetween.getCamera())).target;
    const chooser = p.waitForEvent('filechooser');
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Import model/ }).click();
    const f = sampleFile('BoxTextured');
    await (await chooser).setFiles({ name: f.name, mimeType: 'model/gltf+json', buffer: Buffer.from(f.bytes) });
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
    const s = await modelScene(p);
    expect(s.objects[0]).toMatchObject({ type: 'model', name: 'BoxTextured', asset: s.assets?.[0]?.id });
    expect(s.objects[0]?.keyframes).toHaveLength(1);
    for (let i = 0; i < 3; i++) expect(s.objects[0]?.keyframes[0]?.position[i]).toBeCloseTo(target[i] ?? 0, 3);
    expect(s.objects[0]?.scale).toBeCloseTo(2, 5); // Fit to 2 units: the sample is 1 unit wide
    expect(s.assets).toHaveLength(1);
    await modelsReady(p);
    const drawn = await viewPixels(p);
    // The fitted box at the target covers a good part of the 96×60 view.
    expect(changedPixels(empty, drawn)).toBeGreaterThan(150);
    // The object list names it; Ctrl+Z is one step back to the empty scene, asset and all.
    await expect.poll(() => options(p).allTextContents()).toEqual([expect.stringContaining('BoxTextured')]);
    await p.locator('#viewport canvas').click({ position: { x: 5, y: 5 } });
    await p.keyboard.press('Control+z');
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 0);
    expect((await modelScene(p)).assets ?? []).toEqual([]);
    await frames(p, 3);
    expect(changedPixels(empty, await viewPixels(p))).toBeLessThan(20);
  });

  it('Ctrl+I is File ▸ Import model…; the toolbar button too', async () => {
    const p = b.page;
    await p.locator('#viewport canvas').click({ position: { x: 5, y: 5 } });
    const byKey = p.waitForEvent('filechooser');
    await p.keyboard.press('Control+i');
    await (await byKey).setFiles([]);
    const byButton = p.waitForEvent('filechooser');
    await p.getByRole('button', { name: 'Import model', exact: true }).click();
    const f = sampleFile('Box');
    await (await byButton).setFiles({ name: f.name, mimeType: 'model/gltf+json', buffer: Buffer.from(f.bytes) });
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: { type: string }[] }).objects.some((o) => o.type === 'model'));
  });

  it('dropping a .glb onto the view imports it (named after its file), not opened as a scene', async () => {
    const p = b.page;
    await emptyScene(p);
    const empty = await viewPixels(p);
    const read = await readModel([sampleFile('BoxTextured')]);
    if (!read.ok) throw new Error(read.errors.join('\n'));
    const titleBefore = await p.title();
    await dropFiles(p, [{ name: 'Crate.glb', bytes: read.glb }]);
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
    const s = await modelScene(p);
    expect(s.objects[0]).toMatchObject({ type: 'model', name: 'Crate' });
    expect(await p.title()).toBe(`• ${titleBefore.replace(/^• /, '')}`);
    await modelsReady(p);
    expect(changedPixels(empty, await viewPixels(p))).toBeGreaterThan(150);
  });

  it('a click on the model selects it (picking), and its Model scale and Pivot fields edit it', async () => {
    const p = b.page;
    const s = await modelScene(p);
    const model = s.objects[0]!;
    const cube = { id: 'far', name: 'Far cube', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' }, keyframes: [{ position: [60, 0, 60], speed: 1 }] };
    await openScene(p, [cube, model], s.assets);
    await modelsReady(p);
    await options(p).first().click();
    await expect.poll(() => selectedRow(p).getAttribute('aria-label')).toBe('Far cube');
    // The model sits at the view's target, the centre of the (wheeled-in) view.
    const box = (await p.locator('#viewport canvas').boundingBox())!;
    await p.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await expect.poll(() => selectedRow(p).getAttribute('aria-label')).toBe('Crate');
    await expect.poll(() => selectedRow(p).textContent()).toMatch(/12 triangles, 0\.\d\d MB/);
    await typeValue(p, 'Model scale', '0.5');
    await typeValue(p, 'Pivot Y', '0.25');
    const after = (await modelScene(p)).objects[1] as { scale?: number; pivot?: number[] };
    expect(after.scale).toBe(0.5);
    expect(after.pivot).toEqual([0, 0.25, 0]);
  });

  it('a corrupt model is refused with a message naming it; the scene stays as it was', async () => {
    const p = b.page;
    const before = await modelScene(p);
    const broken = new Uint8Array([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 200, 0, 0, 0, 1, 2, 3, 4]);
    await dropFiles(p, [{ name: 'broken.glb', bytes: broken }]);
    const dialog = p.getByRole('dialog', { name: 'Could not import broken.glb' });
    await dialog.waitFor({ state: 'visible' });
    expect((await dialog.textContent())?.length).toBeGreaterThan(30);
    await p.keyboard.press('Escape');
    expect(await modelScene(p)).toEqual(before);
  });

  it('1,000 objects sharing a model are drawn within 20 + its primitives draw calls', { timeout: 240_000 }, async () => {
    const p = b.page;
    const read = await readModel([sampleFile('BoxTextured')]);
    if (!read.ok) throw new Error(read.errors.join('\n'));
    const s = await modelScene(p);
    const asset = s.assets![0]!;
    const objects = Array.from({ length: 1000 }, (_, i) => ({
      id: `m${i}`, name: `Crate ${i}`, type: 'model', asset: asset.id, scale: 0.5,
      interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [{ position: [(i % 40) - 20, 0, Math.floor(i / 40) - 12], speed: 1 }, { position: [(i % 40) - 20, 3, Math.floor(i / 40) - 12], speed: 1 }],
    }));
    await openScene(p, objects, [asset]);
    await modelsReady(p);
    await p.getByRole('button', { name: 'Play', exact: true }).click();
    await frames(p, 6);
    const calls = (await view(p)).drawCalls;
    await p.getByRole('button', { name: 'Pause', exact: true }).click();
    console.log(`1,000 copies of BoxTextured (${read.info.primitives} primitive): ${calls} draw calls`);
    expect(calls).toBeGreaterThan(0);
    expect(calls).toBeLessThanOrEqual(20 + read.info.primitives);
  });

  it('the autosave brings the models back after a reload, drawn', async () => {
    const p = b.page;
    await emptyScene(p);
    const empty = await viewPixels(p);
    const n0 = await p.evaluate(() => window.inbetweenAutosave?.stats.committed ?? 0);
    await dropFiles(p, [sampleFile('BoxTextured')]);
    await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
    const before = await modelScene(p);
    await p.waitForFunction((n) => (window.inbetweenAutosave?.stats.committed ?? 0) > n, n0);
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    const after = await modelScene(p);
    expect(after.objects).toEqual(before.objects);
    expect(after.assets?.map((a) => a.hash)).toEqual(before.assets?.map((a) => a.hash));
    expect(after.assets?.[0]?.bytes).toBe(before.assets?.[0]?.bytes);
    await modelsReady(p);
    expect(changedPixels(empty, await viewPixels(p))).toBeGreaterThan(150);
    expectNoErrors(errors);
  });
});

describe('compressed models in the editor', () => {
  // Draco and meshopt GLBs made from the Khronos sample with glTF Transform's draco() / meshopt().
  for (const compression of ['draco', 'meshopt'] as const) {
    it(`File ▸ Import model… draws a ${compression}-compressed model with decoders from the app's own origin: no other origin asked, no CSP violation`, async () => {
      const p = b.page;
      await emptyScene(p);
      const empty = await viewPixels(p);
      const origin = new URL(inject('baseUrl')).origin;
      const requests: string[] = [];
      const onRequest = (r: { url(): string }) => requests.push(r.url());
      p.on('request', onRequest);
      const consoleLines: string[] = [];
      const onConsole = (m: { text(): string }) => consoleLines.push(m.text());
      p.on('console', onConsole);
      await p.evaluate(() => {
        const w = window as unknown as { cspViolations: string[] };
        w.cspViolations = [];
        document.addEventListener('securitypolicyviolation', (e) => w.cspViolations.push(`${e.violatedDirective}: ${e.blockedURI}`));
      });
      try {
        const glb = await compressedSample('BoxTextured', compression);
        const chooser = p.waitForEvent('filechooser');
        await p.getByRole('menuitem', { name: 'File' }).click();
        await p.getByRole('menuitem', { name: /^Import model/ }).click();
        const t0 = Date.now();
        await (await chooser).setFiles({ name: `Crate-${compression}.glb`, mimeType: 'model/gltf-binary', buffer: Buffer.from(glb) });
        await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
        const s = await modelScene(p);
        expect(s.objects[0]).toMatchObject({ type: 'model', name: `Crate-${compression}` });
        // The asset keeps the file's compressed bytes.
        expect(Buffer.from(s.assets![0]!.bytes, 'base64').equals(Buffer.from(glb))).toBe(true);
        await modelsReady(p);
        console.log(`File ▸ Import model… of BoxTextured as ${compression} (${glb.byteLength} bytes): drawn after ${Date.now() - t0} ms`);
        expect(changedPixels(empty, await viewPixels(p))).toBeGreaterThan(150);
        await expect.poll(() => selectedRow(p).textContent()).toMatch(/12 triangles/);
      } finally {
        p.off('request', onRequest);
        p.off('console', onConsole);
      }
      const elsewhere = requests.filter((u) => !u.startsWith(`${origin}/`) && !/^(blob|data):/.test(u));
      expect(elsewhere).toEqual([]);
      // Everything the page loaded since it opened came from here. For Draco that includes both
      // decoders: the view's (three's, fetched now) and glTF Transform's (draco3d's, fetched with
      // the first model this page read, perhaps in an earlier test).
      const loaded = await p.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
      expect(loaded.filter((u) => !u.startsWith(`${origin}/`) && !/^(blob|data):/.test(u))).toEqual([]);
      if (compression === 'draco') {
        expect(requests.some((u) => /draco_decoder-[\w-]+\.wasm$/.test(u))).toBe(true);
        expect(loaded.filter((u) => /draco_decoder-[\w-]+\.wasm$/.test(u)).length).toBe(2);
      }
      expect(await p.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
      expect(consoleLines.filter((l) => /Content Security Policy|Refused to/i.test(l))).toEqual([]);
      expectNoErrors(errors);
    });
  }
});
