// `inbetween render FILE -o OUT [--camera NAME] [--size WxH] [--fps N] [--frames A-B | --part I/N]
// [--format mp4|webm|avi|png] [--browser PATH] [--quiet]`: the editor's video export without the
// editor. The scene is read and validated here (read-scene.ts); the frames are drawn by the
// project's own export page (export.html, src/export-page) in headless Chromium, which uses the
// editor's viewport and src/io/video, served from a loopback port that lives as long as the
// command. Outputs are written atomically: a video under a temporary name renamed at the end, each
// PNG frame likewise, so Ctrl+C or SIGTERM leaves no half-written file under a final name.
import { accessSync, constants, mkdirSync, statSync } from 'node:fs';
import { extname, join } from 'node:path';
import type { SceneObject } from '../core/model/types.ts';
import { toSceneJson } from '../core/model/write.ts';
import { SceneMotion, frameCount } from '../core/motion/index.ts';
import type { RenderFormat, RenderJob } from '../export-page/job.ts';
import { AtomicFile, writeFileAtomic } from './atomic-write.ts';
import { browserProblem, DEFAULT_CHROMIUM, startChromium, type Chromium } from './chromium.ts';
import { ensureExportPage } from './export-page-build.ts';
import { parseFrames, parsePart, pngName, type Frames } from './frame-range.ts';
import { commandOptions, parseFps, parseOptions } from './options.ts';
import { servePage, type PageServer } from './page-server.ts';
import { createProgress } from './progress.ts';
import { readSceneFile, type ReadIo } from './read-scene.ts';
import { isSameFile, sameFileMessage } from './same-file.ts';

export const RENDER_USAGE = 'usage: inbetween render FILE -o OUT [--camera NAME] [--size WxH] [--fps N] [--frames A-B | --part I/N] [--format mp4|webm|avi|png] [--browser PATH] [--quiet]';

const FORMATS: readonly RenderFormat[] = ['mp4', 'webm', 'avi', 'png'];
const MAX_SIZE = 7680;

const OPTION_NAMES = {
  '-o': 'out', '--output': 'out', '--camera': 'camera', '--size': 'size', '--fps': 'fps', '--frames': 'frames',
  '--part': 'part', '--format': 'format', '--browser': 'browser',
} as const;

type Name = (typeof OPTION_NAMES)[keyof typeof OPTION_NAMES];

interface RenderOptions {
  readonly file: string;
  readonly out: string;
  readonly format: RenderFormat;
  readonly width: number;
  readonly height: number;
  readonly fps: number | undefined;
  readonly camera: string | undefined;
  readonly frames: string | undefined;
  readonly part: string | undefined;
  readonly browser: string | undefined;
  readonly quiet: boolean;
}

const got = (text: string | undefined): string => (text === undefined ? 'nothing' : JSON.stringify(text));

/** `--size WxH`: even whole numbers (H.264 and VP9 need even sizes; PNG keeps the same frames). */
export function parseSize(text: string | undefined): { width: number; height: number } | string {
  const m = text === undefined ? null : /^([1-9]\d*)x([1-9]\d*)$/.exec(text);
  const width = m ? Number(m[1]) : NaN;
  const height = m ? Number(m[2]) : NaN;
  const ok = (n: number) => n >= 2 && n <= MAX_SIZE && n % 2 === 0;
  return ok(width) && ok(height) ? { width, height } : `--size: must be WIDTHxHEIGHT in even whole pixels from 2 to ${MAX_SIZE}, like 1280x720 (got ${got(text)})`;
}

const isFormat = (text: string | undefined): text is RenderFormat => FORMATS.some((f) => f === text);

/** The format, or why it cannot be told. */
function formatOf(out: string, given: string | undefined, hasFormat: boolean): { readonly format: RenderFormat } | string {
  if (hasFormat) {
    return isFormat(given) ? { format: given } : `--format: must be one of ${FORMATS.join(', ')} (got ${got(given)})`;
  }
  const ext = extname(out).slice(1).toLowerCase();
  if (isFormat(ext) && ext !== 'png') return { format: ext };
  if (out.endsWith('/') || isFolder(out)) return { format: 'png' };
  return `-o: cannot tell the format from ${JSON.stringify(out)}; end it in .mp4, .webm or .avi, or give --format (png writes into a folder)`;
}

function isFolder(path: string): boolean {
  try {
    return statSync(path).isDirectory();
  } catch {
    return false;
  }
}

