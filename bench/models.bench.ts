// `npm run bench:models`: File ▸ Import model… to drawn, in headless Chromium (WebGL2 on
// SwiftShader), for the team's sample models (../shared/models, else the copies in
// src/io/models/fixtures), BoxTextured with a KTX2 texture, and UV spheres of 10,000 to 1,000,000
// textured triangles made here with glTF Transform (src/io/models/model-fixtures.ts, never stored),
// the largest of them also Draco- and meshopt-compressed (`--no-compressed` leaves those out).
// Each import gets a fresh browser on an empty scene, so every decoder starts cold as in a user's
// first import. Per import: the time until the object is in the scene (read, checked, hashed,
// added: one undo step), until the view has drawn it (the model parsed by three, two frames and
// the pixels read back, which waits for the GPU), the longest main-thread task meanwhile, and the
// time of a redraw afterwards (a wheel zoom to its pixels).
// Options: `--rounds N` (default 2), `--max TRIANGLES` (default 1,000,000), `--only REGEX` (the
// models whose names match), `--no-build`, `--json`
// (one JSON object as the last line). No figure is asserted; the machine's load average is printed
// beside each, since a loaded machine stretches every time here.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { launch } from '../e2e/browser.ts';
import { openScene } from '../e2e/model-helpers.ts';
import { buildAndServe } from '../e2e/server.ts';
import { compressModel, ktx2Sample, SAMPLES, sphereModel, sphereTriangles } from '../src/io/models/model-fixtures.ts';

const args = process.argv.slice(2);
const option = (name: string) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const rounds = Number(option('--rounds') ?? 2);
const maxTriangles = Number(option('--max') ?? 1_000_000);
const only = new RegExp(option('--only') ?? '');
/**
 * Waits `n` frames of the page. A string, not e2e/helpers' frames(): tsx (esbuild) wraps named
 * functions in a `__name` helper the page does not have.
 */
const frames = (p: Page, n: number) => p.evaluate(`new Promise((resolve) => { let left = ${n}; const step = () => (--left <= 0 ? resolve() : requestAnimationFrame(step)); requestAnimationFrame(step); })`);
/** Sphere sizes as [quads around, quads from pole to pole]: 2 × lon × (lat − 1) triangles. */
/**
 * Waits for the view's pixels: copying the WebGL canvas into a 2D one waits until the GPU (here
 * SwiftShader, on the CPU) has finished drawing it, which a frame callback alone does not.
 */
const pixels = (p: Page) => p.evaluate(`(() => { const c = document.createElement('canvas'); c.width = c.height = 1; const x = c.getContext('2d'); x.drawImage(document.querySelector('#viewport canvas'), 0, 0, 1, 1); return x.getImageData(0, 0, 1, 1).data[0]; })()`);
const SPHERES: readonly [number, number][] = [[100, 51], [250, 201], [500, 251], [500, 501], [1000, 501]];

const dir = mkdtempSync(join(tmpdir(), 'inbetween-bench-models-'));
interface Model { name: string; path: string; bytes: number; triangles?: number }
const models: Model[] = [];
const shared = fileURLToPath(new URL('../../shared/models/', import.meta.url));
for (const name of SAMPLES) {
  const path = existsSync(join(shared, `${name}.gltf`)) ? join(shared, `${name}.gltf`)
    : fileURLToPath(new URL(`../src/io/models/fixtures/${name}.gltf`, import.meta.url));
  models.push({ name, path, bytes: readFileSync(path).byteLength });
}
const add = (name: string, bytes: Uint8Array, triangles?: number) => {
  const path = join(dir, `${name}.glb`);
  writeFileSync(path, bytes);
  models.push({ name, path, bytes: bytes.byteLength, ...(triangles === undefined ? {} : { triangles }) });
};
add('BoxTextured-ktx2', await ktx2Sample());
const spheres = SPHERES.filter(([lon, lat]) => sphereTriangles(lon, lat) <= maxTriangles);
for (const [lon, lat] of spheres) add(`Sphere-${sphereTriangles(lon, lat)}`, await sphereModel(lon, lat), sphereTriangles(lon, lat));
// The largest sphere compressed as well, as big models often come: both decoders then run in the
// page, glTF Transform's (reading the import) and three's (drawing it).
const largest = spheres.at(-1);
if (largest && !args.includes('--no-compressed')) {
  const glb = await sphereModel(largest[0], largest[1]);
  for (const compression of ['draco', 'meshopt'] as const) {
    add(`Sphere-${sphereTriangles(largest[0], largest[1])}-${compression}`, await compressModel(glb, compression), sphereTriangles(largest[0], largest[1]));
  }
}

