// Keys pinned to a time (version 2 `time`, docs/motion.md#pinned-keys). The typed speeds are the
// shape; each run of keys that ends at a pin gets one common factor c, solved so that the pin holds:
// - the first run is keys 0 … p (the first pinned key p): every speed in it is scaled, so each
//   T_i = 2 L_i / (c (v_i + v_{i+1})) scales as 1/c and c has a closed form;
// - a later run is keys a+1 … b after the previous pin a, whose speed is already fixed by its own
//   run: the segment that leaves a has T_a = 2 L_a / (v_a + c v_{a+1}), the others scale as 1/c;
// - keys after the last pin keep their typed speeds.
// Holds count: the travel time a run must fill is the pin's time minus the previous pin's (or 0)
// minus every hold from the previous pin up to (not including) the pinned key. A run whose speeds
// are all typed 0 has no free speed: it cannot be stretched, and its pin must already hold.
// A pin that needs a speed above LIMITS.maxSpeed, or a speed sum below LIMITS.minSpeedSum, is
// refused with the earliest or latest time that can be reached; it is never approximated.
import { LIMITS } from '../model/schema.ts';
import type { Keyframe } from '../model/types.ts';

export interface PinProblem {
  /** The pinned key that cannot be reached. */
  readonly key: number;
  /** Without location, e.g. `cannot be reached by 3.00 s, the earliest possible is 3.42 s`. */
  readonly message: string;
}

/** A pin is met when the solved travel time is this close (seconds) to the one the pin asks for. */
export const PIN_TOLERANCE_SEC = 1e-9;

export function hasPins(keys: readonly Keyframe[]): boolean {
  for (const k of keys) if (k.time !== undefined) return true;
  return false;
}

/**
 * Writes the speeds used at each key into `speeds` (typed, or solved for the keys of a run that
 * ends at a pin; `solved[i]` is then 1, else 0). `lengths[i]` is segment i's arc length (as
 * prepare computes it). Returns the first pin that cannot be met, after which nothing is solved.
 */
export function solvePins(keys: readonly Keyframe[], lengths: ArrayLike<number>, speeds: Float64Array, solved: Uint8Array): PinProblem | undefined {
  const n = keys.length;
  for (let i = 0; i < n; i++) {
    speeds[i] = keys[i]!.speed;
    solved[i] = 0;
  }
  const t0 = keys[0]?.time;
  if (t0 !== undefined && t0 !== 0) return { key: 0, message: `must be 0 (got ${t0}): the first key is where the motion starts` };
  let anchor = 0; // the previous pinned key (or the start)
  let anchorTime = 0;
  let first = true;
  for (let b = 1; b < n; b++) {
    const pin = keys[b]!.time;
    if (pin === undefined) continue;
    let holds = 0;
    for (let i = anchor; i < b; i++) holds += keys[i]!.hold;
    const travel = pin - anchorTime - holds;
    const problem = solveRun(keys, lengths, speeds, first ? anchor : anchor + 1, anchor, b, travel, anchorTime + holds);
    if (problem !== undefined) return { key: b, message: problem };
    for (let i = first ? anchor : anchor + 1; i <= b; i++) solved[i] = 1;
    anchor = b;
    anchorTime = pin;
    first = false;
  }
  return undefined;
}

/**
 * Scales speeds[from..b] by one factor so that the travel over segments a … b−1 takes `travel`
 * seconds (from = a for the first run, a + 1 after a pin). `offset` is when the travel starts, for
 * the messages. Returns a message when it cannot.
 */
