// What the browser tests share: opening the editor, reading the scene, looking at the pixels.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';

export interface SceneJson {
  objects: {
    id: string; name: string; type: string;
    interpolation: { path: string; rotation: string };
    keyframes: { position: number[]; rotation: number[]; speed: number; tangent: number; hold: number }[];
  }[];
}

export async function openEditor(page: Page, url: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(() => window.inbetween !== undefined);
  return errors;
}

/** A scene file for File ▸ Open…: a path on disk, or a name with its contents. */
export type SceneFile = string | { name: string; contents: string | Buffer };

/**
 * File ▸ Open… and the file chooser with `file`, past the question about unsaved changes when the
 * editor asks it. Resolves once the chooser has the file; the file may yet be refused.
 */
export async function pickSceneFile(page: Page, file: SceneFile): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('menuitem', { name: 'File', exact: true }).click();
  await page.getByRole('menuitem', { name: /^Open/ }).click();
  // The question comes up in the click itself, before any chooser (ui/dialogs.ts showConfirm), so
  // one look after the click says whether it was asked; nothing is left polling the page (the
  // tests of long tasks measure right after an open).
  const discard = page.getByRole('alertdialog', { name: 'Discard unsaved changes?' }).getByRole('button', { name: 'Discard changes' });
  if (await discard.isVisible()) await discard.click();
  await (await chooser).setFiles(typeof file === 'string' ? file : { name: file.name, mimeType: 'application/json', buffer: Buffer.from(file.contents) });
}

/** Opens `file` by File ▸ Open… (pickSceneFile); resolves once the editor has it open. */
export async function openSceneFile(page: Page, file: SceneFile): Promise<void> {
  // The file session marks the end of every open that succeeds (app/file-session.ts).
  const opened = () => page.evaluate(() => performance.getEntriesByName('inbetween:opened').length);
  const before = await opened();
  await pickSceneFile(page, file);
  await page.waitForFunction((n) => performance.getEntriesByName('inbetween:opened').length > n, before);
}

export const scene = (page: Page): Promise<SceneJson> => page.evaluate(() => window.inbetween.getScene() as unknown as SceneJson);
export const time = (page: Page): Promise<number> => page.evaluate(() => window.inbetween.getTime());
export const state = (page: Page): Promise<string> => page.evaluate(() => window.inbetween.getState());

export const button = (page: Page, name: string) => page.getByRole('button', { name, exact: true });
export const field = (page: Page, name: string) => page.getByRole('spinbutton', { name, exact: true });
export const options = (page: Page) => page.getByRole('listbox', { name: 'Objects' }).getByRole('option');

/** Types a value into a number field and presses Enter. */
export async function typeValue(page: Page, name: string, value: string): Promise<void> {
  const f = field(page, name);
  await f.fill(value);
  await f.press('Enter');
}

/** Waits for two animation frames, so what changed has been drawn. */
/** A main-thread task over 50 ms, as the page's PerformanceObserver saw it (ms from navigation). */
export interface LongTask { start: number; ms: number }

/** From the page's next load on, every long task is kept in `window.longTasks` (LongTask[]). */
export async function recordLongTasks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { longTasks: LongTask[] };
    w.longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.longTasks.push({ start: e.startTime, ms: e.duration });
    }).observe({ type: 'longtask' });
  });
}

/** A main-thread task over 50 ms in a Chromium trace, and how much of it V8's garbage collector took. */
export interface TracedTask { readonly ms: number; readonly gcMs: number }

interface TraceEvent { name: string; ph: string; ts: number; dur?: number; pid: number; tid: number; args?: { name?: string } }

/** A task the thread ran, as the trace names it ('toplevel' category). */
const isTask = (e: TraceEvent) => e.name === 'ThreadControllerImpl::RunTask' || e.name === 'RunTask';

/**
 * Traces the page's main thread (Chromium's own trace, over the DevTools protocol) until stop(),
 * which gives its tasks over 50 ms, each with the time of the garbage collections inside it
 * (MinorGC: scavenges of the young generation; MajorGC: mark-compact pauses). A long task's
 * length alone cannot tell the page's own work from the collector's.
 */
