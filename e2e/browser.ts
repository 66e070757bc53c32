// One headless Chromium (Debian's) with WebGL2 on SwiftShader, in a fresh profile.
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { CHROMIUM_ARGS } from '../src/cli/chromium.ts';

export interface Browser {
  readonly context: BrowserContext;
  readonly page: Page;
  close(): Promise<void>;
}

/** `args`: flags besides CHROMIUM_ARGS (e2e/file-chooser exposes the page's garbage collector). */
export async function launch(viewport = { width: 1280, height: 800 }, args: readonly string[] = []): Promise<Browser> {
  const dir = mkdtempSync(join(tmpdir(), 'inbetween-e2e-'));
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    headless: true,
    args: [...CHROMIUM_ARGS, ...args],
    viewport,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  return {
    context, page,
    close: async () => {
      await context.close();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

/**
 * A Chromium this process starts itself, in the profile `dir`, so that a test can kill it the
 * hard way (SIGKILL to its whole process group: no unload, no flush) and start it again on the
 * same profile. Playwright talks to it over the DevTools port it writes into the profile.
 */
export interface KillableBrowser {
  readonly context: BrowserContext;
  readonly page: Page;
  /** SIGKILL to the browser and all its processes; resolves once the browser process is gone. */
  kill(): Promise<void>;
}

export async function launchKillable(dir: string, size = { width: 1280, height: 800 }): Promise<KillableBrowser> {
  const portFile = join(dir, 'DevToolsActivePort');
  rmSync(portFile, { force: true }); // a killed browser leaves its old port behind
  const child = spawn(process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', [
    ...CHROMIUM_ARGS, '--headless', `--user-data-dir=${dir}`, '--remote-debugging-port=0',
    `--window-size=${size.width},${size.height}`, 'about:blank',
  ], { detached: true, stdio: 'ignore' });
  const exited = new Promise<void>((resolve) => child.once('exit', () => resolve()));
  let port = '';
  for (let t0 = Date.now(); !port; await new Promise((r) => setTimeout(r, 50))) {
    if (Date.now() - t0 > 60_000) throw new Error('Chromium did not open its DevTools port');
    if (existsSync(portFile)) port = readFileSync(portFile, 'utf8').split('\n')[0]?.trim() ?? '';
  }
  const browser = await chromium.connectOverCDP(`http://127.0.0.1:${port}`);
  const context = browser.contexts()[0] ?? (await browser.newContext());
  const page = context.pages()[0] ?? (await context.newPage());
  return {
    context, page,
    kill: async () => {
      if (child.pid !== undefined) process.kill(-child.pid, 'SIGKILL');
      await exited;
    },
  };
}
