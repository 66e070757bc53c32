// InstanceLayer.drawWith: an export draws the shared meshes with its own poses and colours, and
// the view's buffers, their contents, versions and the materials' colours are as they were.
import type { InstancedBufferAttribute, InstancedMesh } from 'three';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import type { ObjectId, SceneObject } from '../core/model/types.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { CAMERA_TYPE_INDEX, InstanceLayer, InstancePoses } from './instances.ts';
import { EXPORT_LAYER } from './layers.ts';

const objects: SceneObject[] = [
  { ...makeObject([key([0, 0, 0], { speed: 2 }), key([4, 0, 0], { speed: 2 })]), id: 'a' as ObjectId },
  { ...makeObject([key([0, 1, 0], { speed: 2 }), key([0, 1, 6], { speed: 2 })]), id: 'b' as ObjectId, type: 'sphere' },
];

function posesAt(motion: SceneMotion, t: number): Float32Array {
  const poses = new Float32Array(motion.count * POSE_STRIDE);
  motion.evaluate(t, poses);
  return poses;
}

/** Translation of instance `slot` of `mesh` as the meshes show it now. */
const at = (mesh: InstancedMesh, slot: number) => Array.from(mesh.instanceMatrix.array.slice(slot * 16 + 12, slot * 16 + 15));

describe('InstanceLayer.drawWith', () => {
  it('draws the export poses and gives the view its own buffers, contents and colours back', () => {
    const layer = new InstanceLayer(() => {});
    layer.layout(objects);
    const motion = new SceneMotion(objects);
    layer.writePoses(posesAt(motion, 0));
    const [cubes, spheres] = layer.meshes as [InstancedMesh, InstancedMesh];
    const live = { matrices: cubes.instanceMatrix, contents: Array.from(cubes.instanceMatrix.array), version: cubes.instanceMatrix.version, color: layer.materials[0]!.color.getHex() };

    const own = new InstancePoses();
    let drawn: number[][] = [];
    layer.drawWith(own, posesAt(motion, 2), undefined, () => { drawn = [at(cubes, 0), at(spheres, 0)]; });
    expect(drawn[0]![0]).toBeCloseTo(4);
    expect(drawn[1]![2]).toBeCloseTo(4);

    expect(cubes.instanceMatrix).toBe(live.matrices);
    expect(Array.from(cubes.instanceMatrix.array)).toEqual(live.contents);
    expect(cubes.instanceMatrix.version).toBe(live.version);
    expect(layer.materials[0]!.color.getHex()).toBe(live.color);
    expect(at(cubes, 0)[0]).toBeCloseTo(0);
  });

  it('colours the export by its looks and leaves the view in its own (type colours, no instance colours)', () => {
    const layer = new InstanceLayer(() => {});
    layer.layout(objects);
    const motion = new SceneMotion(objects);
    layer.writePoses(posesAt(motion, 0));
    const looks = new Float32Array(objects.length * LOOK_STRIDE).fill(0.5);
    const typeColour = layer.materials[0]!.color.getHex();
    let inDraw: { colours: InstancedBufferAttribute | null; white: number } | undefined;
    const cubes = layer.meshes[0]!;
    layer.drawWith(new InstancePoses(), posesAt(motion, 1), looks, () => { inDraw = { colours: cubes.instanceColor, white: layer.materials[0]!.color.getHex() }; });
    expect(inDraw?.colours?.array[0]).toBeCloseTo(0.5);
    expect(inDraw?.white).toBe(0xffffff);
    expect(cubes.instanceColor).toBeNull();
    expect(layer.materials[0]!.color.getHex()).toBe(typeColour);
  });

  it('puts the objects on the export layer, also meshes made when the scene grows', () => {
    const layer = new InstanceLayer(() => {});
    layer.layout(Array.from({ length: 100 }, (_, i) => ({ ...objects[0]!, id: `o${i}` as ObjectId })));
    for (const mesh of layer.meshes) expect(mesh.layers.isEnabled(EXPORT_LAYER) && mesh.layers.isEnabled(0)).toBe(true);
  });
});

describe('InstanceLayer and cameras', () => {
  it('draws no mesh instance for a camera (its frustum is lines) and keeps the others in their slots', () => {
    const layer = new InstanceLayer(() => {});
    const cam: SceneObject = { ...makeObject([key([9, 9, 9])]), id: 'cam' as ObjectId, type: 'camera' };
    const list = [objects[0]!, cam, { ...objects[0]!, id: 'c' as ObjectId, type: 'cone' as const }];
    layer.layout(list);
    expect(layer.meshes.map((m) => m.count)).toEqual([1, 0, 1]);
    expect(layer.typeIndexOf(1)).toBe(CAMERA_TYPE_INDEX);
    const motion = new SceneMotion(list);
    layer.writePoses(posesAt(motion, 0));
    expect(at(layer.meshes[2]!, 0)).toEqual([0, 0, 0]);
    expect(layer.objectIndex(layer.meshes[2]!, 0)).toBe(2);
  });
});
