// Takes the manual's picture of the timing controls (docs/manual-timing.png): a smooth object with
// a pinned key, its pin in the dope sheet and its speed graph without corners, solved speeds as
// hollow points. `npx tsx e2e/manual-pictures.ts [--no-build]`. Driven through the page as a user
// does: open the scene, choose the key, type its arrival.
import { launch } from './browser.ts';
import { buildAndServe } from './server.ts';

const out = 'docs/manual-timing.png';
const k = (position: number[], speed: number, hold = 0) => ({ position, speed, hold });
const SCENE = {
  format: 'inbetween.scene', version: 2, fps: 25,
  objects: [
    { id: 'drone', name: 'Drone', type: 'cone', interpolation: { path: 'catmull-rom', rotation: 'euler', ease: 'smooth' },
      keyframes: [k([0, 1, 0], 1), k([6, 3, 2], 5), k([12, 2, -3], 2, 0.5), k([18, 4, 1], 4), k([24, 1, 0], 1.5)] },
    { id: 'rover', name: 'Rover', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [k([0, 0, 6], 2), k([10, 0, 6], 2), k([20, 0, 6], 2)] },
  ],
};

const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 860 });
try {
  const p = b.page;
  const errors: string[] = [];
  p.on('pageerror', (e) => errors.push(String(e)));
  await p.goto(served.url);
  await p.waitForFunction(() => window.inbetween !== undefined);
  await p.getByRole('menuitem', { name: 'File' }).click();
  const [chooser] = await Promise.all([p.waitForEvent('filechooser'), p.getByRole('menuitem', { name: /^Open/ }).click()]);
  await chooser.setFiles({ name: 'timing.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(SCENE)) });
  await p.waitForFunction(() => (window.inbetween.getScene() as { objects: { id: string }[] }).objects[0]?.id === 'drone');
  const type = async (name: string, value: string) => {
    const f = p.getByRole('spinbutton', { name, exact: true });
    await f.fill(value);
    await f.press('Enter');
  };
  // Rover's last key arrives a second late; Drone's fourth key is pinned a little early.
  await p.getByRole('option', { name: 'Rover' }).click();
  await type('Keyframe number', '3');
  await type('Arrive at', '11');
  await p.getByRole('option', { name: 'Drone' }).click();
  await type('Keyframe number', '4');
  const at = Number(await p.getByRole('spinbutton', { name: 'Arrive at', exact: true }).inputValue());
  await type('Arrive at', String(Math.round(at * 0.8 * 2) / 2));
  await type('Keyframe number', '2');
  // Home in the dope sheet fits the whole scene.
  await p.getByRole('application', { name: 'Dope sheet' }).focus();
  await p.keyboard.press('Home');
  await p.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await p.waitForTimeout(500);
  await p.locator('#timeline').screenshot({ path: out });
  if (errors.length) console.error(errors.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await b.close();
  await served.close();
}
