// glTF export of models: content carried with glTF Transform, validator-clean, meshes shared by
// copies, and GLTFLoader playing the wrapper nodes where the engine puts the objects.
import { WebIO, type GLTF } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { validateBytes } from 'gltf-validator';
import { AnimationMixer, Object3D, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../../core/model/factory.ts';
import type { SceneDocument, SceneObject } from '../../core/model/types.ts';
import { POSE_STRIDE, SceneMotion } from '../../core/motion/index.ts';
import { importModel } from '../models/import-model.ts';
import { sampleFile, type SampleName } from '../models/model-fixtures.ts';
import { exportGltf } from './index.ts';
import { exportGltfWithModels } from './models-gltf.ts';

const g = globalThis as { ProgressEvent?: unknown };
g.ProgressEvent ??= class ProgressEvent extends Event {
  readonly lengthComputable = false; readonly loaded = 0; readonly total = 0;
};

let scene: SceneDocument;
const COPIES = 500;

async function add(doc: SceneDocument, name: SampleName, keys: [number, number, number][], more: Partial<SceneObject> = {}): Promise<SceneDocument> {
  const r = await importModel(doc, [sampleFile(name)], { fit: false });
  if (!r.ok) throw new Error(r.errors.join());
  const object: SceneObject = { ...r.object, keyframes: keys.map((p, i) => ({ ...defaultKeyframe(p), speed: 2, rotation: [0, i * 90, 0] as const })), ...more };
  return { ...r.scene, objects: [...doc.objects, object] };
}

beforeAll(async () => {
  let doc = createScene([createObject('cube', 'cube', 'Cube', [defaultKeyframe([0, 0, 0]), defaultKeyframe([3, 0, 0])])]);
  doc = await add(doc, 'BoxTextured', [[0, 1, 0], [4, 1, 2]]);
  doc = await add(doc, 'RiggedSimple', [[0, 1, 5], [0, 3, 5]], { scale: 0.5, pivot: [0, -1, 0] });
  for (let i = 0; i < COPIES; i++) doc = await add(doc, 'Box', [[i, 0, -2], [i, 2, -4], [i + 1, 1, -6]]);
  scene = doc;
}, 120_000);

describe('glTF export with models', () => {
  it('the plain (synchronous) export refuses models and points to the one that carries them', () => {
    expect(exportGltf(scene)).toEqual({ ok: false, message: 'objects[1] is a model: its content is exported by exportGltfWithModels' });
  });

  for (const format of ['glb', 'gltf'] as const) {
    it(`as .${format}: 0 validator errors, and 500 copies of a model store its mesh once`, async () => {
      const r = await exportGltfWithModels(scene, { format });
      if (!r.ok) throw new Error(r.message);
      const report = await validateBytes(r.bytes);
      expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
      const io = new WebIO().registerExtensions(ALL_EXTENSIONS);
      const doc = format === 'glb' ? await io.readBinary(r.bytes)
        : await io.readJSON({ json: JSON.parse(new TextDecoder().decode(r.bytes)) as GLTF.IGLTF, resources: {} });
      const root = doc.getRoot();
      // cube, BoxTextured, RiggedSimple, Box: one mesh each, however many objects show them
      expect(root.listMeshes()).toHaveLength(4);
      expect(root.listTextures()).toHaveLength(1);
      expect(root.listSkins()).toHaveLength(1);
      expect(root.listBuffers()).toHaveLength(1);
      const users = root.listMeshes().map((m) => root.listNodes().filter((n) => n.getMesh() === m).length).sort((a, b) => a - b);
      expect(users).toEqual([1, 1, 1, COPIES]);
      console.log(`glTF export with ${COPIES + 3} objects (${COPIES} copies of Box) as .${format}: ${r.bytes.byteLength} bytes`);
    }, 120_000);
  }

  it('GLTFLoader plays the wrapper nodes within 1e-4 of path length of the engine; pivot and scale place the model', async () => {
    // Without the textured model: three's texture loading needs a browser (the video export's
    // pixel check covers textures); its content in the file is checked above.
    const plain: SceneDocument = { ...scene, objects: scene.objects.filter((_, i) => i !== 1) };
    const r = await exportGltfWithModels(plain);
    if (!r.ok) throw new Error(r.message);
    const bytes = r.bytes;
    const gltf = await new GLTFLoader().parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, '');
    const wrappers = gltf.scene.children;
    expect(wrappers.map((n) => n.userData.inbetweenId as string)).toEqual(plain.objects.map((o) => o.id));
    const motion = new SceneMotion(plain.objects);
    const mixer = new AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]!).play();
    const pose = new Float64Array(plain.objects.length * POSE_STRIDE);
    const at = new Vector3();
    const checked = [0, 1, 2, 3, COPIES + 1];
    for (const t of [0, 0.37, 1.2, 2.5, motion.durationSec * 0.8]) {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      motion.evaluate(t, pose);
      for (const i of checked) {
        wrappers[i]!.getWorldPosition(at);
        const o = i * POSE_STRIDE;
        const d = Math.hypot(at.x - pose[o]!, at.y - pose[o + 1]!, at.z - pose[o + 2]!);
        expect(d, `object ${i} at ${t} s`).toBeLessThanOrEqual(1e-4 * Math.max(1, motion.motion(i).pathLength));
      }
    }
    // RiggedSimple: scale 0.5, pivot (0, -1, 0): its origin sits 0.5 above the path's point
    // (rotated with the object, which turns about y only).
    mixer.setTime(0);
    gltf.scene.updateMatrixWorld(true);
    const pivot = wrappers[1]!.children[0] as Object3D;
    pivot.getWorldPosition(at);
    expect([at.x, at.y, at.z].map((v) => Number(v.toFixed(5)))).toEqual([0, 1.5, 5]);
    expect(pivot.getWorldScale(new Vector3()).x).toBeCloseTo(0.5, 6);
    // the model's own nodes hang below, with its mesh
    let meshes = 0;
    pivot.traverse((n) => { if ((n as { isMesh?: boolean }).isMesh) meshes++; });
    expect(meshes).toBe(1);
  }, 120_000);
});
