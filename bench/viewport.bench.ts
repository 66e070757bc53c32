// `npm run bench:viewport`: JS milliseconds per frame and draw calls of the editor's frame
// (evaluate every pose, write the instance matrices, render) at 1,000 and 10,000 objects of 8
// catmull-rom keys with all paths and keyframes shown, in headless Chromium (WebGL2 on SwiftShader).
// `--json` prints one JSON object as the last line.
import { launch } from '../e2e/browser.ts';
import { buildAndServe } from '../e2e/server.ts';

// Frames per size: SwiftShader rasterises on the CPU, so a frame of 10,000 objects takes seconds
// of wall time; the JS time per frame is what is measured.
const RUNS: readonly (readonly [number, number])[] = [[1000, 40], [10000, 16]];

interface Row {
  objects: number;
  frames: number;
  jsMsPerFrame: number;
  jsMsPerFrameP95: number;
  updateMs: number;
  renderMs: number;
  drawCalls: number;
  triangles: number;
}

const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 800 });
const rows: Row[] = [];
try {
  await b.page.goto(`${served.url}?bench`);
  await b.page.waitForFunction(() => window.inbetweenBench !== undefined);
  for (const [n, frames] of RUNS) {
    await b.page.evaluate((count) => window.inbetweenBench?.load(count), n);
    await b.page.evaluate((count) => window.inbetweenBench?.measure(count), 8); // warm-up
    const row = await b.page.evaluate((count) => window.inbetweenBench?.measure(count), frames);
    if (!row) throw new Error('bench hooks missing');
    rows.push(row);
  }
} finally {
  await b.close();
  await served.close();
}

console.log('objects  JS ms/frame (mean)  p95     poses+matrices  render call  draw calls  triangles');
for (const r of rows) {
  console.log(`${String(r.objects).padStart(7)}  ${r.jsMsPerFrame.toFixed(2).padStart(18)}  ${r.jsMsPerFrameP95.toFixed(2).padStart(6)}  ${r.updateMs.toFixed(2).padStart(14)}  ${r.renderMs.toFixed(2).padStart(11)}  ${String(r.drawCalls).padStart(10)}  ${String(r.triangles).padStart(9)}`);
}
const last = rows[rows.length - 1];
if (last) {
  console.log(`targets at ${last.objects}: JS ≤ 4 ms per frame (${last.jsMsPerFrame <= 4 ? 'met' : 'missed'}), ≤ 20 draw calls (${last.drawCalls <= 20 ? 'met' : 'missed'})`);
}
if (process.argv.includes('--json')) {
  const out: Record<string, number> = {};
  for (const r of rows) {
    out[`viewport_js_ms_per_frame_${r.objects}`] = r.jsMsPerFrame;
    out[`viewport_js_ms_per_frame_p95_${r.objects}`] = r.jsMsPerFrameP95;
    out[`viewport_update_ms_${r.objects}`] = r.updateMs;
    out[`viewport_render_ms_${r.objects}`] = r.renderMs;
    out[`viewport_draw_calls_${r.objects}`] = r.drawCalls;
  }
  console.log(JSON.stringify(out));
}
