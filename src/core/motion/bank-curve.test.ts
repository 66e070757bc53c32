import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../model/factory.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../model/types.ts';
import { bankAngles } from './bank-curve.ts';
import { distanceAtSec, keyArrivalSec, parameterAtDistance, prepareMotion } from './index.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE } from './prepared-motion.ts';

const k = (position: Vec3Tuple): Keyframe => ({ ...defaultKeyframe(position), speed: 8 });
const curve = (bank: number, mode: 'path' | 'keys' = 'path'): SceneObject => ({
  ...createObject('cube', 'plane', 'Plane', [k([-6, 1, 0]), k([0, 1, 0]), k([0, 1, 6])]),
  interpolation: { path: 'catmull-rom', rotation: 'euler' },
  orientation: { mode, bank },
});
const times = Array.from({ length: 40 }, (_, i) => (i * 1.5) / 39);

describe('bank angle over time', () => {
  it('is the coordinated-turn angle scaled by bank: half the bank, half the angle; within ±80°', () => {
    const full = bankAngles(curve(1), times)!;
    const half = bankAngles(curve(0.5), times)!;
    const most = Math.max(...full.map(Math.abs));
    expect(most).toBeGreaterThan(20);
    expect(most).toBeLessThanOrEqual(80 + 1e-9);
    // Below the 80° cap, φ = bank · atan(v²κ/g) halves with the bank.
    for (let i = 0; i < times.length; i++) if (Math.abs(full[i]!) < 79.9) expect(half[i]!).toBeCloseTo(full[i]! / 2, 6);
    expect(full.filter((a) => Math.abs(a) < 79.9 && Math.abs(a) > 1).length).toBeGreaterThan(3);
  });

  it('none without bank or outside follow path', () => {
    expect(bankAngles(curve(0), times)).toBeUndefined();
    expect(bankAngles(curve(1, 'keys'), times)).toBeUndefined();
  });
});

describe('bank on a smooth segment (issue 13 ease)', () => {
  // A flat S in the XZ plane: the rotation-minimizing up stays +Y, so |φ| = atan(v² |κ| / g).
  const keys: Keyframe[] = [
    { ...defaultKeyframe([-8, 0, 0]), speed: 2 }, { ...defaultKeyframe([0, 0, 3]), speed: 12 }, { ...defaultKeyframe([8, 0, -3]), speed: 3 },
  ];
  const object: SceneObject = {
    ...createObject('cube', 'plane', 'Plane', keys),
    interpolation: { path: 'catmull-rom', rotation: 'euler', ease: 'smooth' },
    orientation: { mode: 'path', bank: 1 },
  };

  it('uses the engine\'s own speed: the numeric derivative of its distance, not the linear profile', () => {
    const m = prepareMotion(object);
    const end = keyArrivalSec(m, 2);
    const times = Array.from({ length: 60 }, (_, i) => 0.05 + ((end - 0.1) * i) / 59);
    const angles = bankAngles(object, times)!;
    let checked = 0;
    for (let i = 0; i < times.length; i++) {
      const t = times[i]!;
      const dt = 1e-5;
      const v = (distanceAtSec(m, t + dt) - distanceAtSec(m, t - dt)) / (2 * dt);
      // κ = |Q′ × Q″| / |Q′|³ at the engine's curve parameter there.
      const s = distanceAtSec(m, t);
      const segment = s < m.seg[SEG_LENGTH]! ? 0 : 1;
      const before = segment === 0 ? 0 : m.seg[SEG_LENGTH]!;
      const u = parameterAtDistance(m, segment, s - before);
      const c = m.seg.subarray(segment * SEG_STRIDE + SEG_CUBIC, segment * SEG_STRIDE + SEG_CUBIC + 12);
      const d1 = [0, 1, 2].map((a) => (3 * c[4 * a]! * u + 2 * c[4 * a + 1]!) * u + c[4 * a + 2]!);
      const d2 = [0, 1, 2].map((a) => 6 * c[4 * a]! * u + 2 * c[4 * a + 1]!);
      const cross = Math.hypot(d1[1]! * d2[2]! - d1[2]! * d2[1]!, d1[2]! * d2[0]! - d1[0]! * d2[2]!, d1[0]! * d2[1]! - d1[1]! * d2[0]!);
      const kappa = cross / Math.hypot(...d1) ** 3;
      const expected = Math.min(80, (Math.atan((v * v * kappa) / 9.81) * 180) / Math.PI);
      expect(Math.abs(angles[i]!)).toBeCloseTo(expected, 3);
      if (expected > 1 && expected < 79) checked++;
    }
    expect(checked).toBeGreaterThan(20);
  });
});
