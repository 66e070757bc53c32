// `npm run bench [-- --json]`: the motion engine against three.js, side by side in one run (SPEC §5).
// Machines are noisy: read the ratios. Timings take the best of several rounds.

import * as THREE from 'three';
import { SceneMotion, POSE_STRIDE, keyArrivalSec } from '../src/core/motion/index.ts';
import { ensureAllPieces, writePiece } from '../src/core/motion/pieces.ts';
import { SEG_LENGTH, SEG_STRIDE } from '../src/core/motion/prepared-motion.ts';
import { PIECE_STRIDE } from '../src/core/timing/inverse-table.ts';
import { segmentLengths } from '../src/core/model/pin-check.ts';
import { solvePins } from '../src/core/timing/pins.ts';
import type { Keyframe, SceneObject } from '../src/core/model/types.ts';
import { refPose, refTimeline, type RefObject } from '../test-support/reference-motion.ts';
import { randomObject, randomObjects, rng } from './scenes.ts';

const OBJECTS = 10_000;
const KEYS = 8;
const json = process.argv.includes('--json');
const log = (line: string) => { if (!json) console.log(line); else console.error(line); };

function bestOf(rounds: number, run: () => number): number {
  let best = Infinity;
  for (let r = 0; r < rounds; r++) best = Math.min(best, run());
  return best;
}

/** A frame-loop runner: each call measures `frames` frames and returns ns per object. */
type Runner = (frames: number) => number;

/** What engineRunner does between frames, the page's idle time: the next arc-length pieces are derived (pieces.ts). */
type Idle = 'derive-ahead' | 'none';
/** ns per object and frame spent deriving pieces ahead between the frames of all runs so far (idle time, not timed as frames). */
const aheadSpent = { ns: 0, objectFrames: 0 };

function engineRunner(objects: SceneObject[], startSec = 0, idle: Idle = 'derive-ahead'): Runner {
  const motion = new SceneMotion(objects);
  // The frame loop once every segment has been entered (its table built: first_entry_ns_per_segment
  // reports that cost), so the figure is the steady per-frame cost, as before pieces were lazy.
  enterEverySegment(motion);
  const out = new Float32Array(objects.length * POSE_STRIDE);
  let t = startSec;
  return (frames) => {
    let ns = 0n;
    for (let f = 0; f < frames; f++) {
      if (idle === 'derive-ahead') {
        const idleStart = process.hrtime.bigint();
        motion.deriveAhead(Infinity);
        aheadSpent.ns += Number(process.hrtime.bigint() - idleStart);
        aheadSpent.objectFrames += objects.length;
      }
      const start = process.hrtime.bigint();
      motion.evaluate((t += 1 / 60), out);
      ns += process.hrtime.bigint() - start;
    }
    return Number(ns) / frames / objects.length;
  };
}

/** The same keys as AnimationMixer tracks: position (InterpolateSmooth) and quaternion, at the engine's key times. */
function threeMixerRunner(objects: SceneObject[], motion: SceneMotion): Runner {
  const root = new THREE.Object3D();
  const mixer = new THREE.AnimationMixer(root);
  objects.forEach((object, i) => {
    const node = new THREE.Object3D();
    node.name = object.id;
    root.add(node);
    const m = motion.motion(i);
    const times = object.keyframes.map((_, k) => keyArrivalSec(m, k));
    const positions = object.keyframes.flatMap((k) => [...k.position]);
    const quats = object.keyframes.flatMap((k) => {
      const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(...k.rotation.map(THREE.MathUtils.degToRad) as [number, number, number], 'XYZ'));
      return [q.x, q.y, q.z, q.w];
    });
    const clip = new THREE.AnimationClip(object.id, -1, [
      new THREE.VectorKeyframeTrack(`${object.id}.position`, times, positions, THREE.InterpolateSmooth),
      new THREE.QuaternionKeyframeTrack(`${object.id}.quaternion`, times, quats),
    ]);
    mixer.clipAction(clip).play();
  });
  return (frames) => {
    const start = process.hrtime.bigint();
    for (let f = 0; f < frames; f++) mixer.update(1 / 60);
    return Number(process.hrtime.bigint() - start) / frames / objects.length;
  };
}

