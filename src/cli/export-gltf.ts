// `inbetween export-gltf FILE -o OUT.glb|OUT.gltf [--fps N]`: the scene as glTF 2.0 with its
// animation sampled from the engine (src/io/gltf), written in Node without a browser. The output's
// extension picks the container: .glb binary, .gltf JSON with the buffer embedded.
import { extname } from 'node:path';
import type { GltfFormat } from '../io/gltf/index.ts';
import { exportGltfWithModels } from '../io/gltf/models-gltf.ts';
import { writeFileAtomic } from './atomic-write.ts';
import { commandOptions, parseFps, parseOptions } from './options.ts';
import { readSceneFile } from './read-scene.ts';
import { isSameFile, sameFileMessage } from './same-file.ts';
import type { ValidateIo } from './validate.ts';

export const EXPORT_GLTF_USAGE = 'usage: inbetween export-gltf FILE -o OUT.glb|OUT.gltf [--fps N]';

export type WriteBytes = (path: string, bytes: Uint8Array) => void;

interface ExportOptions { file: string; out: string; format: GltfFormat; fps: number | undefined }

const OPTION_NAMES = { '-o': 'out', '--output': 'out', '--fps': 'fps' } as const;

function parseArgs(args: readonly string[]): ExportOptions | string {
  const parsed = parseOptions(args, OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const { values, positionals } = parsed;
  const out = values.out;
  if ('out' in values && (out === undefined || out === '')) return `${args.includes('--output') ? '--output' : '-o'}: needs a file name`;
  let fps: number | undefined;
  if ('fps' in values) {
    const n = parseFps(values.fps);
    if (typeof n === 'string') return n;
    fps = n;
  }
  if (positionals.length > 1) return `one file at a time (got ${JSON.stringify(positionals[0])} and ${JSON.stringify(positionals[1])})`;
  const file = positionals[0];
  if (file === undefined) return 'no scene file given';
  if (out === undefined) return 'no output given (-o OUT.glb or -o OUT.gltf)';
  const ext = extname(out).toLowerCase();
  if (ext !== '.glb' && ext !== '.gltf') return `-o: the file name must end in .glb or .gltf (got ${JSON.stringify(out)})`;
  return { file, out, format: ext === '.glb' ? 'glb' : 'gltf', fps };
}

/** Atomic: a failed export leaves the old file as it was (atomic-write.ts). */
const nodeWrite: WriteBytes = (path, bytes) => writeFileAtomic(path, bytes);

export async function runExportGltf(args: readonly string[], io: ValidateIo, write: WriteBytes = nodeWrite): Promise<number> {
  const options = commandOptions('export-gltf', EXPORT_GLTF_USAGE, args, io, parseArgs);
  if (typeof options === 'number') return options;
  if (isSameFile(options.file, options.out)) {
    io.stderr(sameFileMessage('export-gltf', options.file, options.out, 'nothing exported'));
    return 1;
  }
  const scene = readSceneFile(options.file, io, 'nothing exported');
  if (scene === undefined) return 1;
  const fps = options.fps ?? scene.fps;
  const result = await exportGltfWithModels(scene, { format: options.format, fps });
  if (!result.ok) { io.stderr(`${options.file}: ${result.message}; nothing exported`); return 1; }
  const { bytes, frameCount: frames } = result;
  try {
    write(options.out, bytes);
  } catch (e) {
    io.stderr(`${options.out}: cannot write the file: ${String((e as Error).message ?? e)}`);
    return 1;
  }
  const n = scene.objects.length;
  io.stdout(`${options.out}: ${n} object${n === 1 ? '' : 's'}, ${frames} samples at ${fps} fps, ${bytes.byteLength} bytes`);
  return 0;
}
