// What the editor's File ▸ Import model…, Ctrl+I and drop call (and what tests build scenes
// with): the model read and checked (read-model.ts), kept as an asset under its content hash, and
// a new object of type `model` that shows it. Importing a model the scene already holds (same
// bytes) reuses that asset, so 500 copies store it once. The scene given is never changed: the
// caller commits the result as one edit (one undo step), or shows the errors and keeps the scene.
import { sha256Hex } from '../../core/model/sha256.ts';
import { LIMITS } from '../../core/model/schema.ts';
import type { Asset, Keyframe, ObjectId, SceneDocument, SceneObject, Vec3Tuple } from '../../core/model/types.ts';
import { readModel, type ModelFile, type ModelInfo } from './read-model.ts';

export type { ModelFile, ModelInfo } from './read-model.ts';

export interface ImportOptions {
  /** Where the object's one key goes (the view's target). */
  readonly position?: Vec3Tuple;
  /** Set `scale` so the model's largest side is 2 units (default true). */
  readonly fit?: boolean;
  /** The new object's id; a free `model-N` when left out. */
  readonly id?: string;
}

export type ImportResult =
  | {
    readonly ok: true;
    /** The asset the object names: the scene's own where it already held these bytes (`isNew` false). */
    readonly asset: Asset;
    readonly isNew: boolean;
    readonly object: SceneObject;
    readonly info: ModelInfo;
    /** The scene with the object (and, if new, the asset) added: what the caller commits. */
    readonly scene: SceneDocument;
  }
  | { readonly ok: false; readonly errors: readonly string[] };

/** Reads `files` (the model first) and builds the asset and the object for `scene`. */
export async function importModel(scene: SceneDocument, files: readonly ModelFile[], options: ImportOptions = {}): Promise<ImportResult> {
  const read = await readModel(files);
  if (!read.ok) return read;
  const fileName = files[0]?.name ?? 'model';
  const name = clip(read.info.sceneName || baseName(fileName));
  const assets = scene.assets ?? [];
  const hash = sha256Hex(read.glb);
  if (!assets.some((a) => a.hash === hash) && assets.length >= LIMITS.maxAssets) {
    return { ok: false, errors: [`the scene already holds ${LIMITS.maxAssets} models, the most a scene may hold`] };
  }
  const { asset, isNew } = keepAsset(assets, read.glb, clip(fileName), hash);
  const id = options.id ?? freeId(scene.objects, 'model');
  const key: Keyframe = { position: options.position ?? [0, 0, 0], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 };
  const object: SceneObject = {
    id: id as ObjectId, name, type: 'model', interpolation: { path: 'catmull-rom', rotation: 'euler' },
    keyframes: [key], asset: asset.id,
    ...(options.fit !== false && read.info.fitScale !== 1 ? { scale: read.info.fitScale } : {}),
  };
  return {
    ok: true, asset, isNew, object, info: read.info,
    scene: { ...scene, objects: [...scene.objects, object], assets: isNew ? [...assets, asset] : assets },
  };
}

/**
 * The asset for `bytes` among `assets`: the one with the same hash if there is one (dedupe),
 * else a new one whose id is taken from the hash (the same model gets the same id everywhere).
 */
export function keepAsset(assets: readonly Asset[], bytes: Uint8Array, name: string, hash = sha256Hex(bytes)): { asset: Asset; isNew: boolean } {
  const same = assets.find((a) => a.hash === hash);
  if (same) return { asset: same, isNew: false };
  const taken = new Set(assets.map((a) => a.id));
  let id = `asset-${hash.slice(0, 12)}`;
  for (let n = 2; taken.has(id); n++) id = `asset-${hash.slice(0, 12)}-${n}`;
  return { asset: { id, name, hash, bytes }, isNew: true };
}

function freeId(objects: readonly SceneObject[], stem: string): string {
  const taken = new Set(objects.map((o) => o.id as string));
  let n = 1;
  while (taken.has(`${stem}-${n}`)) n++;
  return `${stem}-${n}`;
}

const baseName = (file: string): string => (file.split(/[\\/]/).pop() ?? file).replace(/\.(glb|gltf)$/i, '') || 'Model';
const clip = (s: string): string => s.slice(0, LIMITS.maxNameLength);