/**
 * Engine and mixer in alternating rounds, best of each: both see the same machine load, so their
 * ratio holds even when the absolute figures are noisy.
 */
function frameLoopNs(engine: Runner, mixer: Runner): { engine: number; mixer: number } {
  engine(100);
  mixer(50);
  let bestEngine = Infinity, bestMixer = Infinity;
  for (let round = 0; round < 8; round++) {
    bestEngine = Math.min(bestEngine, engine(60));
    bestMixer = Math.min(bestMixer, mixer(20));
  }
  return { engine: bestEngine, mixer: bestMixer };
}

function threeGetPointAtNsPerCall(object: SceneObject): number {
  const curve = new THREE.CatmullRomCurve3(object.keyframes.map((k) => new THREE.Vector3(...k.position)), false, 'catmullrom', 0.5);
  const target = new THREE.Vector3();
  const calls = 200_000;
  curve.getPointAt(0.5, target);
  return bestOf(5, () => {
    const start = process.hrtime.bigint();
    for (let i = 0; i < calls; i++) curve.getPointAt((i * 0.618033988749895) % 1, target);
    return Number(process.hrtime.bigint() - start) / calls;
  });
}

/** Engine position error against the independent reference, as a fraction of the path length. */
function engineArcLengthError(keys: number, samples: number): number {
  const object = randomObject(0, keys, rng(keys * 7 + 3));
  const motion = new SceneMotion([object]);
  const ref: RefObject = { path: 'catmull-rom', rotation: 'euler', keys: object.keyframes.map(toRefKey) };
  const tl = refTimeline(ref);
  const out = new Float64Array(POSE_STRIDE);
  let worst = 0;
  for (let k = 0; k <= samples; k++) {
    const t = (tl.duration * (k + 0.37 * (k % 3))) / samples;
    motion.evaluate(t, out);
    const p = refPose(ref, t, tl).position;
    worst = Math.max(worst, Math.hypot(out[0]! - p[0], out[1]! - p[1], out[2]! - p[2]) / tl.pathLength);
  }
  return worst;
}

const toRefKey = (k: Keyframe) => ({
  position: [...k.position] as [number, number, number], rotation: [...k.rotation] as [number, number, number],
  speed: k.speed, tangent: k.tangent, hold: k.hold,
});

/** getPointAt's distance-along-path error, against a dense polyline (2^20 chords) of the same curve. */
function threeArcLengthError(keys: number, samples: number): number {
  const object = randomObject(0, keys, rng(keys * 7 + 3));
  const curve = new THREE.CatmullRomCurve3(object.keyframes.map((k) => new THREE.Vector3(...k.position)), false, 'catmullrom', 0.5);
  const N = 1 << 20;
  const cumulative = new Float64Array(N + 1);
  const a = new THREE.Vector3(), b = new THREE.Vector3();
  curve.getPoint(0, a);
  for (let i = 1; i <= N; i++) {
    curve.getPoint(i / N, b);
    cumulative[i] = cumulative[i - 1]! + a.distanceTo(b);
    a.copy(b);
  }
  const total = cumulative[N]!;
  let worst = 0;
  for (let k = 0; k <= samples; k++) {
    const sigma = k / samples;
    const t = curve.getUtoTmapping(sigma, 0);
    const x = t * N, i = Math.min(N - 1, Math.floor(x));
    const sTrue = cumulative[i]! + (x - i) * (cumulative[i + 1]! - cumulative[i]!);
    worst = Math.max(worst, Math.abs(sTrue - sigma * total) / total);
  }
  return worst;
}

/**
 * Move one key of one object, then bring the playback data and that object's pose up to date
 * (`dirty`), or evaluate the whole frame (`fullFrame`). Returns a runner giving ms per edit.
 */
