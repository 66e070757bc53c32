// The browser's copy of Draco's .wasm for glTF Transform (decoders.ts): emitted into the build by
// Vite and fetched from the app's own origin (connect-src 'self'), only when the first model is read.
import dracoWasmUrl from 'draco3d/draco_decoder.wasm?url';
import { setDracoWasm } from './decoders.ts';

export function useBundledDecoders(): void {
  setDracoWasm(async () => {
    const response = await fetch(dracoWasmUrl);
    if (!response.ok) throw new Error(`Draco's decoder could not be loaded (${response.status} ${dracoWasmUrl})`);
    return response.arrayBuffer();
  });
}
