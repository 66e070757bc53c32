// glTF export of scenes with models: the primitive build (scene-gltf.ts) gives every model object
// a wrapper node that carries the path's animation; glTF Transform then copies each model's
// nodes, meshes, materials and textures in once and hangs a copy of its node tree under each
// wrapper, through a "pivot" node that applies the object's scale and pivot. The copies share the
// meshes, so 500 objects of one model store its mesh once. A model's own animations are not
// exported: the editor does not play them (they stay in the scene file's asset).
import { Document, Node, Skin, type Extension, type WebIO } from '@gltf-transform/core';
import { copyToDocument, unpartition } from '@gltf-transform/functions';
import { encodeBase64 } from '../../core/model/base64.ts';
import type { Asset, SceneDocument, SceneObject } from '../../core/model/types.ts';
import { COMPRESSIONS, dropCompression, modelIO } from '../models/decoders.ts';
import { glbBytes } from './container.ts';
import { sizeProblem } from './limits.ts';
import { buildGltf, type GltfBuildOptions } from './scene-gltf.ts';

export type GltfModelExport =
  | { readonly ok: true; readonly bytes: Uint8Array; readonly frameCount: number }
  | { readonly ok: false; readonly message: string };

/** The scene as glTF with its models' content; for any scene (without models it is the plain build). */
export async function exportGltfWithModels(scene: SceneDocument, options: GltfBuildOptions = {}): Promise<GltfModelExport> {
  const built = buildGltf(scene, options);
  if (!built.ok) return built;
  const packed = glbBytes(built.parts.json, built.parts.bin);
  if (!packed.ok) return packed;
  try {
    const io = await modelIO();
    const doc = await io.readBinary(packed.bytes);
    // readBinary keeps the order of the nodes: node i is object i's (scene-gltf.ts).
    const wrappers = doc.getRoot().listNodes().slice(0, scene.objects.length);
    const assets = new Map((scene.assets ?? []).map((a) => [a.id, a]));
    const roots = new Map<string, Node[]>();
    const used = new Set<string>();
    for (let i = 0; i < scene.objects.length; i++) {
      const object = scene.objects[i]!;
      if (object.type !== 'model' || object.asset === undefined) continue;
      const asset = assets.get(object.asset);
      if (asset === undefined) return { ok: false, message: `objects[${i}].asset: no asset with id ${JSON.stringify(object.asset)}` };
      let modelRoots = roots.get(asset.id);
      if (modelRoots === undefined) {
        modelRoots = await copyModel(io, doc, asset);
        roots.set(asset.id, modelRoots);
      }
      const pivot = pivotNode(doc, object);
      wrappers[i]!.addChild(pivot);
      // The first object takes the copied tree itself, every further one a copy of it.
      const first = !used.has(asset.id);
      used.add(asset.id);
      for (const root of modelRoots) pivot.addChild(first ? root : cloneTree(doc, root));
    }
    // Compressed models (Draco, meshopt) were decoded on reading and are written plain: the
    // export needs no encoder, and whoever reads it no decoder. One buffer, as a GLB needs.
    await dropCompression(doc);
    await doc.transform(unpartition());
    if (options.format === 'gltf') return { ok: true, bytes: await embeddedText(io, doc), frameCount: built.parts.frameCount };
    const bytes = await io.writeBinary(doc);
    return { ok: true, bytes, frameCount: built.parts.frameCount };
  } catch (e) {
    return { ok: false, message: `the models could not be exported: ${e instanceof Error ? e.message : String(e)}` };
  }
}

/** The model's default-scene nodes copied into `doc` (with their meshes, materials, textures, skins). */
async function copyModel(io: WebIO, doc: Document, asset: Asset): Promise<Node[]> {
  const source = await io.readBinary(asset.bytes);
  for (const a of source.getRoot().listAnimations()) a.dispose();
  const scene = source.getRoot().getDefaultScene() ?? source.getRoot().listScenes()[0];
  const roots = scene?.listChildren() ?? [];
  const map = copyToDocument(doc, source, roots);
  // copyToDocument moves the properties, not the extensions that write them: without this a
  // quantized model (KHR_mesh_quantization, which meshopt files use) loses its declaration, and a
  // material extension is not written at all. The compressions are dropped on writing (below).
  for (const x of source.getRoot().listExtensionsUsed()) {
    if ((COMPRESSIONS as readonly string[]).includes(x.extensionName)) continue;
    const copy = doc.createExtension(x.constructor as new (doc: Document) => Extension);
    if (x.isRequired()) copy.setRequired(true);
  }
  return roots.map((r) => map.get(r) as Node);
}

/** Object scale s and pivot p: world = wrapper · T(−s·p) · S(s) · model, so the path drives the pivot. */
function pivotNode(doc: Document, object: SceneObject): Node {
  const s = object.scale ?? 1;
  const p = object.pivot ?? [0, 0, 0];
  const node = doc.createNode(`${object.name} (model)`);
  if (s !== 1) node.setScale([s, s, s]);
  if (p[0] !== 0 || p[1] !== 0 || p[2] !== 0) node.setTranslation([-s * p[0], -s * p[1], -s * p[2]]);
  return node;
}

/** A copy of the node tree sharing meshes and materials; skins get their own, on the copied joints. */
function cloneTree(doc: Document, root: Node): Node {
  const map = new Map<Node, Node>();
  const copy = (node: Node): Node => {
    const c = doc.createNode(node.getName())
      .setTranslation(node.getTranslation()).setRotation(node.getRotation()).setScale(node.getScale())
      .setMesh(node.getMesh()).setCamera(node.getCamera()).setWeights(node.getWeights()).setExtras({ ...node.getExtras() });
    map.set(node, c);
    for (const child of node.listChildren()) c.addChild(copy(child));
    return c;
  };
  const top = copy(root);
  for (const [node, c] of map) {
    const skin = node.getSkin();
    if (skin) c.setSkin(cloneSkin(doc, skin, map));
  }
  return top;
}

function cloneSkin(doc: Document, skin: Skin, map: ReadonlyMap<Node, Node>): Skin {
  const c = doc.createSkin(skin.getName()).setInverseBindMatrices(skin.getInverseBindMatrices());
  const skeleton = skin.getSkeleton();
  if (skeleton) c.setSkeleton(map.get(skeleton) ?? skeleton);
  for (const j of skin.listJoints()) c.addJoint(map.get(j) ?? j);
  return c;
}

/** A .gltf with its buffer and images embedded as data: URIs (self-contained, as the plain export). */
async function embeddedText(io: WebIO, doc: Document): Promise<Uint8Array> {
  const { json, resources } = await io.writeJSON(doc);
  const uriOf = (uri: string, mime: string) => {
    const bytes = resources[uri];
    return bytes === undefined ? uri : `data:${mime};base64,${encodeBase64(bytes)}`;
  };
  for (const b of json.buffers ?? []) if (b.uri !== undefined) b.uri = uriOf(b.uri, 'application/octet-stream');
  for (const img of json.images ?? []) if (img.uri !== undefined) img.uri = uriOf(img.uri, img.mimeType ?? 'application/octet-stream');
  const text = JSON.stringify(json);
  const tooLarge = sizeProblem('gltf', text.length, 0);
  if (tooLarge !== undefined) throw new Error(tooLarge);
  return new TextEncoder().encode(text);
}
