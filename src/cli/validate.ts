// `inbetween validate FILE… [--max-speed V] [--max-accel A] [--max-lateral-accel G]` (SPEC §3,
// issue 13 §4): exit 0 and a one-line summary per valid file; otherwise exit 1 and every error on
// stderr in the §1 form. With limits, a valid file whose motion passes one also exits 1, listing
// every violation (object, segment, time, value). Messages only, never a stack trace.
import { SceneMotion } from '../core/motion/index.ts';
import { limitViolations, type LimitKind, type LimitViolation, type MotionLimits } from '../core/motion/limits.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { commandOptions, parseOptions, parsePositive } from './options.ts';
import { readModel, type ModelInfo } from '../io/models/read-model.ts';
import { readBoundedFile, readSceneFile, type ReadIo } from './read-scene.ts';

export type ValidateIo = ReadIo;

/** Direct stream writes: main.ts replaces stdout and stderr with ones that wait for a slow reader. */
export const nodeIo: ValidateIo = {
  readFile: (path) => readBoundedFile(path),
  stdout: (line) => void process.stdout.write(`${line}\n`),
  stderr: (line) => void process.stderr.write(`${line}\n`),
};

export const VALIDATE_USAGE = 'usage: inbetween validate FILE... [--max-speed V] [--max-accel A] [--max-lateral-accel G]';

const count = (n: number, noun: string): string => `${n} ${noun}${n === 1 ? '' : 's'}`;

interface ValidateOptions { files: readonly string[]; limits: MotionLimits }

const OPTION_NAMES = { '--max-speed': 'maxSpeed', '--max-accel': 'maxAccel', '--max-lateral-accel': 'maxLateralAccel' } as const;
const OPTION_OF: Record<keyof MotionLimits, string> = { maxSpeed: '--max-speed', maxAccel: '--max-accel', maxLateralAccel: '--max-lateral-accel' };

