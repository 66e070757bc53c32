// A scene as glTF 2.0: one node and one mesh per object (the editor's primitive, coloured as in the
// editor), and one animation whose translation and rotation channels are sampled from the motion
// engine at t = i / fps, i = 0 … ceil(D · fps), LINEAR. The sampled poses carry everything the
// engine does (arc-length timing, holds, Euler turns past 180°), so any glTF player reproduces the
// motion without knowing our interpolation.
//
// Cost: the scene is evaluated once per frame (core/motion/frames.ts) and the poses are written,
// a block of frames at a time, into the objects' sample arrays, which lie in the one output
// buffer: linear in objects × frames, with the buffer's exact size known (and refused if too
// large) before it is allocated.
import { TYPE_COLOR_HEX } from '../../core/model/colors.ts';
import type { Keyframe, ObjectType, PrimitiveType, SceneDocument, SceneObject } from '../../core/model/types.ts';
import { DEFAULTS, LIMITS } from '../../core/model/schema.ts';
import {
  LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE, POSE_STRIDE, SceneMotion, forEachFrame, keyArrivalSec, planFrames,
} from '../../core/motion/index.ts';
import { TYPE_COLOR } from '../../viewport/colors.ts';
import { primitiveGeometry } from '../../viewport/instances.ts';
import { ARRAY_BUFFER, BufferBuilder, ELEMENT_ARRAY_BUFFER, FLOAT, UNSIGNED_INT, UNSIGNED_SHORT, type GltfJson } from './document.ts';
import { sizeProblem, type GltfFormat } from './limits.ts';

export interface GltfBuildOptions {
  /** The container the parts are meant for (its size limit is checked before the buffer is made); .glb when left out. */
  readonly format?: GltfFormat;
  /** Samples per second; the scene's fps when left out. */
  readonly fps?: number;
  readonly generator?: string;
  readonly animationName?: string;
  /** Width / height of the pictures the file is meant for: a camera's aspectRatio (16:9 when left out). */
  readonly aspect?: number;
}

export interface GltfParts {
  readonly json: GltfJson;
  readonly bin: Uint8Array;
  readonly frameCount: number;
}

/** A build either gives the parts or says, in a sentence with the numbers, why it was refused. */
export type GltfBuild = { readonly ok: true; readonly parts: GltfParts } | { readonly ok: false; readonly message: string };

/** The frames gathered before they are written out per object (see buildGltf), within BLOCK_BYTES. */
const MAX_BLOCK_FRAMES = 32;
const BLOCK_BYTES = 48 * 2 ** 20;

/**
 * Bytes of JSON per object at least, besides its name and id (node, mesh, 2 samplers, 2 channels,
 * 2 accessors, 2 views: about 1,100 in practice). A lower bound, so the check before allocating
 * never refuses a file that fits; the container checks the exact JSON again.
 */
const MIN_JSON_BYTES_PER_OBJECT = 800;

/** three.js reads hex colours as sRGB; glTF's baseColorFactor is linear. */
function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

function colorFactor(hex: number): number[] {
  const r = (hex >> 16) & 255;
  const g = (hex >> 8) & 255;
  const b = hex & 255;
  return [r, g, b].map((c) => Math.round(srgbToLinear(c / 255) * 1e6) / 1e6).concat(1);
}

/**
 * Version 2's per-key scale: a uniform VEC3 `scale` channel, sampled like translation, for the
 * objects with a key that sets a scale (the others keep the default scale 1 and get no channel).
 */
function sampleScales(motion: SceneMotion, frames: number, fps: number): Map<number, Float32Array> {
  const out = new Map<number, Float32Array>();
  if (!motion.hasLooks) return out;
  for (let i = 0; i < motion.count; i++) if (motion.lookKinds(i) & LOOK_SCALE) out.set(i, new Float32Array(frames * 3));
  if (out.size === 0) return out;
  const looks = new Float64Array(motion.count * LOOK_STRIDE);
  for (let f = 0; f < frames; f++) {
    motion.evaluateLooks(f / fps, looks);
    for (const [i, a] of out) a.fill(looks[i * LOOK_STRIDE]!, f * 3, f * 3 + 3);
  }
  return out;
}

/**
 * Version 2's per-key colour, which glTF 2.0 cannot animate without KHR_animation_pointer: kept
 * in the node's extras as the keys' colours with their arrival and departure times, to be
 * interpolated in linear RGB over each travel (docs/export.md). Nothing for objects without.
 */
