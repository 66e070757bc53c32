// Takes the manual's picture of a textured model on a path (docs/manual-models.png): the Khronos
// BoxTextured sample (src/io/models/fixtures, licence in its README) on a three-key path,
// paused on the way. `npx tsx e2e/screenshot-models.ts [out.png] [--no-build]`.
import { encodeBase64 } from '../src/core/model/base64.ts';
import { sha256Hex } from '../src/core/model/sha256.ts';
import { sampleFile } from '../src/io/models/model-fixtures.ts';
import { readModel } from '../src/io/models/read-model.ts';
import { launch } from './browser.ts';
import { buildAndServe } from './server.ts';

const out = process.argv.slice(2).find((a) => !a.startsWith('--')) ?? 'docs/manual-models.png';
const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 760 });
try {
  const p = b.page;
  await p.goto(served.url);
  await p.waitForFunction(() => window.inbetween !== undefined);
  const read = await readModel([sampleFile('BoxTextured')]);
  if (!read.ok) throw new Error(read.errors.join('\n'));
  const text = JSON.stringify({
    format: 'inbetween.scene', version: 2, fps: 30,
    objects: [{
      id: 'crate', name: 'Crate', type: 'model', asset: 'box', scale: 3, interpolation: { path: 'catmull-rom', rotation: 'euler' },
      keyframes: [{ position: [-8, 1.5, 2], speed: 3 }, { position: [0, 1.5, -4], rotation: [0, 60, 0], speed: 3 }, { position: [8, 1.5, 2], rotation: [0, 120, 0], speed: 3 }],
    }],
    assets: [{ id: 'box', name: 'BoxTextured.glb', hash: sha256Hex(read.glb), bytes: encodeBase64(read.glb) }],
  });
  await p.evaluate((t) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], 'crate.inbetween.json'));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, text);
  const discard = p.getByRole('button', { name: 'Discard changes' });
  await discard.click({ timeout: 5000 }).catch(() => undefined);
  await p.waitForFunction(() => document.title.startsWith('crate.inbetween.json'));
  await p.waitForFunction(() => window.inbetween.getView().modelsReady);
  await p.getByRole('option').first().click();
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  for (let i = 0; i < 4; i++) await p.keyboard.press('ArrowUp');
  await p.getByRole('button', { name: 'Play', exact: true }).click();
  await p.waitForTimeout(2500);
  await p.getByRole('button', { name: 'Pause', exact: true }).click();
  await p.waitForTimeout(400);
  await p.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await b.close();
  await served.close();
}
