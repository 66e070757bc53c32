import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { runValidate, type ValidateIo } from './validate.ts';

const fixture = (name: string) => fileURLToPath(new URL(`fixtures/${name}`, import.meta.url));
const ROOT = fileURLToPath(new URL('../..', import.meta.url));

/** Fake io over the fixtures folder; a readFile that fails like node:fs does. */
async function run(args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const io: ValidateIo = {
    readFile: (path) => readFileSync(fixture(path)),
    stdout: (line) => out.push(line),
    stderr: (line) => err.push(line),
  };
  const code = await runValidate(args, io);
  return { code, out, err };
}

/** Every error line is `path: message` in the §1 form. */
const SPEC_LINE = /^(\(root\)|[A-Za-z_$][\w$]*(\[\d+\]|\.[A-Za-z_$][\w$]*)*): \S/;

describe('runValidate', () => {
  it('summarises a valid file on one line', async () => {
    expect(await run(['demo.inbetween.json'])).toEqual({
      code: 0, out: ['demo.inbetween.json: valid (3 objects, 14 keyframes, fps 25)'], err: [],
    });
    expect((await run(['minimal.inbetween.json'])).out).toEqual(['minimal.inbetween.json: valid (1 object, 1 keyframe, fps 25)']);
    expect((await run(['extra-fields.inbetween.json'])).out).toEqual(['extra-fields.inbetween.json: valid (1 object, 2 keyframes, fps 30)']);
  });

  const bad: [string, string[]][] = [
    ['bad-json.inbetween.json', ['(root): not valid JSON: expected "," or "}" but found a string (a missing comma?) at line 4, column 3']],
    ['wrong-format.inbetween.json', ['format: must be "inbetween.scene" (got "blender.scene")']],
    ['newer-version.inbetween.json', ['version: version 3 is newer than this editor reads (2); update Inbetween']],
    ['negative-speed.inbetween.json', ['objects[0].keyframes[2].speed: must be a number from 0 to 1000 (got -2)']],
    ['duplicate-id.inbetween.json', ['objects[2].id: "cube-1" is already the id of objects[0]']],
    ['empty-keyframes.inbetween.json', ['objects[0].keyframes: must have at least 1 keyframe (got 0)']],
    ['huge-number.inbetween.json', ['objects[0].keyframes[0].position[1]: must be a finite number (got Infinity, a number too large to store)']],
    ['zero-speed-segment.inbetween.json', ['objects[1].keyframes[3].speed: keys 2 and 3 both have speed 0 but lie apart, so the object would never arrive']],
    // A closed path's segment from the last key back to key 0 is checked like the others.
    ['closed-standstill.inbetween.json', ['objects[0].keyframes[0].speed: keys 3 and 0 both have speed 0 but lie apart, so the object would never arrive (the closed path runs on from the last key back to key 0)']],
    ['closed-too-long.inbetween.json', ['objects[0]: lasts 4.2e7 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds']],
  ];
  it.each(bad)('%s: exit 1, every error on stderr', async (file, errors) => {
    const r = await run([file]);
    expect(r.code).toBe(1);
    expect(r.out).toEqual([]);
    expect(r.err).toEqual([...errors, `${file}: invalid (${errors.length} error${errors.length === 1 ? '' : 's'})`]);
  });

  it('lists every error of a file with many', async () => {
    const r = await run(['many-errors.inbetween.json']);
    expect(r.code).toBe(1);
    expect(r.err).toEqual([
      'fps: must be a number from 1 to 240 (got 0)',
      'objects[0].id: must be a non-empty string (got "")',
      'objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "cylinder")',
      'objects[0].interpolation.path: must be one of "linear", "catmull-rom", "natural", "centripetal" (got "bezier")',
      'objects[0].keyframes[0].position: must be an array of 3 finite numbers (got 2 items)',
      'objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got 1001)',
      'objects[0].keyframes[0].tangent: must be a number from 0 to 10 (got -1)',
      'objects[0].keyframes[0].hold: must be a number from 0 to 3600 (got "long")',
      'objects[1].name: must be a string of at most 200 characters (got 7)',
      'objects[1].keyframes: must be an array (got object)',
      'many-errors.inbetween.json: invalid (10 errors)',
    ]);
    for (const line of r.err.slice(0, -1)) expect(line).toMatch(SPEC_LINE);
  });

  it('sums up with the true number of errors when more than 1000 are found', async () => {
    const text = JSON.stringify({
      format: 'inbetween.scene', version: 1, fps: 25,
      objects: Array.from({ length: 5000 }, () => ({ id: '', type: 'cube', keyframes: [{ position: [0, 0, 0] }] })),
    });
    const err: string[] = [];
    const io: ValidateIo = { readFile: () => new TextEncoder().encode(text), stdout: () => {}, stderr: (l) => err.push(l) };
    expect(await runValidate(['broken.json'], io)).toBe(1);
    expect(err).toHaveLength(1002);
    expect(err.slice(-2)).toEqual(['(root): 4000 more errors not shown', 'broken.json: invalid (5000 errors)']);
  });

  it('says clearly when a file cannot be read, without a stack trace', async () => {
    const r = await run(['no-such.inbetween.json']);
    expect(r).toEqual({ code: 1, out: [], err: ['no-such.inbetween.json: cannot read the file: no such file'] });
    const dir = await run(['.']);
    expect(dir.err).toEqual(['.: cannot read the file: it is a directory']);
    const odd = await runValidate(['x'], { readFile: () => { throw new Error('disk on fire'); }, stdout: () => {}, stderr: (l) => expect(l).toBe('x: cannot read the file: disk on fire') });
    expect(odd).toBe(1);
  });

  it('checks several files and fails if any fails', async () => {
    const r = await run(['demo.inbetween.json', 'duplicate-id.inbetween.json', 'minimal.inbetween.json']);
    expect(r.code).toBe(1);
    expect(r.out).toHaveLength(2);
    expect(r.err).toHaveLength(2);
  });

  it('explains its usage', async () => {
    const usage = 'usage: inbetween validate FILE... [--max-speed V] [--max-accel A] [--max-lateral-accel G]';
    expect(await run([])).toEqual({ code: 1, out: [], err: ['inbetween validate: no file given', usage] });
    expect(await run(['--frobnicate', 'demo.inbetween.json'])).toEqual({ code: 1, out: [], err: ['inbetween validate: unknown option --frobnicate', usage] });
    expect(await run(['-', 'demo.inbetween.json'])).toEqual({ code: 1, out: [], err: ['inbetween validate: unknown option -', usage] });
    const help = await run(['--help']);
    expect(help.code).toBe(0);
    expect(help.out[0]).toBe(usage);
  });
});

