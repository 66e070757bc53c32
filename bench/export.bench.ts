// `npm run bench:export`: frames per second of File ▸ Export ▸ Video… at 1280×720 for the demo
// scene in each format (MP4/H.264, WebM/VP9, AVI/MJPEG), in headless Chromium (WebGL2 on
// SwiftShader), driven through the dialog as a user would. The time is the dialog's own, from
// Export to the finished file (before the download); the last line is one JSON object.
// `--no-build` reuses the last build; `--only mp4,webm` runs only those formats.
// Then `inbetween render` on the same scene and size in each format, as a separate process: its
// steady frames/s (from its last progress line, the browser's start-up left out) beside the
// editor's, and its whole run from start to exit.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { demoScene } from '../src/app/demo.ts';
import { toSceneJson } from '../src/core/model/write.ts';
import { launch } from '../e2e/browser.ts';
import { openEditor } from '../e2e/helpers.ts';
import { buildAndServe } from '../e2e/server.ts';

const ALL = [['mp4', 'MP4 (H.264)'], ['webm', 'WebM (VP9)'], ['avi', 'AVI (MJPEG)']] as const;
const only = process.argv.indexOf('--only');
const FORMATS = only < 0 ? ALL : ALL.filter(([f]) => (process.argv[only + 1] ?? '').split(',').includes(f));
const WIDTH = 1280;
const HEIGHT = 720;

interface Row { format: string; label: string; frames: number; seconds: number; fps: number; bytes: number }

const served = await buildAndServe({ skipBuild: process.argv.includes('--no-build') });
const b = await launch({ width: 1280, height: 800 });
const rows: Row[] = [];
try {
  const p = b.page;
  const errors = await openEditor(p, served.url); // the editor starts with the demo scene
  for (const [format, label] of FORMATS) {
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const dialog = p.getByRole('dialog', { name: 'Export video' });
    await dialog.getByLabel('Format').selectOption(format);
    await dialog.getByLabel('Size').selectOption('720p');
    const [download] = await Promise.all([
      p.waitForEvent('download', { timeout: 120_000 }),
      dialog.getByRole('button', { name: 'Export' }).click(),
    ]);
    const status = dialog.getByRole('status');
    await p.waitForFunction(() => /^Done: /.test(document.querySelector('.video-status')?.textContent ?? ''), undefined, { timeout: 10_000 });
    const text = (await status.textContent()) ?? '';
    const m = /^Done: (\d+) frames in ([\d.]+) s/.exec(text);
    if (!m) throw new Error(`unexpected status: ${text}`);
    const path = await download.path();
    const { statSync } = await import('node:fs');
    const frames = Number(m[1]);
    const seconds = Number(m[2]);
    rows.push({ format, label, frames, seconds, fps: frames / seconds, bytes: path ? statSync(path).size : 0 });
    await dialog.getByRole('button', { name: 'Close' }).click(); // done: Cancel became Close
  }
  const bad = errors.filter((e) => !/favicon/.test(e));
  if (bad.length) throw new Error(`page errors: ${bad.join('\n')}`);
} finally {
  await b.close();
  await served.close();
}

// The command, on the editor's start-up scene (the demo) at the same size.
interface CliRow { format: string; frames: number; steadyFps: number; seconds: number }
const cliRows: CliRow[] = [];
const work = mkdtempSync(join(tmpdir(), 'inbetween-bench-'));
try {
  const scene = join(work, 'demo.inbetween.json');
  writeFileSync(scene, JSON.stringify(toSceneJson(demoScene())));
  for (const [format] of FORMATS) {
    const started = performance.now();
    const r = spawnSync(process.execPath, ['bin/inbetween.mjs', 'render', scene, '-o', join(work, `out.${format}`), '--size', `${WIDTH}x${HEIGHT}`], { encoding: 'utf8' });
    const seconds = (performance.now() - started) / 1000;
    if (r.status !== 0) throw new Error(`inbetween render --format ${format} failed:\n${r.stderr}`);
    const last = [...r.stderr.matchAll(/render: (\d+)\/\d+ frames, ([\d.]+) frames\/s, done/g)].pop();
    if (!last) throw new Error(`no progress from inbetween render:\n${r.stderr}`);
    cliRows.push({ format, frames: Number(last[1]), steadyFps: Number(last[2]), seconds });
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}

console.log(`headless Chromium, WebGL2 on SwiftShader; demo scene at ${WIDTH}×${HEIGHT}, through File ▸ Export ▸ Video… and \`inbetween render\``);
console.log('format       | frames | seconds | frames/s |     MB | render frames/s | render run (s)');
for (const r of rows) {
  const c = cliRows.find((x) => x.format === r.format);
  console.log(`${r.label.padEnd(12)} | ${String(r.frames).padStart(6)} | ${r.seconds.toFixed(1).padStart(7)} | ${r.fps.toFixed(1).padStart(8)} | ${(r.bytes / 1e6).toFixed(2).padStart(6)} | ${(c?.steadyFps.toFixed(1) ?? '-').padStart(15)} | ${(c?.seconds.toFixed(1) ?? '-').padStart(14)}`);
}
const mp4 = rows.find((r) => r.format === 'mp4');
if (mp4) console.log(`target MP4 ≥ 25 frames/s: ${mp4.fps >= 25 ? 'met' : 'missed'}`);
const fps = (f: string) => Math.round((rows.find((r) => r.format === f)?.fps ?? 0) * 100) / 100;
const cliFps = (f: string) => cliRows.find((r) => r.format === f)?.steadyFps ?? 0;
console.log(JSON.stringify({
  mp4_fps: fps('mp4'), webm_fps: fps('webm'), avi_fps: fps('avi'),
  render_mp4_fps: cliFps('mp4'), render_webm_fps: cliFps('webm'), render_avi_fps: cliFps('avi'),
  frames: rows[0]?.frames ?? 0, width: WIDTH, height: HEIGHT,
}));