export async function traceLongTasks(page: Page): Promise<{ stop(): Promise<TracedTask[]> }> {
  const cdp = await page.context().newCDPSession(page);
  const events: TraceEvent[] = [];
  cdp.on('Tracing.dataCollected', (d) => { events.push(...(d.value as unknown as TraceEvent[])); });
  await cdp.send('Tracing.start', { categories: 'toplevel,devtools.timeline', transferMode: 'ReportEvents' });
  return {
    async stop() {
      const done = new Promise<void>((resolve) => cdp.once('Tracing.tracingComplete', () => resolve()));
      await cdp.send('Tracing.end');
      await done;
      await cdp.detach();
      // The page's main thread: of the renderers' main threads, the one that ran the most.
      const mains = events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
      const busy = (m: TraceEvent) => events.reduce((n, e) => n + (e.pid === m.pid && e.tid === m.tid && isTask(e) ? e.dur ?? 0 : 0), 0);
      const main = mains.sort((a, b) => busy(b) - busy(a))[0];
      if (main === undefined) return [];
      const on = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur !== undefined);
      const gc = on.filter((e) => e.name === 'MinorGC' || e.name === 'MajorGC');
      const long = on.filter((e) => isTask(e) && e.dur! > 50_000);
      // The outermost only: a task's event nests in another of the same task.
      const outer = long.filter((t) => !long.some((u) => u !== t && u.ts <= t.ts && u.ts + u.dur! >= t.ts + t.dur! && (u.dur! > t.dur! || u.ts < t.ts)));
      return outer.map((t) => ({
        ms: t.dur! / 1000,
        gcMs: gc.filter((g) => g.ts >= t.ts && g.ts + g.dur! <= t.ts + t.dur!).reduce((n, g) => n + g.dur!, 0) / 1000,
      }));
    },
  };
}

export async function frames(page: Page, n = 2): Promise<void> {
  await page.evaluate((count) => new Promise<void>((resolve) => {
    let left = count;
    const step = () => (--left <= 0 ? resolve() : requestAnimationFrame(step));
    requestAnimationFrame(step);
  }), n);
}

/** The 3D view shrunk to 96×60, as RGB triples row by row, after `settle` frames. */
export async function viewRgb(page: Page, settle = 2): Promise<number[]> {
  await frames(page, settle);
  return page.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas');
    if (!gl) throw new Error('no canvas');
    const w = 96, h = 60;
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const ctx = c.getContext('2d', { willReadFrequently: true });
    if (!ctx) throw new Error('no 2d context');
    ctx.drawImage(gl, 0, 0, w, h);
    const data = ctx.getImageData(0, 0, w, h).data;
    const rgb: number[] = [];
    for (let i = 0; i < data.length; i += 4) rgb.push(data[i]!, data[i + 1]!, data[i + 2]!);
    return rgb;
  });
}

/**
 * The 3D view's pixels, shrunk to 96×60 grey levels, and the share of pixels that differ from
 * the background (the first pixel's colour): enough to say "not blank" and "changed".
 */
export async function viewPixels(page: Page): Promise<{ grey: number[]; nonBackground: number }> {
  const rgb = await viewRgb(page);
  const grey: number[] = [];
  let differ = 0;
  const [br, bg, bb] = [rgb[0] ?? 0, rgb[1] ?? 0, rgb[2] ?? 0];
  for (let i = 0; i < rgb.length; i += 3) {
    const r = rgb[i]!, g = rgb[i + 1]!, b = rgb[i + 2]!;
    grey.push(Math.round(r * 0.3 + g * 0.59 + b * 0.11));
    if (Math.abs(r - br) + Math.abs(g - bg) + Math.abs(b - bb) > 30) differ++;
  }
  return { grey, nonBackground: differ / (rgb.length / 3) };
}

/** How many of the shrunk pixels changed by more than a few grey levels. */
export function changedPixels(a: { grey: number[] }, b: { grey: number[] }): number {
  let n = 0;
  for (let i = 0; i < a.grey.length; i++) if (Math.abs((a.grey[i] ?? 0) - (b.grey[i] ?? 0)) > 8) n++;
  return n;
}

export function expectNoErrors(errors: string[]): void {
  expect(errors.filter((e) => !/favicon/.test(e))).toEqual([]);
}
