// Browser side of the exports: the bytes become a download through a Blob URL. The glTF writer
// itself (io/gltf) knows nothing of the DOM, so the command line shares it.
import { DEFAULTS } from '../core/model/schema.ts';
import type { SceneDocument } from '../core/model/types.ts';
import type { Viewport } from '../viewport/viewport.ts';
import { download } from './files.ts';
import { exportGltf, GLTF_MIME, type GltfExport, type GltfFormat } from './gltf/index.ts';

export type ExportKind = 'glb' | 'gltf' | 'png' | 'video';

/** `scene.inbetween.json` → `scene`, the base name the exports are offered under. */
export function exportBaseName(sceneFileName: string): string {
  const base = sceneFileName.replace(/\.inbetween\.json$|\.json$/i, '');
  return base === '' ? 'scene' : base;
}

/**
 * Offers the glTF as a download and gives its name, or gives why it was refused (nothing downloaded).
 * `aspect` (width / height of the video export's size) is the cameras' aspectRatio. A scene with
 * models goes through glTF Transform (asynchronous, as the command line's export-gltf), which
 * carries each model's content; its code loads only then, as a chunk of its own.
 */
export async function downloadGltf(
  doc: SceneDocument, baseName: string, format: GltfFormat, aspect?: number,
): Promise<{ ok: true; name: string } | { ok: false; message: string }> {
  let result: GltfExport;
  try {
    result = doc.objects.some((o) => o.type === 'model')
      ? await (await import('./gltf/models-gltf.ts')).exportGltfWithModels(doc, { format, aspect })
      : exportGltf(doc, { format, aspect });
  } catch (e) { // the chunk did not load (the app was updated or went offline meanwhile)
    result = { ok: false, message: `the model exporter did not load (${e instanceof Error ? e.message : String(e)})` };
  }
  if (!result.ok) return { ok: false, message: `The glTF was not exported: ${result.message}.` };
  const name = `${baseName}.${format}`;
  download(new Blob([result.bytes as BlobPart], { type: GLTF_MIME[format] }), name);
  return { ok: true, name };
}

/**
 * The current view as PNG, drawn as an export: the view's size and camera, the poses at `timeSec`
 * (the playhead), objects only, grid and axes when the scene's `exportHelpers` is on. It is drawn
 * off the screen (viewport/offscreen.ts), so the view itself is not touched.
 */
export async function viewImage(viewport: Viewport, doc: SceneDocument, timeSec: number): Promise<Blob> {
  const live = viewport.renderer.domElement;
  const offscreen = viewport.offscreen({
    width: live.width, height: live.height, background: doc.background ?? DEFAULTS.background,
    showGridAndAxes: doc.exportHelpers ?? DEFAULTS.exportHelpers, keepDrawingBuffer: true,
  });
  try {
    offscreen.render(viewport.cameraView, timeSec);
    return await new Promise<Blob>((resolve, reject) => {
      offscreen.canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the canvas gave no image'))), 'image/png');
    });
  } finally {
    offscreen.dispose();
  }
}
