// Takes the README screenshot (docs/screenshot.png) of the editor with the demo scene:
// `npx tsx e2e/screenshot.ts [out.png] [--no-build]`.
import { launch } from './browser.ts';
import { buildAndServe } from './server.ts';

const out = process.argv.slice(2).find((a) => !a.startsWith('--')) ?? 'docs/screenshot.png';
const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 760 });
try {
  const errors: string[] = [];
  b.page.on('pageerror', (e) => errors.push(String(e)));
  b.page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await b.page.goto(served.url);
  await b.page.waitForFunction(() => window.inbetween !== undefined);
  await b.page.evaluate(() => document.querySelector<HTMLElement>('[role=option]')?.click());
  await b.page.getByRole('button', { name: 'Play', exact: true }).click();
  await b.page.waitForTimeout(2600);
  await b.page.getByRole('button', { name: 'Pause', exact: true }).click();
  await b.page.waitForTimeout(300);
  await b.page.screenshot({ path: out });
  if (errors.length) console.error(errors.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await b.close();
  await served.close();
}
