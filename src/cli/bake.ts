// `inbetween bake FILE [--fps N] [--format csv|json] [-o OUT] [--max-frames N]` (SPEC §3): samples
// every object at t = f / fps for f = 0 … ceil(duration · fps), in file order, poses from the
// engine in double precision. To stdout with backpressure (output.ts), or atomically to OUT.
import * as nodeFs from 'node:fs';
import { LIMITS } from '../core/model/schema.ts';
import { FrameSampler, POSE_STRIDE, SceneMotion, frameCount } from '../core/motion/index.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { AtomicFile, type AtomicFs } from './atomic-write.ts';
import { commandOptions, parseCount, parseFps, parseOptions } from './options.ts';
import { readSceneFile } from './read-scene.ts';
import { isSameFile, sameFileMessage } from './same-file.ts';
import type { ValidateIo } from './validate.ts';
import { linearToHex } from '../core/model/colors.ts';
import { LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE } from '../core/motion/index.ts';

export interface BakeIo extends ValidateIo {
  /** Raw output, in chunks (a bake can be gigabytes); resolves when the caller may send the next. */
  write(chunk: string): Promise<void>;
}

export const BAKE_USAGE = 'usage: inbetween bake FILE [--fps N] [--format csv|json] [-o OUT] [--max-frames N]';
const CSV_HEADER = 'frame,time,object,x,y,z,qx,qy,qz,qw';
const CHUNK_CHARS = 1 << 20;

type Format = 'csv' | 'json';
interface BakeOptions { file: string; fps: number | undefined; format: Format; out: string | undefined; maxFrames: number }

const OPTION_NAMES = { '--fps': 'fps', '--format': 'format', '-o': 'out', '--output': 'out', '--max-frames': 'maxFrames' } as const;