function colorExtras(motion: SceneMotion, i: number, keys: readonly Keyframe[]): Record<string, unknown> {
  if (!(motion.lookKinds(i) & LOOK_COLOR)) return {};
  const m = motion.motion(i);
  return {
    inbetweenColor: {
      interpolation: 'linear-rgb',
      keys: keys.map((k, j) => {
        const arrival = keyArrivalSec(m, j);
        return { arrival, departure: arrival + k.hold, color: k.color ?? TYPE_COLOR_HEX[motion.motion(i).source.type] };
      }),
    },
  };
}

/** glTF wants a camera's yfov in radians; a file without fov keys has the default 50°. */
function addCamera(json: GltfJson, name: string, keys: readonly Keyframe[], aspect: number | undefined): number {
  json.cameras ??= [];
  json.cameras.push({
    name, type: 'perspective',
    perspective: { yfov: ((keys[0]?.fov ?? DEFAULTS.fovDeg) * Math.PI) / 180, aspectRatio: aspect ?? 16 / 9, znear: CAMERA_NEAR, zfar: CAMERA_FAR },
  });
  return json.cameras.length - 1;
}

/** The viewport's clip planes (viewport/viewport.ts), so a player sees what the editor shows. */
const CAMERA_NEAR = 0.1;
const CAMERA_FAR = 2000;

/**
 * glTF 2.0 cannot animate yfov without KHR_animation_pointer, so the fov track is an extras entry:
 * per key its arrival and departure (s) and the vertical fov (degrees), linear in between (docs/export.md).
 */
function cameraExtras(motion: SceneMotion, i: number, id: string, keys: readonly Keyframe[]): Record<string, unknown> {
  const m = motion.motion(i);
  return {
    inbetweenId: id, inbetweenType: 'camera',
    inbetweenFov: {
      unit: 'degrees', interpolation: 'linear',
      keys: keys.map((k, j) => {
        const arrival = keyArrivalSec(m, j);
        return { arrival, departure: arrival + k.hold, fov: k.fov ?? DEFAULTS.fovDeg };
      }),
    },
  };
}

interface PrimitiveData { position: Float32Array; normal: Float32Array; indices: Uint16Array | Uint32Array }
interface PrimitiveViews { position: number; normal: number; indices: number }
interface PrimitiveAccessors { position: number; normal: number; indices: number }

function primitiveData(type: PrimitiveType): PrimitiveData {
  const geometry = primitiveGeometry(type);
  const position = new Float32Array(geometry.getAttribute('position').array);
  const normal = new Float32Array(geometry.getAttribute('normal').array);
  const index = geometry.getIndex();
  const vertexCount = position.length / 3;
  const source = index ? index.array : Uint32Array.from({ length: vertexCount }, (_, i) => i);
  const indices = vertexCount <= 65535 ? Uint16Array.from(source) : Uint32Array.from(source);
  geometry.dispose();
  return { position, normal, indices };
}

/**
 * Why the time accessor would make an invalid file, or undefined: glTF needs animation input
 * times that strictly increase, and float32 stops telling f / fps from (f + 1) / fps somewhere
 * between 2^23 and 2^24 samples (8.4 and 16.8 million), depending on the fps. The frame cap keeps
 * exports far below that; this checks the array actually written, so no rounding case slips through.
 */
export function timeAccessorProblem(times: Float32Array, fps: number): string | undefined {
  if (times.length === 0) return 'the animation has no samples';
  if (times[0] !== 0) return `sample 0 is at ${times[0]} s, not 0`;
  for (let f = 1; f < times.length; f++) {
    if (!(times[f]! > times[f - 1]!)) {
      return `float32 sample times stop increasing at sample ${f.toLocaleString('en-US')} (${times[f]} s at ${fps} fps): `
        + `glTF times must strictly increase; use a lower fps or a shorter scene`;
    }
  }
  const last = Math.fround((times.length - 1) / fps);
  if (times[times.length - 1] !== last) return `the last sample is at ${times[times.length - 1]} s, not ${last} s`;
  return undefined;
}

/** The loops below skip models first (isModel), so every object they give a mesh is a primitive. */
const primitiveOf = (object: SceneObject): PrimitiveType => object.type as PrimitiveType;
/**
 * A model's node is its wrapper: the path's animation and no mesh. Its own content goes under it
 * afterwards (models-gltf.ts, with glTF Transform), so this build stays synchronous and
 * primitive-only scenes come out exactly as before.
 */
const isModel = (object: SceneObject): boolean => object.type === 'model';

