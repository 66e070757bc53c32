// `inbetween bake FILE [--fps N] [--format csv|json]` (SPEC §3): samples every object at
// t = f / fps for f = 0 … ceil(duration · fps), in file order, poses from the engine in double
// precision.
import { POSE_STRIDE, SceneMotion, frameCount } from '../core/motion/index.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { readSceneFile } from './read-scene.ts';
import type { ValidateIo } from './validate.ts';
import { linearToHex } from '../core/model/colors.ts';
import { LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE } from '../core/motion/index.ts';

export interface BakeIo extends ValidateIo {
  /** Raw output, written in chunks (a bake can be large). */
  write(chunk: string): void;
}

export const BAKE_USAGE = 'usage: inbetween bake FILE [--fps N] [--format csv|json]';
const CSV_HEADER = 'frame,time,object,x,y,z,qx,qy,qz,qw';
const CHUNK_CHARS = 1 << 20;

interface BakeOptions { file: string; fps: number | undefined; format: 'csv' | 'json' }

function parseArgs(args: readonly string[]): BakeOptions | string {
  let file: string | undefined;
  let fps: number | undefined;
  let format: 'csv' | 'json' = 'csv';
  for (let i = 0; i < args.length; i++) {
    const arg = args[i]!;
    const [name, inline] = arg.startsWith('--') && arg.includes('=') ? [arg.slice(0, arg.indexOf('=')), arg.slice(arg.indexOf('=') + 1)] : [arg, undefined];
    const value = (): string | undefined => inline ?? args[++i];
    if (name === '--fps') {
      const text = value();
      const n = Number(text);
      if (text === undefined || text.trim() === '' || !Number.isFinite(n) || n < 1 || n > 240) {
        return `--fps: must be a number from 1 to 240 (got ${text === undefined ? 'nothing' : JSON.stringify(text)})`;
      }
      fps = n;
    } else if (name === '--format') {
      const text = value();
      if (text !== 'csv' && text !== 'json') return `--format: must be csv or json (got ${text === undefined ? 'nothing' : JSON.stringify(text)})`;
      format = text;
    } else if (name.startsWith('-')) {
      return `unknown option ${name}`;
    } else if (file === undefined) {
      file = arg;
    } else {
      return `one file at a time (got ${JSON.stringify(file)} and ${JSON.stringify(arg)})`;
    }
  }
  return file === undefined ? 'no file given' : { file, fps, format };
}

/** Shortest text that reads back as the same double; −0 as 0. */
const num = (v: number): string => (v === 0 ? '0' : String(v));

export function runBake(args: readonly string[], io: BakeIo): number {
  if (args.includes('--help') || args.includes('-h')) {
    io.stdout(BAKE_USAGE);
    return 0;
  }
  const options = parseArgs(args);
  if (typeof options === 'string') {
    io.stderr(`inbetween bake: ${options}`);
    io.stderr(BAKE_USAGE);
    return 1;
  }
  const scene = readSceneFile(options.file, io, 'nothing baked');
  if (scene === undefined) return 1;
  bake(scene, options.fps ?? scene.fps, options.format, io);
  return 0;
}

function bake(scene: SceneDocument, fps: number, format: 'csv' | 'json', io: BakeIo): void {
  const motion = new SceneMotion(scene.objects);
  const ids = scene.objects.map((o) => o.id);
  const pose = new Float64Array(ids.length * POSE_STRIDE);
  // Version 2: `scale` and `color` per pose of the objects whose keys set them (SPEC §7); the CSV stays as it is.
  const looks = format === 'json' && motion.hasLooks ? new Float64Array(ids.length * LOOK_STRIDE) : undefined;
  const frames = frameCount(motion.durationSec, fps);
  let buffer = format === 'csv'
    ? `${CSV_HEADER}\n`
    : `{"fps":${num(fps)},"duration":${num(motion.durationSec)},"frameCount":${frames},"objects":${JSON.stringify(ids)},"frames":[`;
  for (let f = 0; f < frames; f++) {
    const t = f / fps;
    motion.evaluate(t, pose);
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
        return `{"object":${JSON.stringify(id)},"position":[${p.slice(0, 3).join(',')}],"quaternion":[${p.slice(3).join(',')}]${looks ? lookFields(motion.lookKinds(i), looks, i * LOOK_STRIDE) : ''}}`;
      });
      buffer += `${f === 0 ? '' : ','}{"frame":${f},"time":${num(t)},"poses":[${poses.join(',')}]}`;
    }
    if (buffer.length > CHUNK_CHARS) {
      io.write(buffer);
      buffer = '';
    }
  }
  if (format === 'json') buffer += ']}\n';
  io.write(buffer);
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
