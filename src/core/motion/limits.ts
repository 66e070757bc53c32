// Physical limits a motion can be checked against (`inbetween validate --max-speed V --max-accel A
// --max-lateral-accel G`, for drone shows, camera rigs and robot previews). The values are the
// engine's own: speed and tangential acceleration from the segment's ease (timing/ease.ts), lateral
// acceleration v²κ with κ the curvature of the path's cubic where the object is.
import { easedAcceleration, easedDistance, easedSpeed, EASE_SMOOTH } from '../timing/ease.ts';
import { SEG_CUBIC, SEG_DURATION, SEG_LENGTH, SEG_START, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { parameterAtDistance } from './query.ts';

export type LimitKind = 'speed' | 'accel' | 'lateral-accel';

export interface MotionLimits {
  /** Units/s; undefined: not checked. */
  readonly maxSpeed?: number;
  /** Tangential acceleration, units/s² (its magnitude: braking counts as much as speeding up). */
  readonly maxAccel?: number;
  /** Lateral (centripetal) acceleration v²κ, units/s². */
  readonly maxLateralAccel?: number;
}

export interface LimitViolation {
  readonly kind: LimitKind;
  /** Segment i runs from key i to key i + 1. */
  readonly segment: number;
  /** When the value peaks on the segment (playhead seconds). */
  readonly timeSec: number;
  /** The peak value on the segment. */
  readonly value: number;
  readonly limit: number;
}

/**
 * Samples per segment for the lateral acceleration, which has no closed-form peak; the found
 * peak is then refined by golden-section search between its neighbours.
 */
const LATERAL_SAMPLES = 128;

/** Every segment of `m` that passes a limit: one violation per segment and limit, at its peak. */
export function limitViolations(m: PreparedMotion, limits: MotionLimits): LimitViolation[] {
  const out: LimitViolation[] = [];
  for (let i = 0; i < m.keyCount - 1; i++) {
    const so = i * SEG_STRIDE;
    const T = m.seg[so + SEG_DURATION]!;
    if (!(T > 0)) continue; // a point: no travel
    const start = m.seg[so + SEG_START]!;
    const v0 = m.speeds[i]!, v1 = m.speeds[i + 1]!, ease = m.ease[i]!;
    if (limits.maxSpeed !== undefined) {
      // Both profiles are monotone between the keys: the peak is at one end.
      const atEnd = v1 > v0;
      const value = atEnd ? v1 : v0;
      if (value > limits.maxSpeed) out.push({ kind: 'speed', segment: i, timeSec: start + (atEnd ? T : 0), value, limit: limits.maxSpeed });
    }
    if (limits.maxAccel !== undefined) {
      // Linear: constant (reported where it starts); smooth: 1.5 × that at the middle.
      const tau = ease === EASE_SMOOTH ? T / 2 : 0;
      const value = Math.abs(easedAcceleration(ease, tau, v0, v1, T));
      if (value > limits.maxAccel) out.push({ kind: 'accel', segment: i, timeSec: start + tau, value, limit: limits.maxAccel });
    }
    if (limits.maxLateralAccel !== undefined) {
      const L = m.seg[so + SEG_LENGTH]!;
      const lateral = (tau: number) =>
        lateralAccel(m, i, Math.min(L, easedDistance(ease, tau, v0, v1, T)), easedSpeed(ease, tau, v0, v1, T));
      let best = 0, bestTau = 0;
      for (let j = 0; j <= LATERAL_SAMPLES; j++) {
        const tau = (j / LATERAL_SAMPLES) * T;
        const a = lateral(tau);
        if (a > best) { best = a; bestTau = tau; }
      }
      const h = T / LATERAL_SAMPLES;
      const peak = goldenMax(lateral, Math.max(0, bestTau - h), Math.min(T, bestTau + h));
      if (peak.value > best) { best = peak.value; bestTau = peak.x; }
      if (best > limits.maxLateralAccel) out.push({ kind: 'lateral-accel', segment: i, timeSec: start + bestTau, value: best, limit: limits.maxLateralAccel });
    }
  }
  return out;
}

/** v²κ on segment i at distance s along it, at speed v. κ = |r′ × r″| / |r′|³ of the cubic in u. */
function lateralAccel(m: PreparedMotion, i: number, s: number, v: number): number {
  const so = i * SEG_STRIDE;
  const u = parameterAtDistance(m, i, s);
  const c = so + SEG_CUBIC;
  const d1 = [0, 0, 0], d2 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const k3 = m.seg[c + 4 * a]!, k2 = m.seg[c + 4 * a + 1]!, k1 = m.seg[c + 4 * a + 2]!;
    d1[a] = (3 * k3 * u + 2 * k2) * u + k1;
    d2[a] = 6 * k3 * u + 2 * k2;
  }
  const cx = d1[1]! * d2[2]! - d1[2]! * d2[1]!, cy = d1[2]! * d2[0]! - d1[0]! * d2[2]!, cz = d1[0]! * d2[1]! - d1[1]! * d2[0]!;
  const speedU = Math.hypot(d1[0]!, d1[1]!, d1[2]!);
  if (!(speedU > 0)) return 0;
  return (v * v * Math.hypot(cx, cy, cz)) / (speedU * speedU * speedU);
}

function goldenMax(f: (x: number) => number, lo: number, hi: number): { x: number; value: number } {
  const r = (Math.sqrt(5) - 1) / 2;
  let a = lo, b = hi;
  let x1 = b - r * (b - a), x2 = a + r * (b - a);
  let f1 = f(x1), f2 = f(x2);
  for (let k = 0; k < 40; k++) {
    if (f1 < f2) { a = x1; x1 = x2; f1 = f2; x2 = a + r * (b - a); f2 = f(x2); }
    else { b = x2; x2 = x1; f2 = f1; x1 = b - r * (b - a); f1 = f(x1); }
  }
  return f1 > f2 ? { x: x1, value: f1 } : { x: x2, value: f2 };
}
