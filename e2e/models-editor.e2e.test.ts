// Models in the editor, continued (issue 15 §1, §3): File ▸ Export ▸ glTF (.glb) of a scene with a
// model carries the model's mesh under an animated wrapper node (the validator reports 0 errors);
// every selected model is outlined, not only the first; File ▸ Fit imported models to 2 units can
// be turned off (the model keeps its own size) and stays off after a reload; Help ▸ Manual shows
// its pictures. The test models are the Khronos samples of src/io/models/fixtures.
import { readFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { sampleFile } from '../src/io/models/model-fixtures.ts';
import { launch, type Browser } from './browser.ts';
import { dropFiles, modelScene, modelsReady, objectCount, openScene, type ModelScene } from './model-helpers.ts';
import { expectNoErrors, frames, openEditor, options } from './helpers.ts';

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

/** Drops a sample model onto the view and waits for its object. */
async function importSample(p: Page, name: 'Box' | 'BoxTextured'): Promise<ModelScene> {
  const n = await objectCount(p);
  await dropFiles(p, [sampleFile(name)]);
  await p.waitForFunction((count) => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === count + 1, n);
  return modelScene(p);
}

const fitItem = (p: Page) => p.getByRole('menuitemcheckbox', { name: 'Fit imported models to 2 units', exact: true });

/** Pixels of the view, left and right half, within a few levels of the selection colour (#ffd54a). */
async function outlinePixels(p: Page): Promise<{ left: number; right: number }> {
  await frames(p, 3);
  return p.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(gl, 0, 0);
    const { data, width } = ctx.getImageData(0, 0, c.width, c.height);
    let left = 0, right = 0;
    for (let i = 0; i < data.length; i += 4) {
      const near = Math.abs((data[i] ?? 0) - 0xff) + Math.abs((data[i + 1] ?? 0) - 0xd5) + Math.abs((data[i + 2] ?? 0) - 0x4a) < 40;
      if (!near) continue;
      if ((i / 4) % width < width / 2) left++;
      else right++;
    }
    return { left, right };
  });
}

/** Waits until the camera stands still (View ▸ Frame all flies it there). */
async function cameraSettled(p: Page): Promise<void> {
  let last = '';
  for (let i = 0; i < 50; i++) {
    const now = JSON.stringify(await p.evaluate(() => window.inbetween.getCamera()));
    if (now === last) return;
    last = now;
    await p.waitForTimeout(150);
  }
  throw new Error('the camera did not settle');
}

