// `inbetween export-gltf FILE -o OUT.glb|OUT.gltf [--fps N]`: the scene as glTF 2.0 with its
// animation sampled from the engine (src/io/gltf), written in Node without a browser. The output's
// extension picks the container: .glb binary, .gltf JSON with the buffer embedded.
import { writeFileSync } from 'node:fs';
import { extname } from 'node:path';
import { exportGltf, type GltfFormat } from '../io/gltf/index.ts';
import { readSceneFile } from './read-scene.ts';
import type { ValidateIo } from './validate.ts';

export const EXPORT_GLTF_USAGE = 'usage: inbetween export-gltf FILE -o OUT.glb|OUT.gltf [--fps N]';

export type WriteBytes = (path: string, bytes: Uint8Array) => void;

interface ExportOptions { file: string; out: string; format: GltfFormat; fps: number | undefined }

function parseArgs(args: readonly string[]): ExportOptions | string {
  let file: string | undefined;
  let out: string | undefined;
  let fps: number | undefined;
  for (let i = 0; i < args.length; i++) {
    const arg = args[i]!;
    const eq = arg.startsWith('--') ? arg.indexOf('=') : -1;
    const name = eq > 0 ? arg.slice(0, eq) : arg;
    const value = (): string | undefined => (eq > 0 ? arg.slice(eq + 1) : args[++i]);
    if (name === '-o' || name === '--output') {
      out = value();
      if (out === undefined || out === '') return `${name}: needs a file name`;
    } else if (name === '--fps') {
      const text = value();
      const n = Number(text);
      if (text === undefined || text.trim() === '' || !Number.isFinite(n) || n < 1 || n > 1000) {
        return `--fps: must be a number from 1 to 1000 (got ${text === undefined ? 'nothing' : JSON.stringify(text)})`;
      }
      fps = n;
    } else if (name.startsWith('-') && name !== '-') {
      return `unknown option ${name}`;
    } else if (file === undefined) {
      file = arg;
    } else {
      return `one file at a time (got ${JSON.stringify(file)} and ${JSON.stringify(arg)})`;
    }
  }
  if (file === undefined) return 'no scene file given';
  if (out === undefined) return 'no output given (-o OUT.glb or -o OUT.gltf)';
  const ext = extname(out).toLowerCase();
  if (ext !== '.glb' && ext !== '.gltf') return `-o: the file name must end in .glb or .gltf (got ${JSON.stringify(out)})`;
  return { file, out, format: ext === '.glb' ? 'glb' : 'gltf', fps };
}

const nodeWrite: WriteBytes = (path, bytes) => writeFileSync(path, bytes);

export function runExportGltf(args: readonly string[], io: ValidateIo, write: WriteBytes = nodeWrite): number {
  if (args.includes('--help') || args.includes('-h')) {
    io.stdout(EXPORT_GLTF_USAGE);
    return 0;
  }
  const options = parseArgs(args);
  if (typeof options === 'string') {
    io.stderr(`inbetween export-gltf: ${options}`);
    io.stderr(EXPORT_GLTF_USAGE);
    return 1;
  }
  const scene = readSceneFile(options.file, io, 'nothing exported');
  if (scene === undefined) return 1;
  const fps = options.fps ?? scene.fps;
  const result = exportGltf(scene, { format: options.format, fps });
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