// The real command line, once src/cli/main.ts wires `validate` into bin/inbetween.mjs.
describe.skipIf(!existsSync(new URL('main.ts', import.meta.url)))('npx inbetween validate', () => {
  const cli = (...args: string[]) =>
    spawnSync(process.execPath, ['bin/inbetween.mjs', 'validate', ...args], { cwd: ROOT, encoding: 'utf8', timeout: 30_000 });

  it('exits 0 with a summary for a valid file', () => {
    const r = cli('src/cli/fixtures/demo.inbetween.json');
    expect(r.stdout.trim()).toBe('src/cli/fixtures/demo.inbetween.json: valid (3 objects, 14 keyframes, fps 25)');
    expect(r.status).toBe(0);
  });

  it('exits 1 with every error on stderr and no stack trace', () => {
    const r = cli('src/cli/fixtures/many-errors.inbetween.json');
    expect(r.status).toBe(1);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(11);
    expect(lines[0]).toBe('fps: must be a number from 1 to 240 (got 0)');
    expect(r.stderr).not.toMatch(/\n\s+at /);
    const missing = cli('src/cli/fixtures/absent.json');
    expect(missing.status).toBe(1);
    expect(missing.stderr.trim()).toBe('src/cli/fixtures/absent.json: cannot read the file: no such file');
  });
});

describe('runValidate with models', () => {
  const withModels = async (glb: Uint8Array) => {
    const { encodeBase64 } = await import('../core/model/base64.ts');
    const { sha256Hex } = await import('../core/model/sha256.ts');
    const model = (id: string) => ({ id, type: 'model', asset: 'box', keyframes: [{ position: [0, 0, 0] }] });
    return JSON.stringify({
      format: 'inbetween.scene', version: 2, objects: [model('a'), model('b')],
      assets: [{ id: 'box', name: 'BoxTextured.gltf', hash: sha256Hex(glb), bytes: encodeBase64(glb) }],
    });
  };
  const runText = async (text: string) => {
    const out: string[] = [], err: string[] = [];
    const code = await runValidate(['scene.inbetween.json'], { readFile: () => new TextEncoder().encode(text), stdout: (l) => out.push(l), stderr: (l) => err.push(l) });
    return { code, out, err };
  };

  it('says what each model holds and how many objects show it', async () => {
    const { readModel } = await import('../io/models/read-model.ts');
    const { sampleFile } = await import('../io/models/model-fixtures.ts');
    const read = await readModel([sampleFile('BoxTextured')]);
    if (!read.ok) throw new Error(read.errors.join());
    const r = await runText(await withModels(read.glb));
    expect(r).toEqual({
      code: 0, err: [],
      out: [
        'scene.inbetween.json: valid (2 objects, 2 keyframes, fps 25, 1 model)',
        `  model "box" (BoxTextured.gltf): 12 triangles, ${(read.glb.byteLength / 2 ** 20).toFixed(2)} MB, 3 nodes, 1 mesh, 1 material, 1 texture (largest 211 px); shown by 2 objects`,
      ],
    });
  });

  it('refuses a model whose bytes are not a model, saying which', async () => {
    const r = await runText(await withModels(new Uint8Array([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 9, 0, 0, 0])));
    expect(r.code).toBe(1);
    expect(r.err).toEqual([expect.stringMatching(/^assets\[0\]\.bytes: BoxTextured\.gltf: not a valid GLB/), 'scene.inbetween.json: invalid (1 error)']);
  });
});
