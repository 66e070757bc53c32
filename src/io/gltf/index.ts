// glTF export: `.glb` (binary, the default) or `.gltf` (JSON with the buffer embedded as base64).
// Pure of DOM and Node, so the editor and the command line share it. An export that cannot be
// made (too many samples, too large a file) is a value with a message, never a throw.
import type { SceneDocument } from '../../core/model/types.ts';
import { embeddedGltfText, glbBytes } from './container.ts';
import type { GltfFormat } from './limits.ts';
import { buildGltf, type GltfBuildOptions } from './scene-gltf.ts';

export type GltfExportOptions = GltfBuildOptions;
export type { GltfFormat } from './limits.ts';

/** The exported file, or the sentence that says why it was refused (with the numbers). */
export type GltfExport =
  | { readonly ok: true; readonly bytes: Uint8Array; readonly frameCount: number }
  | { readonly ok: false; readonly message: string };

export { buildGltf, timeAccessorProblem, type GltfBuild } from './scene-gltf.ts';
export { embeddedGltf, embeddedGltfText, glbBytes, packGlb } from './container.ts';
export { GLB_MAX_BYTES, GLTF_MAX_CHARS, sizeProblem } from './limits.ts';

/**
 * Primitives only (synchronous); a scene with models goes through exportGltfWithModels of
 * ./models-gltf.ts (glTF Transform is asynchronous). It is not re-exported here, so the editor,
 * which imports this module, loads glTF Transform's functions only when it exports models.
 */
export function exportGltf(scene: SceneDocument, options: GltfExportOptions = {}): GltfExport {
  const model = scene.objects.findIndex((o) => o.type === 'model');
  if (model >= 0) return { ok: false, message: `objects[${model}] is a model: its content is exported by exportGltfWithModels` };
  const built = buildGltf(scene, options);
  if (!built.ok) return built;
  const { json, bin, frameCount } = built.parts;
  if (options.format === 'gltf') {
    const text = embeddedGltfText(json, bin);
    return text.ok ? { ok: true, bytes: new TextEncoder().encode(text.text), frameCount } : text;
  }
  const glb = glbBytes(json, bin);
  return glb.ok ? { ok: true, bytes: glb.bytes, frameCount } : glb;
}

export const GLTF_MIME: Readonly<Record<GltfFormat, string>> = {
  glb: 'model/gltf-binary',
  gltf: 'model/gltf+json',
};
