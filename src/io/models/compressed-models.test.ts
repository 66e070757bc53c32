// Compressed models (issue 15: "bundle the decoders that models commonly need"): Draco and
// meshopt GLBs, made here from the Khronos samples with glTF Transform's draco() and meshopt(),
// are read with the bundled decoders on import, by `inbetween validate` and by `export-gltf`.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { WebIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import draco3d from 'draco3d';
import { validateBytes } from 'gltf-validator';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createScene, defaultKeyframe } from '../../core/model/factory.ts';
import { sha256Hex } from '../../core/model/sha256.ts';
import type { ObjectId, SceneDocument } from '../../core/model/types.ts';
import { serializeScene } from '../../core/model/write.ts';
import { exportGltfWithModels } from '../gltf/models-gltf.ts';
import { importModel } from './import-model.ts';
import { compressedSample, ktx2Sample, sampleFile, type Compression, type SampleName } from './model-fixtures.ts';
import { readModel, type ModelInfo } from './read-model.ts';

const COMPRESSIONS: readonly Compression[] = ['draco', 'meshopt'];
const EXTENSION: Record<Compression, string> = { draco: 'KHR_draco_mesh_compression', meshopt: 'EXT_meshopt_compression' };
const SAMPLES: readonly SampleName[] = ['Box', 'BoxTextured', 'RiggedSimple'];

const compressed = new Map<string, Uint8Array>();
const plainInfo = new Map<SampleName, ModelInfo>();

beforeAll(async () => {
  for (const name of SAMPLES) {
    const plain = await readModel([sampleFile(name)]);
    if (!plain.ok) throw new Error(plain.errors.join());
    plainInfo.set(name, plain.info);
    for (const c of COMPRESSIONS) compressed.set(`${name} ${c}`, await compressedSample(name, c));
  }
}, 120_000);

const near = (a: readonly number[], b: readonly number[], tol: number) => a.every((v, i) => Math.abs(v - b[i]!) <= tol);

describe('importing compressed models', () => {
  for (const c of COMPRESSIONS) {
    for (const name of SAMPLES) {
      it(`${name} as a ${c} GLB: the triangle count and bounds of the original, and the asset keeps the compressed bytes`, async () => {
        const glb = compressed.get(`${name} ${c}`)!;
        const r = await importModel(createScene([]), [{ name: `${name}.glb`, bytes: glb }]);
        if (!r.ok) throw new Error(r.errors.join('\n'));
        const plain = plainInfo.get(name)!;
        expect(r.info.extensions).toContain(EXTENSION[c]);
        expect(r.info.triangles).toBe(plain.triangles);
        expect([r.info.nodes, r.info.meshes, r.info.primitives, r.info.materials, r.info.textures])
          .toEqual([plain.nodes, plain.meshes, plain.primitives, plain.materials, plain.textures]);
        // Draco and meshopt quantize: the box is the same within the quantization step. (Not for
        // the skinned model under meshopt: its quantization goes into the inverse bind matrices,
        // which glTF Transform's getBounds does not apply, so its box is the quantized one.)
        const side = Math.max(...plain.max.map((v, i) => v - plain.min[i]!));
        if (plain.skins === 0 || c === 'draco') expect(near(r.info.min, plain.min, side * 1e-3) && near(r.info.max, plain.max, side * 1e-3)).toBe(true);
        expect(r.asset.bytes).toEqual(glb);
        expect(r.asset.hash).toBe(sha256Hex(glb));
      });
    }
  }

  it('a Draco-compressed .gltf with its .bin becomes a GLB of the decoded geometry (no encoder is bundled)', async () => {
    const io = new WebIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({ 'draco3d.decoder': await draco3d.createDecoderModule(), 'draco3d.encoder': await draco3d.createEncoderModule() });
    const { json, resources } = await io.writeJSON(await io.readBinary(compressed.get('Box draco')!));
    const withNames = { ...json, buffers: json.buffers!.map((b) => ({ ...b, uri: 'box.bin' })) };
    const r = await readModel([
      { name: 'box.gltf', bytes: new TextEncoder().encode(JSON.stringify(withNames)) },
      { name: 'box.bin', bytes: Object.values(resources)[0]! },
    ]);
    if (!r.ok) throw new Error(r.errors.join('\n'));
    expect(r.info.triangles).toBe(12);
    const again = await readModel([{ name: 'box.glb', bytes: r.glb }]);
    expect(again.ok && again.info.extensions).toEqual([]);
    expect((await validateBytes(r.glb)).issues.numErrors).toBe(0);
  });
});