describe('models in the editor: export, outlines, fit, manual', () => {
  it('File ▸ Export ▸ glTF (.glb) of a scene with a model: 0 validator errors, the mesh under an animated wrapper node', async () => {
    const p = b.page;
    await openScene(p, []);
    const s = await importSample(p, 'BoxTextured');
    const [download] = await Promise.all([
      p.waitForEvent('download'),
      (async () => {
        await p.getByRole('menuitem', { name: 'File' }).click();
        await p.getByRole('menuitem', { name: /^Export/ }).click();
        await p.getByRole('menuitem', { name: /^glTF \(\.glb\)/ }).click();
      })(),
    ]);
    expect(download.suggestedFilename()).toBe('models.glb');
    const bytes = new Uint8Array(readFileSync(await download.path()));
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    const info = report.info as { animationCount: number; totalTriangleCount: number; materialCount: number; hasTextures: boolean };
    expect(info).toMatchObject({ animationCount: 1, totalTriangleCount: 12, hasTextures: true });
    // The GLB's JSON chunk: the wrapper node (the object's name) is animated, the model's mesh below it.
    const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length))) as {
      nodes: { name?: string; mesh?: number; children?: number[] }[];
      meshes: unknown[];
      animations: { channels: { target: { node: number } }[] }[];
    };
    expect(json.meshes).toHaveLength(1);
    const wrapper = json.nodes.findIndex((n) => n.name === s.objects[0]!.name);
    expect(wrapper).toBeGreaterThanOrEqual(0);
    expect(json.animations[0]!.channels.map((c) => c.target.node)).toContain(wrapper);
    const below = (i: number): number[] => (json.nodes[i]!.children ?? []).flatMap((c) => [c, ...below(c)]);
    expect(below(wrapper).some((i) => json.nodes[i]!.mesh === 0)).toBe(true);
    await expect.poll(() => p.locator('#status').textContent()).toContain('Exported models.glb');
  });

  it('outlines every selected model: the second of two selected gets its box outline too', async () => {
    const p = b.page;
    await openScene(p, []);
    const s = await importSample(p, 'Box');
    const asset = s.assets![0]!;
    const model = (id: string, x: number) => ({
      id, name: id, type: 'model', asset: asset.id, scale: 2,
      interpolation: { path: 'catmull-rom', rotation: 'euler' },
      keyframes: [{ position: [x, 1, 0], rotation: [0, 0, 0], speed: 1, tangent: 0, hold: 0 }],
    });
    await openScene(p, [model('left', -3), model('right', 3)], [asset]);
    await modelsReady(p);
    await p.getByRole('menuitem', { name: 'View' }).click();
    await p.getByRole('menuitem', { name: /^Frame all/ }).click();
    await cameraSettled(p);
    await options(p).nth(0).click();
    const one = await outlinePixels(p);
    await options(p).nth(1).click({ modifiers: ['Control'] });
    await expect.poll(() => p.evaluate(() => window.inbetween.getSelection().objects)).toEqual(['left', 'right']);
    const both = await outlinePixels(p);
    expect(one.left).toBeGreaterThan(500);
    expect(one.right).toBeLessThan(50);
    // The right model is not the first selected: its outline comes from the multi-selection's meshes.
    expect(both.right).toBeGreaterThan(500);
    expect(both.left).toBeGreaterThan(500);
  });

  it('File ▸ Fit imported models to 2 units, turned off by keyboard, keeps the model at its own size, and stays off after a reload', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'File' }).click();
    await expect(fitItem(p).getAttribute('aria-checked')).resolves.toBe('true');
    await fitItem(p).focus();
    await p.keyboard.press('Enter');
    await p.getByRole('menuitem', { name: 'File' }).click();
    await expect(fitItem(p).getAttribute('aria-checked')).resolves.toBe('false');
    await p.keyboard.press('Escape');
    await openScene(p, []);
    const s = await importSample(p, 'Box');
    expect(s.objects[0]).toMatchObject({ type: 'model', name: 'Box' });
    expect(s.objects[0]!.scale ?? 1).toBe(1); // the sample is 1 unit wide; fitted it would be 2
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    await p.getByRole('menuitem', { name: 'File' }).click();
    await expect(fitItem(p).getAttribute('aria-checked')).resolves.toBe('false');
    await fitItem(p).click();
    await p.getByRole('menuitem', { name: 'File' }).click();
    await expect(fitItem(p).getAttribute('aria-checked')).resolves.toBe('true');
    await p.keyboard.press('Escape');
    await openScene(p, []);
    expect((await importSample(p, 'Box')).objects[0]!.scale).toBeCloseTo(2, 5);
  });

  it('Help ▸ Manual shows every picture the manual names, loaded', async () => {
    const p = b.page;
    const names = [...readFileSync('docs/manual.md', 'utf8').matchAll(/^!\[[^\]]*\]\(([^)]+)\)$/gm)].map((m) => m[1]);
    await p.getByRole('menuitem', { name: 'Help' }).click();
    await p.getByRole('menuitem', { name: /^User manual/ }).click();
    const pictures = p.locator('figure.manual-picture img');
    await expect.poll(() => pictures.count()).toBe(names.length);
    await expect.poll(() => pictures.evaluateAll((imgs) => imgs.every((i) => (i as HTMLImageElement).complete && (i as HTMLImageElement).naturalWidth > 0))).toBe(true);
    expect(names.length).toBeGreaterThanOrEqual(4);
    await p.keyboard.press('Escape');
    expectNoErrors(errors);
  });
});
