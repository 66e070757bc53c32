import { Document, WebIO } from '@gltf-transform/core';
import { validateBytes } from 'gltf-validator';
import { describe, expect, it } from 'vitest';
import { LIMITS } from '../../core/model/schema.ts';
import { manyTriangles, SAMPLES, sampleFile, sampleJson } from './model-fixtures.ts';
import { readModel, type ModelRead } from './read-model.ts';

const textFile = (name: string, json: unknown) => ({ name, bytes: new TextEncoder().encode(JSON.stringify(json)) });
const errorsOf = (r: ModelRead) => (r.ok ? [] : r.errors);

describe('readModel: the sample models', () => {
  it('reads each sample and says what it holds; the GLB it keeps passes the Khronos validator', async () => {
    const seen: Record<string, unknown> = {};
    for (const name of SAMPLES) {
      const r = await readModel([sampleFile(name)]);
      expect(r.ok, name).toBe(true);
      if (!r.ok) continue;
      const { triangles, meshes, textures, animations, skins, largestTexture, fitScale } = r.info;
      seen[name] = { triangles, meshes, textures, animations, skins, largestTexture, fitScale };
      expect(r.info.bytes).toBe(r.glb.byteLength);
      const report = await validateBytes(r.glb);
      expect(report.issues.numErrors, name).toBe(0);
    }
    expect(seen).toEqual({
      Box: { triangles: 12, meshes: 1, textures: 0, animations: 0, skins: 0, largestTexture: 0, fitScale: 2 },
      BoxTextured: { triangles: 12, meshes: 1, textures: 1, animations: 0, skins: 0, largestTexture: 211, fitScale: 2 },
      BoxAnimated: expect.objectContaining({ meshes: 2, animations: 1, skins: 0 }) as unknown,
      RiggedSimple: expect.objectContaining({ triangles: 188, meshes: 1, animations: 1, skins: 1 }) as unknown,
    });
  });

  it('"fit to 2 units" takes the scale from the bounding box', async () => {
    const r = await readModel([sampleFile('RiggedSimple')]);
    if (!r.ok) throw new Error(r.errors.join());
    const side = Math.max(...r.info.max.map((m, i) => m - r.info.min[i]!));
    expect(side * r.info.fitScale).toBeCloseTo(2, 3);
  });
});

