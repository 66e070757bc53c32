import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { AnimationMixer, LoopOnce, PerspectiveCamera, Quaternion, Vector3, type AnimationClip, type KeyframeTrack } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../../../test-support/records.ts';
import type { Keyframe, PathInterpolation, SceneDocument, SceneObject } from '../../core/model/types.ts';
import { parseScene } from '../../core/model/validate.ts';
import { POSE_STRIDE, SceneMotion, frameCount } from '../../core/motion/index.ts';
import { demoScene } from '../../app/demo.ts';
import type { GltfJson } from './document.ts';
import { exportGltf, type GltfExportOptions } from './index.ts';

const fixture = (name: string) => join(import.meta.dirname, '..', '..', 'cli', 'fixtures', name);

function fromFixture(name: string): SceneDocument {
  const r = parseScene(readFileSync(fixture(name), 'utf8'));
  if (!r.ok) throw new Error(`${name} must be valid`);
  return r.scene;
}

const key = (position: [number, number, number], rotation: [number, number, number] = [0, 0, 0], speed = 2, hold = 0): Keyframe =>
  ({ ...defaultKeyframe(position), rotation, speed, hold });

function object(id: string, type: SceneObject['type'], path: PathInterpolation, rotation: 'euler' | 'quaternion', keyframes: Keyframe[]): SceneObject {
  return { ...createObject(type, id, `${type} ${id}`, keyframes), interpolation: { path, rotation } };
}

const everyPath = (): SceneDocument => createScene([
  object('a', 'cube', 'linear', 'euler', [key([0, 0, 0]), key([3, 1, 0], [0, 720, 0], 4, 0.3), key([3, 1, 5], [90, 0, 45], 0)]),
  object('b', 'sphere', 'catmull-rom', 'quaternion', [key([-2, 0, 0], [0, 0, 0], 0), key([0, 3, 1], [180, 0, 0], 5), key([2, 0, 2], [0, 270, 0]), key([4, 2, 0])]),
  object('c', 'cone', 'natural', 'euler', [key([0, 0, -3]), key([1, 1, -4], [0, 0, 350], 7), key([2, 0, -3]), key([3, 2, -5], [-90, 30, 0], 1, 1)]),
  object('d', 'cube', 'natural', 'quaternion', [key([1, 1, 1], [10, 20, 30])]),
], 30);

const scenes: Record<string, () => SceneDocument> = {
  'the demo fixture': () => fromFixture('demo.inbetween.json'),
  'the editor demo': demoScene,
  'every path type': everyPath,
  'a single-key object': () => createScene([object('only', 'sphere', 'catmull-rom', 'euler', [key([1, 2, 3], [0, 45, 0])])]),
  'an empty scene': () => createScene([]),
  'a camera looking at an object that follows its path': () => fromFixture('camera-orient.inbetween.json'),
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
        expect(nodes.map((n): unknown => n.userData.inbetweenId)).toEqual(doc.objects.map((o) => o.id));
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
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength))) as GltfJson;
    expect(json.animations![0]!.channels.map((c) => c.target.path)).toEqual(
      demoScene().objects.flatMap(() => ['translation', 'rotation']));
    expect(json.animations![0]!.samplers.every((s) => s.interpolation === 'LINEAR')).toBe(true);
    expect(json.nodes!.map((n) => n.name)).toEqual(demoScene().objects.map((o) => o.name));
  });
});

describe('glTF export of cameras (issue 12 §2)', () => {
  for (const format of ['glb', 'gltf'] as const) {
    it(`as .${format}: a perspective camera node (yfov in radians, aspect from the export size) that GLTFLoader plays back as the engine moves it, within 1e-4`, async () => {
      const doc = fromFixture('camera-orient.inbetween.json');
      const motion = new SceneMotion(doc.objects);
      const bytes = exported(doc, { format, aspect: 4 / 3 });
      const report = await validateBytes(bytes);
      expect(report.issues.messages).toEqual([]);
      const gltf = await load(bytes);
      const node = gltf.scene.children[1]!;
      expect(node.userData.inbetweenId).toBe('cam');
      // three puts the camera itself in the node (or as its only child).
      const camera = (node instanceof PerspectiveCamera ? node : node.children[0]) as PerspectiveCamera;
      expect(camera).toBeInstanceOf(PerspectiveCamera);
      expect(camera.fov).toBeCloseTo(30, 4);
      expect(camera.aspect).toBeCloseTo(4 / 3, 6);
      expect((node.userData as { inbetweenFov: { keys: { fov: number }[] } }).inbetweenFov.keys.map((k) => k.fov)).toEqual([30, 60]);
      const mixer = new AnimationMixer(gltf.scene);
      const action = mixer.clipAction(gltf.animations[0]!);
      action.setLoop(LoopOnce, 1);
      action.clampWhenFinished = true; // the last sample at the end, not the first again
      action.play();
      const pose = new Float64Array(doc.objects.length * POSE_STRIDE);
      const p = new Vector3(), q = new Quaternion();
      const length = motion.motion(1).pathLength;
      for (const t of [0, 0.25, 0.9, 1.5, 2]) {
        mixer.setTime(t);
        gltf.scene.updateMatrixWorld(true);
        camera.getWorldPosition(p);
        camera.getWorldQuaternion(q);
        motion.evaluate(t, pose);
        const at = POSE_STRIDE;
        expect(Math.hypot(p.x - pose[at]!, p.y - pose[at + 1]!, p.z - pose[at + 2]!)).toBeLessThan(1e-4 * length);
        const dot = Math.abs(q.x * pose[at + 3]! + q.y * pose[at + 4]! + q.z * pose[at + 5]! + q.w * pose[at + 6]!);
        expect(2 * Math.acos(Math.min(1, dot))).toBeLessThan(1e-4);
      }
    });
  }
});
