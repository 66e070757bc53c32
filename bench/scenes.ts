// Deterministic scenes for the benchmarks: objects with random keys (a fixed seed), so every run
// measures the same work.

import { createObject, createScene, defaultKeyframe } from '../src/core/model/factory.ts';
import type { Keyframe, ObjectId, PathInterpolation, PrimitiveType, SceneDocument, SceneObject } from '../src/core/model/types.ts';

export function rng(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
}

export function randomObject(index: number, keyCount: number, random: () => number, path: PathInterpolation = 'catmull-rom'): SceneObject {
  const keyframes = Array.from({ length: keyCount }, () => ({
    position: [random() * 80 - 40, random() * 20, random() * 80 - 40] as const,
    rotation: [random() * 360 - 180, random() * 180 - 90, random() * 360 - 180] as const,
    speed: 1 + random() * 9,
    tangent: 1,
    hold: 0,
  }));
  return {
    id: `obj-${index}` as ObjectId,
    name: `Object ${index}`,
    type: (['cube', 'sphere', 'cone'] as const)[index % 3]!,
    interpolation: { path, rotation: 'euler' },
    keyframes,
  };
}

export function randomObjects(count: number, keyCount: number, seed = 1): SceneObject[] {
  const random = rng(seed);
  return Array.from({ length: count }, (_, i) => randomObject(i, keyCount, random));
}

/**
 * `count` objects with two random keys on a straight path, each lasting exactly `durationSec`
 * (both keys at speed = distance / duration): the frame count stays the same whatever the count,
 * so export times compare across scene sizes.
 */
export function fixedDurationObjects(count: number, durationSec: number, seed = 1): SceneObject[] {
  return randomObjects(count, 2, seed).map((o) => {
    const [a, b] = o.keyframes as [SceneObject['keyframes'][number], SceneObject['keyframes'][number]];
    const speed = Math.hypot(b.position[0] - a.position[0], b.position[1] - a.position[1], b.position[2] - a.position[2]) / durationSec;
    return { ...o, interpolation: { ...o.interpolation, path: 'linear' }, keyframes: [{ ...a, speed }, { ...b, speed }] };
  });
}

const TYPES: readonly PrimitiveType[] = ['cube', 'sphere', 'cone'];

/**
 * The scene of `npm run bench:viewport` (bench/page-hooks.ts): n objects of 8 (or keyCount) catmull-rom keys with
 * varied speeds, spread over the grid. Its own seed and generator, so the figures stay comparable
 * with earlier runs.
 */
export function viewportScene(n: number, keyCount = 8): SceneDocument {
  const objects: SceneObject[] = [];
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let i = 0; i < n; i++) {
    const keys: Keyframe[] = [];
    const cx = rnd() * 90 - 45, cz = rnd() * 90 - 45;
    for (let k = 0; k < keyCount; k++) {
      keys.push({ ...defaultKeyframe([cx + rnd() * 10 - 5, rnd() * 8, cz + rnd() * 10 - 5]), speed: 1 + rnd() * 9, rotation: [0, k * 45, 0] });
    }
    objects.push(createObject(TYPES[i % 3] as PrimitiveType, `o-${i}`, `Object ${i}`, keys));
  }
  return createScene(objects);
}
