// The `inbetween` command: dispatches to the subcommands. User mistakes end with a message and
// exit 1, never with a stack trace. Output goes through output.ts with backpressure; the exit
// code is returned only once every byte is out (bin/inbetween.mjs sets it, never process.exit).
import { BAKE_USAGE, runBake, type BakeIo } from './bake.ts';
import { EXPORT_GLTF_USAGE, runExportGltf } from './export-gltf.ts';
import { CONCAT_USAGE, runConcat } from './concat.ts';
import { OutputFailed, StreamOutput } from './output.ts';
import { RENDER_USAGE, runRender } from './render.ts';
import { TIMING_USAGE, runTiming } from './timing.ts';
import { VALIDATE_USAGE, nodeIo, runValidate } from './validate.ts';

const USAGE = [
  'usage: inbetween <command> [options]',
  '',
  'commands:',
  `  ${VALIDATE_USAGE.replace('usage: inbetween ', '')}    check scene files, list every error`,
  `  ${BAKE_USAGE.replace('usage: inbetween ', '')}    sample every object per frame`,
  `  ${EXPORT_GLTF_USAGE.replace('usage: inbetween ', '')}    the scene and its animation as glTF 2.0`,
  `  ${RENDER_USAGE.replace('usage: inbetween ', '')}    video or PNG frames in headless Chromium`,
  `  ${CONCAT_USAGE.replace('usage: inbetween ', '')}    join rendered parts without re-encoding`,
  `  ${TIMING_USAGE.replace('usage: inbetween ', '')}    arrival, departure and speed of every key`,
].join('\n');

export interface CliIo extends BakeIo {
  /** Waits until everything written is out; the stdout failure, if any. */
  finish(): Promise<OutputFailed | undefined>;
}

export function createCliIo(stdout: NodeJS.WritableStream = process.stdout, stderr: NodeJS.WritableStream = process.stderr): CliIo {
  const out = new StreamOutput(stdout);
  const err = new StreamOutput(stderr);
  return {
    readFile: (path) => nodeIo.readFile(path),
    stdout: (line) => out.line(line),
    stderr: (line) => err.line(line),
    write: (chunk) => out.write(chunk),
    finish: async () => {
      await err.finish();
      return out.finish();
    },
  };
}

export async function main(argv: readonly string[], io: CliIo = createCliIo()): Promise<number> {
  let code = await dispatch(argv, io);
  const failure = await io.finish();
  if (failure !== undefined && !failure.readerQuit) {
    io.stderr(`inbetween: cannot write the output: ${failure.message}`);
    await io.finish();
    code = 1;
  }
  return code;
}

async function dispatch(argv: readonly string[], io: BakeIo): Promise<number> {
  const [command, ...rest] = argv;
  try {
    switch (command) {
      case 'validate': return runValidate(rest, io);
      case 'bake': return await runBake(rest, io);
      case 'export-gltf': return runExportGltf(rest, io);
      case 'render': return await runRender(rest, { ...io, ttyProgress: process.stderr.isTTY ? (t) => void process.stderr.write(t) : undefined });
      case 'concat': return await runConcat(rest, io);
      case 'timing': return await runTiming(rest, io);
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
    // The reader quit (`| head`): what it took was all it wanted, so a quiet exit 0. Any other
    // output failure is reported by main once the output has settled.
    if (e instanceof OutputFailed) return e.readerQuit ? 0 : 1;
    io.stderr(`inbetween: internal error: ${e instanceof Error ? e.message : String(e)}`);
    return 1;
  }
}
