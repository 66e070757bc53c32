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
  nodes?: { name?: string; mesh?: number; camera?: number; translation?: number[]; rotation?: number[]; scale?: number[]; extras?: Record<string, unknown> }[];
  /** Version 2: scene cameras (issue 12 §2). */
  cameras?: { name?: string; type: 'perspective'; perspective: { yfov: number; aspectRatio: number; znear: number; zfar?: number } }[];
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

/**
 * The one binary buffer, laid out before anything is written: reserve() places every bufferView
 * (4-byte aligned), so the exact size is known up front and can be refused before allocating;
 * allocate() then makes the buffer once, and the samples are written straight into it (no copy
 * per object, no second copy at the end).
 */
export class BufferBuilder {
  private length = 0;
  private bytes: Uint8Array | undefined;

  constructor(private readonly json: GltfJson) {}

  /** Bytes reserved so far (the buffer's size once allocated). */
  get byteLength(): number {
    return this.length;
  }

  /** Places a bufferView of byteLength bytes; returns its index. */
  reserve(byteLength: number, target?: number): number {
    const views = (this.json.bufferViews ??= []);
    views.push({ buffer: 0, byteOffset: this.length, byteLength, ...(target === undefined ? {} : { target }) });
    this.length += Math.ceil(byteLength / 4) * 4; // not `& ~3`: that wraps past 2^31
    return views.length - 1;
  }

  /** Makes the buffer, zeroed (RangeError if the engine cannot). */
  allocate(): Uint8Array {
    if (this.bytes !== undefined) throw new Error('the glTF buffer is allocated once');
    this.bytes = new Uint8Array(this.length);
    return this.bytes;
  }

  /** A view's first byte in the buffer. */
  offset(view: number): number {
    return this.json.bufferViews![view]!.byteOffset;
  }

  /** Copies data into a reserved view (of exactly its size). */
  write(view: number, data: Float32Array | Uint16Array | Uint32Array): void {
    const v = this.json.bufferViews![view]!;
    if (data.byteLength !== v.byteLength) throw new RangeError(`${data.byteLength} bytes for a view of ${v.byteLength}`);
    this.allocated().set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength), v.byteOffset);
  }

  /**
   * An accessor over a whole view that already holds its data, with min/max taken from it;
   * returns the accessor index.
   */
  accessor(view: number, componentType: typeof FLOAT | typeof UNSIGNED_SHORT | typeof UNSIGNED_INT, type: GltfAccessor['type']): number {
    const v = this.json.bufferViews![view]!;
    const bytes = this.allocated();
    const data = componentType === FLOAT ? new Float32Array(bytes.buffer, bytes.byteOffset + v.byteOffset, v.byteLength / 4)
      : componentType === UNSIGNED_SHORT ? new Uint16Array(bytes.buffer, bytes.byteOffset + v.byteOffset, v.byteLength / 2)
        : new Uint32Array(bytes.buffer, bytes.byteOffset + v.byteOffset, v.byteLength / 4);
    const width = WIDTH[type];
    const min = new Array<number>(width).fill(Infinity);
    const max = new Array<number>(width).fill(-Infinity);
    for (let i = 0; i < data.length; i += width) {
      for (let c = 0; c < width; c++) {
        const x = data[i + c]!;
        if (x < min[c]!) min[c] = x;
        if (x > max[c]!) max[c] = x;
      }
    }
    const accessors = (this.json.accessors ??= []);
    accessors.push({ bufferView: view, componentType, count: data.length / width, type, min, max });
    return accessors.length - 1;
  }

  /** The buffer, complete once every view was written; registers it as buffers[0] when it holds anything. */
  finish(): Uint8Array {
    const bytes = this.bytes ?? this.allocate();
    if (this.length > 0) this.json.buffers = [{ byteLength: this.length }];
    return bytes;
  }

  private allocated(): Uint8Array {
    if (this.bytes === undefined) throw new Error('the glTF buffer is not allocated yet');
    return this.bytes;
  }
}
