// The scene's models on screen (issue 15 §3): every asset is parsed once by three's GLTFLoader
// from its GLB bytes, and the objects that show it are drawn instanced, one InstancedMesh per mesh
// primitive of the model, so 1,000 copies of a model cost its primitives' draw calls, not 1,000
// times them. Instance matrix of object i, part j: pose · S(key scale) · T(−s·p) · S(s) · part,
// with s the object's `scale` and p its `pivot` (the same as the glTF export's wrapper and pivot
// nodes, io/gltf/models-gltf.ts), so the path drives the model's chosen point.
import {
  Box3, DynamicDrawUsage, Group, InstancedBufferAttribute, InstancedMesh, Matrix4, Mesh, Quaternion, Sphere, TextureLoader, Vector3,
  type BufferGeometry, type Material, type Object3D, type WebGLRenderer,
} from 'three';
import { GLTFLoader, type GLTFParser } from 'three/addons/loaders/GLTFLoader.js';
import type { ListSplice } from '../core/model/list-splice.ts';
import type { Asset, SceneObject } from '../core/model/types.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE } from '../core/motion/scene-motion.ts';
import { alsoOnLayer, EXPORT_LAYER } from './layers.ts';

/** One mesh primitive of a model: its geometry, material and place in the model. */
interface Part {
  readonly geometry: BufferGeometry;
  readonly material: Material | Material[];
  readonly local: Matrix4;
}

/** A parsed model and the meshes that draw its instances. */
interface Loaded {
  readonly parts: readonly Part[];
  /** Bounding sphere of the whole model in its own units (picking, outline). */
  readonly sphere: Sphere;
  readonly box: Box3;
  meshes: InstancedMesh[];
  /** Object index of each instance slot. */
  objectAt: Uint32Array;
  count: number;
}

type Entry = { readonly state: 'loading' } | { readonly state: 'failed'; readonly error: string } | ({ readonly state: 'ready' } & Loaded);

/** What picking and the outline need of an object drawn as a model. */
export interface ModelBounds {
  /** Centre of the model's bounding sphere in the object's frame (after scale and pivot). */
  readonly center: Vector3;
  readonly radius: number;
  readonly box: Box3;
}

export class ModelLayer {
  /** Holds the instanced meshes; on EXPORT_LAYER with its children, so exports draw the models. */
  readonly group = new Group();
  /** By content hash: the same bytes are parsed once whatever their asset id. */
  private readonly models = new Map<string, Entry>();
  private hashOf = new Map<string, string>();
  private readonly assetOf = new Map<string, Asset>();
  private objects: readonly SceneObject[] = [];
  /** Per object index: the model's hash, or undefined for a primitive or camera. */
  private modelOf: (string | undefined)[] = [];
  /** How many objects show a model (modelOf is left empty while none does). */
  private modelCount = 0;
  /** The assets changed since the last setObjects: every object's model is looked up again. */
  private assetsChanged = false;
  private poses: Float32Array | undefined;
  private looks: Float32Array | undefined;
  private wireframe = false;
  private readonly m = new Matrix4();
  private readonly a = new Matrix4();
  private readonly q = new Quaternion();
  private readonly v = new Vector3();
  private readonly s = new Vector3();

  /** `onReady` is told when a model finished loading (the view draws again). */
  /** `renderer`: the one that draws the models; KTX2 textures need it to pick their GPU format. */
  constructor(private readonly onReady: () => void, private readonly renderer?: WebGLRenderer) {
    this.group.name = 'models';
    alsoOnLayer(this.group, EXPORT_LAYER);
  }

  /**
   * The scene's assets; the models of those gone are freed. A model is parsed only once an object
   * shows it (setObjects): an asset no object names costs nothing on screen.
   */
  setAssets(assets: readonly Asset[]): void {
    const hashOf = new Map<string, string>();
    this.assetOf.clear();
    for (const asset of assets) {
      hashOf.set(asset.id, asset.hash);
      this.assetOf.set(asset.hash, asset);
    }
    const kept = new Set(hashOf.values());
    for (const [hash, entry] of this.models) {
      if (kept.has(hash)) continue;
      if (entry.state === 'ready') this.free(entry);
      this.models.delete(hash);
    }
    if (hashOf.size !== this.hashOf.size || [...hashOf].some(([id, h]) => this.hashOf.get(id) !== h)) this.assetsChanged = true;
    this.hashOf = hashOf;
  }

