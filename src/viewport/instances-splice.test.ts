// Adding or deleting an object re-lays out no other instance: after any run of such edits every
// instance still stands for the right object and carries its pose, as after a full layout.
import type { InstancedMesh } from 'three';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import { listSplice } from '../core/model/list-splice.ts';
import type { PrimitiveType, SceneObject } from '../core/model/types.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { InstanceLayer, TYPES, writeMatrix } from './instances.ts';

const make = (i: number): SceneObject => ({ ...makeObject([key([i, 0, 0])], 'linear', 'euler', `o${i}`), type: TYPES[i % 3] as PrimitiveType });

/** A pose per object from its id, so a pose that went to the wrong instance shows. */
function posesOf(list: readonly SceneObject[]): Float32Array {
  const poses = new Float32Array(list.length * POSE_STRIDE);
  list.forEach((o, i) => {
    const v = Number(o.id.slice(1));
    poses.set([v, v * 2, -v, 0, 0, Math.sin(v), Math.cos(v)], i * POSE_STRIDE);
  });
  return poses;
}

function expectDrawn(layer: InstanceLayer, list: readonly SceneObject[], poses: Float32Array): void {
  const seen = new Set<number>();
  const want = new Float32Array(16);
  layer.meshes.forEach((mesh: InstancedMesh, t) => {
    for (let slot = 0; slot < mesh.count; slot++) {
      const i = layer.objectIndex(mesh, slot);
      expect(list[i]?.type).toBe(TYPES[t]);
      seen.add(i);
      writeMatrix(want, 0, poses, i * POSE_STRIDE);
      expect(Array.from((mesh.instanceMatrix.array as Float32Array).subarray(slot * 16, slot * 16 + 16))).toEqual(Array.from(want));
    }
  });
  // Cameras and models have no primitive instance (frustums and model-instances.ts draw them).
  expect(seen.size).toBe(list.filter((o) => (TYPES as readonly string[]).includes(o.type)).length);
}

describe('InstanceLayer.splice', () => {
  it('keeps every instance on its object and pose through adds and deletes, writing only the new poses', () => {
    let list = Array.from({ length: 40 }, (_, i) => make(i));
    const layer = new InstanceLayer(() => undefined);
    layer.layout(list);
    layer.writePoses(posesOf(list));
    let seed = 11;
    const rnd = (n: number) => ((seed = (seed * 1103515245 + 12345) % 2147483648) % n);
    let spliced = 0;
    for (let step = 0; step < 80; step++) {
      const before = list;
      const at = rnd(list.length + 1);
      list = rnd(2) === 0 || list.length < 5 ? [...list.slice(0, at), make(200 + step)] .concat(list.slice(at)) : list.filter((_, i) => i !== at % list.length);
      const splice = listSplice(before, list);
      const poses = posesOf(list);
      if (layer.splice(list, splice)) {
        spliced++;
        layer.writePoses(poses, undefined, Array.from({ length: splice.inserted }, (_, j) => splice.head + j));
      } else {
        layer.layout(list);
        layer.writePoses(poses);
      }
      expectDrawn(layer, list, poses);
    }
    expect(spliced).toBeGreaterThan(60);
  });

  it('an added camera or model takes no primitive instance, as a full layout gives it (frustums and model meshes draw them)', () => {
    const list = Array.from({ length: 12 }, (_, i) => make(i));
    const layer = new InstanceLayer(() => undefined);
    layer.layout(list);
    const camera: SceneObject = { ...make(100), type: 'camera' };
    const model: SceneObject = { ...make(101), type: 'model', asset: 'a' };
    const after = [...list.slice(0, 4), camera, ...list.slice(4), model];
    expect(layer.splice(after, listSplice(list, after))).toBe(true);
    const poses = posesOf(after);
    // An edit's poses for the added camera and model alone (a standing playhead) write no primitive.
    expect(() => layer.writePoses(poses, undefined, [4, after.length - 1])).not.toThrow();
    layer.writePoses(poses);
    const shown = (i: number) => layer.meshes.findIndex((mesh: InstancedMesh) => {
      for (let slot = 0; slot < mesh.count; slot++) if (layer.objectIndex(mesh, slot) === i) return true;
      return false;
    });
    expect(shown(4)).toBe(-1);
    expect(shown(after.length - 1)).toBe(-1);
    expect(layer.meshes.reduce((n: number, mesh: InstancedMesh) => n + mesh.count, 0)).toBe(after.length - 2);
    expectDrawn(layer, after, poses);
    // And the same as a full layout of the same list.
    const full = new InstanceLayer(() => undefined);
    full.layout(after);
    expect(full.meshes.map((m: InstancedMesh) => m.count)).toEqual(layer.meshes.map((m: InstancedMesh) => m.count));
  });
});
