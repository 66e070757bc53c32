// `inbetween concat PARTS… -o OUT.mp4|OUT.webm`: joins the parts of a split render without
// re-encoding, by remuxing the encoded packets with mediabunny (no ffmpeg needed). `render
// --frames`/`--part` keeps every frame at its time in the whole scene (frame i at i / fps), so the
// parts' own timestamps say which frames each holds: the parts are ordered by them (any order on
// the command line), and parts that overlap, leave a gap, or differ in codec, size or frame rate
// are refused, naming the part. The packets are copied with their timestamps unchanged, so the
// joined file has the single render's frame count, times and duration.
import { extname } from 'node:path';
import {
  ALL_FORMATS, BufferTarget, EncodedPacketSink, EncodedVideoPacketSource, FilePathSource, Input, Mp4OutputFormat, Output,
  WebMOutputFormat, type InputVideoTrack, type VideoCodec,
} from 'mediabunny';
import { writeFileAtomic } from './atomic-write.ts';
import { commandOptions, parseOptions } from './options.ts';
import type { ReadIo } from './read-scene.ts';
import { isSameFile, sameFileMessage } from './same-file.ts';

export const CONCAT_USAGE = 'usage: inbetween concat PARTS… -o OUT.mp4|OUT.webm';

interface Part {
  readonly path: string;
  readonly input: Input;
  readonly track: InputVideoTrack;
  readonly codec: VideoCodec;
  readonly codecString: string;
  readonly description: string;
  readonly width: number;
  readonly height: number;
  readonly fps: number;
  /** Frames first … end − 1 of the scene. */
  readonly first: number;
  readonly end: number;
}

class Refusal extends Error {}

const hex = (d: AllowSharedBufferSource | undefined): string => {
  if (d === undefined) return '';
  const bytes = d instanceof ArrayBuffer || d instanceof SharedArrayBuffer ? new Uint8Array(d) : new Uint8Array(d.buffer, d.byteOffset, d.byteLength);
  return Buffer.from(bytes).toString('hex');
};

async function openPart(path: string): Promise<Part> {
  const input = new Input({ source: new FilePathSource(path), formats: ALL_FORMATS });
  try {
    const track = await input.getPrimaryVideoTrack().catch(() => null);
    if (!track) throw new Refusal(`${path}: not an MP4 or WebM video with a video track (concat joins the MP4 and WebM parts of \`inbetween render\`)`);
    const codec = track.codec;
    const config = await track.getDecoderConfig();
    if (!codec || !config) throw new Refusal(`${path}: the video codec is not one concat can copy`);
    let start = Infinity;
    let end = -Infinity;
    let packets = 0;
    for await (const p of new EncodedPacketSink(track).packets(undefined, undefined, { metadataOnly: true })) {
      start = Math.min(start, p.timestamp);
      end = Math.max(end, p.timestamp + p.duration);
      packets++;
    }
    if (packets === 0) throw new Refusal(`${path}: the video has no frames`);
    const fps = Math.round((packets / (end - start)) * 1000) / 1000;
    return {
      path, input, track, codec, codecString: config.codec, description: hex(config.description),
      width: track.displayWidth, height: track.displayHeight, fps,
      first: Math.round(start * fps), end: Math.round(end * fps),
    };
  } catch (e) {
    input.dispose();
    if (e instanceof Refusal) throw e;
    throw new Refusal(`${path}: cannot read the video: ${e instanceof Error ? e.message : String(e)}`);
  }
}

const frames = (p: PartFrames): string => `frames ${p.first}-${p.end - 1}`;

/** Undefined when the parts join into one continuous video; otherwise why not, naming the part. */
export type PartFrames = Pick<Part, 'path' | 'codec' | 'codecString' | 'description' | 'width' | 'height' | 'fps' | 'first' | 'end'>;

