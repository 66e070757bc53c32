// The `inbetween` command: dispatches to the subcommands. User mistakes end with a message and
// exit 1, never with a stack trace.
import { writeSync } from 'node:fs';
import { BAKE_USAGE, runBake, type BakeIo } from './bake.ts';
import { EXPORT_GLTF_USAGE, runExportGltf } from './export-gltf.ts';
import { VALIDATE_USAGE, nodeIo, runValidate } from './validate.ts';

const USAGE = [
  'usage: inbetween <command> [options]',
  '',
  'commands:',
  `  ${VALIDATE_USAGE.replace('usage: inbetween ', '')}    check scene files, list every error`,
  `  ${BAKE_USAGE.replace('usage: inbetween ', '')}    sample every object per frame`,
  `  ${EXPORT_GLTF_USAGE.replace('usage: inbetween ', '')}    the scene and its animation as glTF 2.0`,
].join('\n');

/** Writes synchronously so large bakes keep their order and a closed pipe ends quietly. */
function writeOut(chunk: string): void {
  try {
    writeSync(1, chunk);
  } catch (e) {
    if ((e as { code?: string }).code === 'EPIPE') process.exit(0);
    if ((e as { code?: string }).code === 'EAGAIN') return writeOut(chunk);
    throw e;
  }
}

export const cliIo: BakeIo = { ...nodeIo, write: writeOut, stdout: (line) => writeOut(`${line}\n`) };

export function main(argv: readonly string[], io: BakeIo = cliIo): number {
  const [command, ...rest] = argv;
  try {
    switch (command) {
      case 'validate': return runValidate(rest, io);
      case 'bake': return runBake(rest, io);
      case 'export-gltf': return runExportGltf(rest, io);
      case undefined:
      case '--help':
      case '-h':
      case 'help':
        io.stdout(USAGE);
        return command === undefined ? 1 : 0;
      default:
        io.stderr(`inbetween: unknown command ${JSON.stringify(command)}`);
        io.stderr(USAGE);
        return 1;
    }
  } catch (e) {
    io.stderr(`inbetween: internal error: ${e instanceof Error ? e.message : String(e)}`);
    return 1;
  }
}
