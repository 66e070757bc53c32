// What a glTF file can hold, checked before the bytes are made (docs/export.md § Limits).

/** A .glb states its total length in a uint32 (glTF 2.0 §4.4.3). */
export const GLB_MAX_BYTES = 2 ** 32 - 1;

/**
 * A .gltf is one JSON text with the buffer as base64 inside; V8 (Chromium and Node) cannot make a
 * string longer than 2^29 − 24 characters, so the whole text must stay under it.
 */
export const GLTF_MAX_CHARS = 2 ** 29 - 24;

export type GltfFormat = 'glb' | 'gltf';

export const DATA_URI = 'data:application/octet-stream;base64,';

/** Characters of base64 text for n bytes. */
export const base64Length = (n: number): number => 4 * Math.ceil(n / 3);

const count = (n: number): string => n.toLocaleString('en-US');

/**
 * Why a file of `binBytes` of buffer and about `jsonBytes` of JSON cannot be made in `format`, or
 * undefined. Checked before the buffer is allocated (with an estimate of the JSON) and again on
 * the exact JSON when the container is written.
 */
export function sizeProblem(format: GltfFormat, jsonBytes: number, binBytes: number): string | undefined {
  if (format === 'gltf') {
    const chars = jsonBytes + base64Length(binBytes);
    return chars > GLTF_MAX_CHARS
      ? `the .gltf would be ${count(chars)} characters of text (a ${count(binBytes)}-byte buffer as base64), more than the ${count(GLTF_MAX_CHARS)} a JavaScript string can hold: export .glb instead, or use a lower fps`
      : undefined;
  }
  const total = 12 + 8 + Math.ceil(jsonBytes / 4) * 4 + (binBytes > 0 ? 8 + Math.ceil(binBytes / 4) * 4 : 0);
  return total > GLB_MAX_BYTES
    ? `the .glb would be ${count(total)} bytes, more than the ${count(GLB_MAX_BYTES)} its 32-bit length can state: use a lower fps or export fewer objects`
    : undefined;
}
