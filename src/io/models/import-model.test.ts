import { describe, expect, it } from 'vitest';
import { encodeBase64 } from '../../core/model/base64.ts';
import { createScene } from '../../core/model/factory.ts';
import { sha256Hex } from '../../core/model/sha256.ts';
import { parseScene } from '../../core/model/validate.ts';
import { serializeScene } from '../../core/model/write.ts';
import type { SceneDocument } from '../../core/model/types.ts';
import { importModel, keepAsset } from './import-model.ts';
import { sampleFile } from './model-fixtures.ts';

describe('importModel', () => {
  it('gives the scene a model object at the given point, named after the file, fitted to 2 units, and its asset', async () => {
    const empty = createScene();
    const r = await importModel(empty, [sampleFile('BoxTextured')], { position: [1, 2, 3] });
    if (!r.ok) throw new Error(r.errors.join());
    expect(r.object).toMatchObject({ id: 'model-1', name: 'BoxTextured', type: 'model', asset: r.asset.id, scale: 2 });
    expect(r.object.keyframes).toEqual([{ position: [1, 2, 3], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 }]);
    expect(r.asset).toMatchObject({ name: 'BoxTextured.gltf', hash: sha256Hex(r.asset.bytes) });
    expect(r.isNew).toBe(true);
    expect(empty.objects).toEqual([]); // the scene given is left as it was
    // What it gives is a valid scene that reads back the same from its file text.
    const back = parseScene(serializeScene(r.scene));
    expect(back.ok && back.scene).toEqual(r.scene);
  });

  it('stores a model imported 500 times once, and the file holds its bytes once', async () => {
    let scene: SceneDocument = createScene();
    for (let i = 0; i < 500; i++) {
      const r = await importModel(scene, [sampleFile('Box')]);
      if (!r.ok) throw new Error(r.errors.join());
      expect(r.isNew).toBe(i === 0);
      scene = r.scene;
    }
    expect(scene.objects.length).toBe(500);
    expect(scene.assets!.length).toBe(1);
    expect(new Set(scene.objects.map((o) => o.asset))).toEqual(new Set([scene.assets![0]!.id]));
    const text = serializeScene(scene);
    expect(text.split(encodeBase64(scene.assets![0]!.bytes)).length - 1).toBe(1);
  }, 60_000);

  it('refuses a bad model and leaves the scene as it was', async () => {
    const scene = createScene();
    const r = await importModel(scene, [{ name: 'x.glb', bytes: new Uint8Array([1, 2, 3]) }]);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.errors[0]).toMatch(/^x\.glb: /);
    expect(scene).toEqual(createScene());
  });
});

describe('keepAsset', () => {
  it('dedupes by content hash and gives different bytes different ids', () => {
    const a = keepAsset([], new Uint8Array([1, 2, 3]), 'a.glb');
    const again = keepAsset([a.asset], new Uint8Array([1, 2, 3]), 'copy.glb');
    expect(again).toEqual({ asset: a.asset, isNew: false });
    const other = keepAsset([a.asset], new Uint8Array([3, 2, 1]), 'b.glb');
    expect(other.isNew).toBe(true);
    expect(other.asset.id).not.toBe(a.asset.id);
    expect(a.asset.hash).toBe('039058c6f2c0cb492c533b0a4d14ef77cc0f78abccced5287d84a1a2011cfb81');
  });
});
