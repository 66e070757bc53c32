// The other selected objects' outlines: one instanced mesh per outline shape, models (their
// bounding boxes) as well as primitives and cameras, each instance on its object's pose.
import { BoxGeometry, Matrix4, Vector3, type InstancedMesh } from 'three';
import { describe, expect, it } from 'vitest';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { OUTLINE_SCALE, SelectionOutlines } from './selection-outlines.ts';

/** Poses of `n` objects, object i at (i, 0, 0) unrotated. */
function poses(n: number): Float32Array {
  const out = new Float32Array(n * POSE_STRIDE);
  for (let i = 0; i < n; i++) {
    out[i * POSE_STRIDE] = i;
    out[i * POSE_STRIDE + 6] = 1; // quaternion w
  }
  return out;
}

function placed(mesh: InstancedMesh): number[][] {
  const m = new Matrix4(), p = new Vector3(), s = new Vector3();
  const out: number[][] = [];
  for (let k = 0; k < mesh.count; k++) {
    mesh.getMatrixAt(k, m);
    p.setFromMatrixPosition(m);
    s.setFromMatrixScale(m);
    out.push([p.x, s.x]);
  }
  return out;
}

describe('SelectionOutlines', () => {
  const cube = new BoxGeometry(1, 1, 1);
  const truck = new BoxGeometry(4, 2, 2); // a model's bounding box
  const plane = new BoxGeometry(3, 1, 5).translate(0, 0.5, 0); // another model's

  it('outlines selected models by their boxes, as primitives, one mesh per shape', () => {
    const inScene = new Set<InstancedMesh>();
    const outlines = new SelectionOutlines(0xffaa00, (old, next) => {
      if (old) inScene.delete(old);
      if (next) inScene.add(next);
    });
    const shape = [cube, truck, truck, plane, cube];
    outlines.set([1, 2, 3, 4], (i) => shape[i]!);
    outlines.place(poses(5), (i) => (i === 2 ? 0.5 : 1));
    expect([...inScene].sort((a, b) => a.id - b.id)).toEqual(outlines.meshes.sort((a, b) => a.id - b.id));
    const by = new Map(outlines.meshes.map((m) => [m.geometry, m]));
    expect(by.size).toBe(3);
    expect(placed(by.get(truck)!)).toEqual([[1, expect.closeTo(OUTLINE_SCALE, 6)], [2, expect.closeTo(OUTLINE_SCALE * 0.5, 6)]]);
    expect(placed(by.get(plane)!)).toEqual([[3, expect.closeTo(OUTLINE_SCALE, 6)]]);
    expect(placed(by.get(cube)!)).toEqual([[4, expect.closeTo(OUTLINE_SCALE, 6)]]);
    for (const m of outlines.meshes) expect(m.visible).toBe(true);
  });

  it('takes the meshes of shapes no longer selected out of the scene, and grows a mesh for many', () => {
    const inScene = new Set<InstancedMesh>();
    const outlines = new SelectionOutlines(0xffaa00, (old, next) => {
      if (old) inScene.delete(old);
      if (next) inScene.add(next);
    });
    outlines.set([0, 1], (i) => (i === 0 ? cube : truck));
    expect(inScene.size).toBe(2);
    const many = Array.from({ length: 40 }, (_, i) => i);
    outlines.set(many, () => truck);
    outlines.place(poses(40), () => 1);
    expect(inScene.size).toBe(1);
    const [mesh] = [...inScene];
    expect(mesh!.geometry).toBe(truck);
    expect(mesh!.count).toBe(40);
    outlines.set([], () => cube);
    expect(inScene.size).toBe(0);
  });
});
