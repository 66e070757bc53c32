// The parts of the glTF 2.0 JSON that Inbetween writes, and a builder that packs typed arrays into
// one binary buffer: every bufferView starts on a 4-byte boundary, every accessor carries min/max
// (required for animation inputs and POSITION, and useful to importers everywhere else).

export interface GltfAccessor {
  bufferView: number;
  componentType: number;
  count: number;
  type: 'SCALAR' | 'VEC3' | 'VEC4';
  min: number[];
  max: number[];
  byteOffset?: number;
}

export interface GltfJson {
  asset: { version: '2.0'; generator: string };
  scene?: number;
  scenes?: { name?: string; nodes?: number[] }[];
  nodes?: { name?: string; mesh?: number; translation?: number[]; rotation?: number[]; scale?: number[]; extras?: Record<string, unknown> }[];
  meshes?: { name?: string; primitives: { attributes: Record<string, number>; indices?: number; material?: number; mode?: number }[] }[];
  materials?: { name?: string; pbrMetallicRoughness: { baseColorFactor: number[]; metallicFactor: number; roughnessFactor: number } }[];
  animations?: {
    name?: string;
    samplers: { input: number; output: number; interpolation: 'LINEAR' | 'STEP' }[];
    channels: { sampler: number; target: { node: number; path: 'translation' | 'rotation' | 'scale' } }[];
  }[];
  accessors?: GltfAccessor[];
  bufferViews?: { buffer: number; byteOffset: number; byteLength: number; target?: number }[];
  buffers?: { byteLength: number; uri?: string }[];
}

export const FLOAT = 5126;
export const UNSIGNED_SHORT = 5123;
export const UNSIGNED_INT = 5125;
export const ARRAY_BUFFER = 34962;
export const ELEMENT_ARRAY_BUFFER = 34963;

const WIDTH = { SCALAR: 1, VEC3: 3, VEC4: 4 } as const;

export class BufferBuilder {
  private readonly chunks: Uint8Array[] = [];
  private length = 0;

  constructor(private readonly json: GltfJson) {}

  /** Adds the data as one bufferView and one accessor over it; returns the accessor index. */
  accessor(data: Float32Array | Uint16Array | Uint32Array, type: GltfAccessor['type'], target?: number): number {
    const width = WIDTH[type];
    const count = data.length / width;
    const min = new Array<number>(width).fill(Infinity);
    const max = new Array<number>(width).fill(-Infinity);
    for (let i = 0; i < data.length; i++) {
      const c = i % width;
      const v = data[i]!;
      if (v < min[c]!) min[c] = v;
      if (v > max[c]!) max[c] = v;
    }
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const views = (this.json.bufferViews ??= []);
    views.push({ buffer: 0, byteOffset: this.length, byteLength: bytes.byteLength, ...(target === undefined ? {} : { target }) });
    this.chunks.push(bytes);
    this.length += bytes.byteLength;
    const padding = (4 - (this.length % 4)) % 4;
    if (padding > 0) {
      this.chunks.push(new Uint8Array(padding));
      this.length += padding;
    }
    const componentType = data instanceof Float32Array ? FLOAT : data instanceof Uint16Array ? UNSIGNED_SHORT : UNSIGNED_INT;
    const accessors = (this.json.accessors ??= []);
    accessors.push({ bufferView: views.length - 1, componentType, count, type, min, max });
    return accessors.length - 1;
  }

  /** The whole buffer; registers it as buffers[0] when it holds anything. */
  finish(): Uint8Array {
    const out = new Uint8Array(this.length);
    let at = 0;
    for (const c of this.chunks) {
      out.set(c, at);
      at += c.byteLength;
    }
    if (this.length > 0) this.json.buffers = [{ byteLength: this.length }];
    return out;
  }
}