function editRunner(count: number, fullFrame: boolean): () => number {
  const objects = randomObjects(count, KEYS, 11);
  const motion = new SceneMotion(objects);
  const out = new Float32Array(count * POSE_STRIDE);
  motion.evaluate(1, out);
  const edits = 50;
  return () => {
    const start = process.hrtime.bigint();
    for (let e = 0; e < edits; e++) {
      const target = objects[0]!;
      const keyframes = target.keyframes.map((k, i) => (i === 3 ? { ...k, position: [k.position[0] + 0.01, k.position[1], k.position[2]] as const } : k));
      objects[0] = { ...target, keyframes };
      motion.sync(objects);
      if (fullFrame) motion.evaluate(1, out);
      else motion.evaluateObject(0, 1, out);
    }
    return Number(process.hrtime.bigint() - start) / 1e6 / edits;
  };
}

/** Several runners in alternating rounds, best of each (same load for all). */
function interleavedBest(runners: Array<() => number>, rounds: number): number[] {
  const best = runners.map(() => Infinity);
  for (let r = 0; r < rounds; r++) runners.forEach((run, k) => { best[k] = Math.min(best[k]!, run()); });
  return best;
}

/** Segments of the objects' paths (keys − 1 each): what preparing and three's getLengths both cover. */
function segmentTotal(objects: readonly SceneObject[]): number {
  return objects.reduce((n, o) => n + Math.max(0, o.keyframes.length - 1), 0);
}

/** Every segment of every object entered once: the arc-length pieces that preparing defers (pieces.ts). */
function enterEverySegment(motion: SceneMotion): void {
  for (let i = 0; i < motion.count; i++) ensureAllPieces(motion.motion(i));
}

/**
 * Preparing the motion against three's crude arc-length table on the same paths, in alternating
 * rounds, best of each: ns per segment. three's table is CatmullRomCurve3.getLengths (what
 * getPointAt builds before its first answer) at 200 divisions per segment: getLengths(200) for
 * each segment, as the issue measured it (34–42 µs per segment on the 2-core machine).
 * `prepare` is the cost to a scene that plays (new SceneMotion); `firstEntry` is what that leaves
 * for later: the arc-length pieces of every segment, built when the playhead first enters it.
 */
function prepareVersusGetLengths(objects: readonly SceneObject[], rounds: number): { prepare: number; firstEntry: number; getLengths: number } {
  const segments = segmentTotal(objects);
  const curves = objects.map((o) => {
    const curve = new THREE.CatmullRomCurve3(o.keyframes.map((k) => new THREE.Vector3(...k.position)), false, 'catmullrom', 0.5);
    curve.arcLengthDivisions = 200 * (o.keyframes.length - 1);
    return curve;
  });
  let prepare = Infinity, firstEntry = Infinity, getLengths = Infinity;
  for (let r = 0; r < rounds; r++) {
    let start = process.hrtime.bigint();
    const motion = new SceneMotion(objects);
    prepare = Math.min(prepare, Number(process.hrtime.bigint() - start) / segments);
    start = process.hrtime.bigint();
    enterEverySegment(motion);
    firstEntry = Math.min(firstEntry, Number(process.hrtime.bigint() - start) / segments);
    start = process.hrtime.bigint();
    // updateArcLengths builds the table afresh (it is cached on the curve) at arcLengthDivisions.
    for (const curve of curves) curve.updateArcLengths();
    getLengths = Math.min(getLengths, Number(process.hrtime.bigint() - start) / segments);
  }
  return { prepare, firstEntry, getLengths };
}

/**
 * Heap (JS heap and array buffers) of a SceneMotion of `objects`, right after preparing, after
 * every segment has been entered once (a played-through scene, every arc-length table built), and
 * while playing: 10 s of frames with the next pieces derived between them (pieces.ts, PiecesAhead).
 */
