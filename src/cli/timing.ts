// `inbetween timing FILE [--format json|csv]` (SPEC §7): per object and key, in file order, when the
// key is reached (arrival), when it is left after its hold (departure), the speed used there and
// whether that speed was typed or solved for a pinned key (core/timing/pins.ts). The numbers are
// the engine's own (core/motion/query.ts), to stdout with backpressure like bake.
import { SceneMotion } from '../core/motion/index.ts';
import { keyArrivalSec, keyDepartureSec, keySpeed, keySpeedFrom } from '../core/motion/query.ts';
import type { BakeIo } from './bake.ts';
import { commandOptions, parseOptions } from './options.ts';
import { readSceneFile } from './read-scene.ts';

export const TIMING_USAGE = 'usage: inbetween timing FILE [--format json|csv]';
const CSV_HEADER = 'object,key,arrival,departure,speed,speedFrom';
const CHUNK_CHARS = 1 << 20;

type Format = 'csv' | 'json';
interface TimingOptions { file: string; format: Format }

const OPTION_NAMES = { '--format': 'format' } as const;

function parseArgs(args: readonly string[]): TimingOptions | string {
  const parsed = parseOptions(args, OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const { values, positionals } = parsed;
  let format: Format = 'csv';
  if ('format' in values) {
    const text = values.format;
    if (text !== 'csv' && text !== 'json') return `--format: must be json or csv (got ${text === undefined ? 'nothing' : JSON.stringify(text)})`;
    format = text;
  }
  if (positionals.length > 1) return `one file at a time (got ${JSON.stringify(positionals[0])} and ${JSON.stringify(positionals[1])})`;
  const file = positionals[0];
  return file === undefined ? 'no file given' : { file, format };
}

/** Shortest text that reads back as the same double; −0 as 0. */
const num = (v: number): string => (v === 0 ? '0' : String(v));

/** RFC 4180 quoting for ids that contain a comma, quote or line break. */
const csvField = (text: string): string => (/[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text);

export async function runTiming(args: readonly string[], io: BakeIo): Promise<number> {
  const options = commandOptions('timing', TIMING_USAGE, args, io, parseArgs);
  if (typeof options === 'number') return options;
  const scene = readSceneFile(options.file, io);
  if (scene === undefined) return 1;
  const motion = new SceneMotion(scene.objects);
  const json = options.format === 'json';
  let buffer = json ? '[' : `${CSV_HEADER}\n`;
  let first = true;
  for (let i = 0; i < scene.objects.length; i++) {
    const m = motion.motion(i);
    const id = scene.objects[i]!.id;
    for (let k = 0; k < m.keyCount; k++) {
      const arrival = num(keyArrivalSec(m, k)), departure = num(keyDepartureSec(m, k)), speed = num(keySpeed(m, k));
      const from = keySpeedFrom(m, k);
      buffer += json
        ? `${first ? '' : ','}\n{"object":${JSON.stringify(id)},"key":${k},"arrival":${arrival},"departure":${departure},"speed":${speed},"speedFrom":"${from}"}`
        : `${csvField(id)},${k},${arrival},${departure},${speed},${from}\n`;
      first = false;
      if (buffer.length > CHUNK_CHARS) {
        await io.write(buffer);
        buffer = '';
      }
    }
  }
  if (json) buffer += first ? ']\n' : '\n]\n';
  await io.write(buffer);
  return 0;
}
