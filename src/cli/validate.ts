// `inbetween validate FILE…` (SPEC §3): exit 0 and a one-line summary per valid file; otherwise
// exit 1 and every error on stderr in the §1 form. Messages only, never a stack trace.
import { readFileSync } from 'node:fs';
import { parseScene } from '../core/model/validate.ts';

export interface ValidateIo {
  readFile(path: string): string;
  stdout(line: string): void;
  stderr(line: string): void;
}

export const nodeIo: ValidateIo = {
  readFile: (path) => readFileSync(path, 'utf8'),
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
  let text: string;
  try {
    text = io.readFile(file);
  } catch (e) {
    io.stderr(`${file}: cannot read the file: ${readProblem(e)}`);
    return 1;
  }
  let result: ReturnType<typeof parseScene>;
  try {
    result = parseScene(text);
  } catch (e) {
    // parseScene does not throw for bad input; this is a bug, but still no stack trace for users.
    io.stderr(`${file}: internal error while validating: ${e instanceof Error ? e.message : String(e)}`);
    return 1;
  }
  if (!result.ok) {
    for (const error of result.errors) io.stderr(String(error));
    io.stderr(`${file}: invalid (${count(result.errors.length, 'error')})`);
    return 1;
  }
  for (const warning of result.warnings) io.stderr(`warning: ${String(warning)}`);
  const { scene } = result;
  const keys = scene.objects.reduce((n, o) => n + o.keyframes.length, 0);
  io.stdout(`${file}: valid (${count(scene.objects.length, 'object')}, ${count(keys, 'keyframe')}, fps ${scene.fps})`);
  return 0;
}

function readProblem(e: unknown): string {
  const code = (e as { code?: unknown } | null)?.code;
  switch (code) {
    case 'ENOENT': return 'no such file';
    case 'EISDIR': return 'it is a directory';
    case 'EACCES':
    case 'EPERM': return 'permission denied';
    case 'ERR_STRING_TOO_LONG':
    case 'ERR_FS_FILE_TOO_LARGE': return 'the file is too large';
    default: return e instanceof Error ? e.message : String(e);
  }
}
