// One InstancedMesh per primitive type, so draw calls stay at three however many objects there are.
import {
  BoxGeometry, Color, ConeGeometry, DynamicDrawUsage, InstancedBufferAttribute, InstancedMesh, MeshLambertMaterial, SphereGeometry,
  type BufferGeometry,
} from 'three';
import type { ListSplice } from '../core/model/list-splice.ts';
import type { ObjectType, PrimitiveType, SceneObject } from '../core/model/types.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { TYPE_COLOR } from './colors.ts';
import { EXPORT_LAYER } from './layers.ts';
import { ModelLayer } from './model-instances.ts';

export const TYPES: readonly PrimitiveType[] = ['cube', 'sphere', 'cone'];
/** typeIndexOf() of a camera: no mesh draws it (camera-frustum.ts draws its frustum as lines); the picker's and the outline's pyramid sit at this index, after the primitives. */
export const CAMERA_TYPE_INDEX = TYPES.length;
/** The type index of an object drawn as a model (by the ModelLayer, not these meshes). */
export const MODEL_TYPE = CAMERA_TYPE_INDEX + 1;

/**
 * Above these many objects the spheres and cones get fewer facets (they are small on screen then):
 * detail 0 up to 1,000 objects, 1 up to 20,000, 2 beyond (a 100,000-object scene draws 2.4 million
 * triangles instead of 7.6 million; on a software renderer that is the frame time).
 */
export const LOW_DETAIL_FROM = 1000;
export const LOWEST_DETAIL_FROM = 20000;

export type Detail = 0 | 1 | 2;

export function detailFor(objectCount: number): Detail {
  return objectCount > LOWEST_DETAIL_FROM ? 2 : objectCount > LOW_DETAIL_FROM ? 1 : 0;
}

/**
 * The instanced mesh an object of this type is drawn with. Until the camera frustum and model
 * drawing land (issues 12 §2 and 15 §3), a camera shows as a cone instance and a model as a cube one.
 */
/** The primitive mesh an object is drawn with; cameras (frustums) and models (model-instances.ts) have none. */
/** An object type's index: its mesh (TYPES), CAMERA_TYPE_INDEX or MODEL_TYPE. */
export function meshOf(type: ObjectType): number {
  return type === 'camera' ? CAMERA_TYPE_INDEX : type === 'model' ? MODEL_TYPE : TYPES.indexOf(type);
}

export function primitiveGeometry(type: PrimitiveType, detail: Detail = 0): BufferGeometry {
  switch (type) {
    case 'cube': return new BoxGeometry(1.6, 1.6, 1.6);
    case 'sphere': return detail === 2 ? new SphereGeometry(0.95, 8, 5) : detail === 1 ? new SphereGeometry(0.95, 12, 8) : new SphereGeometry(0.95, 24, 16);
    case 'cone': return new ConeGeometry(0.95, 1.9, detail === 2 ? 8 : detail === 1 ? 12 : 24);
  }
}

export class InstanceLayer {
  readonly meshes: InstancedMesh[] = [];
  readonly materials: MeshLambertMaterial[] = [];
  /** Per object index: which mesh (0 cube, 1 sphere, 2 cone) and which instance slot. */
  private typeOf = new Uint8Array(0);
  private slotOf = new Uint32Array(0);
  /** Per type and slot: the object index (for picking). */
  private objectAt: Uint32Array[] = [new Uint32Array(0), new Uint32Array(0), new Uint32Array(0)];
  private count = 0;
  private detail: Detail = 0;
  /** Whether the instances carry colours of their own (some key sets a scale or colour). */
  private looking = false;
  /** Reused each frame: only the instances in use are uploaded, without allocating a range. */
  private readonly ranges = [{ start: 0, count: 0 }, { start: 0, count: 0 }, { start: 0, count: 0 }];