function parseArgs(args: readonly string[]): ValidateOptions | string {
  if (args.includes('-')) return 'unknown option -';
  const parsed = parseOptions(args, OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const limits: { -readonly [K in keyof MotionLimits]: number } = {};
  for (const key of Object.keys(OPTION_OF) as (keyof MotionLimits)[]) {
    if (!(key in parsed.values)) continue;
    const n = parsePositive(OPTION_OF[key], parsed.values[key]);
    if (typeof n === 'string') return n;
    limits[key] = n;
  }
  if (parsed.positionals.length === 0) return 'no file given';
  return { files: parsed.positionals, limits };
}

/** Returns the exit code: 0 when every file is valid (and within the limits given), 1 otherwise. */
export async function runValidate(args: readonly string[], io: ValidateIo): Promise<number> {
  if (args.includes('--help') || args.includes('-h')) {
    io.stdout(VALIDATE_USAGE);
    io.stdout('Checks scene files (*.inbetween.json) and lists every error with its place in the file.');
    io.stdout('With limits (units/s, units/s²), lists every segment whose speed, tangential acceleration or lateral acceleration v²κ passes one, and exits 1.');
    return 0;
  }
  const options = commandOptions('validate', VALIDATE_USAGE, args, io, parseArgs);
  if (typeof options === 'number') return options;
  let code = 0;
  for (const file of options.files) code = Math.max(code, await validateOne(file, options.limits, io));
  return code;
}

async function validateOne(file: string, limits: MotionLimits, io: ValidateIo): Promise<number> {
  const scene = readSceneFile(file, io);
  if (scene === undefined) return 1;
  const models = await checkAssets(scene);
  if (!models.ok) {
    for (const e of models.errors) io.stderr(e);
    io.stderr(`${file}: invalid (${count(models.errors.length, 'error')})`);
    return 1;
  }
  const keys = scene.objects.reduce((n, o) => n + o.keyframes.length, 0);
  const assets = scene.assets?.length ?? 0;
  io.stdout(`${file}: valid (${count(scene.objects.length, 'object')}, ${count(keys, 'keyframe')}, fps ${scene.fps}${assets > 0 ? `, ${count(assets, 'model')}` : ''})`);
  for (const line of models.lines) io.stdout(line);
  if (Object.keys(limits).length === 0) return 0;
  const found = checkLimits(scene, limits, io);
  if (found === 0) {
    io.stdout(`${file}: within the limits`);
    return 0;
  }
  io.stderr(`${file}: ${count(found, 'violation')} of the limits`);
  return 1;
}

const UNITS: Record<LimitKind, string> = { 'speed': 'units/s', 'accel': 'units/s²', 'lateral-accel': 'units/s²' };
const WHAT: Record<LimitKind, string> = { 'speed': 'speed', 'accel': 'acceleration', 'lateral-accel': 'lateral acceleration' };
const OPTION: Record<LimitKind, string> = { 'speed': '--max-speed', 'accel': '--max-accel', 'lateral-accel': '--max-lateral-accel' };

/** Six significant digits, without trailing zeros. */
const short = (v: number): string => String(Number(v.toPrecision(6)));

/** `objects[0] (id "drone-3"), segment 2 (keys 2 to 3), at 4.120 s: speed 12.5 units/s is above --max-speed 10` */
export function violationLine(objectIndex: number, id: string, v: LimitViolation): string {
  return `objects[${objectIndex}] (id ${JSON.stringify(id)}), segment ${v.segment} (keys ${v.segment} to ${v.segment + 1}), at ${v.timeSec.toFixed(3)} s: `
    + `${WHAT[v.kind]} ${short(v.value)} ${UNITS[v.kind]} is above ${OPTION[v.kind]} ${short(v.limit)}`;
}

function checkLimits(scene: SceneDocument, limits: MotionLimits, io: ValidateIo): number {
  const motion = new SceneMotion(scene.objects);
  let found = 0;
  for (let i = 0; i < scene.objects.length; i++) {
    for (const v of limitViolations(motion.motion(i), limits)) {
      io.stderr(violationLine(i, scene.objects[i]!.id, v));
      found++;
    }
  }
  return found;
}

/**
 * Each asset read and checked as an import checks it (read-model.ts): what it holds, one line
 * each, or located errors. The file's reader has checked the hashes already.
 */
async function checkAssets(scene: SceneDocument): Promise<{ ok: true; lines: string[] } | { ok: false; errors: string[] }> {
  const lines: string[] = [];
  const errors: string[] = [];
  const assets = scene.assets ?? [];
  for (let i = 0; i < assets.length; i++) {
    const a = assets[i]!;
    const r = await readModel([{ name: a.name, bytes: a.bytes }]);
    if (!r.ok) {
      for (const e of r.errors) errors.push(`assets[${i}].bytes: ${e}`);
      continue;
    }
    const users = scene.objects.filter((o) => o.asset === a.id).length;
    lines.push(`  model ${JSON.stringify(a.id)} (${a.name}): ${describeModel(r.info)}; shown by ${count(users, 'object')}`);
  }
  return errors.length > 0 ? { ok: false, errors } : { ok: true, lines };
}

/** "12 triangles, 0.01 MB, 2 nodes, 1 mesh, 1 material, 1 texture (211 px), 1 animation (kept, not played)". */
export function describeModel(m: ModelInfo): string {
  const parts = [
    count(m.triangles, 'triangle'), `${(m.bytes / 2 ** 20).toFixed(2)} MB`, count(m.nodes, 'node'), m.meshes === 1 ? '1 mesh' : `${m.meshes} meshes`,
    count(m.materials, 'material'),
    m.textures > 0 ? `${count(m.textures, 'texture')} (largest ${m.largestTexture} px)` : '0 textures',
  ];
  if (m.animations > 0) parts.push(`${count(m.animations, 'animation')} (kept, not played)`);
  if (m.skins > 0) parts.push(count(m.skins, 'skin'));
  if (m.extensions.length > 0) parts.push(`extensions ${m.extensions.join(', ')}`);
  return parts.join(', ');
}
