// A scene as glTF 2.0: one node and one mesh per object (the editor's primitive, coloured as in the
// editor), and one animation whose translation and rotation channels are sampled from the motion
// engine at t = i / fps, i = 0 … ceil(D · fps), LINEAR. The sampled poses carry everything the
// engine does (arc-length timing, holds, Euler turns past 180°), so any glTF player reproduces the
// motion without knowing our interpolation.
import { TYPE_COLOR_HEX } from '../../core/model/colors.ts';
import type { Keyframe, PrimitiveType, SceneDocument } from '../../core/model/types.ts';
import {
  LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE, POSE_STRIDE, SceneMotion, frameCount, keyArrivalSec,
} from '../../core/motion/index.ts';
import { TYPE_COLOR } from '../../viewport/colors.ts';
import { primitiveGeometry } from '../../viewport/instances.ts';
import { ARRAY_BUFFER, BufferBuilder, ELEMENT_ARRAY_BUFFER, type GltfJson } from './document.ts';

export interface GltfBuildOptions {
  /** Samples per second; the scene's fps when left out. */
  readonly fps?: number;
  readonly generator?: string;
  readonly animationName?: string;
}

export interface GltfParts {
  readonly json: GltfJson;
  readonly bin: Uint8Array;
  readonly frameCount: number;
}

/** Frames at t = i / fps for i = 0 … ceil(D · fps), as `inbetween bake` samples (core/motion/frames.ts). */
export function sampleCount(durationSec: number, fps: number): number {
  return frameCount(durationSec, fps);
}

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

interface PrimitiveAccessors { position: number; normal: number; indices: number }

function addGeometry(buffer: BufferBuilder, type: PrimitiveType): PrimitiveAccessors {
  const geometry = primitiveGeometry(type);
  const position = new Float32Array(geometry.getAttribute('position').array);
  const normal = new Float32Array(geometry.getAttribute('normal').array);
  const index = geometry.getIndex();
  const vertexCount = position.length / 3;
  const source = index ? index.array : Uint32Array.from({ length: vertexCount }, (_, i) => i);
  const indices = vertexCount <= 65535 ? Uint16Array.from(source) : Uint32Array.from(source);
  geometry.dispose();
  return {
    position: buffer.accessor(position, 'VEC3', ARRAY_BUFFER),
    normal: buffer.accessor(normal, 'VEC3', ARRAY_BUFFER),
    indices: buffer.accessor(indices, 'SCALAR', ELEMENT_ARRAY_BUFFER),
  };
}

export function buildGltf(scene: SceneDocument, options: GltfBuildOptions = {}): GltfParts {
  const fps = options.fps ?? scene.fps;
  const json: GltfJson = {
    asset: { version: '2.0', generator: options.generator ?? 'Inbetween' },
    scene: 0,
    // An empty scene keeps no empty `nodes` array (the validator flags empty arrays).
    scenes: [scene.objects.length > 0 ? { name: 'Scene', nodes: scene.objects.map((_, i) => i) } : { name: 'Scene' }],
  };
  const buffer = new BufferBuilder(json);
  const n = scene.objects.length;
  if (n === 0) return { json, bin: buffer.finish(), frameCount: 0 };

  const motion = new SceneMotion(scene.objects);
  const frames = sampleCount(motion.durationSec, fps);
  const times = new Float32Array(frames);
  const translations = Array.from({ length: n }, () => new Float32Array(frames * 3));
  const rotations = Array.from({ length: n }, () => new Float32Array(frames * 4));
  const pose = new Float64Array(n * POSE_STRIDE);
  for (let f = 0; f < frames; f++) {
    const t = f / fps;
    times[f] = t;
    motion.evaluate(t, pose);
    for (let i = 0; i < n; i++) {
      const o = i * POSE_STRIDE;
      translations[i]!.set(pose.subarray(o, o + 3), f * 3);
      const q = rotations[i]!;
      let sign = 1;
      // Keep neighbouring samples in one hemisphere, so no player takes the long way round.
      if (f > 0) {
        const p = (f - 1) * 4;
        const dot = q[p]! * pose[o + 3]! + q[p + 1]! * pose[o + 4]! + q[p + 2]! * pose[o + 5]! + q[p + 3]! * pose[o + 6]!;
        if (dot < 0) sign = -1;
      }
      for (let k = 0; k < 4; k++) q[f * 4 + k] = sign * pose[o + 3 + k]!;
    }
  }

  const scales = sampleScales(motion, frames, fps);
  const geometries = new Map<PrimitiveType, PrimitiveAccessors>();
  const materials = new Map<PrimitiveType, number>();
  json.nodes = [];
  json.meshes = [];
  json.materials = [];
  scene.objects.forEach((object, i) => {
    let geometry = geometries.get(object.type);
    if (geometry === undefined) {
      geometry = addGeometry(buffer, object.type);
      geometries.set(object.type, geometry);
    }
    let material = materials.get(object.type);
    if (material === undefined) {
      json.materials!.push({ name: object.type, pbrMetallicRoughness: { baseColorFactor: colorFactor(TYPE_COLOR[object.type]), metallicFactor: 0, roughnessFactor: 1 } });
      material = json.materials!.length - 1;
      materials.set(object.type, material);
    }
    json.meshes!.push({
      name: object.name,
      primitives: [{ attributes: { POSITION: geometry.position, NORMAL: geometry.normal }, indices: geometry.indices, material }],
    });
    const o = i * POSE_STRIDE;
    motion.evaluate(0, pose);
    json.nodes!.push({
      name: object.name,
      mesh: i,
      translation: Array.from(pose.subarray(o, o + 3)),
      rotation: Array.from(pose.subarray(o + 3, o + 7)),
      extras: { inbetweenId: object.id, inbetweenType: object.type, ...colorExtras(motion, i, object.keyframes) },
    });
    if (scales.has(i)) json.nodes![i]!.scale = Array.from(scales.get(i)!.subarray(0, 3));
  });

  const input = buffer.accessor(times, 'SCALAR');
  const animation: NonNullable<GltfJson['animations']>[number] = { name: options.animationName ?? 'Inbetween', samplers: [], channels: [] };
  for (let i = 0; i < n; i++) {
    animation.samplers.push({ input, output: buffer.accessor(translations[i]!, 'VEC3'), interpolation: 'LINEAR' });
    animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'translation' } });
    animation.samplers.push({ input, output: buffer.accessor(rotations[i]!, 'VEC4'), interpolation: 'LINEAR' });
    animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'rotation' } });
    const scale = scales.get(i);
    if (scale !== undefined) {
      animation.samplers.push({ input, output: buffer.accessor(scale, 'VEC3'), interpolation: 'LINEAR' });
      animation.channels.push({ sampler: animation.samplers.length - 1, target: { node: i, path: 'scale' } });
    }
  }
  json.animations = [animation];
  return { json, bin: buffer.finish(), frameCount: frames };
}
