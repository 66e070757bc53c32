// `npm run bench:viewport`: JS milliseconds per frame and draw calls of the editor's frame
// (evaluate every pose, write the instance matrices, render) at 1,000 and 10,000 objects of 8
// catmull-rom keys with all paths and keyframes shown, in headless Chromium (WebGL2 on SwiftShader).
// The split into evaluate and render comes from the frame loop's own user-timing spans
// (app/editor.ts FRAME_SPANS); the marker rebuilds per edit from the viewport's.
// `--json` prints one JSON object as the last line.
import { launch } from '../e2e/browser.ts';
import { buildAndServe } from '../e2e/server.ts';
import type { BenchResult, EditCostResult, PickResult, RebuildResult } from './page-hooks.ts';

// Frames per size: SwiftShader rasterises on the CPU, so a drawn frame of 10,000 objects takes
// seconds of wall time; the JS time per frame is what is measured.
const RUNS: readonly (readonly [number, number])[] = [[1000, 40], [10000, 16]];
const IDLE_FRAMES = 120;
/** Edits (and slider moves) whose key-marker rebuilds are counted. */
const EDITS = 20;
/** Scene sizes at which one edit's cost is measured (not drawn), and how many rounds of edits. */
const EDIT_SIZES: readonly number[] = [100, 100_000];
const EDIT_ROUNDS = 7;

interface Row extends BenchResult {
  /** The same frame without drawing: no rasteriser competing for the two cores. */
  idle: BenchResult;
}

const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 800 });
const rows: Row[] = [];
const picks: PickResult[] = [];
const rebuilds: RebuildResult[] = [];
const editCosts: EditCostResult[] = [];
try {
  await b.page.goto(`${served.url}?bench`);
  await b.page.waitForFunction(() => window.inbetweenBench !== undefined);
  for (const [n, frames] of process.argv.includes('--edits-only') ? [] : RUNS) {
    await b.page.evaluate((count) => window.inbetweenBench?.load(count), n);
    await b.page.evaluate((count) => window.inbetweenBench?.measure(count), 3); // warm-up
    const drawn = await b.page.evaluate((count) => window.inbetweenBench?.measure(count), frames);
    const idle = await b.page.evaluate((count) => window.inbetweenBench?.measure(count, false), IDLE_FRAMES);
    const pick = await b.page.evaluate(() => window.inbetweenBench?.pick(200));
    const rebuild = await b.page.evaluate((count) => window.inbetweenBench?.rebuilds(count), EDITS);
    if (!drawn || !idle || !pick || !rebuild) throw new Error('bench hooks missing');
    rows.push({ ...drawn, idle });
    picks.push(pick);
    rebuilds.push(rebuild);
  }
  for (const n of EDIT_SIZES) {
    const cost = await b.page.evaluate(([count, rounds]) => window.inbetweenBench?.edits(count, rounds), [n, EDIT_ROUNDS] as const);
    if (!cost) throw new Error('bench hooks missing');
    editCosts.push(cost);
  }
} finally {
  await b.close();
  await served.close();
}