  /**
   * Which objects show which model (after any edit: `scale` and `pivot` are read from here).
   * `splice` (the run where the list differs from the last one) or, for an edit that added and
   * removed nothing, `changed` (the places whose record changed) limit the look to those places;
   * while no object shows a model before or after, nothing else is done, so an edit at 100,000
   * objects without models costs what it does at 100.
   */
  setObjects(objects: readonly SceneObject[], splice?: ListSplice, changed?: readonly number[]): void {
    const before = this.objects;
    this.objects = objects;
    const had = this.modelCount;
    const assetsChanged = this.assetsChanged;
    this.assetsChanged = false;
    const fits = splice !== undefined && splice.inserted <= 1024 && !assetsChanged;
    if (fits && splice.head + splice.removed + splice.tail === before.length && splice.head + splice.inserted + splice.tail === objects.length) {
      const { head, removed, inserted } = splice;
      if (had === 0) {
        // modelOf is empty while no object shows a model: only the new run can bring one.
        for (let i = head; i < head + inserted && this.modelCount === 0; i++) if (objects[i]!.type === 'model') this.modelCount = 1;
        if (this.modelCount === 0) return;
        this.scan(objects);
      } else {
        const hashes: (string | undefined)[] = [];
        for (let i = head; i < head + inserted; i++) hashes.push(this.hashFor(objects[i]!));
        for (let i = head; i < head + removed; i++) if (this.modelOf[i] !== undefined) this.modelCount--;
        for (const h of hashes) if (h !== undefined) this.modelCount++;
        this.modelOf.splice(head, removed, ...hashes);
      }
    } else if (changed && !assetsChanged && before.length === objects.length && had === 0) {
      let any = false;
      for (const i of changed) if (objects[i]?.type === 'model') any = true;
      if (!any) return;
      this.scan(objects);
    } else {
      this.scan(objects);
    }
    if (this.modelCount === 0 && had === 0) return;
    for (const entry of this.models.values()) if (entry.state === 'ready') this.assign(entry);
    if (this.poses) this.writePoses(this.poses, this.looks);
  }

  /** Every object's model, counted (modelOf empty when none shows one). */
  private scan(objects: readonly SceneObject[]): void {
    // A scene without assets shows no model: nothing to look at per object (a scene opened with
    // 100,000 objects spent ~50 ms here writing 100,000 undefined entries).
    if (this.hashOf.size === 0) {
      this.modelOf.length = 0;
      this.modelCount = 0;
      return;
    }
    this.modelOf.length = objects.length;
    this.modelCount = 0;
    for (let i = 0; i < objects.length; i++) {
      const hash = this.hashFor(objects[i]!);
      this.modelOf[i] = hash;
      if (hash !== undefined) this.modelCount++;
    }
    if (this.modelCount === 0) this.modelOf.length = 0;
  }

  /** The hash of the model object `o` shows (its parse started if it is new), else undefined. */
  private hashFor(o: SceneObject): string | undefined {
    const hash = o.type === 'model' && o.asset !== undefined ? this.hashOf.get(o.asset) : undefined;
    if (hash !== undefined && !this.models.has(hash)) this.load(this.assetOf.get(hash)!);
    return hash;
  }

  /** Whether some object of the scene is drawn as a model. */
  get hasModels(): boolean {
    return this.modelCount > 0;
  }

  /** The object's bounds in its own frame (pivot and scale applied), once its model is loaded. */
  boundsOf(index: number): ModelBounds | undefined {
    const hash = this.modelOf[index];
    const entry = hash === undefined ? undefined : this.models.get(hash);
    if (entry?.state !== 'ready') return undefined;
    const o = this.objects[index]!;
    const s = o.scale ?? 1, p = o.pivot ?? [0, 0, 0];
    const center = entry.sphere.center.clone().sub(new Vector3(p[0], p[1], p[2])).multiplyScalar(s);
    const box = entry.box.clone().translate(new Vector3(-p[0], -p[1], -p[2]));
    box.min.multiplyScalar(s);
    box.max.multiplyScalar(s);
    return { center, radius: entry.sphere.radius * s, box };
  }

  /** The largest bounding radius (object frame) of any object drawn as a model; 0 without models. */
  get largestRadius(): number {
    let r = 0;
    for (let i = 0; i < this.modelOf.length; i++) {
      if (this.modelOf[i] === undefined) continue;
      const b = this.boundsOf(i);
      if (b) r = Math.max(r, b.center.length() + b.radius);
    }
    return r;
  }

  /** Why a model could not be drawn, by asset id (a model three could not parse). */
  failure(assetId: string): string | undefined {
    const entry = this.models.get(this.hashOf.get(assetId) ?? '');
    return entry?.state === 'failed' ? entry.error : undefined;
  }

