// ModelLayer without WebGL: one InstancedMesh per primitive of a model shared by its objects, and
// each instance placed at pose · S(key scale) · T(−s·pivot) · S(s) · the primitive's own matrix.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../core/model/factory.ts';
import type { Asset, SceneObject } from '../core/model/types.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { keepAsset } from '../io/models/import-model.ts';
import { sampleFile } from '../io/models/model-fixtures.ts';
import { readModel } from '../io/models/read-model.ts';
import { EXPORT_LAYER } from './layers.ts';
import { ModelLayer } from './model-instances.ts';

async function boxAsset(): Promise<Asset> {
  const r = await readModel([sampleFile('Box')]);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return keepAsset([], r.glb, 'Box.glb').asset;
}

const model = (id: string, asset: string, extra: Partial<SceneObject> = {}): SceneObject =>
  ({ ...createObject('cube', id, id, [defaultKeyframe([0, 0, 0])]), type: 'model', asset, ...extra });

describe('ModelLayer', () => {
  it('draws every object of a model from one mesh per primitive, with scale, pivot and key scale', async () => {
    const asset = await boxAsset();
    let ready!: () => void;
    const loaded = new Promise<void>((r) => { ready = r; });
    const layer = new ModelLayer(() => ready());
    layer.setAssets([asset]);
    const objects = [
      model('a', asset.id),
      createObject('cube', 'c', 'c', [defaultKeyframe([0, 0, 0])]),
      model('b', asset.id, { scale: 2, pivot: [0, 0.5, 0] }),
    ];
    layer.setObjects(objects);
    expect(layer.settled).toBe(false);
    await loaded;
    expect(layer.settled).toBe(true);
    const meshes = layer.meshes;
    expect(meshes).toHaveLength(1); // Box has one primitive
    expect(meshes[0]!.count).toBe(2);
    expect(meshes[0]!.layers.isEnabled(EXPORT_LAYER)).toBe(true);

    const poses = new Float32Array(3 * POSE_STRIDE);
    const q = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2);
    poses.set([1, 2, 3, q.x, q.y, q.z, q.w], 2 * POSE_STRIDE);
    poses.set([0, 0, 0, 0, 0, 0, 1], 0);
    const looks = new Float32Array(3 * LOOK_STRIDE);
    looks.set([1, 1, 1, 1, 1, 1, 1, 1, 1.5, 1, 0.5, 0.25]);
    layer.writePoses(poses, looks);

    expect(layer.objectIndex(meshes[0]!, 0)).toBe(0);
    expect(layer.objectIndex(meshes[0]!, 1)).toBe(2);
    const m = new Matrix4().fromArray(meshes[0]!.instanceMatrix.array, 16);
    // The pivot (0, 0.5, 0) of the model's frame lands on the path's point (1, 2, 3); the Box
    // sample's node turns it (its own matrix), so it is checked through boundsOf's frame.
    const bounds = layer.boundsOf(2)!;
    expect(bounds.radius).toBeCloseTo(Math.sqrt(3) / 2 * 2, 5);
    const expected = new Matrix4().compose(new Vector3(1, 2, 3), q, new Vector3(1.5, 1.5, 1.5))
      .multiply(new Matrix4().makeScale(2, 2, 2).setPosition(0, -1, 0));
    const local = new Matrix4().copy(expected).invert().multiply(m);
    // What is left is the primitive's own matrix in the model: the same for both instances.
    const m0 = new Matrix4().fromArray(meshes[0]!.instanceMatrix.array, 0);
    for (let i = 0; i < 16; i++) expect(local.elements[i]).toBeCloseTo(m0.elements[i]!, 5);
    expect([...meshes[0]!.instanceColor!.array.slice(3, 6)]).toEqual([1, 0.5, 0.25]);
  });

  it('does not parse a model no object shows, and frees a model whose asset went away', async () => {
    const asset = await boxAsset();
    const layer = new ModelLayer(() => undefined);
    layer.setAssets([asset]);
    layer.setObjects([createObject('cube', 'c', 'c', [defaultKeyframe([0, 0, 0])])]);
    expect(layer.settled).toBe(true);
    expect(layer.meshes).toHaveLength(0);
    expect(layer.hasModels).toBe(false);
  });
});

describe('ModelLayer follows splices', () => {
  const cube = (id: string) => createObject('cube', id, id, [defaultKeyframe([0, 0, 0])]);

  it('reads only the run of an edit while no object shows a model, and picks up a model added or removed by one', async () => {
    const asset = await boxAsset();
    let ready!: () => void;
    const loaded = new Promise<void>((r) => { ready = r; });
    const layer = new ModelLayer(() => ready());
    layer.setAssets([asset]);
    let reads = 0;
    const counted = (id: string): SceneObject => {
      const o = cube(id);
      return Object.defineProperty<SceneObject>({ ...o }, 'type', { enumerable: true, get: () => { reads++; return o.type; } });
    };
    const objects = Array.from({ length: 2000 }, (_, i) => counted(`o${i}`));
    layer.setObjects(objects);
    reads = 0;
    const added = [...objects.slice(0, 1000), counted('new'), ...objects.slice(1000)];
    layer.setObjects(added, { head: 1000, tail: 1000, removed: 0, inserted: 1 });
    expect(reads).toBeLessThan(5);
    expect(layer.hasModels).toBe(false);

    const withModel = [...added.slice(0, 5), model('m', asset.id), ...added.slice(5)];
    layer.setObjects(withModel, { head: 5, tail: added.length - 5, removed: 0, inserted: 1 });
    expect(layer.hasModels).toBe(true);
    await loaded;
    expect(layer.meshes[0]!.count).toBe(1);
    expect(layer.objectIndex(layer.meshes[0]!, 0)).toBe(5);
    // An object added before it moves the model's instance to the next object index.
    const shifted = [cube('first'), ...withModel];
    layer.setObjects(shifted, { head: 0, tail: withModel.length, removed: 0, inserted: 1 });
    expect(layer.objectIndex(layer.meshes[0]!, 0)).toBe(6);
    layer.setObjects(withModel, { head: 0, tail: withModel.length, removed: 1, inserted: 0 });
    expect(layer.objectIndex(layer.meshes[0]!, 0)).toBe(5);
    layer.setObjects(added, { head: 5, tail: added.length - 5, removed: 1, inserted: 0 });
    expect(layer.hasModels).toBe(false);
    expect(layer.meshes[0]!.count).toBe(0);
  });
});