interface Result { model: string; bytes: number; round: number; added: number; drawn: number; longestTask: number; frame: number; load: number }
const results: Result[] = [];
const served = await buildAndServe({ skipBuild: args.includes('--no-build') });
try {
  for (let r = 0; r < rounds; r++) {
    for (const m of models.filter((x) => only.test(x.name))) {
      const b = await launch({ width: 1280, height: 800 });
      try {
        const p = b.page;
        p.on('dialog', (d) => void d.accept());
        await p.addInitScript(() => {
          const w = window as unknown as { longTasks: number[] };
          w.longTasks = [];
          new PerformanceObserver((list) => { for (const e of list.getEntries()) w.longTasks.push(Math.round(e.duration)); }).observe({ type: 'longtask' });
        });
        await p.goto(served.url);
        await p.waitForFunction(() => window.inbetween !== undefined);
        await openScene(p, []);
        await frames(p, 4);
        await p.evaluate(() => { (window as unknown as { longTasks: number[] }).longTasks.length = 0; });
        const load = loadavg()[0]!;
        const chooser = p.waitForEvent('filechooser');
        await p.getByRole('menuitem', { name: 'File' }).click();
        await p.getByRole('menuitem', { name: /^Import model/ }).click();
        const fileChooser = await chooser;
        const t0 = Date.now();
        await fileChooser.setFiles(m.path);
        await p.waitForFunction(() => (window.inbetween.getScene() as { objects: unknown[] }).objects.length === 1, undefined, { timeout: 600_000, polling: 20 });
        const added = Date.now() - t0;
        await p.waitForFunction(() => window.inbetween.getView().modelsReady, undefined, { timeout: 600_000, polling: 20 });
        await frames(p, 2);
        await pixels(p);
        const drawn = Date.now() - t0;
        const longestTask = await p.evaluate(() => Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks));
        // One more frame drawn: the wheel zooms the view a little, which redraws it.
        const box = (await p.locator('#viewport canvas').boundingBox())!;
        await p.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        const t1 = Date.now();
        await p.mouse.wheel(0, -100);
        await frames(p, 2);
        await pixels(p);
        const frame = Date.now() - t1;
        results.push({ model: m.name, bytes: m.bytes, round: r + 1, added, drawn, longestTask, frame, load });
        console.log(`${m.name} (${(m.bytes / 2 ** 20).toFixed(2)} MB${m.triangles ? `, ${m.triangles.toLocaleString('en')} triangles` : ''}), round ${r + 1}: in the scene after ${added} ms, drawn after ${drawn} ms; longest task ${longestTask} ms; a redraw (wheel zoom, two frames) ${frame} ms (load average ${load.toFixed(1)})`);
      } finally {
        await b.close();
      }
    }
  }
} finally {
  await served.close();
  rmSync(dir, { recursive: true, force: true });
}

const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2; };
console.log('\nmedian over rounds: model, MB, in the scene ms, drawn ms, redraw ms');
const summary: Record<string, number> = {};
for (const m of models.filter((x) => only.test(x.name))) {
  const mine = results.filter((x) => x.model === m.name);
  const row = { added: median(mine.map((x) => x.added)), drawn: median(mine.map((x) => x.drawn)), frame: median(mine.map((x) => x.frame)) };
  console.log(`${m.name}\t${(m.bytes / 2 ** 20).toFixed(2)}\t${row.added}\t${row.drawn}\t${row.frame}`);
  summary[`models_import_drawn_ms_${m.name}`] = row.drawn;
  summary[`models_import_added_ms_${m.name}`] = row.added;
}
if (args.includes('--json')) console.log(JSON.stringify({ ...summary, results }));
