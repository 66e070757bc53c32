import { LIMITS } from './schema.ts';
import type { Keyframe, SceneObject } from './types.ts';

/**
 * The first segment that could never end — its keys lie apart but their speeds add up to less than
 * LIMITS.minSpeedSum (T = 2 L / (v_i + v_{i+1}), SPEC §2) — as the index of its second key; −1 if none.
 */
export function neverEndingSegment(keys: readonly Keyframe[]): number {
  for (let i = 1; i < keys.length; i++) {
    const a = keys[i - 1]!, b = keys[i]!;
    if (a.speed + b.speed >= LIMITS.minSpeedSum) continue;
    const p = a.position, q = b.position;
    if (p[0] !== q[0] || p[1] !== q[1] || p[2] !== q[2]) return i;
  }
  return -1;
}

/** The editor's invariant for edits: a message for the first object whose motion could never end. */
export function standstillProblem(objects: readonly SceneObject[], previous: readonly SceneObject[]): string | undefined {
  for (let i = 0; i < objects.length; i++) {
    const o = objects[i]!;
    if (o === previous[i]) continue;
    const k = neverEndingSegment(o.keyframes);
    if (k >= 0) {
      return `Keys ${k} and ${k + 1} of ${o.name} would lie apart with speeds ${o.keyframes[k - 1]!.speed} and `
        + `${o.keyframes[k]!.speed}: the object would never arrive. Give one of them a speed above 0.`;
    }
  }
  return undefined;
}
