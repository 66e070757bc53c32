// The part of Draco's npm package (draco3d) glTF Transform needs; it ships no types. Its decoder
// is imported on its own (the package's main file brings the encoder too). The module is handed
// to glTF Transform as it is, so its contents stay opaque here.
declare module 'draco3d/draco_decoder_nodejs.js' {
  export interface DracoModuleOptions {
    /** The .wasm's bytes, when the module must not look for the file itself (the browser). */
    wasmBinary?: ArrayBuffer;
  }
  export type DracoModule = Record<string, unknown>;
  const createDecoderModule: (options?: DracoModuleOptions) => Promise<DracoModule>;
  export default createDecoderModule;
}

declare module 'draco3d' {
  import type { DracoModule, DracoModuleOptions } from 'draco3d/draco_decoder_nodejs.js';
  const draco3d: {
    createDecoderModule(options?: DracoModuleOptions): Promise<DracoModule>;
    createEncoderModule(options?: DracoModuleOptions): Promise<DracoModule>;
  };
  export default draco3d;
}
