// The part of Draco's npm package (draco3d) glTF Transform needs; it ships no types. The modules
// are handed to glTF Transform as they are, so their contents stay opaque here.
declare module 'draco3d' {
  export interface DracoModuleOptions {
    /** The .wasm's bytes, when the module must not look for the file itself (the browser). */
    wasmBinary?: ArrayBuffer;
  }
  export type DracoModule = Record<string, unknown>;
  export function createDecoderModule(options?: DracoModuleOptions): Promise<DracoModule>;
  export function createEncoderModule(options?: DracoModuleOptions): Promise<DracoModule>;
  const draco3d: { createDecoderModule: typeof createDecoderModule; createEncoderModule: typeof createEncoderModule };
  export default draco3d;
}
