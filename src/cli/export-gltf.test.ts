import { spawnSync } from 'node:child_process';
import { linkSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { afterAll, describe, expect, it } from 'vitest';
import type { GltfJson } from '../io/gltf/document.ts';
import { runExportGltf } from './export-gltf.ts';
import { nodeIo } from './validate.ts';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => join(root, 'src', 'cli', 'fixtures', name);
const cli = (...args: string[]) => spawnSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), ...args], { encoding: 'utf8' });
const dir = mkdtempSync(join(tmpdir(), 'inbetween-gltf-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function run(...args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const written: { path: string; bytes: Uint8Array }[] = [];
  const code = await runExportGltf(args, { ...nodeIo, stdout: (l) => out.push(l), stderr: (l) => err.push(l) }, (path, bytes) => written.push({ path, bytes }));
  return { code, out, err, written };
}

describe('inbetween export-gltf', () => {
  it('writes a valid .glb from the command line', async () => {
    const target = join(dir, 'demo.glb');
    const res = cli('export-gltf', fixture('demo.inbetween.json'), '-o', target);
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    expect(res.stdout).toMatch(/demo\.glb: 3 objects, \d+ samples at 25 fps, \d+ bytes/);
    const bytes = readFileSync(target);
    expect(bytes.subarray(0, 4).toString('latin1')).toBe('glTF');
    expect((await validateBytes(new Uint8Array(bytes))).issues.numErrors).toBe(0);
  });

  it('writes .gltf JSON with the buffer embedded when the name ends in .gltf, sampled at --fps', async () => {
    const r = await run(fixture('demo.inbetween.json'), '-o', join(dir, 'demo.gltf'), '--fps', '50');
    expect(r.err).toEqual([]);
    expect(r.code).toBe(0);
    const json = JSON.parse(new TextDecoder().decode(r.written[0]!.bytes)) as GltfJson;
    expect(json.buffers![0]!.uri).toMatch(/^data:application\/octet-stream;base64,/);
    expect(r.out[0]).toContain('at 50 fps');
    expect((await validateBytes(r.written[0]!.bytes)).issues.numErrors).toBe(0);
  });

  it('exports a scene with models from the command line: their meshes once, wrapper nodes animated, 0 validator errors', async () => {
    const target = join(dir, 'models.glb');
    const res = cli('export-gltf', fixture('models.inbetween.json'), '-o', target);
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    expect(res.stdout).toMatch(/models\.glb: 3 objects, 41 samples at 10 fps, \d+ bytes/);
    const bytes = new Uint8Array(readFileSync(target));
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true)))) as {
      meshes: unknown[]; nodes: { name: string; mesh?: number; children?: number[] }[];
    };
    expect(json.meshes).toHaveLength(2); // the cube and the model's one mesh, shared by both model objects
    expect(json.nodes.slice(0, 3).map((n) => [n.name, n.mesh !== undefined, (n.children ?? []).length])).toEqual([
      ['Triangle 1', false, 1], ['Triangle 2', false, 1], ['cube', true, 0],
    ]);
  });

  it('refuses an invalid scene with its errors and exit 1, writing nothing', async () => {
    const res = cli('export-gltf', fixture('negative-speed.inbetween.json'), '-o', join(dir, 'bad.glb'));
    expect(res.status).toBe(1);
    expect(res.stderr).toMatch(/speed: must be a number from 0 to 1000/);
    expect(res.stderr).toMatch(/nothing exported/);
    expect(res.stderr).not.toMatch(/\n\s+at /);
    const bad = await run(fixture('bad-json.inbetween.json'), '-o', 'x.glb');
    expect(bad.code).toBe(1);
    expect(bad.written).toEqual([]);
  });

  it('refuses a missing -o, a wrong extension, a missing file and unknown options with exit 1', async () => {
    const cases: [string[], RegExp][] = [
      [[fixture('demo.inbetween.json')], /no output given/],
      [[fixture('demo.inbetween.json'), '-o'], /-o: needs a file name/],
      [[fixture('demo.inbetween.json'), '-o', 'out.obj'], /must end in \.glb or \.gltf/],
      [[join(dir, 'missing.json'), '-o', 'out.glb'], /no such file/],
      [[fixture('demo.inbetween.json'), '-o', 'out.glb', '--fps', '0'], /--fps: must be a number/],
      [[fixture('demo.inbetween.json'), '-o', 'out.glb', '--loop'], /unknown option --loop/],
      [[], /no scene file given/],
    ];
    for (const [args, message] of cases) {
      const r = await run(...args);
      expect(r.code, args.join(' ')).toBe(1);
      expect(r.err.join('\n')).toMatch(message);
      expect(r.written).toEqual([]);
    }
  });

  it('reports a file it cannot write with exit 1', () => {
    const res = cli('export-gltf', fixture('demo.inbetween.json'), '-o', join(dir, 'no', 'such', 'dir', 'x.glb'));
    expect(res.status).toBe(1);
    expect(res.stderr).toMatch(/cannot write the file/);
  });

  it('refuses to write over its own input: the same name, a symbolic link or a hard link', () => {
    const input = join(dir, 'scene.gltf');
    const text = readFileSync(fixture('demo.inbetween.json'), 'utf8');
    writeFileSync(input, text);
    symlinkSync(input, join(dir, 'sym.gltf'));
    linkSync(input, join(dir, 'hard.glb'));
    for (const out of [input, join(dir, 'sym.gltf'), join(dir, 'hard.glb'), join(dir, '..', dir.split('/').at(-1)!, 'scene.gltf')]) {
      const res = cli('export-gltf', input, '-o', out);
      expect(res.status, out).toBe(1);
      expect(res.stderr.trim()).toBe(`inbetween export-gltf: the output ${JSON.stringify(out)} is the input file ${JSON.stringify(input)} (the same file on disk); nothing exported, choose another output name`);
      expect(readFileSync(input, 'utf8')).toBe(text);
    }
    // A symbolic link given as the input, the real file as the output.
    expect(cli('export-gltf', join(dir, 'sym.gltf'), '-o', input).status).toBe(1);
    expect(readFileSync(input, 'utf8')).toBe(text);
  });
});
