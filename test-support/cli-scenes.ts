// Scenes and helpers for the command-line tests: files written to a temporary folder, the real
// `bin/inbetween.mjs` run through a shell so that pipes and redirects behave as for a user.
import { spawnSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

export const ROOT = join(import.meta.dirname, '..');
export const BIN = join(ROOT, 'bin', 'inbetween.mjs');

/** A valid scene of `objects` cubes, each moving through `keys` keys (speed 1, optional hold). */
export function sceneJson(objects: number, keys = 3, hold = 0): string {
  return JSON.stringify({
    format: 'inbetween.scene',
    version: 1,
    fps: 25,
    objects: Array.from({ length: objects }, (_, i) => ({
      id: `cube-${i}`,
      type: 'cube',
      keyframes: Array.from({ length: keys }, (_, k) => ({ position: [k, i % 7, (i * k) % 5], rotation: [0, 30 * k, 0], speed: 1, hold })),
    })),
  });
}

export function writeScene(dir: string, name: string, text: string): string {
  const path = join(dir, name);
  writeFileSync(path, text);
  return path;
}

/** Single quotes for a POSIX shell. */
export const sh = (arg: string): string => `'${arg.replaceAll("'", "'\\''")}'`;

/**
 * `node bin/inbetween.mjs ARGS` followed by `tail` (a redirect or a pipe), through bash in `cwd`;
 * `before` runs first in the same shell (e.g. `ulimit -f 32`).
 */
export function shell(args: readonly string[], tail: string, cwd = ROOT, before = '') {
  const command = `${sh(process.execPath)} ${sh(BIN)} ${args.map(sh).join(' ')} ${tail}`;
  return spawnSync('bash', ['-c', `set -o pipefail; ${before} ${command}`], { cwd, encoding: 'utf8', timeout: 300_000 });
}
