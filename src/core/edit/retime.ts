// Retiming keys by pinning them (version 2 `time`, docs/motion.md#pinned-keys): the dope sheet's
// diamond drag and the time scaling of selected keys. Each function returns the object's new keys
// from the arrivals of the keys before the edit; the pin solver then derives the speeds, and the
// store's invariant refuses pins that cannot be met (nothing is approximated here).
import type { Keyframe } from '../model/types.ts';

/** Pins are stored to the microsecond: a drag or a factor gives 2.4, not 2.4000000000000004. */
export const roundPin = (t: number): number => Math.round(t * 1e6) / 1e6;

/**
 * Key `key` pinned to arrive at `timeSec`. With `later`, every later key is pinned to its arrival
 * moved by the same amount, so the rest of the motion moves with it unchanged in shape (only pins
 * hold times exactly: an unpinned later key would shift by however the solved speed at `key`
 * changes its segment). Returns a message for a time that no key 0 can take or that is not a number.
 */
export function retimeKeys(keys: readonly Keyframe[], arrivals: readonly number[], key: number, timeSec: number, later: boolean): Keyframe[] | string {
  if (!Number.isFinite(timeSec)) return `Key ${key + 1}: the time must be a number (got ${String(timeSec)})`;
  if (key === 0) return 'Key 1 is where the motion starts (0 s): it cannot be moved in time';
  if (timeSec < 0) return `Key ${key + 1} cannot arrive before 0 s`;
  const old = keys[key];
  const at = arrivals[key];
  if (!old || at === undefined) return `There is no key ${key + 1}`;
  const t = roundPin(timeSec);
  const out = keys.slice();
  out[key] = { ...old, time: t };
  if (later) {
    const shift = t - at;
    for (let j = key + 1; j < keys.length; j++) out[j] = { ...keys[j]!, time: roundPin(arrivals[j]! + shift) };
  }
  return out;
}

/**
 * The selected keys of one object (`selected`, indices) scaled in time by `factor` around
 * `anchorSec` (the first selected key's arrival): each selected key after the anchor is pinned to
 * anchor + (arrival − anchor)·factor; a selected key at the anchor is pinned where it is, so the
 * solver does not move it. Key 0 is never pinned (it always starts at 0).
 */
export function scaleKeyTimes(keys: readonly Keyframe[], arrivals: readonly number[], selected: readonly number[], anchorSec: number, factor: number): Keyframe[] {
  const out = keys.slice();
  for (const k of selected) {
    const old = keys[k];
    const a = arrivals[k];
    if (!old || a === undefined || k === 0) continue;
    out[k] = { ...old, time: roundPin(a <= anchorSec ? a : anchorSec + (a - anchorSec) * factor) };
  }
  return out;
}
