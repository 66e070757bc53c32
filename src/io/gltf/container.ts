// glTF 2.0 containers: a binary .glb (header, JSON chunk padded with spaces, BIN chunk padded with
// zeros, both to 4 bytes; glTF 2.0 §4.4) or a .gltf whose one buffer is an embedded base64 data URI.
import type { GltfJson } from './document.ts';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a; // 'JSON'
const CHUNK_BIN = 0x004e4942; // 'BIN\0'

const pad4 = (n: number): number => (n + 3) & ~3;

export function packGlb(json: GltfJson, bin: Uint8Array): Uint8Array {
  const doc: GltfJson = json.buffers?.length ? { ...json, buffers: [{ byteLength: bin.byteLength }] } : json;
  const jsonBytes = new TextEncoder().encode(JSON.stringify(doc));
  const jsonLength = pad4(jsonBytes.byteLength);
  const binLength = bin.byteLength > 0 ? pad4(bin.byteLength) : 0;
  const total = 12 + 8 + jsonLength + (binLength > 0 ? 8 + binLength : 0);
  const out = new Uint8Array(total);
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
  return out;
}

export function embeddedGltf(json: GltfJson, bin: Uint8Array): string {
  const doc: GltfJson = json.buffers?.length
    ? { ...json, buffers: [{ byteLength: bin.byteLength, uri: `data:application/octet-stream;base64,${base64(bin)}` }] }
    : json;
  return `${JSON.stringify(doc, null, 1)}\n`;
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