export function checkParts(parts: readonly PartFrames[]): string | undefined {
  const [a] = parts;
  if (!a) return 'no parts given';
  for (const p of parts) {
    if (p.codec !== a.codec) return `${p.path}: its codec ${p.codec} (${p.codecString}) differs from ${a.path}'s ${a.codec} (${a.codecString})`;
    if (p.width !== a.width || p.height !== a.height) return `${p.path}: its size ${p.width}x${p.height} differs from ${a.path}'s ${a.width}x${a.height}`;
    if (Math.abs(p.fps - a.fps) > 1e-3 * a.fps) return `${p.path}: its frame rate ${p.fps} fps differs from ${a.path}'s ${a.fps} fps`;
    // The decoder set-up (profile and level, H.264's SPS/PPS) goes once into the joined file.
    if (p.codecString !== a.codecString || p.description !== a.description) return `${p.path}: its encoder settings (${p.codecString}) differ from those of ${a.path}; parts join only when rendered alike`;
  }
  for (let i = 1; i < parts.length; i++) {
    const prev = parts[i - 1]!;
    const p = parts[i]!;
    if (p.first < prev.end) return `${p.path}: its ${frames(p)} overlap ${prev.path}'s ${frames(prev)}`;
    if (p.first > prev.end) return `${p.path}: a gap before it: frames ${prev.end}-${p.first - 1} are in no part (${prev.path} ends at frame ${prev.end - 1}, ${p.path} starts at ${p.first})`;
  }
  return undefined;
}

async function join(parts: readonly Part[], container: 'mp4' | 'webm'): Promise<Uint8Array> {
  const target = new BufferTarget();
  const output = new Output({ format: container === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat(), target });
  const source = new EncodedVideoPacketSource(parts[0]!.codec);
  output.addVideoTrack(source, { frameRate: parts[0]!.fps });
  await output.start();
  let first = true;
  for (const part of parts) {
    const decoderConfig = first ? (await part.track.getDecoderConfig()) ?? undefined : undefined;
    for await (const packet of new EncodedPacketSink(part.track).packets()) {
      await source.add(packet, first ? { decoderConfig } : undefined);
      first = false;
    }
  }
  await output.finalize();
  if (!target.buffer) throw new Error('the muxer gave no output');
  return new Uint8Array(target.buffer);
}

interface ConcatOptions {
  readonly out: string;
  readonly container: 'mp4' | 'webm';
  /** The part files as given (any order). */
  readonly parts: readonly string[];
}

const OPTION_NAMES = { '-o': 'out', '--output': 'out' } as const;

export function parseConcatArgs(args: readonly string[]): ConcatOptions | string {
  const parsed = parseOptions(args, OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const out = parsed.values.out;
  if (out === undefined || out === '') return 'no output given (-o OUT.mp4 or -o OUT.webm)';
  const ext = extname(out).toLowerCase();
  const container = ext === '.mp4' ? 'mp4' : ext === '.webm' ? 'webm' : undefined;
  if (!container) return `-o: the file name must end in .mp4 or .webm (got ${JSON.stringify(out)})`;
  if (parsed.positionals.length === 0) return 'no parts given';
  return { out, container, parts: parsed.positionals };
}

export async function runConcat(args: readonly string[], io: ReadIo): Promise<number> {
  const options = commandOptions('concat', CONCAT_USAGE, args, io, parseConcatArgs);
  if (typeof options === 'number') return options;
  const { out, container } = options;
  const fail = (message: string) => {
    io.stderr(`inbetween concat: ${message}`);
    return 1;
  };
  const input = options.parts.find((p) => isSameFile(p, out));
  if (input !== undefined) {
    io.stderr(sameFileMessage('concat', input, out, 'nothing joined'));
    return 1;
  }
  const parts: Part[] = [];
  try {
    for (const path of options.parts) parts.push(await openPart(path));
    parts.sort((a, b) => a.first - b.first);
    const problem = checkParts(parts);
    if (problem !== undefined) return fail(`${problem}; nothing joined`);
    const bytes = await join(parts, container);
    try {
      writeFileAtomic(out, bytes);
    } catch (e) {
      return fail(`${out}: cannot write the file: ${e instanceof Error ? e.message : String(e)}`);
    }
    const last = parts[parts.length - 1]!;
    io.stderr(`inbetween concat: wrote ${out}: frames ${parts[0]!.first}-${last.end - 1} (${last.end - parts[0]!.first}) from ${parts.length} part${parts.length === 1 ? '' : 's'}, ${bytes.byteLength} bytes`);
    return 0;
  } catch (e) {
    if (e instanceof Refusal) return fail(`${e.message}; nothing joined`);
    throw e;
  } finally {
    for (const p of parts) p.input.dispose();
  }
}
