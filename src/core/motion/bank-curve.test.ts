import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../model/factory.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../model/types.ts';
import { bankAngles } from './bank-curve.ts';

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
