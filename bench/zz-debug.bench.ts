import { launch } from '../e2e/browser.ts';
import { buildAndServe } from '../e2e/server.ts';
const served = await buildAndServe({ skipBuild: true });
const b = await launch({ width: 1280, height: 800 });
b.page.on('console', (m) => console.log('page:', m.text()));
b.page.on('pageerror', (e) => console.log('err:', String(e)));
try {
  await b.page.goto(`${served.url}?bench`);
  await b.page.waitForFunction(() => window.inbetweenBench !== undefined);
  for (const n of [10000]) {
    let t = Date.now();
    await b.page.evaluate((count) => window.inbetweenBench?.load(count), n);
    console.log('load', n, Date.now() - t); t = Date.now();
    const r = await b.page.evaluate((frames) => window.inbetweenBench?.measure(frames), 10);
    console.log('measure', Date.now() - t, JSON.stringify(r));
  }
} finally { await b.close(); await served.close(); }
