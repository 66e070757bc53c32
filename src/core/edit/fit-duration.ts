// Edit ▸ Fit to duration… as a pure function (issue 13 §3): scales the speeds of all objects, or of
// the chosen ones, by one factor c so that the animation lasts exactly the seconds asked. Every
// travel time T_i = 2 L_i / (v_i + v_{i+1}) becomes T_i / c and holds stay, so an object lasts
// H + S / c (H its holds, S its travel). The scene lasts the longest object; the smallest c that
// brings every scaled object to the target or under is c = max over them of S / (target − H), and
// then the longest one lasts the target exactly. Pinned keys move with the motion: each pin is set
// to the key's new arrival, so the solver (timing/pins.ts) gives the scaled speeds back. The
// speeds written are rounded to the fewest significant digits that keep the object's duration
// within ROUNDING_SEC of the exact fit (4, not 4.000000000000001, when the factor is 1 by rounding).
import { segmentLengths } from '../model/pin-check.ts';
import { playabilityProblem } from '../model/playable.ts';
import { LIMITS } from '../model/schema.ts';
import type { Keyframe, ObjectId, SceneObject } from '../model/types.ts';
import { hasPins, solvePins } from '../timing/pins.ts';
import { segmentDurationSec } from '../timing/speed-profile.ts';
import type { DocumentStore } from './store.ts';

export type FitResult =
  | { readonly ok: true; readonly objects: readonly SceneObject[]; readonly factor: number }
  | { readonly ok: false; readonly message: string };

/** One object's timing: holds, travel, and the speeds and arrivals the engine uses, from its segments' lengths. */
interface Timing { holds: number; travel: number; speeds: Float64Array; arrivals: Float64Array; maxSpeed: number; lengths: Float64Array }

function timingOf(o: SceneObject): Timing {
  return keyTiming(o.keyframes, segmentLengths(o));
}

function keyTiming(keys: readonly Keyframe[], lengths: Float64Array): Timing {
  const n = keys.length;
  const speeds = new Float64Array(n);
  if (hasPins(keys)) solvePins(keys, lengths, speeds, new Uint8Array(n)); // the document's pins are met
  else for (let i = 0; i < n; i++) speeds[i] = keys[i]!.speed;
  const arrivals = new Float64Array(n);
  let holds = 0, travel = 0, t = 0, maxSpeed = 0;
  for (let i = 0; i < n; i++) {
    arrivals[i] = t;
    holds += keys[i]!.hold;
    t += keys[i]!.hold;
    maxSpeed = Math.max(maxSpeed, speeds[i]!);
    if (i < lengths.length) {
      // A closed path's last segment runs back to key 0, met again at its typed speed (path/closed-keys.ts: never solved for a pin).
      const T = segmentDurationSec(lengths[i]!, speeds[i]!, i + 1 === n ? keys[0]!.speed : speeds[i + 1]!);
      travel += T;
      t += T;
    }
  }
  return { holds, travel, speeds, arrivals, maxSpeed, lengths };
}

/** How much longer than the target an object left alone may be by rounding alone (the pins' 1e-9 s). */
const FIT_TOLERANCE_SEC = 1e-9;
/**
 * How far the rounding of the written speeds may move a scaled object's duration from the exact
 * fit: half the tolerance, so the scene still lasts the target within FIT_TOLERANCE_SEC.
 */
const ROUNDING_SEC = FIT_TOLERANCE_SEC / 2;
/**
 * How far rounding may move one speed: half the last decimal the Speed field shows (four,
 * ui/dom.ts formatNumber), so the field shows what the exact factor gives even where the duration
 * hardly depends on a speed (a segment of almost no length).
 */
const SPEED_ROUNDING = 0.5e-4;

const sec = (s: number): string => `${Number(s.toFixed(3))} s`;

/**
 * The objects with speeds scaled so that the scene lasts `targetSec`. `ids`: the objects to scale
 * (all when undefined); the others keep their timing, and must fit in the target as they are.
 */
