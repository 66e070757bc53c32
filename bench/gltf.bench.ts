// `npm run bench:gltf [-- --json]`: the glTF export (.glb) of 10,000 and 100,000 objects, in
// process, from a scene already in memory. Kept out of `npm run bench`: the 100k case makes an
// 818 MB file, needs about 2.1 GB of memory and takes 10–60 s depending on the machine's load.
//
// Scenes: bench/scenes.ts fixedDurationObjects, two random keys on a straight path lasting exactly
// 10 s, at 25 fps: 251 samples per object at every scene size. Wall times swing with the machine's
// load; the CPU times (the process' user + system time) much less. The ratios read on a noisy
// machine: a linear export gives export_gltf_100000_over_10000 ≈ 10 (the quadratic one gave ≈ 100),
// and export_over_evaluate says how much writing the file adds to evaluating the same frames.
import type { SceneDocument } from '../src/core/model/types.ts';
import { POSE_STRIDE, SceneMotion, forEachFrame, frameCount } from '../src/core/motion/index.ts';
import { exportGltf } from '../src/io/gltf/index.ts';
import { fixedDurationObjects } from './scenes.ts';

const DURATION_SEC = 10;
const FPS = 25;
const json = process.argv.includes('--json');
const log = (line: string) => { if (!json) console.log(line); else console.error(line); };
const gc = (globalThis as { gc?: () => void }).gc;
if (gc === undefined) throw new Error('run with node --expose-gc (npm run bench:gltf does)');

function scene(count: number): SceneDocument {
  return { format: 'inbetween.scene', version: 1, fps: FPS, objects: fixedDurationObjects(count, DURATION_SEC, 1) };
}

/** Wall and CPU milliseconds for one export, and its size. */
function exportMs(doc: SceneDocument): { ms: number; cpuMs: number; bytes: number; samples: number } {
  gc!();
  const cpu = process.cpuUsage();
  const start = performance.now();
  const r = exportGltf(doc, { format: 'glb' });
  const ms = performance.now() - start;
  const used = process.cpuUsage(cpu);
  if (!r.ok) throw new Error(r.message);
  return { ms, cpuMs: (used.user + used.system) / 1000, bytes: r.bytes.byteLength, samples: r.frameCount };
}

/** Milliseconds to prepare the scene and evaluate every frame the export samples, writing nothing. */
function evaluateMs(doc: SceneDocument): number {
  gc!();
  const start = performance.now();
  const motion = new SceneMotion(doc.objects);
  const pose = new Float64Array(doc.objects.length * POSE_STRIDE);
  let sum = 0;
  forEachFrame(motion, FPS, frameCount(motion.durationSec, FPS), pose, () => { sum += pose[0]!; });
  const ms = performance.now() - start;
  if (!Number.isFinite(sum)) throw new Error('unreachable');
  return ms;
}

const results: Record<string, number> = {};
const small = scene(10_000);
exportMs(small); // warm-up
let best10k = Infinity;
let cpu10k = Infinity;
for (let round = 0; round < 3; round++) {
  const r = exportMs(small);
  best10k = Math.min(best10k, r.ms);
  cpu10k = Math.min(cpu10k, r.cpuMs);
}
const large = scene(100_000);
const big = exportMs(large);
const evaluate100k = evaluateMs(large);
log(`10,000 objects: ${best10k.toFixed(0)} ms; 100,000 objects × ${big.samples} samples: ${big.ms.toFixed(0)} ms, ${big.bytes.toLocaleString('en-US')} bytes`);

results.export_gltf_ms_10000_objects = best10k;
results.export_gltf_ms_100000_objects = big.ms;
results.export_gltf_cpu_ms_10000_objects = cpu10k;
results.export_gltf_cpu_ms_100000_objects = big.cpuMs;
results.export_gltf_100000_over_10000 = big.ms / best10k;
results.export_gltf_cpu_100000_over_10000 = big.cpuMs / cpu10k;
results.export_gltf_cpu_ns_per_object_sample = (big.cpuMs * 1e6) / (100_000 * big.samples);
results.export_over_evaluate_100000_objects = big.ms / evaluate100k;
results.export_gltf_mb_100000_objects = big.bytes / 2 ** 20;
results.peak_rss_mb = process.resourceUsage().maxRSS / 1024;
for (const [k, v] of Object.entries(results)) log(`${k.padEnd(40)} ${v.toFixed(3)}`);
console.log(JSON.stringify(results));
