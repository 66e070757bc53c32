// Timing of one segment from its length and the speeds at its two keys (SPEC §2, thesis ch. 3):
// the speed changes linearly in time from v0 to v1, i.e. constant acceleration.

/** T = 2 L / (v0 + v1); 0 for a point segment. Both speeds 0 on a real segment never ends. */
export function segmentDurationSec(length: number, v0: number, v1: number): number {
  if (!(length > 0)) return 0;
  const sum = v0 + v1;
  if (!(sum > 0)) throw new RangeError('both keys have speed 0 but lie apart: the segment would never end');
  return (2 * length) / sum;
}

/** The acceleration term a/2 of s(τ) = v0 τ + (a/2) τ², a = (v1 − v0) / T. */
export function halfAcceleration(durationSec: number, v0: number, v1: number): number {
  return durationSec > 0 ? (v1 - v0) / (2 * durationSec) : 0;
}

/** Distance travelled τ seconds into the segment. */
export function distanceAt(tauSec: number, v0: number, halfAccel: number): number {
  return tauSec * (v0 + halfAccel * tauSec);
}