export function buildGltf(scene: SceneDocument, options: GltfBuildOptions = {}): GltfBuild {
  const fps = options.fps ?? scene.fps;
  if (!(Number.isFinite(fps) && fps > 0)) return { ok: false, message: `fps: must be a number above 0 (got ${fps})` };
  const json: GltfJson = {
    asset: { version: '2.0', generator: options.generator ?? 'Inbetween' },
    scene: 0,
    // An empty scene keeps no empty `nodes` array (the validator flags empty arrays).
    scenes: [scene.objects.length > 0 ? { name: 'Scene', nodes: scene.objects.map((_, i) => i) } : { name: 'Scene' }],
  };
  const buffer = new BufferBuilder(json);
  const n = scene.objects.length;
  if (n === 0) return { ok: true, parts: { json, bin: buffer.finish(), frameCount: 0 } };

  const motion = new SceneMotion(scene.objects);
  const plan = planFrames(motion.durationSec, fps, LIMITS.maxFrames, 'samples');
  if (!plan.ok) return { ok: false, message: plan.message };
  const frames = plan.frames;

  const scales = sampleScales(motion, frames, fps);
  // Keys in the order the file has always had them (nodes, meshes, materials, then the buffer's).
  json.nodes = [];
  json.meshes = [];
  json.materials = [];
  // Lay the buffer out: geometry of each type in order of first use, the shared times, then each
  // object's translations and rotations.
  const geometryData = new Map<PrimitiveType, PrimitiveData>();
  const geometryViews = new Map<PrimitiveType, PrimitiveViews>();
  for (const object of scene.objects) {
    if (object.type === 'camera' || isModel(object)) continue;
    const type = primitiveOf(object);
    if (geometryData.has(type)) continue;
    const data = primitiveData(type);
    geometryData.set(type, data);
    geometryViews.set(type, {
      position: buffer.reserve(data.position.byteLength, ARRAY_BUFFER),
      normal: buffer.reserve(data.normal.byteLength, ARRAY_BUFFER),
      indices: buffer.reserve(data.indices.byteLength, ELEMENT_ARRAY_BUFFER),
    });
  }
  const timesView = buffer.reserve(frames * 4);
  const firstSampleView = timesView + 1;
  for (let i = 0; i < n; i++) {
    buffer.reserve(frames * 12);
    buffer.reserve(frames * 16);
  }
  // Version 2: a scale view per object with scale keys, after the contiguous sample views.
  const scaleViews = new Map<number, number>();
  for (const i of scales.keys()) scaleViews.set(i, buffer.reserve(frames * 12));
  let names = 0;
  for (const object of scene.objects) names += 2 * object.name.length + object.id.length; // node and mesh name, id
  const tooLarge = sizeProblem(options.format ?? 'glb', n * MIN_JSON_BYTES_PER_OBJECT + names, buffer.byteLength);
  if (tooLarge !== undefined) {
    return { ok: false, message: `${n.toLocaleString('en-US')} objects × ${frames.toLocaleString('en-US')} samples at ${fps} fps: ${tooLarge}` };
  }
  let bin: Uint8Array;
  try {
    bin = buffer.allocate();
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    return { ok: false, message: `cannot allocate the glTF buffer of ${buffer.byteLength.toLocaleString('en-US')} bytes (${e.message}): use a lower fps or export fewer objects` };
  }
  for (const [i, view] of scaleViews) buffer.write(view, scales.get(i)!);
  for (const [type, data] of geometryData) {
    const views = geometryViews.get(type)!;
    buffer.write(views.position, data.position);
    buffer.write(views.normal, data.normal);
    buffer.write(views.indices, data.indices);
  }

  // Every sample view is a multiple of 4 bytes from a 4-aligned start, so one float view reaches them all.
  const floats = new Float32Array(bin.buffer, bin.byteOffset, bin.byteLength / 4);
  const timesAt = buffer.offset(timesView) / 4;
  const samplesAt = buffer.offset(firstSampleView) / 4;
  const perObject = frames * 7; // 3 translation + 4 rotation floats per sample
  // Frames are gathered in blocks and written object by object: one frame's poses scattered
  // straight into 100,000 sample arrays touch 100,000 pages each (7 KB apart), and the cache and
  // TLB misses cost more than evaluating. A block of B frames writes B samples per object in a row.
  const stride = n * POSE_STRIDE;
  const blockFrames = Math.max(1, Math.min(MAX_BLOCK_FRAMES, Math.floor(BLOCK_BYTES / (stride * 8)), frames));
  const block = new Float64Array(blockFrames * stride);
  const start = new Float64Array(stride);
  const pose = new Float64Array(stride);
  const flush = (first: number, count: number): void => {
    if (first === 0) start.set(block.subarray(0, stride));
    for (let i = 0, o = 0, base = samplesAt; i < n; i++, o += POSE_STRIDE, base += perObject) {
      for (let b = 0, p = o, f = first; b < count; b++, p += stride, f++) {
        const tr = base + f * 3;
        floats[tr] = block[p]!;
        floats[tr + 1] = block[p + 1]!;
        floats[tr + 2] = block[p + 2]!;
        const q = base + frames * 3 + f * 4;
        let sign = 1;
        // Keep neighbouring samples in one hemisphere, so no player takes the long way round.
        if (f > 0 && floats[q - 4]! * block[p + 3]! + floats[q - 3]! * block[p + 4]! + floats[q - 2]! * block[p + 5]! + floats[q - 1]! * block[p + 6]! < 0) sign = -1;
        floats[q] = sign * block[p + 3]!;
        floats[q + 1] = sign * block[p + 4]!;
        floats[q + 2] = sign * block[p + 5]!;
        floats[q + 3] = sign * block[p + 6]!;
      }
    }
  };
  forEachFrame(motion, fps, frames, pose, (f, t) => {
    floats[timesAt + f] = t;
    const slot = f % blockFrames;
    block.set(pose, slot * stride);
    if (slot === blockFrames - 1 || f === frames - 1) flush(f - slot, slot + 1);
  });
  const timeProblem = timeAccessorProblem(floats.subarray(timesAt, timesAt + frames), fps);
  if (timeProblem !== undefined) return { ok: false, message: timeProblem };

  const geometries = new Map<ObjectType, PrimitiveAccessors>();
  const materials = new Map<ObjectType, number>();
  scene.objects.forEach((object, i) => {
    const o = i * POSE_STRIDE;
    const base = {
      name: object.name,
      translation: [start[o]!, start[o + 1]!, start[o + 2]!],
      rotation: [start[o + 3]!, start[o + 4]!, start[o + 5]!, start[o + 6]!],
    };
    if (object.type === 'camera') {
      json.nodes!.push({ ...base, camera: addCamera(json, object.name, object.keyframes, options.aspect), extras: cameraExtras(motion, i, object.id, object.keyframes) });
      return;
    }
    const extras = { inbetweenId: object.id, inbetweenType: object.type, ...colorExtras(motion, i, object.keyframes) };
    if (isModel(object)) {
      json.nodes!.push({ ...base, extras: { ...extras, inbetweenAsset: object.asset } });
      if (scales.has(i)) json.nodes![i]!.scale = Array.from(scales.get(i)!.subarray(0, 3));
      return;
    }
    const type = primitiveOf(object);
    let geometry = geometries.get(type);
    if (geometry === undefined) {
      const views = geometryViews.get(type)!;
      const wide = geometryData.get(type)!.indices instanceof Uint32Array;
      geometry = {
        position: buffer.accessor(views.position, FLOAT, 'VEC3'),
        normal: buffer.accessor(views.normal, FLOAT, 'VEC3'),
        indices: buffer.accessor(views.indices, wide ? UNSIGNED_INT : UNSIGNED_SHORT, 'SCALAR'),
      };
      geometries.set(type, geometry);
    }
    let material = materials.get(type);
    if (material === undefined) {
      json.materials!.push({ name: type, pbrMetallicRoughness: { baseColorFactor: colorFactor(TYPE_COLOR[type]), metallicFactor: 0, roughnessFactor: 1 } });
      material = json.materials!.length - 1;
      materials.set(type, material);
    }
    json.meshes!.push({
      name: object.name,
      primitives: [{ attributes: { POSITION: geometry.position, NORMAL: geometry.normal }, indices: geometry.indices, material }],
    });
    json.nodes!.push({
      ...base,
      mesh: json.meshes!.length - 1,
      extras,
    });
    if (scales.has(i)) json.nodes![i]!.scale = Array.from(scales.get(i)!.subarray(0, 3));
  });

  const input = buffer.accessor(timesView, FLOAT, 'SCALAR');
  const animation: NonNullable<GltfJson['animations']>[number] = { name: options.animationName ?? 'Inbetween', samplers: [], channels: [] };
  for (let i = 0; i < n; i++) {
    animation.samplers.push({ input, output: buffer.accessor(firstSampleView + 2 * i, FLOAT, 'VEC3'), interpolation: 'LINEAR' });
    animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'translation' } });
    animation.samplers.push({ input, output: buffer.accessor(firstSampleView + 2 * i + 1, FLOAT, 'VEC4'), interpolation: 'LINEAR' });
    animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'rotation' } });
    const scaleView = scaleViews.get(i);
    if (scaleView !== undefined) {
      animation.samplers.push({ input, output: buffer.accessor(scaleView, FLOAT, 'VEC3'), interpolation: 'LINEAR' });
      animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'scale' } });
    }
  }
  json.animations = [animation];
  return { ok: true, parts: { json, bin: buffer.finish(), frameCount: frames } };
}
