// `inbetween validate FILE…` (SPEC §3): exit 0 and a one-line summary per valid file; otherwise
// exit 1 and every error on stderr in the §1 form. Messages only, never a stack trace.
import type { SceneDocument } from '../core/model/types.ts';
import { readModel, type ModelInfo } from '../io/models/read-model.ts';
import { readBoundedFile, readSceneFile, type ReadIo } from './read-scene.ts';

export type ValidateIo = ReadIo;

/** Direct stream writes: main.ts replaces stdout and stderr with ones that wait for a slow reader. */
export const nodeIo: ValidateIo = {
  readFile: (path) => readBoundedFile(path),
  stdout: (line) => void process.stdout.write(`${line}\n`),
  stderr: (line) => void process.stderr.write(`${line}\n`),
};

export const VALIDATE_USAGE = 'usage: inbetween validate FILE...';

const count = (n: number, noun: string): string => `${n} ${noun}${n === 1 ? '' : 's'}`;

/** Returns the exit code: 0 when every file is valid, 1 otherwise. */
export async function runValidate(args: readonly string[], io: ValidateIo): Promise<number> {
  if (args.includes('--help') || args.includes('-h')) {
    io.stdout(VALIDATE_USAGE);
    io.stdout('Checks scene files (*.inbetween.json) and lists every error with its place in the file.');
    return 0;
  }
  const unknown = args.find((a) => a.startsWith('-'));
  if (unknown !== undefined) {
    io.stderr(`inbetween validate: unknown option ${unknown}`);
    io.stderr(VALIDATE_USAGE);
    return 1;
  }
  if (args.length === 0) {
    io.stderr('inbetween validate: no file given');
    io.stderr(VALIDATE_USAGE);
    return 1;
  }
  let code = 0;
  for (const file of args) code = Math.max(code, await validateOne(file, io));
  return code;
}

async function validateOne(file: string, io: ValidateIo): Promise<number> {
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
  return 0;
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
