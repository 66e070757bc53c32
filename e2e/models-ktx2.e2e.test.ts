// KTX2/Basis textures in the 3D view (issue 15): a KHR_texture_basisu model imported by File ▸
// Import model… is drawn with its texture, under the page's CSP (no 'unsafe-eval'), with the
// transcoder from the app's own origin. Three's own transcoder glue makes functions from strings,
// which the CSP refuses in KTX2Loader's worker: the model never finished loading
// (src/viewport/vendor/basis/README.md).
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { ktx2Sample, sampleFile, untexturedSample } from '../src/io/models/model-fixtures.ts';
import { stringEvaluation } from '../scripts/basis-transcoder-patch.ts';
import { launch, type Browser } from './browser.ts';
import { modelScene, modelsReady, openScene } from './model-helpers.ts';
import { expectNoErrors, frames, openEditor, viewRgb } from './helpers.ts';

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


/** How many pixels of `a` and `b` differ by more than `by` in some channel. */
function differing(a: number[], b: number[], by = 40): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 3) {
    if (Math.max(Math.abs(a[i]! - b[i]!), Math.abs(a[i + 1]! - b[i + 1]!), Math.abs(a[i + 2]! - b[i + 2]!)) > by) n++;
  }
  return n;
}

/**
 * Wheels the camera in on its target (where an import puts the model) until it is 4 units away, so
 * a fitted model fills much of the view. Polled: a scene just opened may still set its camera.
 */
async function closeUp(p: Page): Promise<void> {
  const distance = () => p.evaluate(() => {
    const c = window.inbetween.getCamera();
    return Math.hypot(...c.position.map((v, i) => v - (c.target[i] ?? 0)));
  });
  const box = (await p.locator('#viewport canvas').boundingBox())!;
  await p.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 60 && (await distance()) > 4; i++) {
    await p.mouse.wheel(0, -200);
    await frames(p, 2);
  }
  expect(await distance()).toBeLessThanOrEqual(4);
  await frames(p, 4);
}

/** File ▸ Import model… with `bytes` as the chosen file; resolves once the model is drawn. */
async function importModel(p: Page, name: string, bytes: Uint8Array): Promise<number> {
  const chooser = p.waitForEvent('filechooser');
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Import model/ }).click();
  const t0 = Date.now();
  await (await chooser).setFiles({ name, mimeType: name.endsWith('.glb') ? 'model/gltf-binary' : 'model/gltf+json', buffer: Buffer.from(bytes) });
  await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1);
  await modelsReady(p);
  return Date.now() - t0;
}

/** Undo of the import, back to the empty scene. */
async function undoImport(p: Page): Promise<void> {
  await p.locator('#viewport canvas').click({ position: { x: 5, y: 5 } });
  await p.keyboard.press('Control+z');
  await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 0);
}

describe('KTX2 textures in the view', () => {
  it('File ▸ Import model… draws a KHR_texture_basisu model with its texture: transcoder from the app\'s origin, no CSP violation', { timeout: 240_000 }, async () => {
    const p = b.page;
    const origin = new URL(inject('baseUrl')).origin;
    const consoleLines: string[] = [];
    p.on('console', (m) => consoleLines.push(m.text()));
    p.on('worker', (w) => w.on('console', (m) => consoleLines.push(`worker: ${m.text()}`)));
    await p.evaluate(() => {
      const w = window as unknown as { cspViolations: string[] };
      w.cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => w.cspViolations.push(`${e.violatedDirective}: ${e.blockedURI}`));
    });
    await openScene(p, []);
    await closeUp(p);
    const empty = await viewRgb(p, 3);

    // The same box three ways, at the same spot: its PNG texture, no texture, its KTX2 texture.
    await importModel(p, 'BoxTextured.gltf', sampleFile('BoxTextured').bytes);
    const png = await viewRgb(p, 3);
    await undoImport(p);
    await importModel(p, 'BoxUntextured.glb', await untexturedSample());
    const untextured = await viewRgb(p, 3);
    await undoImport(p);
    const ktx2 = await ktx2Sample();
    const ms = await importModel(p, 'BoxKtx2.glb', ktx2);
    const drawn = await viewRgb(p, 3);
    console.log(`File ▸ Import model… of BoxTextured with a KTX2 texture (${ktx2.byteLength} bytes): drawn after ${ms} ms`);
    expect((await modelScene(p)).objects[0]).toMatchObject({ type: 'model', name: 'BoxKtx2' });

    const area = differing(empty, png);
    console.log(`KTX2 model: ${area} pixels of 5,760 drawn; differing from the PNG-textured: ${differing(png, drawn)}, untextured from PNG-textured: ${differing(png, untextured)}, KTX2 from untextured: ${differing(untextured, drawn)}`);
    expect(area).toBeGreaterThan(150);
    // The textured box is told from the untextured one by its pixels, and the KTX2 box looks like
    // the PNG one (Basis UASTC is close to its source), not like the untextured one.
    expect(differing(png, untextured)).toBeGreaterThan(area / 4);
    expect(differing(png, drawn)).toBeLessThan(area / 20);
    expect(differing(untextured, drawn)).toBeGreaterThan(area / 4);

    // The transcoder came from here, and so did everything else the page loaded.
    const loaded = await p.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
    const transcoder = loaded.filter((u) => u.startsWith(`${origin}/`) && /basis_transcoder-[\w-]+\.js$/.test(u));
    expect(transcoder).toHaveLength(1);
    // What the page was served makes no code from strings.
    expect(stringEvaluation(await p.evaluate(async (u) => (await fetch(u)).text(), transcoder[0]!))).toEqual([]);
    expect(loaded.some((u) => u.startsWith(`${origin}/`) && /basis_transcoder-[\w-]+\.wasm$/.test(u))).toBe(true);
    expect(loaded.filter((u) => !u.startsWith(`${origin}/`) && !/^(blob|data):/.test(u))).toEqual([]);
    expect(await p.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
    expect(consoleLines.filter((l) => /Content Security Policy|Refused to|unsafe-eval|EvalError/i.test(l))).toEqual([]);
    // The GPU took the texture (a block-compressed texture it refuses is drawn black).
    expect(consoleLines.filter((l) => /GL_INVALID|KTX2Loader/.test(l))).toEqual([]);
    expectNoErrors(errors);
  });
});
