// Exported pictures leave helpers out by three.js layer, not by name (viewport/layers.ts): a
// helper added to the scene with no layer of its own, one named like the grid, and one attached
// to the objects' mesh all show in the live view and in no exported frame, with or without
// "Show helpers in export". The page is a blank one with the viewport and the video export's
// frame renderer bundled in (fixtures/export-layers-page.ts), since the editor has no way to add
// a helper of a kind that does not exist yet.
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import type { LayerCounts } from './fixtures/export-layers-page.ts';

const root = fileURLToPath(new URL('..', import.meta.url));
let b: Browser;
let code: string;

const SCENE = {
  format: 'inbetween.scene', version: 2, fps: 10,
  objects: [{
    id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
    keyframes: [{ position: [0, 0, 0], speed: 5 }, { position: [1, 0, 0], speed: 5 }],
  }],
};

beforeAll(async () => {
  const out = await build({
    root, configFile: false, logLevel: 'warn',
    build: { write: false, minify: false, lib: { entry: 'e2e/fixtures/export-layers-page.ts', formats: ['iife'], name: 'exportLayersPage' } },
  });
  const first = (Array.isArray(out) ? out[0] : out) as { output: { type: string; code?: string }[] };
  const chunk = first.output.find((o) => o.type === 'chunk');
  if (!chunk?.code) throw new Error('the test page did not build');
  code = chunk.code;
  b = await launch({ width: 640, height: 480 });
});
afterAll(async () => {
  await b?.close();
});

async function measure(exportHelpers: boolean): Promise<LayerCounts> {
  const p = b.page;
  await p.setContent('<!doctype html><body style="margin:0"><div id="view" style="width:320px;height:200px"></div></body>');
  await p.addScriptTag({ content: code });
  return p.evaluate((json) => window.measureLayers!(json), JSON.stringify({ ...SCENE, exportHelpers }));
}

describe('helpers in exported pictures', () => {
  for (const exportHelpers of [false, true]) {
    it(`helpers without an export layer stay out of the picture (Show helpers in export ${exportHelpers ? 'on' : 'off'})`, async () => {
      const c = await measure(exportHelpers);
      expect(c.liveHelpers, 'the helpers are in the live view').toBeGreaterThan(150);
      expect(c.exportedCube, 'the cube is in the picture').toBeGreaterThan(30);
      expect(c.exportedHelpers).toBe(0);
      if (exportHelpers) expect(c.exportedGrid, 'the grid is in the picture').toBeGreaterThan(200);
      else expect(c.exportedGrid).toBeLessThan(20);
    });
  }
});