function parseArgs(args: readonly string[]): BakeOptions | string {
  const parsed = parseOptions(args, OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const { values, positionals } = parsed;
  let fps: number | undefined;
  if ('fps' in values) {
    const n = parseFps(values.fps);
    if (typeof n === 'string') return n;
    fps = n;
  }
  let format: Format = 'csv';
  if ('format' in values) {
    const text = values.format;
    if (text !== 'csv' && text !== 'json') return `--format: must be csv or json (got ${text === undefined ? 'nothing' : JSON.stringify(text)})`;
    format = text;
  }
  let maxFrames: number = LIMITS.maxFrames;
  if ('maxFrames' in values) {
    const n = parseCount('--max-frames', values.maxFrames);
    if (typeof n === 'string') return n;
    maxFrames = n;
  }
  const out = values.out;
  if ('out' in values && (out === undefined || out === '')) return '-o: needs a file name';
  if (positionals.length > 1) return `one file at a time (got ${JSON.stringify(positionals[0])} and ${JSON.stringify(positionals[1])})`;
  const file = positionals[0];
  return file === undefined ? 'no file given' : { file, fps, format, out, maxFrames };
}

/** Shortest text that reads back as the same double; −0 as 0. */
const num = (v: number): string => (v === 0 ? '0' : String(v));

export async function runBake(args: readonly string[], io: BakeIo, fs: AtomicFs = nodeFs): Promise<number> {
  const options = commandOptions('bake', BAKE_USAGE, args, io, parseArgs);
  if (typeof options === 'number') return options;
  const { file, out, format, maxFrames } = options;
  if (out !== undefined && isSameFile(file, out)) {
    io.stderr(sameFileMessage('bake', file, out, 'nothing baked'));
    return 1;
  }
  const scene = readSceneFile(file, io, 'nothing baked');
  if (scene === undefined) return 1;
  const fps = options.fps ?? scene.fps;
  const motion = new SceneMotion(scene.objects);
  const frames = frameCount(motion.durationSec, fps);
  if (frames > maxFrames) {
    io.stderr(`inbetween bake: ${file} would write ${frames} frames (${num(motion.durationSec)} s at ${num(fps)} fps), `
      + `more than the cap of ${maxFrames} frames; nothing baked`);
    io.stderr(`give --max-frames ${frames} to bake them all, or a lower --fps`);
    return 1;
  }
  if (out === undefined) {
    await bake(scene, motion, fps, format, (chunk) => io.write(chunk));
    return 0;
  }
  let target: AtomicFile | undefined;
  try {
    const sink = new AtomicFile(out, fs);
    target = sink;
    await bake(scene, motion, fps, format, (chunk) => sink.write(chunk));
    sink.commit();
  } catch (e) {
    target?.abort();
    io.stderr(`${out}: cannot write the file: ${e instanceof Error ? e.message : String(e)}; nothing baked`);
    return 1;
  }
  // The summary would land in the data with `-o /dev/stdout`: only for a real file.
  if (!target.replacesFile) return 0;
  const n = scene.objects.length;
  io.stdout(`${out}: ${frames} frames of ${n} object${n === 1 ? '' : 's'} at ${num(fps)} fps (${format}), ${target.bytesWritten} bytes`);
  return 0;
}

async function bake(scene: SceneDocument, motion: SceneMotion, fps: number, format: Format, write: (chunk: string) => Promise<void> | void): Promise<void> {
  const ids = scene.objects.map((o) => o.id);
  const pose = new Float64Array(ids.length * POSE_STRIDE);
  // Version 2: `scale` and `color` per pose of the objects whose keys set them (SPEC §7); the CSV stays as it is.
  const looks = format === 'json' && motion.hasLooks ? new Float64Array(ids.length * LOOK_STRIDE) : undefined;
  const frames = frameCount(motion.durationSec, fps);
  let buffer = format === 'csv'
    ? `${CSV_HEADER}\n`
    : `{"fps":${num(fps)},"duration":${num(motion.durationSec)},"frameCount":${frames},"objects":${JSON.stringify(ids)},"frames":[`;
  // The frame rule and the evaluation every export shares (core/motion/frames.ts).
  const sampler = new FrameSampler(motion, fps, frames, pose);
  while (sampler.next()) {
    const f = sampler.frame, t = sampler.timeSec;
    if (format === 'csv') {
      for (let i = 0; i < ids.length; i++) {
        const o = i * POSE_STRIDE;
        buffer += `${f},${num(t)},${csvField(ids[i]!)}`;
        for (let k = 0; k < POSE_STRIDE; k++) buffer += `,${num(pose[o + k]!)}`;
        buffer += '\n';
      }
    } else {
      if (looks) motion.evaluateLooks(t, looks);
      const poses = ids.map((id, i) => {
        const o = i * POSE_STRIDE;
        const p = Array.from(pose.subarray(o, o + POSE_STRIDE), num);
        // Version 2: a camera's vertical field of view (degrees) at this time.
        const fov = motion.isCamera(i) ? `,"fov":${num(motion.fovAt(i, t))}` : '';
        return `{"object":${JSON.stringify(id)},"position":[${p.slice(0, 3).join(',')}],"quaternion":[${p.slice(3).join(',')}]${fov}${looks ? lookFields(motion.lookKinds(i), looks, i * LOOK_STRIDE) : ''}}`;
      });
      buffer += `${f === 0 ? '' : ','}{"frame":${f},"time":${num(t)},"poses":[${poses.join(',')}]}`;
    }
    if (buffer.length > CHUNK_CHARS) {
      await write(buffer);
      buffer = '';
    }
  }
  if (format === 'json') buffer += ']}\n';
  await write(buffer);
}

function lookFields(kinds: number, looks: Float64Array, o: number): string {
  let out = '';
  if (kinds & LOOK_SCALE) out += `,"scale":${num(looks[o]!)}`;
  if (kinds & LOOK_COLOR) out += `,"color":"${linearToHex(looks[o + 1]!, looks[o + 2]!, looks[o + 3]!)}"`;
  return out;
}

/** RFC 4180 quoting for ids that contain a comma, quote or line break. */
function csvField(text: string): string {
  return /[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}