function heapMb(objects: SceneObject[]): { prepared: number; played: number; playing: number } {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (gc === undefined) throw new Error('run with node --expose-gc (npm run bench does)');
  const used = () => { gc(); gc(); const m = process.memoryUsage(); return m.heapUsed + m.arrayBuffers; };
  const before = used();
  const motion = new SceneMotion(objects);
  const prepared = used();
  enterEverySegment(motion);
  const played = used();
  const out = new Float32Array(objects.length * POSE_STRIDE);
  for (let f = 0; f < 600; f++) {
    motion.deriveAhead(Infinity);
    motion.evaluate(f / 60, out);
  }
  const playing = used() - out.byteLength;
  if (motion.count !== objects.length) throw new Error('unreachable');
  const mb = (bytes: number) => (bytes - before) / (1 << 20);
  return { prepared: mb(prepared), played: mb(played), playing: mb(playing) };
}

/**
 * What deriving a built segment's pieces again costs (pieces.ts: a segment keeps its shape, not its
 * pieces): every piece of every segment of `objects`, in order, as playing it forward does with no
 * idle time to derive them ahead. ns per segment and per piece, best of `rounds`.
 */
function rederiveNs(objects: readonly SceneObject[], rounds: number): { perSegment: number; perPiece: number } {
  const motion = new SceneMotion(objects);
  enterEverySegment(motion);
  const io = new Float64Array(2 + PIECE_STRIDE);
  let segments = 0, pieces = 0;
  const run = () => {
    segments = 0;
    pieces = 0;
    const start = process.hrtime.bigint();
    for (let k = 0; k < motion.count; k++) {
      const m = motion.motion(k);
      for (let i = 0; i < m.keyCount - 1; i++) {
        const length = m.seg[i * SEG_STRIDE + SEG_LENGTH]!;
        segments++;
        // From the first piece, each window's end is where the next one starts.
        io[0] = 0;
        for (;;) {
          writePiece(m, i, io, 0, 2, 1);
          pieces++;
          if (!(io[1]! < length) || !(io[1]! > io[0])) break;
          io[0] = io[1]!;
        }
      }
    }
    return Number(process.hrtime.bigint() - start);
  };
  const best = bestOf(rounds, run);
  return { perSegment: best / segments, perPiece: best / pieces };
}

/**
 * Version 2 timing (issue 13): the frame loop with every segment `smooth` next to `linear` (same
 * keys, alternating rounds), whether a smooth frame allocates, and the pin solver at 10,000 objects:
 * alone (lengths given), and prepare with pins against prepare without.
 */
function timingFigures(linear: SceneObject[]): Record<string, number> {
  const smooth = linear.map((o) => ({ ...o, interpolation: { ...o.interpolation, ease: 'smooth' as const } }));
  const runLinear = engineRunner(linear), runSmooth = engineRunner(smooth);
  runLinear(100);
  runSmooth(100);
  const [linearNs, smoothNs] = interleavedBest([() => runLinear(60), () => runSmooth(60)], 8);
  // The frame loop alone (no timer, whose bigints allocate): any growth is evaluate's.
  const smoothMotion = new SceneMotion(smooth);
  enterEverySegment(smoothMotion); // a first entry allocates its segment's pieces; a frame must not
  const out = new Float32Array(smooth.length * POSE_STRIDE);
  for (let f = 0; f < 100; f++) smoothMotion.evaluate(f / 60, out);
  const gc = (globalThis as { gc?: () => void }).gc!;
  gc();
  const before = process.memoryUsage().heapUsed;
  for (let f = 100; f < 400; f++) smoothMotion.evaluate(f / 60, out);
  const growth = process.memoryUsage().heapUsed - before;
  // Pins at keys 3 and 7, 10 % later than the typed speeds would arrive: every object is solved.
  const plain = new SceneMotion(linear);
  const pinned = linear.map((o, i) => {
    const m = plain.motion(i);
    return { ...o, keyframes: o.keyframes.map((k, j) => (j === 3 || j === 7 ? { ...k, time: keyArrivalSec(m, j) * 1.1 } : k)) };
  });
  const lengths = pinned.map(segmentLengths);
  const speeds = new Float64Array(KEYS), solved = new Uint8Array(KEYS);
  const [solverMs] = interleavedBest([() => {
    const start = performance.now();
    for (let i = 0; i < pinned.length; i++) {
      if (solvePins(pinned[i]!.keyframes, lengths[i]!, speeds, solved) !== undefined) throw new Error(`pin of object ${i} not met`);
    }
    return performance.now() - start;
  }], 5);
  const [preparePlainMs, preparePinnedMs] = interleavedBest([
    () => { const start = performance.now(); new SceneMotion(linear); return performance.now() - start; },
    () => { const start = performance.now(); new SceneMotion(pinned); return performance.now() - start; },
  ], 3);
  return {
    engine_linear_ns_per_object: linearNs!,
    engine_smooth_ns_per_object: smoothNs!,
    smooth_over_linear: smoothNs! / linearNs!,
    smooth_300_frames_heap_growth_bytes: growth,
    pin_solver_ms_10000_objects: solverMs!,
    prepare_unpinned_ms_10000_objects: preparePlainMs!,
    prepare_pinned_ms_10000_objects: preparePinnedMs!,
  };
}

