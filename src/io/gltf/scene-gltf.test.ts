import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import type { AnimationClip, KeyframeTrack } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { createObject } from '../../core/model/factory.ts';
import type { Keyframe, PathInterpolation, PrimitiveType, SceneDocument, SceneObject } from '../../core/model/types.ts';
import { parseScene } from '../../core/model/validate.ts';
import { POSE_STRIDE, SceneMotion, frameCount } from '../../core/motion/index.ts';
import { demoScene } from '../../app/demo.ts';
import { exportGltf, type GltfExportOptions } from './index.ts';

const fixture = (name: string) => join(import.meta.dirname, '..', '..', 'cli', 'fixtures', name);

function fromFixture(name: string): SceneDocument {
  const r = parseScene(readFileSync(fixture(name), 'utf8'));
  if (!r.ok) throw new Error(`${name} must be valid`);
  return r.scene;
}

const key = (position: [number, number, number], rotation: [number, number, number] = [0, 0, 0], speed = 2, hold = 0): Keyframe =>
  ({ position, rotation, speed, tangent: 1, hold });

function scene(objects: SceneObject[], fps = 25): SceneDocument {
  return { format: 'inbetween.scene', version: 1, fps, objects };
}

function object(id: string, type: PrimitiveType, path: PathInterpolation, rotation: 'euler' | 'quaternion', keyframes: Keyframe[]): SceneObject {
  return { ...createObject(type, id), name: `${type} ${id}`, interpolation: { path, rotation }, keyframes };
}

const everyPath = (): SceneDocument => scene([
  object('a', 'cube', 'linear', 'euler', [key([0, 0, 0]), key([3, 1, 0], [0, 720, 0], 4, 0.3), key([3, 1, 5], [90, 0, 45], 0)]),
  object('b', 'sphere', 'catmull-rom', 'quaternion', [key([-2, 0, 0], [0, 0, 0], 0), key([0, 3, 1], [180, 0, 0], 5), key([2, 0, 2], [0, 270, 0]), key([4, 2, 0])]),
  object('c', 'cone', 'natural', 'euler', [key([0, 0, -3]), key([1, 1, -4], [0, 0, 350], 7), key([2, 0, -3]), key([3, 2, -5], [-90, 30, 0], 1, 1)]),
  object('d', 'cube', 'natural', 'quaternion', [key([1, 1, 1], [10, 20, 30])]),
], 30);

const scenes: Record<string, () => SceneDocument> = {
  'the demo fixture': () => fromFixture('demo.inbetween.json'),
  'the editor demo': demoScene,
  'every path type': everyPath,
  'a single-key object': () => scene([object('only', 'sphere', 'catmull-rom', 'euler', [key([1, 2, 3], [0, 45, 0])])]),
  'an empty scene': () => scene([]),
};

// GLTFLoader fetches the .gltf's data URI through FileLoader, which reports progress with the
// browser's ProgressEvent; Node 20 has fetch but not that class.
const g = globalThis as { ProgressEvent?: unknown };
g.ProgressEvent ??= class ProgressEvent extends Event {
  readonly lengthComputable: boolean; readonly loaded: number; readonly total: number;
  constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
};

async function load(bytes: Uint8Array) {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new GLTFLoader().parseAsync(buffer, '');
}

/** The file's bytes; the export must not be refused. */
function exported(doc: SceneDocument, options: GltfExportOptions = {}): Uint8Array {
  const r = exportGltf(doc, options);
  if (!r.ok) throw new Error(`refused: ${r.message}`);
  return r.bytes;
}

function track(clip: AnimationClip, name: string): KeyframeTrack {
  const t = clip.tracks.find((k) => k.name === name);
  if (!t) throw new Error(`no track ${name} in ${clip.tracks.map((k) => k.name).join(', ')}`);
  return t;
}