  /** Whether every model of the scene is parsed (tests and exports wait for it). */
  get settled(): boolean {
    for (const entry of this.models.values()) if (entry.state === 'loading') return false;
    return true;
  }

  /** The meshes drawing instances of models, for counting draw calls and tests. */
  get meshes(): InstancedMesh[] {
    const all: InstancedMesh[] = [];
    for (const entry of this.models.values()) if (entry.state === 'ready') all.push(...entry.meshes);
    return all;
  }

  /** The object an instance of a model mesh stands for, or −1. */
  objectIndex(mesh: InstancedMesh, instance: number): number {
    for (const entry of this.models.values()) {
      if (entry.state === 'ready' && entry.meshes.includes(mesh)) return entry.objectAt[instance] ?? -1;
    }
    return -1;
  }

  setWireframe(on: boolean): void {
    this.wireframe = on;
    for (const mesh of this.meshes) for (const m of materials(mesh)) (m as Material & { wireframe?: boolean }).wireframe = on;
  }

  /** The poses (and looks: key scale and tint) into every model instance; no allocation. */
  writePoses(poses: Float32Array, looks?: Float32Array): void {
    this.poses = poses;
    this.looks = looks;
    for (const entry of this.models.values()) if (entry.state === 'ready' && entry.count > 0) this.writeEntry(entry, poses, looks);
  }

  /**
   * Runs `draw` with the model meshes showing `poses` from buffers of `own`'s, then gives them
   * their own back (the export's counterpart of InstanceLayer.drawWith).
   */
  drawWith(own: Map<InstancedMesh, { matrices: InstancedBufferAttribute; colors: InstancedBufferAttribute }>,
    poses: Float32Array, looks: Float32Array | undefined, draw: () => void): void {
    const saved: [InstancedMesh, InstancedBufferAttribute, InstancedBufferAttribute | null][] = [];
    for (const mesh of this.meshes) {
      let buffers = own.get(mesh);
      const capacity = mesh.instanceMatrix.count;
      if (buffers === undefined || buffers.matrices.count < capacity) {
        buffers = { matrices: dynamic(new Float32Array(capacity * 16), 16), colors: dynamic(new Float32Array(capacity * 3), 3) };
        own.set(mesh, buffers);
      }
      saved.push([mesh, mesh.instanceMatrix, mesh.instanceColor]);
      mesh.instanceMatrix = buffers.matrices;
      if (mesh.instanceColor) mesh.instanceColor = buffers.colors;
    }
    const keptPoses = this.poses, keptLooks = this.looks;
    try {
      this.writePoses(poses, looks);
      draw();
    } finally {
      for (const [mesh, matrices, colors] of saved) {
        mesh.instanceMatrix = matrices;
        mesh.instanceColor = colors;
      }
      this.poses = keptPoses;
      this.looks = keptLooks;
    }
  }

  private writeEntry(entry: Loaded, poses: Float32Array, looks: Float32Array | undefined): void {
    const tint = looks !== undefined && looks.length >= this.objects.length * LOOK_STRIDE;
    for (let slot = 0; slot < entry.count; slot++) {
      const i = entry.objectAt[slot]!;
      const o = this.objects[i]!, po = i * POSE_STRIDE;
      const k = tint ? looks[i * LOOK_STRIDE]! : 1;
      const s = o.scale ?? 1, p = o.pivot;
      // pose · S(k) · T(−s·p) · S(s)
      this.v.fromArray(poses, po);
      this.q.fromArray(poses, po + 3);
      this.s.set(k, k, k);
      this.m.compose(this.v, this.q, this.s);
      this.a.makeScale(s, s, s);
      if (p) this.a.setPosition(-s * p[0], -s * p[1], -s * p[2]);
      this.m.multiply(this.a);
      for (let j = 0; j < entry.parts.length; j++) {
        const mesh = entry.meshes[j]!;
        this.a.multiplyMatrices(this.m, entry.parts[j]!.local);
        this.a.toArray(mesh.instanceMatrix.array, slot * 16);
        if (tint) {
          mesh.instanceColor ??= dynamic(new Float32Array(mesh.instanceMatrix.count * 3), 3);
          const c = mesh.instanceColor.array as Float32Array, l = i * LOOK_STRIDE;
          c[slot * 3] = looks[l + 1]!;
          c[slot * 3 + 1] = looks[l + 2]!;
          c[slot * 3 + 2] = looks[l + 3]!;
        }
      }
    }
    for (const mesh of entry.meshes) {
      mesh.instanceMatrix.needsUpdate = true;
      if (!tint && mesh.instanceColor) {
        mesh.instanceColor.dispose();
        mesh.instanceColor = null;
      }
      if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
    }
  }