const objects = randomObjects(OBJECTS, KEYS, 1);
const t0 = performance.now();
const motion = new SceneMotion(objects);
const prepareMs = performance.now() - t0;
log(`prepared ${OBJECTS} objects × ${KEYS} keys in ${prepareMs.toFixed(0)} ms`);
const results: Record<string, number> = {};
// engine_ns_per_object keeps its meaning, a frame's whole cost: the runner derives no pieces ahead
// in idle time, so every piece a frame enters is derived in that frame (what the mixer is compared with).
const loop = frameLoopNs(engineRunner(objects, 0, 'none'), threeMixerRunner(objects, motion));
results.engine_ns_per_object = loop.engine;
results.three_mixer_ns_per_object = loop.mixer;
results.mixer_over_engine = results.three_mixer_ns_per_object / results.engine_ns_per_object;
// The same frames with idle time between them (the next arc-length pieces derived: pieces.ts) and
// with none at all (a video export, or a scene too big for idle time), in alternating rounds:
// without it every frame derives the pieces it enters itself.
{
  const withIdle = engineRunner(objects), noIdle = engineRunner(objects, 0, 'none');
  withIdle(60);
  noIdle(60);
  const [withNs, noNs] = interleavedBest([() => withIdle(60), () => noIdle(60)], 8);
  results.engine_no_idle_ns_per_object = noNs!;
  results.engine_with_idle_ns_per_object = withNs!;
  results.engine_no_idle_over_idle = noNs! / withNs!;
  // The idle time those frames with it had, per object and frame. Read here, after they ran: read
  // before (where it was), no runner had derived ahead yet, and the key was 0 / 0, NaN.
  results.engine_ahead_idle_ns_per_object = aheadSpent.ns / aheadSpent.objectFrames;
}
// The same objects after their last key, every one in its final hold: a hold already standing in
// the output is not written again (core/motion/evaluate.ts), so this is the loop's own cost.
const [travelNs, heldNs] = interleavedBest([engineRunner(objects), engineRunner(objects, 1e6)].map((run) => { run(60); return () => run(60); }), 8);
results.engine_held_ns_per_object = heldNs!;
results.engine_held_over_travel = heldNs! / travelNs!;
results.three_getpointat_ns_per_call = threeGetPointAtNsPerCall(objects[0]!);
const e16 = engineArcLengthError(16, 400), e256 = engineArcLengthError(256, 300);
results.arclength_error_max = Math.max(e16, e256);
results.arclength_error_16_keys = e16;
results.arclength_error_256_keys = e256;
const t16 = threeArcLengthError(16, 2000), t256 = threeArcLengthError(256, 2000);
results.three_arclength_error_max = Math.max(t16, t256);
results.three_arclength_error_16_keys = t16;
results.three_arclength_error_256_keys = t256;
const [edit10, edit10k, full10, full10k] = interleavedBest(
  [editRunner(10, false), editRunner(OBJECTS, false), editRunner(10, true), editRunner(OBJECTS, true)], 8);