describe('glTF export', () => {
  for (const [label, make] of Object.entries(scenes)) {
    for (const format of ['glb', 'gltf'] as const) {
      it(`${label} as .${format}: the Khronos validator reports no errors and no warnings`, async () => {
        const bytes = exported(make(), { format });
        const report = await validateBytes(bytes);
        expect(report.issues.messages).toEqual([]);
        expect(report.issues.numErrors).toBe(0);
      });
    }
  }

  for (const [label, make] of Object.entries(scenes).filter(([l]) => l !== 'an empty scene')) {
    for (const format of ['glb', 'gltf'] as const) {
      it(`${label} as .${format}: GLTFLoader reads back one node per object and the engine's poses`, async () => {
        const doc = make();
        const motion = new SceneMotion(doc.objects);
        const gltf = await load(exported(doc, { format }));
        expect(gltf.animations).toHaveLength(1);
        const clip = gltf.animations[0]!;
        expect(clip.tracks).toHaveLength(doc.objects.length * 2);
        const frames = frameCount(motion.durationSec, doc.fps);
        const pose = new Float64Array(doc.objects.length * POSE_STRIDE);
        const nodes = gltf.scene.children;
        expect(nodes.map((n) => n.userData.inbetweenId)).toEqual(doc.objects.map((o) => o.id));
        doc.objects.forEach((o, i) => {
          const node = nodes[i]!;
          expect(node.name.replace(/_/g, ' ')).toBe(o.name);
          const position = track(clip, `${node.name}.position`);
          const quaternion = track(clip, `${node.name}.quaternion`);
          expect(position.times.length).toBe(frames);
          expect(quaternion.times.length).toBe(frames);
          const tolerance = Math.max(1e-4 * motion.motion(i).pathLength, 1e-6 * (1 + Math.hypot(...o.keyframes[0]!.position)));
          for (let f = 0; f < frames; f++) {
            expect(position.times[f]).toBe(Math.fround(f / doc.fps));
            motion.evaluate(f / doc.fps, pose);
            const at = i * POSE_STRIDE;
            const d = Math.hypot(position.values[f * 3]! - pose[at]!, position.values[f * 3 + 1]! - pose[at + 1]!, position.values[f * 3 + 2]! - pose[at + 2]!);
            expect(d).toBeLessThanOrEqual(tolerance);
            // Same orientation up to sign: |q · q'| = 1.
            let dot = 0;
            for (let k = 0; k < 4; k++) dot += quaternion.values[f * 4 + k]! * pose[at + 3 + k]!;
            expect(Math.abs(dot)).toBeGreaterThan(1 - 1e-6);
          }
          // Consecutive samples in one hemisphere, so slerp between them takes the short way.
          for (let f = 1; f < frames; f++) {
            let dot = 0;
            for (let k = 0; k < 4; k++) dot += quaternion.values[f * 4 + k]! * quaternion.values[(f - 1) * 4 + k]!;
            expect(dot).toBeGreaterThanOrEqual(0);
          }
        });
      });
    }
  }

  it('samples finer than the scene fps on request, and gives cubes, spheres and cones their editor colours', async () => {
    const doc = everyPath();
    const motion = new SceneMotion(doc.objects);
    const gltf = await load(exported(doc, { fps: 120 }));
    const clip = gltf.animations[0]!;
    expect(clip.tracks[0]!.times.length).toBe(frameCount(motion.durationSec, 120));
    expect(clip.duration).toBeGreaterThanOrEqual(motion.durationSec - 1e-6);
    const colour = (i: number) => {
      const mesh = gltf.scene.children[i] as unknown as { material: { color: { getHexString(): string } } };
      return mesh.material.color.getHexString();
    };
    expect([colour(0), colour(1), colour(2)]).toEqual(['d9453b', '3b6fd9', '3fae4a']);
  });

  it('writes a GLB whose chunks are 4-byte aligned and whose length matches the header', () => {
    const bytes = exported(demoScene());
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    expect(view.getUint32(0, true)).toBe(0x46546c67);
    expect(view.getUint32(8, true)).toBe(bytes.byteLength);
    const jsonLength = view.getUint32(12, true);
    expect(jsonLength % 4).toBe(0);
    expect(view.getUint32(20 + jsonLength, true) % 4).toBe(0);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
    expect(json.animations[0].channels.map((c: { target: { path: string } }) => c.target.path)).toEqual(
      demoScene().objects.flatMap(() => ['translation', 'rotation']));
    expect(json.animations[0].samplers.every((s: { interpolation: string }) => s.interpolation === 'LINEAR')).toBe(true);
    expect(json.nodes.map((n: { name: string }) => n.name)).toEqual(demoScene().objects.map((o) => o.name));
  });
});
