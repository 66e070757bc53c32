// Reading and checking one model (a .glb, or a .gltf with the files it names) with glTF Transform
// (@gltf-transform/core and its extensions): no glTF parser of our own. The result is the model as
// a GLB (what a scene's asset holds, whatever the user dropped) and what it holds, or a list of
// sentences saying why it was refused. Never throws for bad input; the same in the browser and Node.
import { Document, ImageUtils, getBounds, type JSONDocument, type Primitive } from '@gltf-transform/core';
import { locateJsonError } from '../../core/model/json-error.ts';
import { LIMITS } from '../../core/model/schema.ts';
import { dropCompression, modelIO, usesCompression } from './decoders.ts';

/** One file the user gave: a model, or a file that a .gltf names (a .bin, a texture). */
export interface ModelFile {
  readonly name: string;
  readonly bytes: Uint8Array;
}

/** What a model holds, as the object list and `inbetween validate` show it. */
export interface ModelInfo {
  /** Triangles its default scene draws (a mesh used by two nodes counts twice). */
  readonly triangles: number;
  /** Bytes of the GLB kept in the scene. */
  readonly bytes: number;
  readonly nodes: number;
  readonly meshes: number;
  readonly primitives: number;
  readonly materials: number;
  readonly textures: number;
  /** Its own animations: kept in the file, not played (the path drives the model). */
  readonly animations: number;
  readonly skins: number;
  /** Largest texture side in pixels (0 without textures). */
  readonly largestTexture: number;
  readonly extensions: readonly string[];
  /** Bounding box of the default scene, in the model's units. */
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
  /** The uniform scale that makes its largest side 2 units ("Fit to 2 units"), within (0, 1000]. */
  readonly fitScale: number;
  /** The glTF scene's name, or '' (the import names the object after it, else after the file). */
  readonly sceneName: string;
}

export type ModelRead =
  | { readonly ok: true; readonly glb: Uint8Array; readonly info: ModelInfo }
  | { readonly ok: false; readonly errors: readonly string[] };

const refuse = (...errors: string[]): ModelRead => ({ ok: false, errors });
const MB = (n: number) => `${(n / 2 ** 20).toFixed(1)} MB`;

const GLB_MAGIC = 0x46546c67; // "glTF"

/**
 * Reads `files[0]` (the model: .glb or .gltf) with the rest as the files a .gltf may name.
 * The limits of LIMITS (64 MB, 5 million triangles, 8192 px textures) are checked here.
 */
export async function readModel(files: readonly ModelFile[]): Promise<ModelRead> {
  const main = files[0];
  if (main === undefined) return refuse('no file was given');
  if (main.bytes.byteLength > LIMITS.maxModelBytes) {
    return refuse(`${main.name}: the model is ${MB(main.bytes.byteLength)}, more than the ${MB(LIMITS.maxModelBytes)} a model may have`);
  }
  let doc: Document;
  const io = await modelIO().catch((e: unknown) => e instanceof Error ? e : new Error(String(e)));
  if (io instanceof Error) return refuse(`${main.name}: the model decoders could not start (${io.message})`);
  try {
    if (isGlb(main.bytes)) doc = await io.readBinary(main.bytes);
    else {
      const json = parseGltfJson(main);
      if (typeof json === 'string') return refuse(json);
      const missing = missingFiles(json, files);
      if (missing.length > 0) {
        return refuse(`${main.name} refers to ${missing.length === 1 ? 'a file' : 'files'} that ${missing.length === 1 ? 'was' : 'were'} not given: ${missing.join(', ')}. Drop ${missing.length === 1 ? 'it' : 'them'} together with ${main.name}, or export the model as a .glb.`);
      }
      doc = await io.readJSON(json);
    }
  } catch (e) {
    return refuse(`${main.name}: ${readError(e, main.bytes)}`);
  }
  const checked = measure(doc, main.name);
  if (typeof checked === 'string') return refuse(checked);
  let glb: Uint8Array;
  try {
    // A compressed GLB is kept as given: writing it again would decode it (or, for Draco, encode
    // it once more, lossily). A compressed .gltf becomes a GLB of the decoded geometry.
    const compressed = usesCompression(doc);
    if (compressed && isGlb(main.bytes)) glb = main.bytes;
    else {
      if (compressed) await dropCompression(doc);
      glb = await io.writeBinary(doc);
    }
  } catch (e) {
    return refuse(`${main.name}: the model could not be written as a GLB (${e instanceof Error ? e.message : String(e)})`);
  }
  if (glb.byteLength > LIMITS.maxModelBytes) {
    return refuse(`${main.name}: the model is ${MB(glb.byteLength)} as a GLB, more than the ${MB(LIMITS.maxModelBytes)} a model may have`);
  }
  return { ok: true, glb, info: { ...checked, bytes: glb.byteLength } };
}

const isGlb = (b: Uint8Array): boolean =>
  b.byteLength >= 4 && new DataView(b.buffer, b.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;

/** The .gltf's JSON, with the files it names left for missingFiles; or why it is not JSON. */
function parseGltfJson(file: ModelFile): JSONDocument | string {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(file.bytes);
  } catch {
    return `${file.name}: is neither a GLB nor UTF-8 text (a .gltf is JSON text)`;
  }
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    const at = locateJsonError(text);
    return `${file.name}: not valid JSON: ${at === null ? (e instanceof Error ? e.message : String(e)) : `${at.message} at line ${at.line}, column ${at.column}`}`;
  }
  if (typeof json !== 'object' || json === null || Array.isArray(json) || typeof (json as { asset?: unknown }).asset !== 'object') {
    return `${file.name}: is JSON but not glTF (it has no "asset")`;
  }
  return { json: json as JSONDocument['json'], resources: {} };
}