describe('glTF export of compressed models', () => {
  let scene: SceneDocument;
  beforeAll(async () => {
    scene = createScene([]);
    for (const c of COMPRESSIONS) {
      for (const name of ['BoxTextured', 'RiggedSimple'] as const) {
        const r = await importModel(scene, [{ name: `${name}-${c}.glb`, bytes: compressed.get(`${name} ${c}`)! }], { position: [scene.objects.length * 3, 0, 0] });
        if (!r.ok) throw new Error(r.errors.join('\n'));
        scene = { ...r.scene, objects: r.scene.objects.map((o) => o.id === r.object.id ? { ...o, keyframes: [...o.keyframes, defaultKeyframe([0, 2, 0])] } : o) };
      }
    }
  }, 60_000);

  it('writes them decoded: 0 validator errors, and a reader without any decoder gets every triangle', async () => {
    const r = await exportGltfWithModels(scene);
    if (!r.ok) throw new Error(r.message);
    const report = await validateBytes(r.bytes);
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    const doc = await new WebIO().registerExtensions(ALL_EXTENSIONS).readBinary(r.bytes);
    const used = doc.getRoot().listExtensionsUsed().map((x) => x.extensionName);
    expect(used).not.toContain(EXTENSION.draco);
    expect(used).not.toContain(EXTENSION.meshopt);
    const triangles = doc.getRoot().listMeshes().flatMap((m) => m.listPrimitives()).reduce((n, p) => n + p.getIndices()!.getCount() / 3, 0);
    expect(triangles).toBe(2 * (plainInfo.get('BoxTextured')!.triangles + plainInfo.get('RiggedSimple')!.triangles));
  });
});

describe('the command line with compressed models', () => {
  const root = join(import.meta.dirname, '..', '..', '..');
  const dir = mkdtempSync(join(tmpdir(), 'inbetween-compressed-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const cli = (...args: string[]) => spawnSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), ...args], { encoding: 'utf8' });

  const sceneFile = () => {
    const assets = COMPRESSIONS.map((c) => {
      const glb = compressed.get(`Box ${c}`)!;
      return { id: c, name: `Box-${c}.glb`, hash: sha256Hex(glb), bytes: glb };
    });
    const objects = COMPRESSIONS.map((c, i) => ({
      id: `box-${c}` as ObjectId, name: `Box ${c}`, type: 'model' as const, asset: c, interpolation: { path: 'catmull-rom' as const, rotation: 'euler' as const },
      keyframes: [defaultKeyframe([i * 2, 0, 0]), defaultKeyframe([i * 2, 2, 0])],
    }));
    const path = join(dir, 'compressed.inbetween.json');
    writeFileSync(path, serializeScene({ ...createScene(objects), assets }));
    return path;
  };

  it('validate reads each compressed model and says what it holds', () => {
    const res = cli('validate', sceneFile());
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    expect(res.stdout).toContain('valid (2 objects, 4 keyframes, fps 25, 2 models)');
    expect(res.stdout).toMatch(/model "draco" \(Box-draco\.glb\): 12 triangles, .*extensions KHR_draco_mesh_compression/);
    expect(res.stdout).toMatch(/model "meshopt" \(Box-meshopt\.glb\): 12 triangles, .*extensions EXT_meshopt_compression/);
  });

  it('export-gltf writes them into a file with 0 validator errors', async () => {
    const target = join(dir, 'compressed.glb');
    const res = cli('export-gltf', sceneFile(), '-o', target);
    expect(res.stderr).toBe('');
    expect(res.status).toBe(0);
    const report = await validateBytes(new Uint8Array(readFileSync(target)));
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
  });
});

describe('KTX2 textures', () => {
  it('a model whose texture is KTX2/Basis (KHR_texture_basisu) imports with the texture sized by its container', async () => {
    const r = await readModel([{ name: 'BoxTextured-ktx2.glb', bytes: await ktx2Sample() }]);
    if (!r.ok) throw new Error(r.errors.join('\n'));
    expect(r.info.extensions).toContain('KHR_texture_basisu');
    expect([r.info.triangles, r.info.textures, r.info.largestTexture]).toEqual([12, 1, 256]);
  });
});
