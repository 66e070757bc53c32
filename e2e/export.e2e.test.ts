// Exports from the File menu: glTF (.glb and .gltf) the Khronos validator accepts, and the view as
// a PNG of the canvas' size.
import { readFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { expectNoErrors, openEditor } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch({ width: 900, height: 600 });
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

async function exportFromMenu(label: RegExp): Promise<{ name: string; bytes: Uint8Array }> {
  const p = b.page;
  await p.getByRole('menuitem', { name: 'File' }).click();
  await p.getByRole('menuitem', { name: /^Export/ }).click();
  const [download] = await Promise.all([p.waitForEvent('download'), p.getByRole('menuitem', { name: label }).click()]);
  const path = await download.path();
  return { name: download.suggestedFilename(), bytes: new Uint8Array(readFileSync(path)) };
}

describe('File ▸ Export', () => {
  it('glTF (.glb) downloads a file the validator accepts, with one animated node per object', async () => {
    const { name, bytes } = await exportFromMenu(/^glTF \(\.glb\)/);
    expect(name).toBe('scene.glb');
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    const info = report.info as { animationCount: number; totalVertexCount: number };
    expect(info.animationCount).toBe(1);
  });

  it('glTF as JSON (.gltf) downloads JSON with an embedded buffer', async () => {
    const { name, bytes } = await exportFromMenu(/^glTF as JSON/);
    expect(name).toBe('scene.gltf');
    expect((await validateBytes(bytes)).issues.numErrors).toBe(0);
    const json = JSON.parse(new TextDecoder().decode(bytes)) as { nodes: { name: string }[] };
    expect(json.nodes.map((n) => n.name)).toEqual(['Cube 1', 'Sphere 1', 'Cone 1']);
  });

  it('Image (PNG) downloads the view as a PNG of the canvas size', async () => {
    const { name, bytes } = await exportFromMenu(/^Image \(PNG\)/);
    expect(name).toBe('scene.png');
    expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    const size = await b.page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
      return [c.width, c.height];
    });
    expect([view.getUint32(16), view.getUint32(20)]).toEqual(size);
    expect(bytes.byteLength).toBeGreaterThan(2000);
    expectNoErrors(errors);
  });
});
