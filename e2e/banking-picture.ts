// Takes the manual's banking picture (docs/manual-banking.png): a plane on a closed loop in follow path
// mode with Bank 1, View ▸ Show frame ticks on, so the up ticks lean into the turns.
// `npx tsx e2e/banking-picture.ts [out.png] [--no-build]` (as e2e/screenshot.ts).
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch } from './browser.ts';
import { buildAndServe } from './server.ts';

const out = process.argv.slice(2).find((a) => !a.startsWith('--')) ?? 'docs/manual-banking.png';
const key = (position: number[], speed = 6) => ({ position, speed, scale: 0.6 });
const SCENE = {
  format: 'inbetween.scene', version: 2, fps: 25,
  objects: [{
    id: 'plane', name: 'Plane', type: 'cube',
    interpolation: { path: 'centripetal', rotation: 'euler', closed: true },
    orientation: { mode: 'path', bank: 1 },
    keyframes: [key([-8, 2, 0]), key([0, 2, -5]), key([8, 2, 0]), key([0, 2, 5])],
  }],
};

const file = join(mkdtempSync(join(tmpdir(), 'inbetween-picture-')), 'banking.inbetween.json');
writeFileSync(file, JSON.stringify(SCENE));
const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 760 });
try {
  const p = b.page;
  await p.goto(served.url);
  await p.waitForFunction(() => window.inbetween !== undefined);
  await p.getByRole('menuitem', { name: 'File' }).click();
  const chooser = p.waitForEvent('filechooser');
  await p.getByRole('menuitem', { name: /^Open/ }).click();
  await (await chooser).setFiles(file);
  await p.waitForFunction(() => (window.inbetween.getScene() as { objects: { id: string }[] }).objects[0]?.id === 'plane');
  await p.getByRole('option', { name: 'Plane' }).click();
  await p.getByRole('menuitem', { name: 'View' }).click();
  await p.getByRole('menuitemcheckbox', { name: /Show frame ticks/ }).click();
  await p.getByRole('spinbutton', { name: 'Keyframe number', exact: true }).fill('2');
  await p.getByRole('spinbutton', { name: 'Keyframe number', exact: true }).press('Enter');
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('f');
  await p.waitForTimeout(2000); // the camera's flight to the path ends
  await p.getByRole('application', { name: '3D view' }).screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await b.close();
  await served.close();
}
