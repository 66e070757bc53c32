// glTF 2.0 containers: a binary .glb (header, JSON chunk padded with spaces, BIN chunk padded with
// zeros, both to 4 bytes; glTF 2.0 §4.4) or a .gltf whose one buffer is an embedded base64 data URI.
import type { GltfJson } from './document.ts';
import { DATA_URI, sizeProblem } from './limits.ts';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a; // 'JSON'
const CHUNK_BIN = 0x004e4942; // 'BIN\0'

// Arithmetic, not `(n + 3) & ~3`: bit operators wrap at 2^31, and a .glb may reach 2^32 − 1 bytes.
const pad4 = (n: number): number => Math.ceil(n / 4) * 4;

function glbLength(jsonBytes: number, binBytes: number): number {
  const binLength = binBytes > 0 ? pad4(binBytes) : 0;
  return 12 + 8 + pad4(jsonBytes) + (binLength > 0 ? 8 + binLength : 0);
}

/** The .glb bytes, or why they cannot be made (too long for a uint32 length, or no memory for them). */
export function glbBytes(json: GltfJson, bin: Uint8Array): { ok: true; bytes: Uint8Array } | { ok: false; message: string } {
  const doc: GltfJson = json.buffers?.length ? { ...json, buffers: [{ byteLength: bin.byteLength }] } : json;
  const jsonBytes = new TextEncoder().encode(JSON.stringify(doc));
  const problem = sizeProblem('glb', jsonBytes.byteLength, bin.byteLength);
  if (problem !== undefined) return { ok: false, message: problem };
  const jsonLength = pad4(jsonBytes.byteLength);
  const binLength = bin.byteLength > 0 ? pad4(bin.byteLength) : 0;
  const total = glbLength(jsonBytes.byteLength, bin.byteLength);
  let out: Uint8Array;
  try {
    out = new Uint8Array(total);
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    return { ok: false, message: `cannot allocate the .glb of ${total.toLocaleString('en-US')} bytes (${e.message}): use a lower fps or export fewer objects` };
  }
  const view = new DataView(out.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  out.set(jsonBytes, 20);
  out.fill(0x20, 20 + jsonBytes.byteLength, 20 + jsonLength);
  if (binLength > 0) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, CHUNK_BIN, true);
    out.set(bin, at + 8); // the padding stays zero
  }
  return { ok: true, bytes: out };
}

/** The .glb bytes; throws RangeError where glbBytes refuses. */
export function packGlb(json: GltfJson, bin: Uint8Array): Uint8Array {
  const r = glbBytes(json, bin);
  if (!r.ok) throw new RangeError(r.message);
  return r.bytes;
}

/**
 * The .gltf text, or why it cannot be made: the JSON is written with an empty uri first, so the
 * full length is known before the (4/3 as large) base64 text is built.
 */
export function embeddedGltfText(json: GltfJson, bin: Uint8Array): { ok: true; text: string } | { ok: false; message: string } {
  if (!json.buffers?.length) return { ok: true, text: `${JSON.stringify(json, null, 1)}\n` };
  const skeleton = `${JSON.stringify({ ...json, buffers: [{ byteLength: bin.byteLength, uri: '' }] }, null, 1)}\n`;
  const problem = sizeProblem('gltf', skeleton.length + DATA_URI.length, bin.byteLength);
  if (problem !== undefined) return { ok: false, message: problem };
  // buffers is the document's last key, so the last empty uri is the buffer's (names are escaped).
  const at = skeleton.lastIndexOf('"uri": ""') + '"uri": "'.length;
  return { ok: true, text: skeleton.slice(0, at) + DATA_URI + base64(bin) + skeleton.slice(at) };
}

/** The .gltf text; throws RangeError past GLTF_MAX_CHARS (callers use embeddedGltfText for the message). */
export function embeddedGltf(json: GltfJson, bin: Uint8Array): string {
  const r = embeddedGltfText(json, bin);
  if (!r.ok) throw new RangeError(r.message);
  return r.text;
}

/** Base64 without Buffer or btoa on one huge string, so it runs in Node and the browser alike. */
export function base64(bytes: Uint8Array): string {
  const abc = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
  const parts: string[] = [];
  let line = '';
  let i = 0;
  for (; i + 2 < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | (bytes[i + 1]! << 8) | bytes[i + 2]!;
    line += abc[n >> 18]! + abc[(n >> 12) & 63]! + abc[(n >> 6) & 63]! + abc[n & 63]!;
    if (line.length >= 8192) {
      parts.push(line);
      line = '';
    }
  }
  const rest = bytes.length - i;
  if (rest === 1) {
    const n = bytes[i]! << 16;
    line += `${abc[n >> 18]!}${abc[(n >> 12) & 63]!}==`;
  } else if (rest === 2) {
    const n = (bytes[i]! << 16) | (bytes[i + 1]! << 8);
    line += `${abc[n >> 18]!}${abc[(n >> 12) & 63]!}${abc[(n >> 6) & 63]!}=`;
  }
  parts.push(line);
  return parts.join('');
}
