// The longest scene (LIMITS.maxDurationSec): checked on a file's JSON by the validator, and on
// each edit by the editor. Speeds of 1e-6 make objects that last about 1e9 s, which no timeline,
// frame loop, bake or float32 glTF time can hold.
import { isClosed } from '../path/closed-keys.ts';
import { durationBeyondSec, TimingBuffers } from '../timing/duration.ts';
import type { Report } from './check-fields.ts';
import { isPlainObject } from './check-fields.ts';
import { pinnedTiming } from './pin-check.ts';
import { DEFAULTS, keyframeSchema, LIMITS } from './schema.ts';
import type { PathInterpolation, SceneObject } from './types.ts';

/** "1.2e9 s" for huge numbers, "86,400.1 s" near the limit (rounded up, so it never reads as the limit itself). */
export function formatLongSec(sec: number): string {
  if (sec >= 1e6) return `${sec.toExponential(1).replace('e+', 'e')} s`;
  return `${(Math.ceil(sec * 10) / 10).toLocaleString('en', { maximumFractionDigits: 1 })} s`;
}

const LIMIT_TEXT = `${LIMITS.maxDurationSec.toLocaleString('en')} s (${LIMITS.maxDurationSec / 3600} h)`;

/** `1.2e9 s; a scene may last at most 86,400 s (24 h)…`, after "lasts" or "would last". */
export const overLimitText = (sec: number): string =>
  `${formatLongSec(sec)}; a scene may last at most ${LIMIT_TEXT}: give it higher speeds or shorter holds`;

const buffers = new TimingBuffers();

/** The object's duration when it is over the limit, else undefined. */
export function objectTooLongSec(o: SceneObject): number | undefined {
  const pinned = pinnedTiming(o);
  if (pinned !== undefined) return pinned.durationSec > LIMITS.maxDurationSec ? pinned.durationSec : undefined;
  const keys = o.keyframes;
  buffers.reserve(keys.length);
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i]!;
    buffers.positions.set(k.position, 3 * i);
    buffers.tangentScales[i] = k.tangent;
    buffers.speeds[i] = k.speed;
    buffers.holds[i] = k.hold;
  }
  const sec = durationBeyondSec(buffers.input(o.interpolation.path, keys.length, isClosed(o)), LIMITS.maxDurationSec);
  return sec > LIMITS.maxDurationSec ? sec : undefined;
}

/**
 * Checked on the raw JSON, so it is reported alongside any other error. Only objects whose path
 * and keys are valid take part (the others report their own errors), and none with a segment that
 * never ends (checkStandstill reports it).
 */
export function checkDurations(objects: readonly unknown[], base: number, r: Report): void {
  for (let i = 0; i < objects.length; i++) {
    const o: unknown = objects[i];
    const oi = base + i;
    if (!isPlainObject(o)) continue;
    const path = pathOf(o['interpolation']);
    const keys = o['keyframes'];
    if (path === undefined || !Array.isArray(keys) || keys.length > LIMITS.maxKeyframesPerObject) continue;
    if (keys.some((k) => isPlainObject(k) && k['time'] !== undefined)) continue; // checkPins, with the solved speeds
    const closed = closedRaw(o) && keys.length >= 2;
    if (!readKeys(keys, closed)) continue;
    const sec = durationBeyondSec(buffers.input(path, keys.length, closed), LIMITS.maxDurationSec);
    if (sec > LIMITS.maxDurationSec) r.add(`objects[${oi}]`, `lasts ${overLimitText(sec)}`);
  }
}

const PATHS: readonly string[] = ['linear', 'catmull-rom', 'natural', 'centripetal'];

/** `interpolation.closed` is true in the raw JSON (its own check reports any other value). */
export const closedRaw = (o: unknown): boolean =>
  isPlainObject(o) && isPlainObject(o['interpolation']) && o['interpolation']['closed'] === true;

function pathOf(interpolation: unknown): PathInterpolation | undefined {
  if (interpolation === undefined) return DEFAULTS.path;
  if (!isPlainObject(interpolation)) return undefined;
  const p = interpolation['path'] ?? DEFAULTS.path;
  return typeof p === 'string' && PATHS.includes(p) ? p as PathInterpolation : undefined;
}

/** Fills the buffers from raw keys; false when a key is not valid or a segment (the closing one too) never ends. */
function readKeys(keys: readonly unknown[], closed: boolean): boolean {
  buffers.reserve(keys.length);
  const { positions, tangentScales, speeds, holds } = buffers;
  for (let i = 0; i < keys.length; i++) {
    const k: unknown = keys[i];
    if (!isPlainObject(k)) return false;
    const p = k['position'];
    if (!Array.isArray(p) || p.length !== 3) return false;
    for (let a = 0; a < 3; a++) {
      const c: unknown = p[a];
      if (typeof c !== 'number' || !(Math.abs(c) <= LIMITS.maxCoordinate)) return false;
      positions[3 * i + a] = c;
    }
    const speed = inRange(k['speed'] ?? DEFAULTS.speed, KEY.speed.max);
    const tangent = inRange(k['tangent'] ?? DEFAULTS.tangent, KEY.tangent.max);
    const hold = inRange(k['hold'] ?? DEFAULTS.hold, KEY.hold.max);
    if (speed === undefined || tangent === undefined || hold === undefined) return false;
    speeds[i] = speed;
    tangentScales[i] = tangent;
    holds[i] = hold;
    if (i > 0 && speeds[i - 1]! + speed < LIMITS.minSpeedSum && !samePoint(positions, i, i - 1)) return false;
  }
  const last = keys.length - 1;
  return !closed || speeds[last]! + speeds[0]! >= LIMITS.minSpeedSum || samePoint(positions, last, 0);
}

const KEY = keyframeSchema.fields;

const inRange = (v: unknown, max: number): number | undefined =>
  typeof v === 'number' && v >= 0 && v <= max ? v : undefined;

const samePoint = (p: Float64Array, i: number, j: number): boolean =>
  p[3 * i] === p[3 * j] && p[3 * i + 1] === p[3 * j + 1] && p[3 * i + 2] === p[3 * j + 2];

/**
 * Objects with pinned keys, once the scene is otherwise valid: the first pin each cannot meet, at
 * that key's `time`, else its duration from the solved speeds against the limit.
 */
export function checkPins(objects: readonly SceneObject[], base: number, r: Report): void {
  objects.forEach((o, i) => {
    const oi = base + i;
    const pinned = pinnedTiming(o);
    if (pinned === undefined) return;
    if (pinned.problem !== undefined) r.add(`objects[${oi}].keyframes[${pinned.problem.key}].time`, pinned.problem.message);
    else if (pinned.durationSec > LIMITS.maxDurationSec) r.add(`objects[${oi}]`, `lasts ${overLimitText(pinned.durationSec)}`);
  });
}