export function parseRenderArgs(args: readonly string[]): RenderOptions | string {
  const quiet = args.includes('--quiet');
  const parsed = parseOptions(args.filter((a) => a !== '--quiet'), OPTION_NAMES);
  if (typeof parsed === 'string') return parsed;
  const { values, positionals } = parsed;
  for (const [spelling, name] of Object.entries(OPTION_NAMES) as [string, Name][]) {
    if (name in values && (values[name] === undefined || values[name] === '') && args.includes(spelling)) return `${spelling}: needs a value`;
  }
  if (positionals.length > 1) return `one scene file at a time (got ${JSON.stringify(positionals[0])} and ${JSON.stringify(positionals[1])})`;
  const file = positionals[0];
  if (file === undefined) return 'no scene file given';
  const out = values.out;
  if (out === undefined) return 'no output given (-o OUT.mp4, or -o FOLDER/ with --format png)';
  const chosen = formatOf(out, values.format, 'format' in values);
  if (typeof chosen === 'string') return chosen;
  const size = 'size' in values ? parseSize(values.size) : { width: 1280, height: 720 };
  if (typeof size === 'string') return size;
  let fps: number | undefined;
  if ('fps' in values) {
    const n = parseFps(values.fps);
    if (typeof n === 'string') return n;
    fps = n;
  }
  if ('frames' in values && 'part' in values) return '--frames and --part both choose the frames: give one of them';
  return {
    file, out, format: chosen.format, ...size, fps, quiet,
    camera: values.camera, frames: values.frames, part: values.part, browser: values.browser,
  };
}

/** The output side: the video's temporary file, or the PNG folder. */
interface Sink {
  video(bytes: Buffer): void;
  frame(index: number, bytes: Buffer): void;
  readonly framesWritten: number;
  /** Renames the video into place (PNG frames are in place as they arrive). */
  commit(): void;
  abort(): void;
}

function openSink(options: RenderOptions, total: number): Sink {
  if (options.format === 'png') {
    mkdirSync(options.out, { recursive: true });
    accessSync(options.out, constants.W_OK);
    let written = 0;
    return {
      video: () => { throw new Error('a PNG render takes frames'); },
      frame: (i, bytes) => {
        writeFileAtomic(join(options.out, pngName(i, total)), bytes);
        written++;
      },
      get framesWritten() { return written; },
      commit: () => undefined,
      abort: () => undefined,
    };
  }
  // Found now, not after the render: a rename over a folder would fail at the very end.
  if (isFolder(options.out)) throw Object.assign(new Error('a folder'), { code: 'EISDIR' });
  const file = new AtomicFile(options.out);
  let got = false;
  return {
    video: (bytes) => {
      file.write(bytes);
      got = true;
    },
    frame: () => { throw new Error('a video render takes one file'); },
    get framesWritten() { return 0; },
    commit: () => {
      if (!got) throw new Error('the page sent no video');
      file.commit();
    },
    abort: () => file.abort(),
  };
}

function problem(e: unknown): string {
  const code = (e as { code?: unknown } | null)?.code;
  if (code === 'EACCES' || code === 'EPERM' || code === 'EROFS') return 'permission denied';
  if (code === 'ENOENT') return 'no such folder';
  if (code === 'ENOTDIR' || code === 'EEXIST') return 'a file is in the way (PNG frames go into a folder)';
  if (code === 'EISDIR') return 'it is a folder (a video goes into a file; --format png writes frames into a folder)';
  return e instanceof Error ? e.message : String(e);
}

export interface RenderIo extends ReadIo {
  /** Progress on a terminal: raw text (a bar redrawn with \r); undefined when stderr is no TTY. */
  readonly ttyProgress?: (text: string) => void;
}

type Outcome = { kind: 'done' } | { kind: 'stopped'; signal: NodeJS.Signals };

