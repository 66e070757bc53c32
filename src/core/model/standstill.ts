import { isClosed } from '../path/closed-keys.ts';
import { LIMITS } from './schema.ts';
import type { Keyframe, SceneObject } from './types.ts';

/**
 * The first segment that could never end — its keys lie apart but their speeds add up to less than
 * LIMITS.minSpeedSum (T = 2 L / (v_i + v_{i+1}), SPEC §2) — as the index of its second key; −1 if none.
 * A closed path's segment from the last key back to key 0 counts too: it is reported as
 * keys.length (its second key is key 0).
 */
export function neverEndingSegment(keys: readonly Keyframe[], closed = false): number {
  const n = keys.length;
  // Two keys closed make one pair twice (0 → 1 → 0): the pair is checked once.
  const last = closed && n >= 3 ? n : n - 1;
  for (let i = 1; i <= last; i++) {
    const a = keys[i - 1]!, b = keys[i % n]!;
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
    const keys = o.keyframes;
    const k = neverEndingSegment(keys, isClosed(o));
    if (k >= 0) {
      // Keys counted from 1, as the keyframe window numbers them.
      const closing = k === keys.length;
      return `Keys ${k} and ${closing ? 1 : k + 1} of ${o.name} would lie apart with speeds ${keys[k - 1]!.speed} and `
        + `${keys[k % keys.length]!.speed}: the object would never arrive${closing ? ' (its closed path runs on from the last key back to the first)' : ''}. `
        + 'Give one of them a speed above 0.';
    }
  }
  return undefined;
}
