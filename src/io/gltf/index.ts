// glTF export: `.glb` (binary, the default) or `.gltf` (JSON with the buffer embedded as base64).
// Pure of DOM and Node, so the editor and the command line share it.
import type { SceneDocument } from '../../core/model/types.ts';
import { embeddedGltf, packGlb } from './container.ts';
import { buildGltf, type GltfBuildOptions } from './scene-gltf.ts';

export type GltfFormat = 'glb' | 'gltf';

export interface GltfExportOptions extends GltfBuildOptions {
  readonly format?: GltfFormat;
}

export { buildGltf, sampleCount } from './scene-gltf.ts';
export { embeddedGltf, packGlb } from './container.ts';

/** The exported file's bytes. */
export function exportGltf(scene: SceneDocument, options: GltfExportOptions = {}): Uint8Array {
  const { json, bin } = buildGltf(scene, options);
  return options.format === 'gltf' ? new TextEncoder().encode(embeddedGltf(json, bin)) : packGlb(json, bin);
}

export const GLTF_MIME: Readonly<Record<GltfFormat, string>> = {
  glb: 'model/gltf-binary',
  gltf: 'model/gltf+json',
};