  private load(asset: Asset): void {
    const hash = asset.hash;
    this.models.set(hash, { state: 'loading' });
    const bytes = asset.bytes;
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    const loader = new GLTFLoader();
    // Textures through <img> from blob: URLs (the CSP's img-src allows blob:); three's default
    // ImageBitmapLoader fetch()es them, which connect-src 'self' refuses.
    loader.register((parser: GLTFParser) => {
      (parser as unknown as { textureLoader: TextureLoader }).textureLoader = new TextureLoader(parser.options.manager);
      return { name: 'inbetween_texture_loader' };
    });
    // The decoders' module is imported when the first model loads: the command line, which
    // reaches this file through the exports but draws nothing, never imports its `?url` files.
    import('./model-decoders.ts').then(({ withDecoders }) => withDecoders(loader, this.renderer).parseAsync(buffer, '')).then((gltf) => {
      if (this.models.get(hash)?.state !== 'loading') return; // removed meanwhile
      const entry: Loaded & { state: 'ready' } = { state: 'ready', ...partsOf(gltf.scene), meshes: [], objectAt: new Uint32Array(0), count: 0 };
      this.models.set(hash, entry);
      this.assign(entry);
      if (this.poses) this.writeEntry(entry, this.poses, this.looks);
      this.onReady();
    }, (error: unknown) => {
      if (this.models.get(hash)?.state !== 'loading') return;
      this.models.set(hash, { state: 'failed', error: error instanceof Error ? error.message : String(error) });
      this.onReady();
    });
  }

  /** Gives the model's instances to the objects that show it, growing the meshes as needed. */
  private assign(entry: Loaded & { state: 'ready' }): void {
    const hash = [...this.models].find(([, e]) => e === entry)?.[0];
    let count = 0;
    for (let i = 0; i < this.modelOf.length; i++) if (this.modelOf[i] === hash) count++;
    if (entry.objectAt.length < count) entry.objectAt = new Uint32Array(Math.max(16, count * 2));
    let slot = 0;
    for (let i = 0; i < this.modelOf.length; i++) if (this.modelOf[i] === hash) entry.objectAt[slot++] = i;
    entry.count = count;
    if (entry.meshes.length === 0 || entry.meshes[0]!.instanceMatrix.count < count) {
      for (const mesh of entry.meshes) this.group.remove(mesh);
      entry.meshes = entry.parts.map((part, j) => this.makeMesh(part, Math.max(16, count * 2), j));
      for (const mesh of entry.meshes) this.group.add(mesh);
    }
    for (const mesh of entry.meshes) mesh.count = count;
  }

  private makeMesh(part: Part, capacity: number, j: number): InstancedMesh {
    const mesh = new InstancedMesh(part.geometry, part.material, 0);
    mesh.instanceMatrix = dynamic(new Float32Array(capacity * 16), 16);
    mesh.frustumCulled = false; // the poses move every frame
    mesh.name = `model-part-${j}`;
    mesh.layers.enable(EXPORT_LAYER);
    for (const m of materials(mesh)) (m as Material & { wireframe?: boolean }).wireframe = this.wireframe;
    return mesh;
  }

  private free(entry: Loaded): void {
    for (const mesh of entry.meshes) {
      this.group.remove(mesh);
      mesh.dispose();
    }
    for (const part of entry.parts) {
      part.geometry.dispose();
      for (const m of Array.isArray(part.material) ? part.material : [part.material]) m.dispose();
    }
  }
}

/** Every mesh of the parsed scene, with its matrix relative to the scene's root (the model's frame). */
function partsOf(root: Object3D): { parts: Part[]; sphere: Sphere; box: Box3 } {
  root.updateMatrixWorld(true);
  const parts: Part[] = [];
  const box = new Box3();
  root.traverse((node) => {
    if (!(node instanceof Mesh)) return;
    const mesh = node as Mesh;
    parts.push({ geometry: mesh.geometry, material: mesh.material, local: mesh.matrixWorld.clone() });
    mesh.geometry.computeBoundingBox();
    const b = mesh.geometry.boundingBox;
    if (b) box.union(b.clone().applyMatrix4(mesh.matrixWorld));
  });
  if (box.isEmpty()) box.set(new Vector3(), new Vector3());
  return { parts, box, sphere: box.getBoundingSphere(new Sphere()) };
}

function materials(mesh: InstancedMesh): Material[] {
  return Array.isArray(mesh.material) ? mesh.material : [mesh.material];
}

function dynamic(array: Float32Array, size: number): InstancedBufferAttribute {
  const a = new InstancedBufferAttribute(array, size);
  a.setUsage(DynamicDrawUsage);
  return a;
}
