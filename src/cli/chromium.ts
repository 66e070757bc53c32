// Finding and starting the headless Chromium that `inbetween render` draws in: the system one
// (Debian's /usr/bin/chromium) unless --browser names another, with WebGL2 on SwiftShader so it
// needs no GPU, in a fresh profile that is removed afterwards.
import { accessSync, constants, mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { BrowserContext } from 'playwright-core';

export const DEFAULT_CHROMIUM = '/usr/bin/chromium';

/** The flags headless Chromium needs here (root, no GPU: WebGL2 on SwiftShader); the browser tests use them too. */
export const CHROMIUM_ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

/** Undefined when `path` is an executable file; otherwise the message that says how to get one. */
export function browserProblem(path: string, chosen: boolean): string | undefined {
  try {
    if (!statSync(path).isFile()) throw new Error('not a file');
    accessSync(path, constants.X_OK);
    return undefined;
  } catch {
    const what = chosen ? `--browser: no Chromium at ${JSON.stringify(path)} (not an executable file)` : `no Chromium found at ${path}`;
    return `inbetween render: ${what}. Install one (Debian/Ubuntu: \`sudo apt-get install chromium\`; Fedora: \`sudo dnf install chromium\`; macOS: \`brew install --cask chromium\`) or name its executable with --browser PATH`;
  }
}

export interface Chromium {
  readonly context: BrowserContext;
  close(): Promise<void>;
}

export async function startChromium(executablePath: string): Promise<Chromium> {
  const { chromium } = await import('playwright-core');
  const profile = mkdtempSync(join(tmpdir(), 'inbetween-render-'));
  let context: BrowserContext;
  try {
    // No signal handlers of playwright's own: the command stops the browser itself on Ctrl+C.
    context = await chromium.launchPersistentContext(profile, {
      executablePath, headless: true, args: CHROMIUM_ARGS, handleSIGINT: false, handleSIGTERM: false, handleSIGHUP: false,
    });
  } catch (e) {
    rmSync(profile, { recursive: true, force: true });
    throw e;
  }
  let closed: Promise<void> | undefined;
  return {
    context,
    close: () => (closed ??= context.close().catch(() => undefined).finally(() => rmSync(profile, { recursive: true, force: true }))),
  };
}