describe('readModel refuses bad models, saying why', () => {
  it('a corrupt GLB', async () => {
    const glb = new Uint8Array([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 200, 0, 0, 0, 1, 2, 3]);
    expect(errorsOf(await readModel([{ name: 'bad.glb', bytes: glb }]))).toEqual([expect.stringMatching(/^bad\.glb: not a valid GLB \(.+\)$/)]);
  });

  it('a .gltf that is not JSON, with the line and column', async () => {
    const bytes = new TextEncoder().encode('{\n  "asset": {"version": "2.0"}\n  "scenes": []\n}');
    expect(errorsOf(await readModel([{ name: 'broken.gltf', bytes }]))).toEqual([
      expect.stringMatching(/^broken\.gltf: not valid JSON: .* at line 3, column 3$/),
    ]);
  });

  it('a required extension that is not supported', async () => {
    const json = { ...sampleJson('Box'), extensionsUsed: ['EXT_made_up'], extensionsRequired: ['EXT_made_up'] };
    expect(errorsOf(await readModel([textFile('Box.gltf', json)]))).toEqual([
      'Box.gltf: it needs the glTF extension EXT_made_up, which Inbetween does not support',
    ]);
  });

  it('a texture over 8192 px', async () => {
    // A PNG's size is in its IHDR chunk, which is all glTF Transform reads of it.
    const png = new Uint8Array(33);
    png.set([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52]);
    new DataView(png.buffer).setUint32(16, 9000);
    new DataView(png.buffer).setUint32(20, 16);
    const doc = new Document();
    doc.createBuffer();
    doc.createTexture('huge').setImage(png).setMimeType('image/png');
    const glb = await new WebIO().writeBinary(doc);
    expect(errorsOf(await readModel([{ name: 'huge.glb', bytes: glb }]))).toEqual([
      'huge.glb: texture "huge" is 9000 × 16 px, larger than the 8192 px a texture may have',
    ]);
  });

  it('more than 5 million triangles (a mesh drawn by many nodes counts for each)', async () => {
    const glb = await manyTriangles(100_001, 50);
    expect(errorsOf(await readModel([{ name: 'many.glb', bytes: glb }]))).toEqual([
      'many.glb: the model has 5,000,050 triangles, more than the 5,000,000 a model may have',
    ]);
    const fits = await readModel([{ name: 'fits.glb', bytes: await manyTriangles(100_000, 50) }]);
    expect(fits.ok && fits.info.triangles).toBe(5_000_000);
  });

  it('more than 64 MB', async () => {
    const bytes = new Uint8Array(LIMITS.maxModelBytes + 1);
    expect(errorsOf(await readModel([{ name: 'big.glb', bytes }]))).toEqual([
      'big.glb: the model is 64.0 MB, more than the 64.0 MB a model may have',
    ]);
  });

  it('a .gltf with external files names the missing ones, and reads once they are given', async () => {
    const json = sampleJson('BoxTextured') as { buffers: { uri: string }[]; images: { uri: string }[] };
    const bin = Buffer.from(json.buffers[0]!.uri.split(',')[1]!, 'base64');
    const png = Buffer.from(json.images[0]!.uri.split(',')[1]!, 'base64');
    json.buffers[0]!.uri = 'BoxTextured0.bin';
    json.images[0]!.uri = 'textures/Cesium%20Logo.png';
    expect(errorsOf(await readModel([textFile('BoxTextured.gltf', json)]))).toEqual([
      'BoxTextured.gltf refers to files that were not given: BoxTextured0.bin, textures/Cesium Logo.png. Drop them together with BoxTextured.gltf, or export the model as a .glb.',
    ]);
    const r = await readModel([textFile('BoxTextured.gltf', json), { name: 'BoxTextured0.bin', bytes: bin }, { name: 'Cesium Logo.png', bytes: png }]);
    expect(r.ok && [r.info.triangles, r.info.largestTexture]).toEqual([12, 211]);
  });
});

describe('readModel, fuzzed', () => {
  it('truncated and bit-flipped GLBs give a model or a message, never a throw or NaN', async () => {
    let seed = 15;
    const random = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
    let cases = 0, refused = 0;
    for (const name of SAMPLES) {
      const r = await readModel([sampleFile(name)]);
      if (!r.ok) throw new Error(r.errors.join());
      const glb = r.glb;
      for (let i = 0; i < 150; i++) {
        const truncated = glb.slice(0, Math.floor(random() * glb.length));
        const flipped = glb.slice();
        const flips = 1 + Math.floor(random() * 8);
        // Most flips go into the JSON chunk (the first few hundred bytes), where they change meaning.
        for (let f = 0; f < flips; f++) {
          const at = Math.floor(random() * (random() < 0.7 ? Math.min(glb.length, 1200) : glb.length));
          flipped[at] = (flipped[at] as number) ^ (1 << Math.floor(random() * 8));
        }
        for (const bytes of [truncated, flipped]) {
          cases++;
          const out = await readModel([{ name: 'fuzz.glb', bytes }]);
          if (out.ok) {
            for (const v of [out.info.triangles, out.info.fitScale, ...out.info.min, ...out.info.max]) expect(Number.isFinite(v)).toBe(true);
            expect(out.info.fitScale).toBeGreaterThan(0);
          } else {
            refused++;
            expect(out.errors.length).toBeGreaterThan(0);
            for (const e of out.errors) expect(e).toMatch(/^fuzz\.glb/);
          }
        }
      }
    }
    console.log(`readModel fuzz: ${cases} cases, ${refused} refused with a message, ${cases - refused} read`);
    expect(cases).toBe(1200);
  }, 120_000);
});
