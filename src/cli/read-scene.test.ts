// The size guard and the decoding rule for every command (issue 11, items 7 and 11): a regular
// file's size is checked before reading, a device or pipe is read up to 400 MB + 1 byte (the limit
// for a file with models; 64 MB without them is checked on the text), and all
// three commands refuse with the same message; UTF-16 is refused naming the encoding.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { BIN, ROOT, sceneJson } from '../../test-support/cli-scenes.ts';
import { LIMITS } from '../core/model/schema.ts';
import { FileTooLarge, readBoundedFile } from './read-scene.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-read-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const COMMANDS = ['validate', 'bake', 'export-gltf'];
/** The command's arguments for reading `file`. */
const run = (command: string, file: string): string[] => (command === 'export-gltf' ? [command, file, '-o', join(dir, 'out.glb')] : [command, file]);

const TIME = '/usr/bin/time';
/** The command, and its peak memory in MB as GNU time measures it (undefined without GNU time). */
function measured(args: string[]) {
  const report = join(dir, 'time.txt');
  const withTime = existsSync(TIME);
  const res = withTime
    ? spawnSync(TIME, ['-f', '%M', '-o', report, process.execPath, BIN, ...args], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 })
    : spawnSync(process.execPath, [BIN, ...args], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 });
  const peakMb = withTime ? Number(readFileSync(report, 'utf8').trim().split('\n').at(-1)) / 1024 : undefined;
  return { ...res, peakMb };
}

const streamRefusal = (file: string): string =>
  `${file}: cannot read the file: larger than 400 MB, the limit for a scene file with models (a device or pipe: stopped reading after ${LIMITS.maxFileBytesWithAssets + 1} bytes)`;

describe('the size guard, the same for validate, bake and export-gltf', () => {
  it.each(COMMANDS)('/dev/zero (%s): exit 1 with the 400 MB message, memory bounded', (command) => {
    const r = measured(run(command, '/dev/zero'));
    expect(r.stderr.trim()).toBe(streamRefusal('/dev/zero'));
    expect(r.status).toBe(1);
    expect(r.stdout).toBe('');
    // 400 MB read plus the runtime: far from the 16.9 GB the old reader took before it crashed.
    if (r.peakMb !== undefined) expect(r.peakMb).toBeLessThan(800);
  });

  it.each(COMMANDS)('a sparse 1 GB file (%s) is refused from its size, without reading it', (command) => {
    const file = join(dir, 'sparse.inbetween.json');
    writeFileSync(file, '');
    truncateSync(file, 2 ** 30);
    const r = measured(run(command, file));
    expect(r.stderr.trim()).toBe(`${file}: cannot read the file: larger than 400 MB, the limit for a scene file with models (1073741824 bytes)`);
    expect(r.status).toBe(1);
    if (r.peakMb !== undefined) expect(r.peakMb).toBeLessThan(200);
  });

  it.each(COMMANDS)('a FIFO (%s): a scene through it is read, an endless stream is refused', async (command) => {
    const fifo = join(dir, `scene-${command}.fifo`);
    expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
    const feed = (source: string) => spawn('sh', ['-c', `cat ${source} > '${fifo}'`], { stdio: 'ignore' });
    const good = join(dir, 'good.inbetween.json');
    writeFileSync(good, sceneJson(2));
    const writer = feed(`'${good}'`);
    const ok = spawnSync(process.execPath, [BIN, ...run(command, fifo)], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
    expect(ok.stderr).toBe('');
    expect(ok.status).toBe(0);
    await new Promise((resolve) => writer.on('close', resolve));
    const endless = feed('/dev/zero');
    const r = spawnSync(process.execPath, [BIN, ...run(command, fifo)], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
    expect(r.stderr.trim()).toBe(streamRefusal(fifo));
    expect(r.status).toBe(1);
    await new Promise((resolve) => endless.on('close', resolve)); // cat ends on the closed pipe
  });

  it.each(COMMANDS)('UTF-16 LE with a byte order mark (%s): refused, naming the encoding', (command) => {
    const file = join(dir, 'utf16.inbetween.json');
    writeFileSync(file, Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(sceneJson(1), 'utf16le')]));
    const r = spawnSync(process.execPath, [BIN, ...run(command, file)], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
    const refusal = command === 'validate' ? '' : command === 'bake' ? ', nothing baked' : ', nothing exported';
    expect(r.stderr.trim().split('\n')).toEqual([
      '(root): the file is UTF-16 (little-endian) text; scene files are UTF-8: save it as UTF-8 and open it again',
      `${file}: invalid (1 error)${refusal}`,
    ]);
    expect(r.status).toBe(1);
  });
});

describe('readBoundedFile', () => {
  it('reads a file of exactly the limit and refuses one byte more', () => {
    const file = join(dir, 'limit.bin');
    writeFileSync(file, Buffer.alloc(1000, 0x20));
    expect(readBoundedFile(file, 1000).byteLength).toBe(1000);
    expect(() => readBoundedFile(file, 999)).toThrow(FileTooLarge);
    expect(readBoundedFile('/dev/null', 10).byteLength).toBe(0);
    expect(() => readBoundedFile('/dev/zero', 10)).toThrow(/stopped reading after/);
  });
});