/** The URIs (buffers, images) that are not data: URIs and were not given; the given ones go into `json.resources`. */
function missingFiles(json: JSONDocument, files: readonly ModelFile[]): string[] {
  const byName = new Map<string, Uint8Array>();
  for (const f of files.slice(1)) {
    byName.set(f.name, f.bytes);
    byName.set(f.name.split(/[\\/]/).pop() ?? f.name, f.bytes);
  }
  const missing: string[] = [];
  const refs = [...(json.json.buffers ?? []), ...(json.json.images ?? [])] as { uri?: unknown }[];
  for (const ref of refs) {
    const uri = ref.uri;
    if (typeof uri !== 'string' || uri.startsWith('data:')) continue;
    let name = uri;
    try { name = decodeURIComponent(uri); } catch { /* a bad escape: look for it as written */ }
    const bytes = byName.get(name) ?? byName.get(name.split('/').pop() ?? name);
    if (bytes === undefined) { if (!missing.includes(name)) missing.push(name); }
    else json.resources[uri] = bytes as Uint8Array<ArrayBuffer>;
  }
  return missing;
}

/** glTF Transform's message, in words a user can act on where we know the case. */
function readError(e: unknown, bytes: Uint8Array): string {
  const m = e instanceof Error ? e.message : String(e);
  const required = /Missing required extension, "([^"]+)"/.exec(m);
  if (required) return `it needs the glTF extension ${required[1]}, which Inbetween does not support`;
  if (/dependency|decoder/i.test(m)) return `it is compressed in a way this build cannot decode (${m})`;
  if (isGlb(bytes)) return `not a valid GLB (${m})`;
  return `not a valid glTF (${m})`;
}

type Measured = Omit<ModelInfo, 'bytes'>;

/** Counts what the model holds and checks the limits; a sentence when over one. */
function measure(doc: Document, fileName: string): Measured | string {
  const root = doc.getRoot();
  const problems: string[] = [];
  let largest = 0;
  for (const texture of root.listTextures()) {
    const image = texture.getImage();
    const size = image ? ImageUtils.getSize(image, texture.getMimeType()) : null;
    if (size === null) continue; // a format glTF Transform cannot size (KTX2 is sized by its extension)
    const side = Math.max(size[0], size[1]);
    largest = Math.max(largest, side);
    if (side > LIMITS.maxTextureSize) {
      problems.push(`${fileName}: texture ${JSON.stringify(texture.getName() || texture.getURI() || root.listTextures().indexOf(texture))} is ${size[0]} × ${size[1]} px, larger than the ${LIMITS.maxTextureSize} px a texture may have`);
    }
  }
  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  let triangles = 0;
  scene?.traverse((node) => {
    const mesh = node.getMesh();
    if (mesh) for (const p of mesh.listPrimitives()) triangles += trianglesOf(p);
  });
  if (triangles > LIMITS.maxModelTriangles) {
    problems.push(`${fileName}: the model has ${triangles.toLocaleString('en-US')} triangles, more than the ${LIMITS.maxModelTriangles.toLocaleString('en-US')} a model may have`);
  }
  if (problems.length > 0) return problems.join('\n');
  const box = scene ? getBounds(scene) : { min: [0, 0, 0], max: [0, 0, 0] };
  const finite = [...box.min, ...box.max].every(Number.isFinite);
  const min = (finite ? box.min : [0, 0, 0]) as [number, number, number];
  const max = (finite ? box.max : [0, 0, 0]) as [number, number, number];
  const side = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  return {
    triangles,
    nodes: root.listNodes().length,
    meshes: root.listMeshes().length,
    primitives: root.listMeshes().reduce((n, m) => n + m.listPrimitives().length, 0),
    materials: root.listMaterials().length,
    textures: root.listTextures().length,
    animations: root.listAnimations().length,
    skins: root.listSkins().length,
    largestTexture: largest,
    extensions: root.listExtensionsUsed().map((x) => x.extensionName),
    min, max,
    fitScale: fitScale(side),
    sceneName: scene?.getName() ?? '',
  };
}

/** 2 / the largest side, rounded to 4 significant digits, within the scale field's (0, 1000]. */
export function fitScale(side: number): number {
  if (!(side > 0) || !Number.isFinite(side)) return 1;
  const s = Number((2 / side).toPrecision(4));
  return Math.min(LIMITS.maxScale, Math.max(s, 1e-6));
}

const TRIANGLES = 4, TRIANGLE_STRIP = 5, TRIANGLE_FAN = 6;

function trianglesOf(p: Primitive): number {
  const n = p.getIndices()?.getCount() ?? p.getAttribute('POSITION')?.getCount() ?? 0;
  switch (p.getMode()) {
    case TRIANGLES: return Math.floor(n / 3);
    case TRIANGLE_STRIP: case TRIANGLE_FAN: return Math.max(0, n - 2);
    default: return 0; // points and lines
  }
}
