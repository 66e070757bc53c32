// What the keyframe window's number fields accept (SPEC §1 ranges). A refused value is never stored.
import { DEFAULTS, LIMITS } from '../model/schema.ts';
import type { Keyframe } from '../model/types.ts';

export type FieldName =
  | 'positionX' | 'positionY' | 'positionZ' | 'rotationX' | 'rotationY' | 'rotationZ'
  | 'speed' | 'tangent' | 'hold' | 'scale'
  | 'roll' | 'fov';

export interface FieldRange {
  readonly min: number;
  readonly max: number;
  /** min itself is refused: (min, max] (a key's scale must stay above 0). */
  readonly exclusiveMin?: boolean;
}

/**
 * Narrower than the file's ±LIMITS.maxCoordinate (1e9), on purpose: a file may hold such values
 * (they are read and kept), but the editor offers only what it can show and edit well. The view
 * draws in float32, which near 1e6 already steps by 1/16 of a unit, so three decimals are no longer
 * what is drawn; and 100 turns each way is more than any key needs, while a typed angle beyond it
 * is almost always a slip that would spin the object hundreds of times between two keys. The
 * ranges are documented in docs/scene-format.md.
 */
export const EDITOR_MAX_POSITION = 1e6;
const EDITOR_MAX_ANGLE = 36_000;

/** Speed, tangent, hold and scale have the file format's ranges (schema LIMITS). */
export const FIELD_RANGES: Readonly<Record<FieldName, FieldRange>> = {
  positionX: { min: -EDITOR_MAX_POSITION, max: EDITOR_MAX_POSITION },
  positionY: { min: -EDITOR_MAX_POSITION, max: EDITOR_MAX_POSITION },
  positionZ: { min: -EDITOR_MAX_POSITION, max: EDITOR_MAX_POSITION },
  rotationX: { min: -EDITOR_MAX_ANGLE, max: EDITOR_MAX_ANGLE },
  rotationY: { min: -EDITOR_MAX_ANGLE, max: EDITOR_MAX_ANGLE },
  rotationZ: { min: -EDITOR_MAX_ANGLE, max: EDITOR_MAX_ANGLE },
  speed: { min: 0, max: LIMITS.maxSpeed },
  tangent: { min: 0, max: LIMITS.maxTangent },
  hold: { min: 0, max: LIMITS.maxHoldSec },
  scale: { min: 0, max: LIMITS.maxScale, exclusiveMin: true },
  roll: { min: -EDITOR_MAX_ANGLE, max: EDITOR_MAX_ANGLE },
  fov: { min: LIMITS.minFovDeg, max: LIMITS.maxFovDeg },
};

/** The keyframe window's Arrive at field: a pin's time in seconds from the start (the file's range). */
export const ARRIVAL_RANGE: FieldRange = { min: 0, max: LIMITS.maxDurationSec };

export type ParsedNumber = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly message: string };

/** Parses what the user typed: a plain decimal number (comma accepted as decimal point) in range. */
export function parseFieldValue(text: string, range: FieldRange): ParsedNumber {
  const trimmed = text.trim().replace(',', '.');
  if (trimmed === '') return { ok: false, message: 'Enter a number' };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(trimmed)) {
    return { ok: false, message: `Not a number: ${text.trim().slice(0, 40)}` };
  }
  const value = Number(trimmed);
  if (range.exclusiveMin === true && !(value > range.min && value <= range.max)) {
    return { ok: false, message: `Must be a number greater than ${range.min} and at most ${range.max}` };
  }
  if (!Number.isFinite(value) || value < range.min || value > range.max) {
    return { ok: false, message: `Must be a number from ${range.min} to ${range.max}` };
  }
  return { ok: true, value: Object.is(value, -0) ? 0 : value };
}

/** A key's value of a keyframe-window field (what the field shows; scale 1, roll 0 and fov 50 where the key sets none). */
export function keyFieldValue(k: Keyframe, field: FieldName): number {
  switch (field) {
    case 'positionX': return k.position[0];
    case 'positionY': return k.position[1];
    case 'positionZ': return k.position[2];
    case 'rotationX': return k.rotation[0];
    case 'rotationY': return k.rotation[1];
    case 'rotationZ': return k.rotation[2];
    case 'speed': return k.speed;
    case 'tangent': return k.tangent;
    case 'hold': return k.hold;
    case 'scale': return k.scale ?? 1;
    case 'roll': return k.roll ?? 0;
    case 'fov': return k.fov ?? DEFAULTS.fovDeg;
  }
}

/** The other direction: the change to key `k` that sets `field` to `v`. */
export function keyPatch(k: Keyframe, field: FieldName, v: number): Partial<Keyframe> {
  const p = k.position;
  const r = k.rotation;
  switch (field) {
    case 'positionX': return { position: [v, p[1], p[2]] };
    case 'positionY': return { position: [p[0], v, p[2]] };
    case 'positionZ': return { position: [p[0], p[1], v] };
    case 'rotationX': return { rotation: [v, r[1], r[2]] };
    case 'rotationY': return { rotation: [r[0], v, r[2]] };
    case 'rotationZ': return { rotation: [r[0], r[1], v] };
    case 'speed': return { speed: v };
    case 'tangent': return { tangent: v };
    case 'hold': return { hold: v };
    case 'scale': return { scale: v };
    case 'roll': return { roll: v };
    case 'fov': return { fov: v };
  }
}