  /**
   * `models` draws the objects of type `model` (model-instances.ts); layout, writePoses and
   * drawWith pass them on, so the view and the exports draw models where they draw primitives.
   */
  constructor(
    private readonly onMeshesChanged: (old: InstancedMesh, next: InstancedMesh) => void,
    readonly models: ModelLayer = new ModelLayer(() => undefined),
  ) {
    for (let t = 0; t < TYPES.length; t++) {
      const type = TYPES[t] as PrimitiveType;
      const material = new MeshLambertMaterial({ color: TYPE_COLOR[type] });
      this.materials.push(material);
      this.meshes.push(this.makeMesh(t, 16));
    }
  }

  /** Assigns every object its mesh and slot; called when objects are added, removed or retyped. */
  /** `kinds[i]`, when given, is meshOf(objects[i].type), worked out beside the loading of an opened file. */
  layout(objects: readonly SceneObject[], kinds?: Uint8Array): void {
    const n = objects.length;
    if (this.typeOf.length < n) {
      this.typeOf = new Uint8Array(n * 2);
      this.slotOf = new Uint32Array(n * 2);
    }
    const perType = [0, 0, 0];
    for (let i = 0; i < n; i++) {
      const t = kinds ? kinds[i]! : meshOf(objects[i]!.type);
      this.typeOf[i] = t;
      if (t >= TYPES.length) continue; // a camera or a model: no primitive instance
      this.slotOf[i] = perType[t]!;
      perType[t] = perType[t]! + 1;
    }
    for (let t = 0; t < 3; t++) if (this.objectAt[t]!.length < perType[t]!) this.objectAt[t] = new Uint32Array(perType[t]! * 2);
    for (let i = 0; i < n; i++) if (this.typeOf[i]! < TYPES.length) this.objectAt[this.typeOf[i]!]![this.slotOf[i]!] = i;
    const detail = detailFor(n);
    const detailChanged = detail !== this.detail;
    this.detail = detail;
    for (let t = 0; t < TYPES.length; t++) {
      const need = perType[t]!;
      let mesh = this.meshes[t]!;
      if (mesh.instanceMatrix.count < need) {
        const next = this.makeMesh(t, Math.max(16, need * 2));
        this.onMeshesChanged(mesh, next);
        mesh.dispose();
        this.meshes[t] = next;
        mesh = next;
      }
      if (detailChanged) {
        mesh.geometry.dispose();
        mesh.geometry = primitiveGeometry(TYPES[t] as PrimitiveType, detail);
      }
      mesh.count = need;
    }
    this.count = n;
  }

  /**
   * Objects were added or removed as one short run (listSplice): a removed object's slot takes its
   * mesh's last instance (its matrix moves along), an added object takes the next slot of its mesh,
   * and the other objects keep their slots, so nothing is re-laid out or uploaded but the slots
   * touched. The added objects' matrices come with the next writePoses (`only`). Returns false
   * where layout() is needed: a long run, a change of detail, or a mesh without room.
   */
  splice(objects: readonly SceneObject[], splice: ListSplice): boolean {
    const { head, removed, inserted } = splice;
    const n = objects.length, old = this.count;
    if (removed > 64 || inserted > 64 || old !== head + removed + splice.tail || n !== head + inserted + splice.tail) return false;
    if (detailFor(n) !== this.detail || this.looking || this.typeOf.length < n) return false;
    const perType = this.meshes.map((m) => m.count);
    for (let i = head; i < head + inserted; i++) {
      const t = meshOf((objects[i] as SceneObject).type);
      if (t < TYPES.length) perType[t]!++;
    }
    for (let t = 0; t < 3; t++) {
      if ((this.meshes[t] as InstancedMesh).instanceMatrix.count < (perType[t] as number) || (this.objectAt[t] as Uint32Array).length < (perType[t] as number)) return false;
    }
    const typeOf = this.typeOf, slotOf = this.slotOf;
    for (let i = head + removed - 1; i >= head; i--) {
      const t = typeOf[i] as number, slot = slotOf[i] as number;
      if (t >= TYPES.length) continue; // a camera or a model: no primitive instance
      const mesh = this.meshes[t] as InstancedMesh, at = this.objectAt[t] as Uint32Array;
      const last = mesh.count - 1;
      if (slot !== last) {
        const m = mesh.instanceMatrix.array as Float32Array;
        m.copyWithin(slot * 16, last * 16, last * 16 + 16);
        this.sendSlot(mesh, slot);
        const moved = at[last] as number;
        at[slot] = moved;
        slotOf[moved] = slot;
      }
      mesh.count = last;
    }
    typeOf.copyWithin(head + inserted, head + removed, old);
    slotOf.copyWithin(head + inserted, head + removed, old);
    const shift = inserted - removed;
    const from = head + removed;
    if (shift !== 0 && from < old) {
      // The objects after the run are now numbered differently.
      for (let t = 0; t < 3; t++) {
        const at = this.objectAt[t] as Uint32Array, count = (this.meshes[t] as InstancedMesh).count;
        for (let k = 0; k < count; k++) if ((at[k] as number) >= from) at[k] = (at[k] as number) + shift;
      }
    }
    for (let i = head; i < head + inserted; i++) {
      const t = meshOf((objects[i] as SceneObject).type);
      typeOf[i] = t;
      if (t >= TYPES.length) continue;
      const mesh = this.meshes[t] as InstancedMesh;
      const slot = mesh.count++;
      typeOf[i] = t;
      slotOf[i] = slot;
      (this.objectAt[t] as Uint32Array)[slot] = i;
    }
    this.count = n;
    return true;
  }

