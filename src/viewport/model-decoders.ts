// The decoders three's GLTFLoader needs to draw compressed models (issue 15): Draco meshes, meshopt
// buffers and KTX2/Basis textures. Their files are three's own copies (three/examples/jsm/libs;
// Draco's glTF build, the smaller one), except the Basis transcoder's JavaScript glue: three's
// makes functions from strings, which the CSP forbids, so ours is three's patched to closures
// (vendor/basis, made by `npm run vendor:basis`; its WebAssembly is three's). Vite serves them
// from the app's origin (`?url`: emitted into the build as assets), so a model never makes the
// editor fetch from anywhere else; the page's CSP allows their WebAssembly with
// 'wasm-unsafe-eval' and keeps connect-src 'self'. Each decoder starts on the first model that
// needs it, in a worker of its own (DRACOLoader, KTX2Loader) or inline (meshopt).
import { LoadingManager, type WebGLRenderer } from 'three';
import dracoWasmUrl from 'three/addons/libs/draco/gltf/draco_decoder.wasm?url';
import dracoWrapperUrl from 'three/addons/libs/draco/gltf/draco_wasm_wrapper.js?url';
import basisWasmUrl from 'three/addons/libs/basis/basis_transcoder.wasm?url';
import basisJsUrl from './vendor/basis/basis_transcoder.js?url';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import type { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { KTX2Loader } from 'three/addons/loaders/KTX2Loader.js';

let draco: DRACOLoader | undefined;
let ktx2: KTX2Loader | undefined;

/** KTX2Loader asks for its two files by name under a path; the manager turns them into the emitted URLs. */
const BASIS_PATH = 'inbetween-basis/';
const BASIS_FILES: Readonly<Record<string, string>> = {
  [`${BASIS_PATH}basis_transcoder.js`]: basisJsUrl,
  [`${BASIS_PATH}basis_transcoder.wasm`]: basisWasmUrl,
};

/**
 * Gives `loader` the Draco and meshopt decoders, and the KTX2 transcoder when a renderer is known
 * (it picks the GPU format the transcoder writes). The loaders are shared by every model.
 */
export function withDecoders(loader: GLTFLoader, renderer: WebGLRenderer | undefined): GLTFLoader {
  draco ??= new DRACOLoader().setDecoderPath({ js: dracoWrapperUrl, wasm: dracoWasmUrl });
  loader.setDRACOLoader(draco).setMeshoptDecoder(MeshoptDecoder);
  if (renderer) {
    if (!ktx2) {
      const manager = new LoadingManager();
      manager.setURLModifier((url) => BASIS_FILES[url] ?? url);
      ktx2 = new KTX2Loader(manager).setTranscoderPath(BASIS_PATH).detectSupport(renderer);
    }
    loader.setKTX2Loader(ktx2);
  }
  return loader;
}
