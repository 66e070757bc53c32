// `inbetween validate FILE…` (SPEC §3): exit 0 and a one-line summary per valid file; otherwise
// exit 1 and every error on stderr in the §1 form. Messages only, never a stack trace.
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
export function runValidate(args: readonly string[], io: ValidateIo): number {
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
  for (const file of args) code = Math.max(code, validateOne(file, io));
  return code;
}

function validateOne(file: string, io: ValidateIo): number {
  const scene = readSceneFile(file, io);
  if (scene === undefined) return 1;
  const keys = scene.objects.reduce((n, o) => n + o.keyframes.length, 0);
  io.stdout(`${file}: valid (${count(scene.objects.length, 'object')}, ${count(keys, 'keyframe')}, fps ${scene.fps})`);
  return 0;
}
