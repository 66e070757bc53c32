import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { POSE_STRIDE, SceneMotion, keyArrivalSec, prepareMotion } from './index.ts';
import { SEG_LENGTH, SEG_STRIDE } from './prepared-motion.ts';

const objects = (): SceneObject[] => [
  makeObject([key([0, 0, 0]), key([10, 0, 0]), key([10, 0, 10]), key([0, 5, 10])], 'catmull-rom', 'euler', 'a'),
  makeObject([key([0, 0, 0], { speed: 4 }), key([0, 20, 0], { speed: 4 })], 'linear', 'quaternion', 'b'),
];

describe('SceneMotion', () => {
  it('lasts as long as its longest object and evaluates every object', () => {
    const scene = new SceneMotion(objects());
    expect(scene.count).toBe(2);
    expect(scene.durationSec).toBeCloseTo(Math.max(scene.motion(0).durationSec, 5), 12);
    const out = new Float32Array(2 * POSE_STRIDE);
    scene.evaluate(1e9, out);
    expect(Array.from(out.slice(0, 3))).toEqual([0, 5, 10]);
    expect(Array.from(out.slice(POSE_STRIDE, POSE_STRIDE + 3))).toEqual([0, 20, 0]);
  });

  it('re-prepares only what changed, and gives what a fresh preparation gives', () => {
    const list = objects();
    const scene = new SceneMotion(list);
    const untouched = scene.motion(1);
    const edited = { ...list[0]!, keyframes: list[0]!.keyframes.map((k, i) => (i === 3 ? { ...k, position: [1, 6, 11] as const } : k)) };
    const next = [edited, list[1]!];
    scene.sync(next);
    expect(scene.motion(1)).toBe(untouched);
    const fresh = prepareMotion(edited);
    expect(Array.from(scene.motion(0).pieces)).toEqual(Array.from(fresh.pieces));
    expect(Array.from(scene.motion(0).seg)).toEqual(Array.from(fresh.seg));
    // Only the segments whose shape the moved key touches got new arc-length tables.
    expect(scene.motion(0).rebuiltSegments).toBeLessThan(3);
    expect(scene.motion(0).seg[0 * SEG_STRIDE + SEG_LENGTH]).toBe(prepareMotion(list[0]!).seg[SEG_LENGTH]);
  });

  it('moving one key of a long catmull-rom path rebuilds only the four segments around it', () => {
    const keys = Array.from({ length: 20 }, (_, i) => key([i * 3, Math.sin(i) * 4, Math.cos(i * 0.5) * 6]));
    const object = makeObject(keys, 'catmull-rom', 'euler', 'long');
    const scene = new SceneMotion([object]);
    expect(scene.motion(0).rebuiltSegments).toBe(19);
    const moved = { ...object, keyframes: keys.map((k, i) => (i === 10 ? { ...k, position: [30, 1, 0.5] as const } : k)) };
    scene.sync([moved]);
    expect(scene.motion(0).rebuiltSegments).toBe(4); // segments 8–11 use key 10 or its tangent
    const speedOnly = { ...moved, keyframes: moved.keyframes.map((k, i) => (i === 5 ? { ...k, speed: 7 } : k)) };
    scene.sync([speedOnly]);
    expect(scene.motion(0).rebuiltSegments).toBe(0); // timing changed, shape did not
  });

  it('follows inserts, deletes and reorders by id, and playback picks up edits at once', () => {
    const list = objects();
    const scene = new SceneMotion(list);
    const out = new Float32Array(3 * POSE_STRIDE);
    scene.evaluate(1, out);
    const c = makeObject([key([7, 7, 7])], 'linear', 'euler', 'c');
    scene.sync([list[1]!, c, list[0]!]);
    expect(scene.count).toBe(3);
    scene.evaluate(1, out);
    expect(out[1]).toBeCloseTo(4, 5); // b moved 4 units up in 1 s
    expect(Array.from(out.slice(POSE_STRIDE, POSE_STRIDE + 3))).toEqual([7, 7, 7]);
    scene.sync([c]);
    scene.evaluate(1, out);
    expect(Array.from(out.slice(0, 3))).toEqual([7, 7, 7]);
  });

  it('evaluateObject writes the same pose as evaluate, for that object only', () => {
    const scene = new SceneMotion(objects());
    const a = new Float32Array(2 * POSE_STRIDE), b = new Float32Array(2 * POSE_STRIDE).fill(-1);
    for (const t of [0, 0.7, 2.2, 3.9, 50]) {
      scene.evaluate(t, a);
      scene.evaluateObject(0, t, b);
      expect(Array.from(b.slice(0, POSE_STRIDE))).toEqual(Array.from(a.slice(0, POSE_STRIDE)));
    }
    expect(b[POSE_STRIDE]).toBe(-1);
  });

  it('plays backward as well as forward (hot records reload in both directions)', () => {
    const scene = new SceneMotion(objects());
    const fwd: number[] = [], back: number[] = [];
    const out = new Float64Array(2 * POSE_STRIDE);
    const steps = 200, d = scene.durationSec;
    for (let k = 0; k <= steps; k++) {
      scene.evaluate((d * k) / steps, out);
      fwd.push(out[0]!, out[2]!, out[3]!);
    }
    for (let k = steps; k >= 0; k--) {
      scene.evaluate((d * k) / steps, out);
      back.unshift(out[0]!, out[2]!, out[3]!);
    }
    expect(back).toEqual(fwd);
  });

  it('a hold is written once into the buffer the last frame wrote, and whatever else runs in between, every frame shows what a fresh scene shows', () => {
    // Holds between the keys, a camera (fovAt), a `path` and a `look-at` object beside the typed ones.
    const held = (id: string, dx: number): SceneObject => makeObject(
      [key([dx, 0, 0], { hold: 0.5 }), key([dx + 4, 1, 0], { hold: 1.5, rotation: [0, 90, 0] }), key([dx + 4, 1, 6], { rotation: [30, 0, 10] })],
      'catmull-rom', 'euler', id,
    );
    const base: SceneObject[] = [
      held('h0', 0), held('h1', 10),
      { ...held('p', 20), orientation: { mode: 'path', bank: 0.5 } },
      { ...held('l', 30), orientation: { mode: 'look-at', target: [0, 50, 200], bank: 0 } },
      { ...held('cam', 40), type: 'camera' },
    ];
    // Times anywhere, and often inside one of the three holds (at key 0, at key 1, after the end).
    const first = new SceneMotion(base).motion(0);
    const time = fc.oneof(
      fc.double({ min: 0, max: first.durationSec + 1, noNaN: true }),
      fc.constantFrom(0.25, keyArrivalSec(first, 1) + 0.5, keyArrivalSec(first, 1) + 1.2, first.durationSec + 0.5),
    );
    const op = fc.oneof(
      fc.record({ kind: fc.constant('frame' as const), t: time, other: fc.boolean() }),
      fc.record({ kind: fc.constant('object' as const), i: fc.integer({ min: 0, max: 4 }), t: time, other: fc.boolean() }),
      fc.record({ kind: fc.constant('fov' as const), t: time }),
      fc.record({ kind: fc.constant('edit' as const), i: fc.integer({ min: 0, max: 4 }), hold: fc.double({ min: 0, max: 2, noNaN: true }) }),
    );
    fc.assert(fc.property(fc.array(op, { minLength: 1, maxLength: 40 }), (ops) => {
      let list = base.slice();
      const scene = new SceneMotion(list);
      const a = new Float32Array(list.length * POSE_STRIDE), b = new Float32Array(list.length * POSE_STRIDE);
      for (const o of ops) {
        if (o.kind === 'frame') {
          const out = o.other ? b : a;
          scene.evaluate(o.t, out);
          const fresh = new Float32Array(list.length * POSE_STRIDE);
          new SceneMotion(list).evaluate(o.t, fresh);
          expect(Array.from(out)).toEqual(Array.from(fresh));
        } else if (o.kind === 'object') {
          scene.evaluateObject(o.i, o.t, o.other ? b : a);
        } else if (o.kind === 'fov') {
          expect(scene.fovAt(4, o.t)).toBe(50);
        } else {
          list = list.map((x, i) => (i === o.i ? { ...x, keyframes: x.keyframes.map((k, j) => (j === 1 ? { ...k, hold: o.hold } : k)) } : x));
          scene.sync(list);
        }
      }
    }), { numRuns: 200 });
  });
});
