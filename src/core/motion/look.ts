// Scale and colour over time (version 2, per key `scale` and `color`): prepared per object into a
// small table, evaluated in a pass of its own so the position + orientation loop (evaluate.ts)
// stays exactly as fast as before. Only objects with a key that sets either have a table; the
// rest show scale 1 and their type's colour. Over segment i both are linear in the segment's time
// fraction f = τ / T_i (the fraction Euler rotation uses, SPEC §2), the colour in linear RGB;
// during a hold, before the start and after the end, the key's own values.

import { hexToNumber, srgbToLinear, TYPE_COLOR_HEX } from '../model/colors.ts';
import type { ObjectType, SceneObject } from '../model/types.ts';
import { motionKeys } from '../path/closed-keys.ts';
import { SEG_DURATION, SEG_START, SEG_STRIDE, segmentAt } from './prepared-motion.ts';

/** Numbers per object in a look buffer, and per key in a table: scale, then r, g, b in linear RGB. */
export const LOOK_STRIDE = 4;

/** Which of the two an object's keys set (bits), so bake writes only what the file has. */
export const LOOK_SCALE = 1;
export const LOOK_COLOR = 2;

export interface PreparedLook {
  /** LOOK_SCALE | LOOK_COLOR: what any key of the object sets. */
  readonly kinds: number;
  /** LOOK_STRIDE numbers per key, unset values filled with the defaults. */
  readonly keys: Float64Array;
}

function linearOf(hex: string, out: Float64Array, o: number): void {
  const n = hexToNumber(hex);
  out[o] = srgbToLinear(((n >> 16) & 255) / 255);
  out[o + 1] = srgbToLinear(((n >> 8) & 255) / 255);
  out[o + 2] = srgbToLinear((n & 255) / 255);
}

/** The type's colour in linear RGB, per type (what an object without colour keys shows). */
const TYPE_LINEAR: Readonly<Record<ObjectType, Float64Array>> = {
  cube: new Float64Array(3), sphere: new Float64Array(3), cone: new Float64Array(3), camera: new Float64Array(3), model: new Float64Array(3),
};
for (const t of ['cube', 'sphere', 'cone', 'camera', 'model'] as const) linearOf(TYPE_COLOR_HEX[t], TYPE_LINEAR[t], 0);

/** The object's table, or undefined when no key sets scale or colour. */
export function prepareLook(object: SceneObject): PreparedLook | undefined {
  const keys = motionKeys(object);
  let kinds = 0;
  for (const k of keys) {
    if (k.scale !== undefined) kinds |= LOOK_SCALE;
    if (k.color !== undefined) kinds |= LOOK_COLOR;
  }
  if (kinds === 0) return undefined;
  const table = new Float64Array(LOOK_STRIDE * keys.length);
  const base = TYPE_LINEAR[object.type];
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i]!, o = i * LOOK_STRIDE;
    table[o] = k.scale ?? 1;
    if (k.color !== undefined) linearOf(k.color, table, o + 1);
    else table.set(base, o + 1);
  }
  return { kinds, keys: table };
}

/** Scale 1 and the type's colour: the look of an object without a table. */
export function writeDefaultLook(type: ObjectType, out: Float32Array | Float64Array, o: number): void {
  const c = TYPE_LINEAR[type];
  out[o] = 1;
  out[o + 1] = c[0]!;
  out[o + 2] = c[1]!;
  out[o + 3] = c[2]!;
}

/**
 * Writes scale, r, g, b (linear) at tSec into out[o..o+3]. `seg` and keyCount are the object's
 * prepared timing (prepared-motion.ts). No allocation: a binary search over the segment starts.
 */
export function evaluateLook(look: PreparedLook, seg: Float64Array, keyCount: number, tSec: number, out: Float32Array | Float64Array, o: number): void {
  const t = look.keys;
  const segCount = keyCount - 1;
  let key = 0;
  if (segCount > 0 && tSec >= seg[SEG_START]!) {
    const lo = segmentAt(seg, segCount, tSec);
    const so = lo * SEG_STRIDE;
    const tau = tSec - seg[so + SEG_START]!;
    const duration = seg[so + SEG_DURATION]!;
    if (tau < duration) {
      const f = tau / duration; // > 0 duration: a point segment is never entered
      const a = lo * LOOK_STRIDE, b = a + LOOK_STRIDE;
      out[o] = t[a]! + f * (t[b]! - t[a]!);
      out[o + 1] = t[a + 1]! + f * (t[b + 1]! - t[a + 1]!);
      out[o + 2] = t[a + 2]! + f * (t[b + 2]! - t[a + 2]!);
      out[o + 3] = t[a + 3]! + f * (t[b + 3]! - t[a + 3]!);
      return;
    }
    key = lo + 1;
  }
  const k = key * LOOK_STRIDE;
  out[o] = t[k]!;
  out[o + 1] = t[k + 1]!;
  out[o + 2] = t[k + 2]!;
  out[o + 3] = t[k + 3]!;
}