function solveRun(
  keys: readonly Keyframe[], lengths: ArrayLike<number>, speeds: Float64Array,
  from: number, a: number, b: number, travel: number, offset: number,
): string | undefined {
  // f(c) = A / (v_a + c w) + G / c: A and w only when speed v_a is fixed (a later run).
  let A = 0, w = 0, va = 0, G = 0, vmax = 0, cMin = 0;
  for (let i = from; i <= b; i++) vmax = Math.max(vmax, speeds[i]!);
  for (let i = a; i < b; i++) {
    const L = lengths[i]!;
    if (!(L > 0)) continue;
    if (i < from) {
      A = 2 * L;
      va = speeds[i]!;
      w = speeds[i + 1]!;
      if (w > 0) cMin = Math.max(cMin, (LIMITS.minSpeedSum - va) / w);
    } else {
      const sum = speeds[i]! + speeds[i + 1]!;
      G += (2 * L) / sum; // sum > 0: the validator refused typed standstills
      cMin = Math.max(cMin, LIMITS.minSpeedSum / sum);
    }
  }
  const f = (c: number): number => (A > 0 ? A / (va + c * w) : 0) + (G > 0 ? G / c : 0);
  const stretchable = vmax > 0 && (G > 0 || (A > 0 && w > 0));
  if (!stretchable) {
    // No free speed (all typed 0) or no distance: the travel time is what it is.
    const fixed = A > 0 ? A / va : 0;
    if (Math.abs(fixed - travel) <= PIN_TOLERANCE_SEC) return undefined;
    const why = A === 0 && G === 0 ? 'the keys since the previous pin lie on one point' : 'every speed since the previous pin is 0, so none can be solved';
    return outOfReach(offset + travel, offset + fixed, travel < fixed) + ` (${why}; change a hold instead)`;
  }
  const cMax = LIMITS.maxSpeed / vmax;
  // Only rounding is let through at the limits: a pin just past one would be missed by up to the slack.
  const slack = 4 * Number.EPSILON * Math.max(1, Math.abs(offset + travel));
  const earliest = f(cMax);
  if (travel < earliest - slack) return outOfReach(offset + travel, offset + earliest, true);
  // Without segments that scale as 1/c the slowest is c = cMin (0 is allowed: the pinned key stops).
  const latest = G > 0 && !(cMin > 0) ? Infinity : f(cMin);
  if (travel > latest + slack) return outOfReach(offset + travel, offset + latest, false);
  let c: number;
  if (A > 0 && w > 0) c = solveFactor(f, A, va, w, G, travel, Math.max(cMin, Number.MIN_VALUE), cMax);
  else if (A > 0) c = G / (travel - A / va); // the first segment's time is fixed: A / va
  else c = G / travel; // every time scales as 1 / c
  c = Math.min(cMax, Math.max(cMin, c));
  for (let i = from; i <= b; i++) speeds[i] = Math.min(LIMITS.maxSpeed, speeds[i]! * c);
  return undefined;
}

/**
 * The root of f(c) = travel for f(c) = A / (va + c w) + G / c (decreasing): Newton's method kept
 * inside the bracket [lo, hi], bisecting when a step leaves it, until c stops changing.
 */
function solveFactor(f: (c: number) => number, A: number, va: number, w: number, G: number, travel: number, lo: number, hi: number): number {
  let c = Math.min(hi, Math.max(lo, (A / Math.max(va + w, Number.MIN_VALUE) + G) / travel));
  for (let k = 0; k < 200; k++) {
    const g = f(c) - travel;
    if (g > 0) lo = c; // too slow: c must grow
    else if (g < 0) hi = c;
    else return c;
    const d = va + c * w;
    const slope = -(A * w) / (d * d) - G / (c * c);
    let next = c - g / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (Math.abs(next - c) <= 1e-16 * c) return next;
    c = next;
  }
  return c;
}

/** `cannot be reached by 3.00 s, the earliest possible is 3.42 s`, with digits enough to tell them apart. */
function outOfReach(askedSec: number, limitSec: number, early: boolean): string {
  for (let digits = 2; ; digits++) {
    const scale = 10 ** digits;
    const limit = (early ? Math.ceil(limitSec * scale - 1e-6) : Math.floor(limitSec * scale + 1e-6)) / scale;
    const asked = askedSec.toFixed(digits), shown = limit.toFixed(digits);
    if (asked !== shown || digits >= 9) {
      return early
        ? `cannot be reached by ${asked} s, the earliest possible is ${shown} s`
        : `cannot be reached as late as ${asked} s, the latest possible is ${shown} s`;
    }
  }
}
