// The built export page for `inbetween render`. It is built with Vite on first use into a cache
// folder named after a fingerprint of its inputs (every file under src/, export.html, the Vite
// config and the lock file: path, size, modification time), so an edited source gives a fresh
// build and an unchanged tree reuses the last one. Parallel renders (a render farm on one machine)
// may build at once: each builds into its own temporary folder and renames it into place; the
// first rename wins and the others drop theirs, so nobody ever serves a half-written build.
import { createHash, randomBytes } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));

/** INBETWEEN_RENDER_CACHE moves the cache (e.g. into a container image's writable layer). */
export const cacheRoot = (): string => process.env.INBETWEEN_RENDER_CACHE ?? join(ROOT, 'node_modules', '.cache', 'inbetween-render');

function fingerprint(): string {
  const hash = createHash('sha256');
  const add = (path: string): void => {
    const s = statSync(path);
    if (s.isDirectory()) {
      for (const name of readdirSync(path).sort()) add(join(path, name));
      return;
    }
    hash.update(`${path.slice(ROOT.length)}\0${s.size}\0${s.mtimeMs}\n`);
  };
  for (const input of ['src', 'export.html', 'vite.config.ts', 'package-lock.json']) {
    if (existsSync(join(ROOT, input))) add(join(ROOT, input));
  }
  return hash.digest('hex').slice(0, 16);
}

/** The folder holding export.html and its assets; builds it first when missing or stale. */
export async function ensureExportPage(say: (line: string) => void): Promise<string> {
  const dir = join(cacheRoot(), `page-${fingerprint()}`);
  if (existsSync(join(dir, 'export.html'))) return dir;
  let vite: typeof import('vite');
  try {
    vite = await import('vite');
  } catch {
    throw new Error('building the export page needs Vite (a development dependency): run `npm ci` in the Inbetween folder');
  }
  mkdirSync(cacheRoot(), { recursive: true });
  const temp = join(cacheRoot(), `.building-${process.pid}-${randomBytes(4).toString('hex')}`);
  const started = performance.now();
  say('inbetween render: building the export page (once per source change)…');
  try {
    await vite.build({
      root: ROOT, configFile: false, logLevel: 'warn', base: './',
      build: { target: 'es2022', outDir: temp, emptyOutDir: true, sourcemap: false, chunkSizeWarningLimit: 1500, rollupOptions: { input: join(ROOT, 'export.html') } },
    });
    try {
      renameSync(temp, dir);
    } catch (e) {
      // Another render finished the same build first: use theirs.
      if (!existsSync(join(dir, 'export.html'))) throw e;
    }
  } finally {
    rmSync(temp, { recursive: true, force: true });
  }
  say(`inbetween render: built the export page in ${((performance.now() - started) / 1000).toFixed(1)} s`);
  return dir;
}
