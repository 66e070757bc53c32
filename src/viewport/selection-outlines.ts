// The outlines of the other selected objects (the first selected one has its own mesh,
// viewport.ts): one InstancedMesh per primitive type, back faces slightly larger, as many
// instances as there are selected objects of that type. They follow the poses each frame without
// allocating; draw calls stay at one per type however many are selected.
import { BackSide, InstancedMesh, Matrix4, MeshBasicMaterial, Quaternion, Vector3, type BufferGeometry } from 'three';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';

/** How much larger than the object its outline is (as the first selected object's). */
export const OUTLINE_SCALE = 1.18;

export class SelectionOutlines {
  readonly meshes: InstancedMesh[];
  private readonly material: MeshBasicMaterial;
  /** Object indices per type index. */
  private byType: number[][];
  private readonly m = new Matrix4();
  private readonly p = new Vector3();
  private readonly q = new Quaternion();
  private readonly s = new Vector3();

  /** `replace(old, next)` swaps a mesh in the scene when one must grow. */
  constructor(private readonly geometries: readonly BufferGeometry[], color: number, private readonly replace: (old: InstancedMesh, next: InstancedMesh) => void) {
    this.material = new MeshBasicMaterial({ color, side: BackSide });
    this.meshes = geometries.map((g) => this.make(g, 16));
    this.byType = geometries.map(() => []);
  }

  /** The objects to outline (`typeOf`: an object's type index). */
  set(indices: readonly number[], typeOf: (index: number) => number): void {
    this.byType = this.geometries.map(() => []);
    for (const i of indices) this.byType[typeOf(i)]?.push(i);
    this.byType.forEach((list, t) => {
      const mesh = this.meshes[t]!;
      if (list.length > mesh.instanceMatrix.count) {
        const next = this.make(this.geometries[t]!, list.length * 2);
        this.replace(mesh, next);
        mesh.dispose();
        this.meshes[t] = next;
      }
    });
  }

  /** Each outline onto its object's pose; `scaleOf`: the object's scale (version 2 `scale`). */
  place(poses: Float32Array, scaleOf: (index: number) => number): void {
    this.byType.forEach((list, t) => {
      const mesh = this.meshes[t]!;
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
    });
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