  /** Uploads one more instance's matrix at the next draw (a range of its own). */
  private sendSlot(mesh: InstancedMesh, slot: number): void {
    mesh.instanceMatrix.addUpdateRange(slot * 16, 16);
    mesh.instanceMatrix.needsUpdate = true;
  }

  /**
   * Copies the poses (POSE_STRIDE per object) into the instance matrices; no allocation. `looks`
   * (LOOK_STRIDE per object: scale, linear r, g, b), when the scene has any, scales the matrices
   * and colours the instances.
   */
  writePoses(poses: Float32Array, looks?: Float32Array, only?: readonly number[]): void {
    if (only !== undefined && looks === undefined && !this.looking) {
      this.writeSome(poses, only);
      return;
    }
    const typeOf = this.typeOf;
    const slotOf = this.slotOf;
    const a0 = this.meshes[0]!.instanceMatrix.array as Float32Array;
    const a1 = this.meshes[1]!.instanceMatrix.array as Float32Array;
    const a2 = this.meshes[2]!.instanceMatrix.array as Float32Array;
    for (let i = 0; i < this.count; i++) {
      const t = typeOf[i];
      if (t === MODEL_TYPE || t === CAMERA_TYPE_INDEX) continue;
      writeMatrix(t === 0 ? a0 : t === 1 ? a1 : a2, slotOf[i]! * 16, poses, i * POSE_STRIDE);
    }
    if (looks !== undefined && looks.length >= this.count * LOOK_STRIDE) this.writeLooks(looks);
    else this.clearLooks();
    this.models.writePoses(poses, looks);
    for (let t = 0; t < 3; t++) {
      const mesh = this.meshes[t]!;
      const range = this.ranges[t] as { start: number; count: number };
      // A zero-length range would mean "to the end of the array" to bufferSubData.
      if (mesh.count === 0) continue;
      range.count = mesh.count * 16;
      mesh.instanceMatrix.clearUpdateRanges();
      mesh.instanceMatrix.updateRanges.push(range);
      mesh.instanceMatrix.needsUpdate = true;
    }
  }

  /** After an edit of a few objects: only their matrices are written and uploaded. */
  private writeSome(poses: Float32Array, only: readonly number[]): void {
    let models = false;
    for (const i of only) {
      if (i >= this.count) continue;
      const t = this.typeOf[i] as number;
      if (t === MODEL_TYPE) models = true;
      if (t >= TYPES.length) continue; // a camera (its frustum is written by the view) or a model (below)
      const mesh = this.meshes[t] as InstancedMesh;
      const slot = this.slotOf[i] as number;
      writeMatrix(mesh.instanceMatrix.array as Float32Array, slot * 16, poses, i * POSE_STRIDE);
      // A whole-range upload already pending (the frame loop's) covers this slot too.
      if (!mesh.instanceMatrix.updateRanges.includes(this.ranges[t] as { start: number; count: number })) this.sendSlot(mesh, slot);
    }
    if (models) this.models.writePoses(poses, undefined);
  }