results.edit_ms_10_objects = edit10!;
results.edit_ms_10000_objects = edit10k!;
results.edit_full_frame_ms_10_objects = full10!;
results.edit_full_frame_ms_10000_objects = full10k!;
// Version 2 (issue 12): the same objects in `path` mode (bank 0.5, so the bank term is paid) and in
// `look-at` mode (each at the next object), against `keys` mode and the mixer of this run.
const pathObjects = objects.map((o): SceneObject => ({ ...o, orientation: { mode: 'path', bank: 0.5 } }));
// The default bank is 0: follow path without banking, whose cost is the frame alone.
const pathUnbankedObjects = objects.map((o): SceneObject => ({ ...o, orientation: { mode: 'path', bank: 0 } }));
const lookObjects = objects.map((o, i): SceneObject => ({ ...o, orientation: { mode: 'look-at', target: objects[(i + 1) % objects.length]!.id, bank: 0 } }));
const orientRunners = [engineRunner(objects), engineRunner(pathObjects), engineRunner(lookObjects), engineRunner(pathUnbankedObjects)];
orientRunners.forEach((run) => run(60));
const [keysNs, pathNs, lookNs, pathUnbankedNs] = interleavedBest(orientRunners.map((run) => () => run(60)), 8);
results.orient_keys_ns_per_object = keysNs!;
results.orient_path_ns_per_object = pathNs!;
results.orient_look_at_ns_per_object = lookNs!;
results.orient_path_over_keys = pathNs! / keysNs!;
results.orient_look_at_over_keys = lookNs! / keysNs!;
results.orient_path_bank0_ns_per_object = pathUnbankedNs!;
results.orient_path_bank0_over_keys = pathUnbankedNs! / keysNs!;
const heap10k = heapMb(objects);
results.heap_mb_10000_objects = heap10k.prepared;
results.heap_mb_10000_objects_played = heap10k.played;
results.heap_mb_10000_objects_playing = heap10k.playing;
const rederive = rederiveNs(objects.slice(0, 1000), 3);
results.rederive_ns_per_segment = rederive.perSegment;
results.rederive_ns_per_piece = rederive.perPiece;
Object.assign(results, timingFigures(objects));
results.prepare_ms_10000_objects = prepareMs;
const prep = prepareVersusGetLengths(objects.slice(0, 1000), 5);
results.prepare_ns_per_segment = prep.prepare;
results.first_entry_ns_per_segment = prep.firstEntry;
results.three_getlengths_ns_per_segment = prep.getLengths;
results.prepare_over_three_getlengths = prep.prepare / prep.getLengths;
results.prepare_and_first_entry_over_three_getlengths = (prep.prepare + prep.firstEntry) / prep.getLengths;
// 100,000 objects of the same kind, prepared for the heap figure only (a minute on a slow machine).
const heap100k = heapMb(randomObjects(100_000, KEYS, 2));
results.heap_mb_100000_objects = heap100k.prepared;
results.heap_mb_100000_objects_played = heap100k.played;
results.heap_mb_100000_objects_playing = heap100k.playing;
for (const [k, v] of Object.entries(results)) log(`${k.padEnd(36)} ${v < 1e-3 ? v.toExponential(2) : v.toFixed(3)}`);
console.log(JSON.stringify(results));
// A figure that is not a number is a broken measurement (JSON writes NaN as null): say so, by name.
const broken = Object.entries(results).filter(([, v]) => !Number.isFinite(v)).map(([k]) => k);
if (broken.length > 0) {
  console.error(`not measured (not a finite number): ${broken.join(', ')}`);
  process.exitCode = 1;
}
