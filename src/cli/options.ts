// The command line's option grammar, shared by every subcommand: `--name value`, `--name=value`,
// short names like `-o value`, positional arguments, and `--` before arguments that start with
// "-". Node's util.parseArgs reads the grammar; it runs with strict: false and tokens, so the
// messages stay ours ("unknown option --loop") and a value may start with "-" (`--fps -5` is
// then refused by --fps with its range, not taken for an option). Numbers are plain decimals only:
// Number() would also read "0x10" as 16, "1e1" as 10, " 25 " as 25 and "Infinity", which nobody
// means as a frame rate.
import { parseArgs } from 'node:util';
import { sceneSchema } from '../core/model/schema.ts';

export interface ParsedArgs<K extends string> {
  /** The value given for each option that appeared; undefined when its value was missing. */
  readonly values: Partial<Record<K, string | undefined>>;
  readonly positionals: readonly string[];
}

type ArgsConfig = NonNullable<Parameters<typeof parseArgs>[0]>['options'];

/**
 * `names` maps every accepted spelling to its option, e.g. `{ '-o': 'out', '--output': 'out' }`;
 * every option takes a value. Returns the message for an unknown option. A lone "-" is positional.
 */
export function parseOptions<K extends string>(args: readonly string[], names: Readonly<Record<string, K>>): ParsedArgs<K> | string {
  // parseArgs knows options by a long name with an optional one-letter short: each spelling
  // becomes one, named by the spelling itself, and a token is matched back by the spelling typed.
  const options: ArgsConfig = {};
  for (const spelling of Object.keys(names)) {
    options[spelling.startsWith('--') ? spelling.slice(2) : spelling] = spelling.startsWith('--') ? { type: 'string' } : { type: 'string', short: spelling.slice(1) };
  }
  const { tokens } = parseArgs({ args: [...args], options, strict: false, allowPositionals: true, tokens: true });
  const values: Partial<Record<K, string | undefined>> = {};
  const positionals: string[] = [];
  for (const token of tokens) {
    if (token.kind === 'positional') positionals.push(token.value);
    if (token.kind !== 'option') continue;
    // The argument must be the spelling itself or `--name=value`: "-ofile" and "-abc" are not ours.
    const arg = args[token.index]!;
    const whole = arg === token.rawName || (token.rawName.startsWith('--') && arg.startsWith(`${token.rawName}=`));
    const key = whole && Object.hasOwn(names, token.rawName) ? names[token.rawName] : undefined;
    if (key === undefined) return `unknown option ${arg.startsWith('--') && arg.indexOf('=') > 0 ? arg.slice(0, arg.indexOf('=')) : arg}`;
    values[key] = token.value;
  }
  return { values, positionals };
}

const got = (text: string | undefined): string => (text === undefined ? 'nothing' : JSON.stringify(text));

const DECIMAL = /^\d+(\.\d+)?$/;
const WHOLE = /^[1-9]\d*$/;

const FPS = sceneSchema.fields.fps;

/** `--fps`: the file's own range (SPEC §1), as a plain decimal like 25 or 29.97. */
export function parseFps(text: string | undefined): number | string {
  const n = text !== undefined && DECIMAL.test(text) ? Number(text) : NaN;
  return n >= FPS.min && n <= FPS.max ? n : `--fps: must be a number from ${FPS.min} to ${FPS.max} (got ${got(text)})`;
}

/** A positive whole number written in decimal digits, e.g. `--max-frames 5000000`. */
export function parseCount(option: string, text: string | undefined): number | string {
  const n = text !== undefined && WHOLE.test(text) ? Number(text) : NaN;
  return Number.isSafeInteger(n) ? n : `${option}: must be a whole number of at least 1, in decimal digits (got ${got(text)})`;
}

/** A number greater than 0 written as a plain decimal, e.g. `--max-speed 12.5`. */
export function parsePositive(option: string, text: string | undefined): number | string {
  const n = text !== undefined && DECIMAL.test(text) ? Number(text) : NaN;
  return n > 0 && Number.isFinite(n) ? n : `${option}: must be a number greater than 0, as a plain decimal like 12.5 (got ${got(text)})`;
}

/**
 * How every command starts: `--help` or `-h` (before any `--`) prints its usage (exit 0);
 * arguments that do not parse print `inbetween NAME: message` and the usage (exit 1). Otherwise
 * the parsed options.
 */
export function commandOptions<T extends object>(
  name: string, usage: string, args: readonly string[],
  io: { stdout(line: string): void; stderr(line: string): void },
  parse: (args: readonly string[]) => T | string,
): T | number {
  const end = args.indexOf('--');
  const flags = end < 0 ? args : args.slice(0, end);
  if (flags.includes('--help') || flags.includes('-h')) {
    io.stdout(usage);
    return 0;
  }
  const options = parse(args);
  if (typeof options === 'string') {
    io.stderr(`inbetween ${name}: ${options}`);
    io.stderr(usage);
    return 1;
  }
  return options;
}