  /** Scales each instance's matrix and sets its colour (materials white, so the colour is the key's). */
  private writeLooks(looks: Float32Array): void {
    for (let t = 0; t < 3; t++) {
      const mesh = this.meshes[t]!;
      const capacity = mesh.instanceMatrix.count;
      if (mesh.instanceColor === null || mesh.instanceColor.count < capacity) {
        mesh.instanceColor = new InstancedBufferAttribute(new Float32Array(capacity * 3), 3);
        mesh.instanceColor.setUsage(DynamicDrawUsage);
      }
      (this.materials[t] as MeshLambertMaterial).color.setRGB(1, 1, 1);
    }
    const typeOf = this.typeOf, slotOf = this.slotOf;
    for (let i = 0; i < this.count; i++) {
      if (typeOf[i] === MODEL_TYPE || typeOf[i] === CAMERA_TYPE_INDEX) continue;
      const mesh = this.meshes[typeOf[i]!]!;
      const slot = slotOf[i]!, l = i * LOOK_STRIDE;
      const m = mesh.instanceMatrix.array as Float32Array, c = mesh.instanceColor!.array as Float32Array;
      const s = looks[l]!, mo = slot * 16;
      for (let k = 0; k < 11; k++) if (k % 4 !== 3) m[mo + k] = m[mo + k]! * s;
      c[slot * 3] = looks[l + 1]!;
      c[slot * 3 + 1] = looks[l + 2]!;
      c[slot * 3 + 2] = looks[l + 3]!;
    }
    for (let t = 0; t < 3; t++) {
      const colors = this.meshes[t]!.instanceColor;
      if (colors) colors.needsUpdate = true;
    }
    this.looking = true;
  }

  /** Back to the type colours once no key sets a scale or colour (the matrices are already unscaled). */
  private clearLooks(): void {
    if (!this.looking) return;
    this.looking = false;
    for (let t = 0; t < 3; t++) {
      const mesh = this.meshes[t]!;
      mesh.instanceColor?.dispose();
      mesh.instanceColor = null;
      (this.materials[t] as MeshLambertMaterial).color.setHex(TYPE_COLOR[TYPES[t] as PrimitiveType]);
    }
  }

  /**
   * Runs `draw` with the meshes showing `poses` (and `looks`) from `own`'s buffers instead of the
   * view's, then gives the meshes their own buffers and colours back: an export draws the same
   * meshes at another time while the view's poses, and the live renderer's copies of them on the
   * GPU, stay as they are. Nothing is allocated once `own` has grown to the meshes' capacity.
   */
  drawWith(own: InstancePoses, poses: Float32Array, looks: Float32Array | undefined, draw: () => void): void {
    const saved = own.saved;
    for (let t = 0; t < 3; t++) {
      const mesh = this.meshes[t] as InstancedMesh;
      saved.matrices[t] = mesh.instanceMatrix;
      saved.colors[t] = mesh.instanceColor;
      const material = this.materials[t] as MeshLambertMaterial;
      (saved.materialColors[t] as Color).copy(material.color);
      // The type's colour unless the export's looks turn the material white (writeLooks).
      material.color.setHex(TYPE_COLOR[TYPES[t] as PrimitiveType]);
      let matrices = own.matrices[t];
      if (matrices === undefined || matrices.count < mesh.instanceMatrix.count) {
        matrices?.dispose();
        matrices = new InstancedBufferAttribute(new Float32Array(mesh.instanceMatrix.count * 16), 16);
        matrices.setUsage(DynamicDrawUsage);
        own.matrices[t] = matrices;
      }
      mesh.instanceMatrix = matrices;
      mesh.instanceColor = own.colors[t] ?? null;
    }
    const looking = this.looking;
    this.looking = own.looking;
    try {
      this.writePoses(poses, looks);
      own.looking = this.looking;
      for (let t = 0; t < 3; t++) own.colors[t] = (this.meshes[t] as InstancedMesh).instanceColor ?? undefined;
      this.models.drawWith(own.modelBuffers, poses, looks, draw);
    } finally {
      this.looking = looking;
      for (let t = 0; t < 3; t++) {
        const mesh = this.meshes[t] as InstancedMesh;
        mesh.instanceMatrix = saved.matrices[t] as InstancedBufferAttribute;
        mesh.instanceColor = saved.colors[t] ?? null;
        (this.materials[t] as MeshLambertMaterial).color.copy(saved.materialColors[t] as Color);
      }
    }
  }