const f = (v: number, w: number) => v.toFixed(2).padStart(w);
console.log('headless Chromium, WebGL2 on SwiftShader; all paths, keyframes and tangents shown; ms of JS per frame');
console.log('objects | drawn frames: total   p95  evaluate  render  other | not drawn: total  evaluate  other | draw calls  triangles');
for (const r of rows) {
  console.log(`${String(r.objects).padStart(7)} | ${f(r.jsMsPerFrame, 19)} ${f(r.jsMsPerFrameP95, 5)} ${f(r.evaluateMs, 9)} ${f(r.renderMs, 7)} ${f(r.otherMs, 6)} | ${f(r.idle.jsMsPerFrame, 16)} ${f(r.idle.evaluateMs, 9)} ${f(r.idle.otherMs, 6)} | ${String(r.drawCalls).padStart(10)} ${String(r.triangles).padStart(10)}`);
}
console.log('picking (hover or click), ms per pointer position, all keyframe markers shown');
console.log('objects | ours: still  moving | three.js raycast | agree');
for (const r of picks) {
  console.log(`${String(r.objects).padStart(7)} | ${f(r.pickMs, 11)} ${f(r.pickMovingMs, 7)} | ${f(r.threeRaycastMs, 16)} | ${r.agree}/${r.probes}`);
}
console.log('key-marker rebuilds per document change (all keyframes shown)');
console.log('objects | per typed edit | per slider move');
for (const r of rebuilds) {
  console.log(`${String(r.objects).padStart(7)} | ${r.rebuildsPerEdit.toFixed(2).padStart(14)} | ${r.rebuildsPerMove.toFixed(2).padStart(15)}`);
}
console.log('one edit, main-thread ms (median, nothing drawn); the autosave diff comes on top of it');
console.log('objects |    add  delete  rename    undo    redo | autosave diff');
for (const r of editCosts) {
  console.log(`${String(r.objects).padStart(7)} | ${f(r.addMs, 6)} ${f(r.deleteMs, 7)} ${f(r.renameMs, 7)} ${f(r.undoMs, 7)} ${f(r.redoMs, 7)} | ${f(r.autosaveDiffMs, 13)}`);
}
const small = editCosts[0], large = editCosts[editCosts.length - 1];
if (small && large && small !== large) {
  const ratio = (k: 'addMs' | 'deleteMs' | 'renameMs' | 'undoMs' | 'redoMs') => large[k] / small[k];
  console.log(`edit at ${large.objects} over the same at ${small.objects}: add ${ratio('addMs').toFixed(1)}×, delete ${ratio('deleteMs').toFixed(1)}×, rename ${ratio('renameMs').toFixed(1)}×, undo ${ratio('undoMs').toFixed(1)}×, redo ${ratio('redoMs').toFixed(1)}× (target ≤ 2×)`);
}
const last = rows[rows.length - 1];
if (last) {
  console.log(`targets at ${last.objects}: JS ≤ 4 ms per frame: ${last.jsMsPerFrame <= 4 ? 'met' : 'missed'} (drawn), ${last.idle.jsMsPerFrame <= 4 ? 'met' : 'missed'} (not drawn); ≤ 20 draw calls: ${last.drawCalls <= 20 ? 'met' : 'missed'}`);
}
if (process.argv.includes('--json')) {
  const out: Record<string, number> = {};
  for (const r of rows) {
    out[`viewport_js_ms_per_frame_${r.objects}`] = r.jsMsPerFrame;
    out[`viewport_js_ms_per_frame_p95_${r.objects}`] = r.jsMsPerFrameP95;
    out[`viewport_evaluate_ms_${r.objects}`] = r.evaluateMs;
    out[`viewport_render_ms_${r.objects}`] = r.renderMs;
    out[`viewport_other_ms_${r.objects}`] = r.otherMs;
    out[`viewport_idle_js_ms_per_frame_${r.objects}`] = r.idle.jsMsPerFrame;
    out[`viewport_idle_evaluate_ms_${r.objects}`] = r.idle.evaluateMs;
    out[`viewport_draw_calls_${r.objects}`] = r.drawCalls;
  }
  for (const r of rebuilds) {
    out[`marker_rebuilds_per_edit_${r.objects}`] = r.rebuildsPerEdit;
    out[`marker_rebuilds_per_move_${r.objects}`] = r.rebuildsPerMove;
  }
  for (const r of editCosts) {
    out[`edit_add_ms_${r.objects}`] = r.addMs;
    out[`edit_delete_ms_${r.objects}`] = r.deleteMs;
    out[`edit_rename_ms_${r.objects}`] = r.renameMs;
    out[`edit_undo_ms_${r.objects}`] = r.undoMs;
    out[`edit_redo_ms_${r.objects}`] = r.redoMs;
    out[`edit_autosave_diff_ms_${r.objects}`] = r.autosaveDiffMs;
  }
  for (const r of picks) {
    out[`pick_ms_${r.objects}`] = r.pickMs;
    out[`pick_moving_ms_${r.objects}`] = r.pickMovingMs;
    out[`three_raycast_ms_${r.objects}`] = r.threeRaycastMs;
  }
  console.log(JSON.stringify(out));
}
