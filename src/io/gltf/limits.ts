// What a glTF file can hold, checked before the bytes are made (docs/export.md § Limits).

/** A .glb states its total length in a uint32 (glTF 2.0 §4.4.3). */
export const GLB_MAX_BYTES = 2 ** 32 - 1;

/**
 * A .gltf is one JSON text with the buffer as base64 inside; V8 (Chromium and Node) cannot make a
 * string longer than 2^29 − 24 characters, so the whole text must stay under it.
 */
export const GLTF_MAX_CHARS = 2 ** 29 - 24;
