// The outlines of the other selected objects (the first selected one has its own mesh,
// viewport.ts): one InstancedMesh per outline shape (a primitive, a camera's pyramid, a model's
// bounding box), back faces slightly larger, as many instances as there are selected objects of
// that shape. They follow the poses each frame without allocating; draw calls stay at one per
// shape however many are selected.
import { BackSide, InstancedMesh, Matrix4, MeshBasicMaterial, Quaternion, Vector3, type BufferGeometry } from 'three';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';

/** How much larger than the object its outline is (as the first selected object's). */
export const OUTLINE_SCALE = 1.18;

export class SelectionOutlines {
  private readonly material: MeshBasicMaterial;
  /** The mesh and the object indices of each shape in use. */
  private groups = new Map<BufferGeometry, { mesh: InstancedMesh; list: number[] }>();
  private readonly m = new Matrix4();
  private readonly p = new Vector3();
  private readonly q = new Quaternion();
  private readonly s = new Vector3();

  /** `swap(old, next)` takes a mesh out of the scene and puts one in (either may be absent). */
  constructor(color: number, private readonly swap: (old: InstancedMesh | undefined, next: InstancedMesh | undefined) => void) {
    this.material = new MeshBasicMaterial({ color, side: BackSide });
  }

  /** The meshes in the scene now (one per shape of the objects outlined). */
  get meshes(): InstancedMesh[] {
    return [...this.groups.values()].map((g) => g.mesh);
  }

  /** The objects to outline (`shapeOf`: an object's outline geometry, the same one for the same shape). */
  set(indices: readonly number[], shapeOf: (index: number) => BufferGeometry): void {
    const lists = new Map<BufferGeometry, number[]>();
    for (const i of indices) {
      const g = shapeOf(i);
      const list = lists.get(g);
      if (list) list.push(i);
      else lists.set(g, [i]);
    }
    const next = new Map<BufferGeometry, { mesh: InstancedMesh; list: number[] }>();
    for (const [g, list] of lists) {
      let mesh = this.groups.get(g)?.mesh;
      if (!mesh || list.length > mesh.instanceMatrix.count) {
        const grown = this.make(g, Math.max(16, list.length * 2));
        this.swap(mesh, grown);
        mesh?.dispose();
        mesh = grown;
      }
      next.set(g, { mesh, list });
    }
    // Shapes no longer outlined leave the scene (a model's box may have been replaced meanwhile).
    for (const [g, { mesh }] of this.groups) {
      if (next.has(g)) continue;
      this.swap(mesh, undefined);
      mesh.dispose();
    }
    this.groups = next;
  }

  /** Each outline onto its object's pose; `scaleOf`: the object's scale (version 2 `scale`). */
  place(poses: Float32Array, scaleOf: (index: number) => number): void {
    for (const { mesh, list } of this.groups.values()) {
      let n = 0;
      for (const i of list) {
        const o = i * POSE_STRIDE;
        if (o + POSE_STRIDE > poses.length) continue;
        this.p.fromArray(poses, o);
        this.q.fromArray(poses, o + 3);
        this.s.setScalar(OUTLINE_SCALE * scaleOf(i));
        mesh.setMatrixAt(n++, this.m.compose(this.p, this.q, this.s));
      }
      mesh.count = n;
      mesh.visible = n > 0;
      mesh.instanceMatrix.needsUpdate = true;
    }
  }

  private make(geometry: BufferGeometry, capacity: number): InstancedMesh {
    const mesh = new InstancedMesh(geometry, this.material, capacity);
    mesh.count = 0;
    mesh.visible = false;
    mesh.frustumCulled = false;
    mesh.name = 'selection-others';
    return mesh;
  }
}
