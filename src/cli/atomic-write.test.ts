// Atomic output (issue 11, item 6): a failure at any step leaves the old file byte-identical and
// no temporary file behind; a normal write replaces the file.
import { spawn, spawnSync } from 'node:child_process';
import * as fs from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { sceneJson, shell, writeScene } from '../../test-support/cli-scenes.ts';
import { AtomicFile, writeFileAtomic, type AtomicFs } from './atomic-write.ts';
import { runBake } from './bake.ts';
import { runExportGltf } from './export-gltf.ts';
import { nodeIo } from './validate.ts';

const dir = fs.mkdtempSync(join(tmpdir(), 'inbetween-atomic-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));
const OLD = Buffer.from('the old, good file\n'.repeat(500));

let n = 0;
function oldFile(name = 'out'): string {
  const folder = join(dir, `case-${n++}`);
  fs.mkdirSync(folder);
  const path = join(folder, name);
  fs.writeFileSync(path, OLD);
  return path;
}

const folderOf = (path: string): string[] => fs.readdirSync(join(path, '..'));

const enospc = (): Error => Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' });

type WriteBuffer = (fd: number, buffer: Uint8Array, offset?: number | null, length?: number | null) => number;
/** A writeSync that writes at most `most(asked)` bytes of each call, as a real one may. */
const partialWrites = (most: (asked: number) => number): AtomicFs['writeSync'] =>
  ((fd, buffer, offset, length) => {
    const at = offset ?? 0;
    return fs.writeSync(fd, buffer, at, most(length ?? buffer.byteLength - at));
  }) as WriteBuffer as AtomicFs['writeSync'];

/** A disk that fills up after `room` bytes: the write that crosses it writes what fits, the next throws. */
function fullDiskAfter(room: number): AtomicFs {
  let left = room;
  return {
    ...fs,
    writeSync: partialWrites((asked) => {
      if (left === 0) throw enospc();
      const k = Math.min(asked, left);
      left -= k;
      return k;
    }),
  };
}

describe('writeFileAtomic', () => {
  it('replaces the file, keeps its permissions, and leaves nothing else in the folder', () => {
    const path = oldFile();
    fs.chmodSync(path, 0o640);
    writeFileAtomic(path, Buffer.from('new'));
    expect(fs.readFileSync(path, 'utf8')).toBe('new');
    expect(fs.statSync(path).mode & 0o777).toBe(0o640);
    expect(folderOf(path)).toEqual(['out']);
  });

  it('writes every byte when the file system takes a few at a time', () => {
    const path = oldFile();
    const bytes = Buffer.from('x'.repeat(10_000));
    const trickle: AtomicFs = { ...fs, writeSync: partialWrites((asked) => Math.min(asked, 7)) };
    writeFileAtomic(path, bytes, trickle);
    expect(fs.readFileSync(path).equals(bytes)).toBe(true);
  });

  it.each([
    ['the disk fills up mid-write', fullDiskAfter(4096)],
    ['fsync fails', { ...fs, fsyncSync: () => { throw Object.assign(new Error('EIO: i/o error, fsync'), { code: 'EIO' }); } }],
    ['rename fails', { ...fs, renameSync: () => { throw Object.assign(new Error('EXDEV: cross-device link'), { code: 'EXDEV' }); } }],
  ] as [string, AtomicFs][])('%s: the old file is untouched and the temporary file is gone', (_name, failing) => {
    const path = oldFile();
    expect(() => writeFileAtomic(path, Buffer.alloc(100_000, 1), failing)).toThrow();
    expect(fs.readFileSync(path).equals(OLD)).toBe(true);
    expect(folderOf(path)).toEqual(['out']);
  });

  it('replaces the file a symbolic link points to, and the link stays a link', () => {
    const path = oldFile('real.glb');
    const link = join(path, '..', 'link.glb');
    fs.symlinkSync(path, link);
    writeFileAtomic(link, Buffer.from('new'));
    expect(fs.lstatSync(link).isSymbolicLink()).toBe(true);
    expect(fs.readFileSync(path, 'utf8')).toBe('new');
  });

  it('writes a FIFO directly, without replacing it by a file', async () => {
    const folder = join(dir, `case-${n++}`);
    fs.mkdirSync(folder);
    const fifo = join(folder, 'out.fifo');
    expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
    const reader = spawn('sh', ['-c', `cat '${fifo}' > '${fifo}.got'`], { stdio: 'ignore' });
    const closed = new Promise((resolve) => reader.on('close', resolve));
    writeFileAtomic(fifo, Buffer.from('through the pipe'));
    await closed;
    expect(fs.statSync(fifo).isFIFO()).toBe(true);
    expect(fs.readFileSync(`${fifo}.got`, 'utf8')).toBe('through the pipe');
    expect(folderOf(fifo).sort()).toEqual(['out.fifo', 'out.fifo.got']);
  });

  it('AtomicFile.abort removes the temporary file', () => {
    const path = oldFile();
    const file = new AtomicFile(path);
    file.write('partial');
    expect(folderOf(path)).toHaveLength(2);
    file.abort();
    expect(folderOf(path)).toEqual(['out']);
    expect(fs.readFileSync(path).equals(OLD)).toBe(true);
  });
});

describe('export-gltf and bake -o write atomically', () => {
  const scene = writeScene(dir, 'big.inbetween.json', sceneJson(200));
  const quiet = { ...nodeIo, stdout: () => {}, stderr: () => {} };

  it('export-gltf on a full disk: exit 1, the old .glb untouched, no temporary file', async () => {
    const path = oldFile('scene.glb');
    const err: string[] = [];
    const code = await runExportGltf([scene, '-o', path], { ...quiet, stderr: (l) => err.push(l) }, (p, b) => writeFileAtomic(p, b, fullDiskAfter(4096)));
    expect(code).toBe(1);
    expect(err.join('\n')).toMatch(/cannot write the file: ENOSPC/);
    expect(fs.readFileSync(path).equals(OLD)).toBe(true);
    expect(folderOf(path)).toEqual(['scene.glb']);
  });

  it('bake -o on a full disk: exit 1, the old file untouched, no temporary file', async () => {
    const path = oldFile('poses.csv');
    const err: string[] = [];
    const code = await runBake([scene, '--fps', '50', '-o', path], { ...quiet, stderr: (l) => err.push(l), write: async () => {} }, fullDiskAfter(3 << 20));
    expect(code).toBe(1);
    expect(err).toEqual([`${path}: cannot write the file: ENOSPC: no space left on device, write; nothing baked`]);
    expect(fs.readFileSync(path).equals(OLD)).toBe(true);
    expect(folderOf(path)).toEqual(['poses.csv']);
  });

  // The real command line with a file-size limit (ulimit -f): the write fails with EFBIG part-way.
  it.each([
    ['export-gltf', 'scene.glb', (out: string) => ['export-gltf', scene, '-o', out]],
    ['bake -o', 'poses.csv', (out: string) => ['bake', scene, '--fps', '50', '-o', out]],
  ])('%s past a file-size limit: exit 1, the old file is untouched', (_name, name, args) => {
    const path = oldFile(name);
    const r = shell(args(path), '', dir);
    expect(r.status).toBe(0);
    const good = fs.readFileSync(path);
    expect(good.byteLength).toBeGreaterThan(64 * 1024);
    fs.writeFileSync(path, OLD);
    // 32 KB (ulimit counts 1024-byte blocks): the write past it fails with EFBIG.
    const small = shell(args(path), '', dir, 'ulimit -f 32;');
    expect(small.status).toBe(1);
    expect(small.stderr).toMatch(/cannot write the file: EFBIG/);
    expect(fs.readFileSync(path).equals(OLD)).toBe(true);
    expect(folderOf(path)).toEqual([name]);
  });
});