export async function runRender(args: readonly string[], io: RenderIo): Promise<number> {
  const options = commandOptions('render', RENDER_USAGE, args, io, parseRenderArgs);
  if (typeof options === 'number') return options;
  if (isSameFile(options.file, options.out)) {
    io.stderr(sameFileMessage('render', options.file, options.out, 'nothing rendered'));
    return 1;
  }
  const scene = readSceneFile(options.file, io, 'nothing rendered');
  if (scene === undefined) return 1;
  const camera = options.camera === undefined ? undefined : findCamera(scene.objects, options.camera);
  if (typeof camera === 'object') {
    io.stderr(`inbetween render: --camera: ${camera.problem}; nothing rendered`);
    return 1;
  }
  const fps = options.fps ?? scene.fps;
  const total = frameCount(new SceneMotion(scene.objects).durationSec, fps);
  const range: Frames | string = options.frames !== undefined ? parseFrames(options.frames, total)
    : options.part !== undefined ? parsePart(options.part, total) : { first: 0, last: total - 1 };
  if (typeof range === 'string') {
    io.stderr(`inbetween render: ${range}`);
    return 1;
  }
  const browser = options.browser ?? DEFAULT_CHROMIUM;
  const noBrowser = browserProblem(browser, options.browser !== undefined);
  if (noBrowser !== undefined) {
    io.stderr(noBrowser);
    return 1;
  }
  let sink: Sink;
  try {
    sink = openSink(options, total);
  } catch (e) {
    io.stderr(`${options.out}: cannot write the output: ${problem(e)}; nothing rendered`);
    return 1;
  }

  const say = (line: string) => { if (!options.quiet) io.stderr(line); };
  const count = range.last - range.first + 1;
  const progress = createProgress({ line: say, raw: (t) => io.ttyProgress?.(t) }, io.ttyProgress !== undefined);
  let stop!: (signal: NodeJS.Signals) => void;
  const stopped = new Promise<Outcome>((resolve) => { stop = (signal) => resolve({ kind: 'stopped', signal }); });
  let halted = false;
  const onSignal = (signal: NodeJS.Signals) => { halted = true; stop(signal); };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);

  let server: PageServer | undefined;
  let chromium: Chromium | undefined;
  const pageErrors: string[] = [];
  // Idempotent: called once the command ends, and by the work itself when a signal came while it
  // was still starting the server or the browser (after the command's own cleanup ran).
  const cleanup = async () => {
    await chromium?.close();
    await server?.close();
  };
  const work = async (): Promise<Outcome> => {
    const dir = await ensureExportPage(say);
    if (halted) return stopped;
    server = await servePage(dir, {
      video: (bytes) => { if (!halted) sink.video(bytes); },
      frame: (i, bytes) => {
        if (halted) throw new Error('stopped');
        if (i < range.first || i > range.last) throw new Error(`frame ${i} is not in ${range.first}-${range.last}`);
        sink.frame(i, bytes);
      },
    });
    if (halted) return cleanup().then(() => stopped);
    chromium = await startChromium(browser);
    if (halted) return cleanup().then(() => stopped);
    const page = chromium.context.pages()[0] ?? (await chromium.context.newPage());
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.exposeFunction('inbetweenProgress', (done: number, all: number) => { if (!options.quiet) progress.update(done, all); });
    await page.goto(`${server.url}export.html`);
    await page.waitForFunction(() => window.inbetweenRender !== undefined);
    const job: RenderJob = {
      sceneJson: JSON.stringify(toSceneJson(scene)), format: options.format, width: options.width, height: options.height, fps, ...range,
      ...(camera !== undefined && { camera }),
    };
    await page.evaluate((j) => window.inbetweenRender!(j), job);
    if (halted) return stopped;
    if (options.format === 'png' && sink.framesWritten !== count) throw new Error(`the page sent ${sink.framesWritten} of ${count} frames`);
    sink.commit();
    return { kind: 'done' };
  };

  const started = performance.now();
  try {
    // After a signal the page is closed under the work, which then fails: that failure is moot.
    const running = work();
    running.catch(() => undefined);
    // A failure that comes from the stop itself (the browser went first) is still a stop.
    const outcome = await Promise.race([running, stopped]).catch((e: unknown) => {
      if (halted) return stopped;
      throw e;
    });
    progress.end();
    if (outcome.kind === 'stopped') {
      io.stderr(`inbetween render: stopped by ${outcome.signal}; ${options.format === 'png'
        ? `the ${sink.framesWritten} frames already in ${options.out} are complete, no partial frame was left`
        : `nothing written to ${options.out}`}`);
      return outcome.signal === 'SIGINT' ? 130 : 143;
    }
    const seconds = (performance.now() - started) / 1000;
    say(`inbetween render: wrote ${options.out}: frames ${range.first}-${range.last} (${count}) at ${options.width}x${options.height}, ${fps} fps, in ${seconds.toFixed(1)} s with the browser's start (${(count / seconds).toFixed(1)} frames/s overall)`);
    return 0;
  } catch (e) {
    progress.end();
    const message = e instanceof Error ? e.message.split('\n')[0] : String(e);
    io.stderr(`inbetween render: the render failed: ${message}${pageErrors.length ? ` (page: ${pageErrors.join('; ')})` : ''}; ${options.format === 'png'
      ? `the ${sink.framesWritten} frames written to ${options.out} are complete`
      : `nothing written to ${options.out}`}`);
    return 1;
  } finally {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
    sink.abort();
    await cleanup();
  }
}

/**
 * `--camera NAME`: the id of the scene's camera object named NAME (or, failing that, with the id
 * NAME); a problem that lists the scene's cameras when there is none or several.
 */
export function findCamera(objects: readonly SceneObject[], name: string): string | { problem: string } {
  const cameras = objects.filter((o) => o.type === 'camera');
  const named = cameras.filter((o) => o.name === name);
  if (named.length === 1) return named[0]!.id;
  const list = cameras.map((o) => `${JSON.stringify(o.name)} (id ${o.id})`).join(', ');
  if (named.length > 1) return { problem: `${named.length} cameras are named ${JSON.stringify(name)}: give one's id instead (${named.map((o) => o.id).join(', ')})` };
  const byId = cameras.find((o) => o.id === name);
  if (byId) return byId.id;
  return {
    problem: cameras.length === 0
      ? `the scene has no camera named ${JSON.stringify(name)} (it has no cameras; without --camera the editor's home view is used)`
      : `the scene has no camera named ${JSON.stringify(name)}; its cameras: ${list}`,
  };
}