export function fitToDuration(objects: readonly SceneObject[], targetSec: number, ids?: ReadonlySet<ObjectId>): FitResult {
  if (!(targetSec > 0 && targetSec <= LIMITS.maxDurationSec)) {
    return { ok: false, message: `The duration must be a number of seconds above 0 and at most ${LIMITS.maxDurationSec} (got ${targetSec}).` };
  }
  const chosen = (o: SceneObject) => ids === undefined || ids.has(o.id);
  const timings = new Map<SceneObject, Timing>();
  let factor = 0;
  let longestFixed = 0;
  for (const o of objects) {
    const t = timingOf(o);
    if (!chosen(o)) {
      longestFixed = Math.max(longestFixed, t.holds + t.travel);
      continue;
    }
    timings.set(o, t);
    if (t.travel === 0) {
      if (t.holds > targetSec) return { ok: false, message: `${o.name} holds for ${sec(t.holds)} and does not move: it cannot last ${sec(targetSec)}.` };
      continue;
    }
    if (!(t.holds < targetSec)) {
      return { ok: false, message: `${o.name} holds for ${sec(t.holds)} in all: it cannot last ${sec(targetSec)}. Shorten its holds.` };
    }
    factor = Math.max(factor, t.travel / (targetSec - t.holds));
  }
  // Within the pins' 1e-9 s: an object that lasts the target exactly (its sum of travel times off
  // by a rounding) is not "longer".
  if (longestFixed > targetSec + FIT_TOLERANCE_SEC) {
    return { ok: false, message: `An object that is not scaled lasts ${sec(longestFixed)}, longer than ${sec(targetSec)}.` };
  }
  if (factor === 0) return { ok: false, message: 'Nothing moves, so no speed can make the animation last longer or shorter.' };
  for (const [o, t] of timings) {
    if (t.maxSpeed * factor > LIMITS.maxSpeed) {
      const shortest = t.holds + (t.travel * t.maxSpeed) / LIMITS.maxSpeed;
      return { ok: false, message: `${o.name} would need a speed of ${Number((t.maxSpeed * factor).toPrecision(4))}, above ${LIMITS.maxSpeed}: it lasts at least ${sec(shortest)}.` };
    }
  }
  const out = objects.map((o) => {
    const t = timings.get(o);
    return t === undefined || t.travel === 0 ? o : scaled(o, t, factor);
  });
  const problem = playabilityProblem(out, objects);
  return problem === undefined ? { ok: true, objects: out, factor } : { ok: false, message: problem };
}

/** Typed speeds × c (rounded, see roundedSpeeds); pins at the arrivals of the scaled motion (holds unchanged, travel / c). */
function scaled(o: SceneObject, t: Timing, c: number): SceneObject {
  const keys = o.keyframes;
  let arrival = 0;
  const next: Keyframe[] = keys.map((k, i) => {
    if (i > 0) arrival += keys[i - 1]!.hold + (t.arrivals[i]! - t.arrivals[i - 1]! - keys[i - 1]!.hold) / c;
    const speed = Math.min(LIMITS.maxSpeed, k.speed * c);
    return k.time === undefined ? { ...k, speed } : { ...k, speed, time: i === 0 ? 0 : arrival };
  });
  return { ...o, keyframes: roundedSpeeds(next, t.lengths) };
}

const lasts = (t: Timing): number => t.holds + t.travel;

/**
 * The keys with their speeds at the fewest significant digits (the same count for every key of
 * the object, 1 to 15) that move no speed by more than SPEED_ROUNDING and the duration by no more
 * than ROUNDING_SEC; the keys as they are when no count does (a double needs up to 17 digits). The
 * duration is the engine's: pins solved.
 */
function roundedSpeeds(keys: readonly Keyframe[], lengths: Float64Array): readonly Keyframe[] {
  const exact = lasts(keyTiming(keys, lengths));
  digits: for (let digits = 1; digits <= 15; digits++) {
    let changed = false;
    const rounded: Keyframe[] = [];
    for (const k of keys) {
      const speed = Math.min(LIMITS.maxSpeed, Number(k.speed.toPrecision(digits)));
      if (!(Math.abs(speed - k.speed) <= SPEED_ROUNDING)) continue digits;
      changed ||= speed !== k.speed;
      rounded.push(speed === k.speed ? k : { ...k, speed });
    }
    if (!changed) return keys;
    if (Math.abs(lasts(keyTiming(rounded, lengths)) - exact) <= ROUNDING_SEC) return rounded;
  }
  return keys;
}

/**
 * Fit to duration as one transaction (one undo step) on the store; returns the message when it
 * cannot be done (nothing changes then), for the dialog to show beside its field.
 */
export function fitToDurationCommand(store: DocumentStore, targetSec: number, ids?: ReadonlySet<ObjectId>): string | undefined {
  const r = fitToDuration(store.doc.objects, targetSec, ids);
  if (!r.ok) return r.message;
  store.transact('Fit to duration', (d) => {
    r.objects.forEach((o, i) => {
      if (o !== store.doc.objects[i]) d.update(o.id, () => o);
    });
  });
  return store.refusal;
}
