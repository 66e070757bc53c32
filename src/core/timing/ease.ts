// Speed profiles of one segment (version 2 `ease`, docs/motion.md#speed-profiles). Both keep
// T = 2 L / (v0 + v1), so the solver and the layout never depend on the ease:
// - linear: v(τ) = v0 + (v1 − v0)·x, x = τ / T (constant acceleration, today's motion);
// - smooth: v(τ) = v0 + (v1 − v0)·h(x), h(x) = 3x² − 2x³ (∫₀¹h = 1/2), acceleration 0 at both keys.
// Plain numbers in, numbers out: nothing allocates, so evaluate may call these every frame.
import type { Ease, Keyframe, SceneObject } from '../model/types.ts';

/** Ease codes as stored in PreparedMotion.ease (one per segment). */
export const EASE_LINEAR = 0;
export const EASE_SMOOTH = 1;

/** The ease of the segment leaving key `key`: its own, else the object's default, else linear. */
export function easeOfKey(object: SceneObject, key: Keyframe): Ease {
  return key.ease ?? object.interpolation.ease ?? 'linear';
}

export const easeCode = (e: Ease): number => (e === 'smooth' ? EASE_SMOOTH : EASE_LINEAR);

/** Distance τ seconds into a segment of duration T (> 0), speeds v0 → v1, clamped to [0, T]. */
export function easedDistance(ease: number, tau: number, v0: number, v1: number, T: number): number {
  const t = tau < 0 ? 0 : tau > T ? T : tau;
  const dv = v1 - v0;
  if (ease === EASE_SMOOTH) {
    const x = t / T;
    return v0 * t + dv * T * x * x * x * (1 - 0.5 * x);
  }
  return t * (v0 + (dv * t) / (2 * T));
}

/** Speed τ seconds into the segment. */
export function easedSpeed(ease: number, tau: number, v0: number, v1: number, T: number): number {
  const x = tau <= 0 ? 0 : tau >= T ? 1 : tau / T;
  return v0 + (v1 - v0) * (ease === EASE_SMOOTH ? x * x * (3 - 2 * x) : x);
}

/** Tangential acceleration τ seconds into the segment: (v1 − v0)/T, or (v1 − v0)/T · 6x(1 − x) when smooth. */
export function easedAcceleration(ease: number, tau: number, v0: number, v1: number, T: number): number {
  const x = tau <= 0 ? 0 : tau >= T ? 1 : tau / T;
  const a = (v1 - v0) / T;
  return ease === EASE_SMOOTH ? a * 6 * x * (1 - x) : a;
}

/** How close timeAtDistance gets to the true τ (seconds). */
export const TIME_TOLERANCE_SEC = 1e-12;

/**
 * The inverse s → τ on a segment of length L travelled in T (> 0) seconds. Linear: the root of
 * v0 τ + (a/2) τ² = s in the form that does not cancel when a is small. Smooth has no closed form:
 * Newton's method on s(τ) − s = 0 from the linear root, kept inside a bracket [lo, hi] that always
 * holds the root (s(τ) only grows); a step that leaves it, or meets a speed of 0, bisects instead.
 * Stops when the step is below TIME_TOLERANCE_SEC.
 */
export function timeAtDistance(ease: number, s: number, v0: number, v1: number, T: number, L: number): number {
  if (!(s > 0)) return 0;
  if (!(s < L)) return T;
  const halfAccel = (v1 - v0) / (2 * T);
  const root = Math.sqrt(Math.max(0, v0 * v0 + 4 * halfAccel * s));
  let tau = root + v0 > 0 ? (2 * s) / (v0 + root) : 0;
  tau = tau < 0 ? 0 : tau > T ? T : tau;
  if (ease !== EASE_SMOOTH) return tau;
  let lo = 0, hi = T;
  for (let k = 0; k < 200; k++) {
    const f = easedDistance(EASE_SMOOTH, tau, v0, v1, T) - s;
    if (f > 0) hi = tau;
    else if (f < 0) lo = tau;
    else return tau;
    const v = easedSpeed(EASE_SMOOTH, tau, v0, v1, T);
    let next = v > 0 ? tau - f / v : NaN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = Math.abs(next - tau);
    tau = next;
    if (step <= TIME_TOLERANCE_SEC || hi - lo <= TIME_TOLERANCE_SEC) break;
  }
  return tau;
}
