// `npm run bench:open`: opening 100,000 objects of 2–8 catmull-rom keys (the scene of
// e2e/scale.e2e.test.ts) in headless Chromium, a `?bench` page that draws nothing: wall time to a
// playable scene, the main-thread tasks over 50 ms, and each stage's time (the detail of the
// `inbetween:open-times` mark, app/file-session.ts). `--base REF` builds the git ref REF as well
// and opens the file in both, alternately, `--rounds N` times each, so the two are compared in one
// run on the same machine (state ratios, not absolute times: a loaded machine stretches both).
// `--workers N[,M…]`: the page is told it has N cores (navigator.hardwareConcurrency), so it
// starts N − 1 preparing helpers beside the loading worker; each count is opened in turn, every
// round (default: the machine's own count).
// The file is generated into the temp folder; each open gets a fresh browser.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';
import { launch } from '../e2e/browser.ts';
import { freePort } from '../e2e/server.ts';
import { scaleSceneFile } from '../test-support/scale-scene.ts';

const COUNT = 100_000;
const args = process.argv.slice(2);
const option = (name: string) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const baseRef = option('--base');
const rounds = Number(option('--rounds') ?? 1);
const workerCounts: (number | undefined)[] = option('--workers')?.split(',').map(Number) ?? [undefined];

const dir = mkdtempSync(join(tmpdir(), 'inbetween-bench-open-'));
const path = join(dir, 'scale.inbetween.json');
writeFileSync(path, scaleSceneFile(COUNT));
const roots: [string, string][] = [['this tree', process.cwd()]];
if (baseRef) {
  const base = join(dir, 'base');
  execFileSync('sh', ['-c', `mkdir -p '${base}' && git archive '${baseRef}' | tar -x -C '${base}'`]);
  symlinkSync(join(process.cwd(), 'node_modules'), join(base, 'node_modules'));
  roots.unshift([baseRef, base]);
}
const urls: string[] = [];
for (const [, root] of roots) {
  await build({ root, logLevel: 'error', build: { sourcemap: false, chunkSizeWarningLimit: 5000 } });
  const port = await freePort();
  await preview({ root, logLevel: 'error', preview: { host: '127.0.0.1', port, strictPort: true } });
  urls.push(`http://127.0.0.1:${port}/?bench`);
}

for (let r = 0; r < rounds; r++) {
  for (const workers of workerCounts) for (let w = 0; w < roots.length; w++) {
    const b = await launch();
    const p = b.page;
    // As text: tsx wraps a function's inner arrows in a helper the page does not have.
    if (workers !== undefined) await p.addInitScript(`Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get() { return ${workers}; }, configurable: true });`);
    await p.addInitScript(() => {
      const w = window as unknown as { longTasks: number[] };
      w.longTasks = [];
      new PerformanceObserver((list) => { for (const e of list.getEntries()) w.longTasks.push(Math.round(e.duration)); }).observe({ type: 'longtask' });
    });
    await p.goto(urls[w]!);
    await p.waitForFunction(() => window.inbetween !== undefined);
    await p.evaluate(() => { (window as unknown as { longTasks: number[] }).longTasks.length = 0; });
    const load = loadavg()[0]!;
    const t0 = Date.now();
    const chooser = p.waitForEvent('filechooser');
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Open/ }).click();
    await (await chooser).setFiles(path);
    await p.waitForFunction(() => document.title === 'scale.inbetween.json – Inbetween', undefined, { timeout: 300_000, polling: 50 });
    const wall = Date.now() - t0;
    await p.waitForTimeout(600);
    const long = await p.evaluate(() => (window as unknown as { longTasks: number[] }).longTasks);
    const stages = await p.evaluate(() => (performance.getEntriesByName('inbetween:open-times').at(-1) as PerformanceMark | undefined)?.detail as Record<string, number> | undefined);
    const shown = stages ? `; stages (ms): ${Object.entries(stages).map(([k, v]) => `${k} ${Math.round(v)}`).join(', ')}` : '';
    console.log(`${roots[w]![0]}${workers === undefined ? '' : ` (${workers} cores)`}: ${wall} ms to a playable scene (load average ${load.toFixed(1)}); ${long.length} tasks over 50 ms, longest ${Math.max(0, ...long)} ms${shown}`);
    await b.close();
  }
}
rmSync(dir, { recursive: true, force: true });
process.exit(0);