  /** The object an instance stands for. */
  objectIndex(mesh: InstancedMesh, instance: number): number {
    const t = this.meshes.indexOf(mesh);
    return t < 0 ? this.models.objectIndex(mesh, instance) : (this.objectAt[t]![instance] ?? -1);
  }

  typeIndexOf(objectIndex: number): number {
    return this.typeOf[objectIndex] ?? 0;
  }

  setWireframe(on: boolean): void {
    this.models.setWireframe(on);
    for (const m of this.materials) m.wireframe = on;
  }

  private makeMesh(t: number, capacity: number): InstancedMesh {
    const type = TYPES[t] as PrimitiveType;
    // Made empty and given its matrix buffer after: three's constructor would write an identity
    // matrix into every slot (tens of milliseconds at 100,000 objects); writePoses fills the slots in use.
    const mesh = new InstancedMesh(primitiveGeometry(type, this.detail), this.materials[t], 0);
    mesh.instanceMatrix = new InstancedBufferAttribute(new Float32Array(capacity * 16), 16);
    mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    // The poses move every frame; a stale bounding sphere would cull visible objects.
    mesh.frustumCulled = false;
    mesh.count = 0;
    mesh.name = `instances-${type}`;
    mesh.layers.enable(EXPORT_LAYER);
    return mesh;
  }
}

/** An export's own instance buffers (InstanceLayer.drawWith); dispose() frees them. */
export class InstancePoses {
  readonly matrices: (InstancedBufferAttribute | undefined)[] = [undefined, undefined, undefined];
  readonly colors: (InstancedBufferAttribute | undefined)[] = [undefined, undefined, undefined];
  looking = false;
  /** The export's own buffers for the model meshes (ModelLayer.drawWith). */
  readonly modelBuffers = new Map<InstancedMesh, { matrices: InstancedBufferAttribute; colors: InstancedBufferAttribute }>();
  /** The view's buffers and colours while drawWith runs. */
  readonly saved = {
    matrices: [] as (InstancedBufferAttribute | undefined)[],
    colors: [] as (InstancedBufferAttribute | null)[],
    materialColors: [new Color(), new Color(), new Color()],
  };

  dispose(): void {
    for (const a of [...this.matrices, ...this.colors]) a?.dispose();
    for (const b of this.modelBuffers.values()) {
      b.matrices.dispose();
      b.colors.dispose();
    }
  }
}

/** Column-major rotation-translation matrix from position + unit quaternion (scale 1). */
export function writeMatrix(m: Float32Array, o: number, p: Float32Array, po: number): void {
  const x = p[po + 3]!, y = p[po + 4]!, z = p[po + 5]!, w = p[po + 6]!;
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  m[o] = 1 - (yy + zz); m[o + 1] = xy + wz; m[o + 2] = xz - wy; m[o + 3] = 0;
  m[o + 4] = xy - wz; m[o + 5] = 1 - (xx + zz); m[o + 6] = yz + wx; m[o + 7] = 0;
  m[o + 8] = xz + wy; m[o + 9] = yz - wx; m[o + 10] = 1 - (xx + yy); m[o + 11] = 0;
  m[o + 12] = p[po]!; m[o + 13] = p[po + 1]!; m[o + 14] = p[po + 2]!; m[o + 15] = 1;
}
