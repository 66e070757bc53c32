// The decoders glTF Transform needs to read compressed models (issue 15: Draco, meshopt; KTX2
// textures need none, glTF Transform keeps their bytes as they are), for the editor and the
// command line alike. Both are well-kept packages bundled with the app: meshoptimizer's decoder
// carries its wasm inline; Draco's (draco3d) reads its .wasm next to it in Node, and in the browser
// gets the bytes from the app's own origin through `setDracoWasm` (decoder-files.ts), so a model
// never makes the editor fetch anything from elsewhere. Each decoder starts once, on first use.
import { Logger, WebIO, type Document } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { unpartition } from '@gltf-transform/functions';
import type { DracoModule } from 'draco3d/draco_decoder_nodejs.js';
import { MeshoptDecoder } from 'meshoptimizer/decoder';

let dracoWasm: (() => Promise<ArrayBuffer>) | undefined;
let draco: Promise<DracoModule> | undefined;

/** The page says where Draco's .wasm comes from (its own origin); Node needs no call. */
export function setDracoWasm(load: () => Promise<ArrayBuffer>): void {
  dracoWasm = load;
  draco = undefined;
}

function dracoDecoder(): Promise<DracoModule> {
  // Imported when first needed: in the browser it is a chunk of its own, off the start-up path.
  draco ??= (async () => {
    const { default: createDecoderModule } = await import('draco3d/draco_decoder_nodejs.js');
    return createDecoderModule(dracoWasm ? { wasmBinary: await dracoWasm() } : {});
  })();
  // A failed start (the .wasm could not be had) is tried again on the next read.
  draco.catch(() => { draco = undefined; });
  return draco;
}

/**
 * A glTF Transform reader and writer with every extension it knows and the decoders registered.
 * It writes no Draco or meshopt compression (no encoder is bundled): see `dropCompression`.
 */
export async function modelIO(): Promise<WebIO> {
  await MeshoptDecoder.ready;
  return new WebIO()
    .registerExtensions(ALL_EXTENSIONS)
    .registerDependencies({ 'draco3d.decoder': await dracoDecoder(), 'meshopt.decoder': MeshoptDecoder })
    .setLogger(new Logger(Logger.Verbosity.SILENT));
}

/** The compressions a model may use that glTF Transform decodes on reading and could only re-encode on writing. */
export const COMPRESSIONS = ['KHR_draco_mesh_compression', 'EXT_meshopt_compression'] as const;

export const usesCompression = (doc: Document): boolean =>
  doc.getRoot().listExtensionsUsed().some((x) => (COMPRESSIONS as readonly string[]).includes(x.extensionName));

/**
 * Makes `doc` write its geometry plain: the compression extensions go (the data was decoded on
 * reading) and the buffers are joined into one, as a GLB needs (meshopt's fallback buffer is a
 * second one). Re-encoding instead would need the encoders in the app, and Draco's is lossy.
 */
export async function dropCompression(doc: Document): Promise<void> {
  for (const x of doc.getRoot().listExtensionsUsed()) {
    if ((COMPRESSIONS as readonly string[]).includes(x.extensionName)) x.dispose();
  }
  if (doc.getRoot().listBuffers().length > 1) await doc.transform(unpartition());
}
