import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { referenceFrames, referenceLookAt, type V3 } from '../../../test-support/reference-frame.ts';
import type { Keyframe, Orientation, PathInterpolation, SceneObject } from '../model/types.ts';
import { HOT_STRIDE, H_SEGMENT, H_U, inHold } from './evaluate.ts';
import { SceneMotion } from './index.ts';
import { SEG_CUBIC, SEG_LENGTH, SEG_STRIDE } from './prepared-motion.ts';
import { bankFittedShare, cosSmall, prepareOrientation, sinSmall } from './orient.ts';
import { distanceAtSec, prepareMotion } from './index.ts';

const rotateByQ = (q: ArrayLike<number>, o: number, v: V3): V3 => {
  const x = q[o]!, y = q[o + 1]!, z = q[o + 2]!, w = q[o + 3]!;
  // v + 2 w (q × v) + 2 q × (q × v)
  const cx = y * v[2] - z * v[1], cy = z * v[0] - x * v[2], cz = x * v[1] - y * v[0];
  return [
    v[0] + 2 * (w * cx + y * cz - z * cy),
    v[1] + 2 * (w * cy + z * cx - x * cz),
    v[2] + 2 * (w * cz + x * cy - y * cx),
  ];
};
const angle = (a: V3, b: V3) => Math.atan2(Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);

const oriented = (keys: Keyframe[], path: PathInterpolation, orientation: Orientation, closed = false, id = 'obj'): SceneObject => ({
  ...makeObject(keys, path, 'euler', id), interpolation: { path, rotation: 'euler', closed }, orientation,
});

/** Engine frame (forward +x, up +y) of object 0 at t, and where on the path (segment, u, hold?). */
function engineFrame(sm: SceneMotion, t: number, out = new Float64Array(7 * sm.count)) {
  sm.evaluate(t, out);
  const hot = (sm as unknown as { hot: Float64Array }).hot;
  return {
    forward: rotateByQ(out, 3, [1, 0, 0]), up: rotateByQ(out, 3, [0, 1, 0]),
    segment: hot[H_SEGMENT]!, u: hot[H_U]!, hold: inHold(hot, 0), out,
  };
}

function reference(sm: SceneMotion, closed: boolean) {
  const m = sm.motion(0);
  const cubics: number[][] = [], lengths: number[] = [];
  for (let i = 0; i < m.keyCount - 1; i++) {
    cubics.push(Array.from(m.seg.subarray(i * SEG_STRIDE + SEG_CUBIC, i * SEG_STRIDE + SEG_CUBIC + 12)));
    lengths.push(m.seg[i * SEG_STRIDE + SEG_LENGTH]!);
  }
  return referenceFrames(cubics, lengths, closed);
}

const WAVY: Keyframe[] = [key([0, 0, 0], { speed: 2 }), key([5, 2, 1], { speed: 3 }), key([8, -1, 4]), key([4, 3, 9], { speed: 1.5 }), key([-2, 1, 6], { speed: 2.5 }), key([-4, 5, 0])];

describe('path orientation against the independent reference (fine-step ODE of the frame)', () => {
  for (const [path, closed] of [['catmull-rom', false], ['natural', false], ['centripetal', true], ['linear', false], ['natural', true]] as const) {
    it(`${path}${closed ? ', closed' : ''}: forward is the unit tangent and up the rotation-minimizing normal within 1e-6 rad`, () => {
      const sm = new SceneMotion([oriented(WAVY, path, { mode: 'path', bank: 0 }, closed)]);
      const ref = reference(sm, closed);
      let worstUp = 0, worstForward = 0;
      for (let k = 0; k <= 300; k++) {
        const f = engineFrame(sm, (k / 300) * sm.durationSec * 0.999);
        if (f.hold) continue;
        const r = ref.at(f.segment, f.u);
        worstForward = Math.max(worstForward, angle(f.forward, r.t));
        worstUp = Math.max(worstUp, angle(f.up, r.r));
      }
      expect(worstForward).toBeLessThan(1e-9);
      expect(worstUp).toBeLessThan(1e-6);
    });
  }

  it('starts with world +Y made orthogonal to the first tangent, and −Z when the path starts straight up', () => {
    const flat = new SceneMotion([oriented([key([0, 0, 0]), key([3, 3, 0])], 'linear', { mode: 'path', bank: 0 })]);
    const a = engineFrame(flat, 0);
    expect(a.up[0]).toBeCloseTo(-Math.SQRT1_2, 12);
    expect(a.up[1]).toBeCloseTo(Math.SQRT1_2, 12);
    const up = new SceneMotion([oriented([key([0, 0, 0]), key([0, 3, 0])], 'linear', { mode: 'path', bank: 0 })]);
    const b = engineFrame(up, 0.5);
    expect(b.forward[1]).toBeCloseTo(1, 12);
    expect(b.up[2]).toBeCloseTo(-1, 12);
  });

  it('turns by the minimal rotation at a corner of a linear path, and keeps the frame during a hold', () => {
    const sm = new SceneMotion([oriented([key([0, 0, 0]), key([4, 0, 0], { hold: 1 }), key([4, 0, 4])], 'linear', { mode: 'path', bank: 0 })]);
    const before = engineFrame(sm, 3.5), hold = engineFrame(sm, 4.5), after = engineFrame(sm, 5.5);
    expect(hold.hold).toBe(true);
    expect(angle(hold.forward, [1, 0, 0])).toBeLessThan(1e-12);
    expect(angle(hold.up, before.up)).toBeLessThan(1e-12);
    expect(angle(after.forward, [0, 0, 1])).toBeLessThan(1e-12);
    expect(angle(after.up, [0, 1, 0])).toBeLessThan(1e-12);
  });

  it('spreads the closing twist of a closed path evenly, so the frame meets itself at the seam', () => {
    const sm = new SceneMotion([oriented(WAVY, 'catmull-rom', { mode: 'path', bank: 0 }, true)]);
    const end = engineFrame(sm, sm.durationSec - 1e-6), start = engineFrame(sm, 1e-6);
    expect(angle(end.forward, start.forward)).toBeLessThan(1e-4);
    expect(angle(end.up, start.up)).toBeLessThan(1e-4);
    expect((sm as unknown as { orients: { twistPerLength: number }[] }).orients[0]!.twistPerLength).not.toBe(0);
  });
});

// Random paths like the bench's (8 keys in a 80 × 20 × 80 box, speeds 1–10): they turn sharply.
const random = (seed: number, n = 8): Keyframe[] => {
  let state = seed;
  const next = () => ((state = (Math.imul(state, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  return Array.from({ length: n }, () => key([next() * 80 - 40, next() * 20, next() * 80 - 40], { speed: 1 + next() * 9 }));
};

/**
 * For a banked frame a and the same object's unbanked frame b at one time: κ = Q″ · side / |Q′|²
 * (side = forward × up of b) at a's curve parameter, and the angle a's up is turned from b's about
 * forward; undefined where Q′ is about 0.
 */
function bankOfFrames(sm: SceneMotion, a: ReturnType<typeof engineFrame>, b: ReturnType<typeof engineFrame>, forward: V3, up: V3) {
  const m = sm.motion(0), o = a.segment * SEG_STRIDE + SEG_CUBIC, u = a.u;
  const d1 = [0, 1, 2].map((k) => (3 * m.seg[o + 4 * k]! * u + 2 * m.seg[o + 4 * k + 1]!) * u + m.seg[o + 4 * k + 2]!) as V3;
  const d2 = [0, 1, 2].map((k) => 6 * m.seg[o + 4 * k]! * u + 2 * m.seg[o + 4 * k + 1]!) as V3;
  const speed2 = d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2;
  if (speed2 < 1e-6) return undefined;
  const f = rotateByQ(b.out, 3, forward), r = rotateByQ(b.out, 3, up);
  const side: V3 = [f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]];
  const kappa = (d2[0] * side[0] + d2[1] * side[1] + d2[2] * side[2]) / speed2;
  const ra = rotateByQ(a.out, 3, up);
  const turned = Math.atan2(ra[0] * side[0] + ra[1] * side[1] + ra[2] * side[2], ra[0] * r[0] + ra[1] * r[1] + ra[2] * r[2]);
  return { kappa, turned, f };
}

describe('path frame tables (issue 12 §1 performance)', () => {
  const tableBytes = (sm: SceneMotion) => {
    const p = (sm as unknown as { orients: Record<string, unknown>[] }).orients[0]!;
    return Object.values(p).reduce<number>((sum, v) => sum + (ArrayBuffer.isView(v) ? v.byteLength : 0), 0);
  };

  it('keeps a random 8-key path within 1e-6 rad of the reference with a table of a few kilobytes', () => {
    let bytes = 0;
    for (let seed = 1; seed <= 6; seed++) {
      const sm = new SceneMotion([oriented(random(seed), 'catmull-rom', { mode: 'path', bank: 0 })]);
      bytes += tableBytes(sm);
      const ref = reference(sm, false);
      let worst = 0;
      for (let k = 0; k <= 150; k++) {
        const f = engineFrame(sm, (k / 150) * sm.durationSec * 0.999);
        if (f.hold) continue;
        worst = Math.max(worst, angle(f.up, ref.at(f.segment, f.u).r));
      }
      expect(worst).toBeLessThan(1e-6);
    }
    // The dense samples of before took about 20 KB per such object; the knot intervals a third of that at most.
    expect(bytes / 6).toBeLessThan(8000);
  });

  it('keeps every other object\'s record (and a look-at\'s last valid orientation) through an edit elsewhere', () => {
    const eye = oriented([key([0, 0, 0]), key([4, 0, 0], { speed: 1 })], 'linear', { mode: 'look-at', target: [2, 5, 0], bank: 0 }, false, 'eye');
    const other = makeObject([key([9, 9, 9]), key([9, 9, 0])], 'linear', 'euler', 'other');
    const sm = new SceneMotion([eye, other]);
    const out = new Float64Array(14);
    sm.evaluate(1.9, out);
    const before = Array.from(out.subarray(3, 7));
    sm.sync([eye, { ...other, name: 'renamed' }]);
    sm.evaluate(2, out); // straight below the target: the last valid orientation, kept across the edit
    expect(Array.from(out.subarray(3, 7))).toEqual(before);
  });

  it('evaluates the same frame whichever order the playhead visits times in (the cached knot interval is only a cache)', () => {
    const objects = [oriented(random(7), 'natural', { mode: 'path', bank: 0.5 })];
    const forward = new SceneMotion(objects), jumping = new SceneMotion(objects);
    const a = new Float64Array(7), b = new Float64Array(7);
    const times = Array.from({ length: 40 }, (_, k) => (k / 40) * forward.durationSec);
    const shuffled = [...times].sort((x, y) => Math.sin(x * 7.1) - Math.sin(y * 7.1));
    const seen = new Map<number, number[]>();
    for (const t of times) { forward.evaluate(t, a); seen.set(t, Array.from(a)); }
    for (const t of shuffled) { jumping.evaluate(t, b); expect(Array.from(b)).toEqual(seen.get(t)); }
  });
});

describe('helix: the engine\'s own frame against the closed form', () => {
  // A natural or centripetal spline through 48 keys per turn of the helix (a cos θ, a sin θ, c θ),
  // followed with orientation 'path'. The exact rotation-minimizing frame of the helix is Frenet
  // rotated by −τ s (τ = c / (a² + c²), s = L θ arc length), from whatever normal the frame has at
  // the first sample. The engine follows the spline, not the helix, so its forward differs from the
  // helix tangent by the spline's tangent error. For key spacing h (rad), the Catmull-Rom chord
  // (P_{i+1} − P_{i−1}) / 2 leans off the helix tangent by δ = atan(c / (a sin h / h)) − atan(c / a)
  // ≈ (a c / L²) h² / 6 (7.1e-4 rad here), and the centripetal tangents of equally spaced keys are
  // those chords; the natural (C2) spline is closer still (h³ against h²). So forward and up may be
  // off by δ; the twist about forward (the rotation-minimizing part, up against the closed form's
  // normal projected off the engine's forward) is a fourth-order error (measured 5.6e-4, 3.7e-5,
  // 2.3e-6 rad at 24, 48, 96 keys per turn), held here to δ / 10. Half a turn at each end is left
  // out: there the open spline's end tangents (eq. 3.18, or the reflected end points) are first order.
  for (const path of ['natural', 'centripetal'] as const) {
    it(`${path}: forward and up within δ of the helix's, the twist within δ / 10`, () => {
      const a = 3, c = 0.8, L = Math.hypot(a, c), tau = c / (a * a + c * c), turns = 3, perTurn = 48;
      const h = (2 * Math.PI) / perTurn;
      const delta = Math.atan(c / ((a * Math.sin(h)) / h)) - Math.atan(c / a);
      const keys = Array.from({ length: turns * perTurn + 1 }, (_, i) => {
        const th = i * h;
        return key([a * Math.cos(th), a * Math.sin(th), c * th], { speed: 2 });
      });
      const sm = new SceneMotion([oriented(keys, path, { mode: 'path', bank: 0 })]);
      const tangent = (th: number): V3 => [-a * Math.sin(th) / L, a * Math.cos(th) / L, c / L];
      const normal = (th: number): V3 => [-Math.cos(th), -Math.sin(th), 0];
      const binormal = (th: number): V3 => {
        const t = tangent(th), n = normal(th);
        return [t[1] * n[2] - t[2] * n[1], t[2] * n[0] - t[0] * n[2], t[0] * n[1] - t[1] * n[0]];
      };
      const dot = (u: V3, v: V3) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      let phi0: number | undefined, worstForward = 0, worstUp = 0, worstTwist = 0, previous = 0, samples = 0;
      for (let k = 0; k <= 2000; k++) {
        const f = engineFrame(sm, (k / 2000) * sm.durationSec);
        let th = Math.atan2(f.out[1]!, f.out[0]!); // where on the helix: the angle about z, unwrapped
        while (th < previous - Math.PI) th += 2 * Math.PI;
        previous = th;
        if (th < Math.PI || th > turns * 2 * Math.PI - Math.PI) continue;
        // The frame's angle from N towards B, less the −τ s it has turned since s = 0.
        phi0 ??= Math.atan2(dot(f.up, binormal(th)), dot(f.up, normal(th))) + tau * L * th;
        const phi = phi0 - tau * L * th, n = normal(th), b = binormal(th);
        const exact: V3 = [0, 1, 2].map((i) => n[i]! * Math.cos(phi) + b[i]! * Math.sin(phi)) as V3;
        const along = dot(exact, f.forward);
        const projected: V3 = [0, 1, 2].map((i) => exact[i]! - along * f.forward[i]!) as V3;
        worstForward = Math.max(worstForward, angle(f.forward, tangent(th)));
        worstUp = Math.max(worstUp, angle(f.up, exact));
        worstTwist = Math.max(worstTwist, angle(f.up, projected));
        samples++;
      }
      expect(samples).toBeGreaterThan(1000);
      expect(worstForward).toBeLessThanOrEqual(1.05 * delta); // 5 %: between keys the lean is a little over the keys' δ
      expect(worstUp).toBeLessThanOrEqual(1.05 * delta + delta / 10);
      expect(worstTwist).toBeLessThanOrEqual(delta / 10);
    });
  }
});

describe('properties (fast-check)', () => {
  const coord = fc.double({ min: -20, max: 20, noNaN: true });
  const keysArb = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 6 }).map((ps) => ps.map((p) => key(p, { speed: 2 })));
  it('the frame is orthonormal, forward is the unit tangent, and the twist rate about the tangent is zero', () => {
    fc.assert(fc.property(keysArb, fc.constantFrom<PathInterpolation>('catmull-rom', 'natural', 'centripetal'), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (keys, path, frac) => {
      const sm = new SceneMotion([oriented(keys, path, { mode: 'path', bank: 0 })]);
      const t = frac * sm.durationSec, h = 1e-5;
      const a = engineFrame(sm, t), b = engineFrame(sm, t + h);
      if (a.hold || b.hold || a.segment !== b.segment) return;
      const m = sm.motion(0);
      const o = a.segment * SEG_STRIDE + SEG_CUBIC;
      const d = [0, 1, 2].map((k) => (3 * m.seg[o + 4 * k]! * a.u + 2 * m.seg[o + 4 * k + 1]!) * a.u + m.seg[o + 4 * k + 2]!) as V3;
      const speed = Math.hypot(...d);
      if (speed < 1e-3) return;
      const side = rotateByQ(a.out, 3, [0, 0, 1]);
      expect(Math.abs(Math.hypot(...a.up) - 1)).toBeLessThan(1e-6);
      expect(Math.abs(a.up[0] * a.forward[0] + a.up[1] * a.forward[1] + a.up[2] * a.forward[2])).toBeLessThan(1e-6);
      expect(angle(a.forward, d.map((v) => v / speed) as V3)).toBeLessThan(1e-6);
      // Twist rate: the up vector's change seen along the side axis, per unit of arc length.
      const du = [0, 1, 2].map((k) => (b.up[k]! - a.up[k]!)) as V3;
      const ds = Math.hypot(b.out[0]! - a.out[0]!, b.out[1]! - a.out[1]!, b.out[2]! - a.out[2]!);
      if (ds < 1e-9) return;
      expect(Math.abs(du[0] * side[0] + du[1] * side[1] + du[2] * side[2]) / ds).toBeLessThan(1e-3);
    }), { numRuns: 60 });
  });
});

describe('roll and bank', () => {
  const ring = (n = 12, r = 10, speed = 5) => Array.from({ length: n }, (_, i) => key([r * Math.cos((2 * Math.PI * i) / n), 0, r * Math.sin((2 * Math.PI * i) / n)], { speed }));

  it('banks into the turn by φ = bank · atan(v² κ / 9.81), towards the centre, with κ from the path itself', () => {
    for (const bank of [1, 0.5]) {
      const sm = new SceneMotion([oriented(ring(), 'natural', { mode: 'path', bank }, true)]);
      const f = engineFrame(sm, sm.durationSec / 3);
      // κ = |Q′ × Q″| / |Q′|³ of the segment the object is on (a flat path: the whole curvature is lateral).
      const m = sm.motion(0), o = f.segment * SEG_STRIDE + SEG_CUBIC, u = f.u;
      const d1 = [0, 1, 2].map((k) => (3 * m.seg[o + 4 * k]! * u + 2 * m.seg[o + 4 * k + 1]!) * u + m.seg[o + 4 * k + 2]!) as V3;
      const d2 = [0, 1, 2].map((k) => 6 * m.seg[o + 4 * k]! * u + 2 * m.seg[o + 4 * k + 1]!) as V3;
      const kappa = Math.hypot(d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]) / Math.hypot(...d1) ** 3;
      const phi = bank * Math.atan((25 * kappa) / 9.81);
      const p = [f.out[0]!, f.out[1]!, f.out[2]!];
      const inward = [-p[0]!, 0, -p[2]!].map((v) => v / Math.hypot(p[0]!, p[2]!)) as V3;
      expect(Math.acos(f.up[1])).toBeCloseTo(phi, 9);
      expect(f.up[0] * inward[0] + f.up[2] * inward[2]).toBeGreaterThan(0); // leans towards the centre
      expect(phi).toBeGreaterThan(0.1 * bank);
    }
  });

  it('caps the bank at ±80°', () => {
    const sm = new SceneMotion([oriented(ring(12, 1, 500), 'natural', { mode: 'path', bank: 1 }, true)]);
    const f = engineFrame(sm, sm.durationSec / 3);
    expect(Math.acos(Math.min(1, f.up[1]))).toBeCloseTo((80 * Math.PI) / 180, 6);
  });

  it('rolls about the forward axis, linear in the time fraction, and holds the key\'s roll', () => {
    const sm = new SceneMotion([oriented([key([0, 0, 0], { roll: 0 }), key([4, 0, 0], { roll: 90, hold: 1 })], 'linear', { mode: 'path', bank: 0 })]);
    const mid = engineFrame(sm, 2), hold = engineFrame(sm, 4.5);
    expect(angle(mid.up, [0, Math.SQRT1_2, Math.SQRT1_2])).toBeLessThan(1e-9);
    expect(angle(hold.up, [0, 0, 1])).toBeLessThan(1e-9);
  });
});

describe('look-at', () => {
  it('aims the forward axis at another object at the same t, up = world +Y made orthogonal', () => {
    const target = makeObject([key([10, 2, 0], { speed: 2 }), key([10, 2, 10], { speed: 2 })], 'linear', 'euler', 'target');
    const eye = oriented([key([0, 0, 0]), key([0, 0, 5])], 'linear', { mode: 'look-at', target: 'target', bank: 0 });
    const sm = new SceneMotion([eye, target]);
    for (const t of [0, 1.5, 3, 7]) {
      const f = engineFrame(sm, t);
      const ref = referenceLookAt([f.out[0]!, f.out[1]!, f.out[2]!], [f.out[7]!, f.out[8]!, f.out[9]!])!;
      expect(angle(f.forward, ref.t)).toBeLessThan(1e-9);
      expect(angle(f.up, ref.r)).toBeLessThan(1e-9);
    }
  });

  it('rolls a look-at about its forward axis, linear in the time fraction, the key\'s roll during a hold', () => {
    const eye = oriented([key([0, 0, 0], { roll: 0 }), key([0, 0, 4], { roll: 90, hold: 1 })], 'linear', { mode: 'look-at', target: [10, 0, 2], bank: 0 });
    const sm = new SceneMotion([eye]);
    for (const [t, rollDeg] of [[0, 0], [2, 45], [4.5, 90]] as const) {
      const f = engineFrame(sm, t);
      const ref = referenceLookAt([f.out[0]!, f.out[1]!, f.out[2]!], [10, 0, 2], (rollDeg * Math.PI) / 180)!;
      expect(angle(f.forward, ref.t)).toBeLessThan(1e-9);
      expect(angle(f.up, ref.r)).toBeLessThan(1e-9);
    }
  });

  it('a camera looks along −z with +y up, at a fixed point', () => {
    const cam: SceneObject = { ...oriented([key([0, 0, 10])], 'linear', { mode: 'look-at', target: [0, 0, 0], bank: 0 }), type: 'camera' };
    const sm = new SceneMotion([cam]);
    const out = new Float64Array(7);
    sm.evaluate(0, out);
    expect(angle(rotateByQ(out, 3, [0, 0, -1]), [0, 0, -1])).toBeLessThan(1e-12);
    expect(angle(rotateByQ(out, 3, [0, 1, 0]), [0, 1, 0])).toBeLessThan(1e-12);
    expect(sm.fovAt(0, 0)).toBe(50);
  });

  it('keeps the last valid orientation when the target is on the object or straight above, never NaN', () => {
    const eye = oriented([key([0, 0, 0]), key([4, 0, 0], { speed: 1 })], 'linear', { mode: 'look-at', target: [2, 5, 0], bank: 0 });
    const sm = new SceneMotion([eye]);
    const out = new Float64Array(7);
    sm.evaluate(1.9, out);
    const before = Array.from(out.subarray(3));
    sm.evaluate(2, out); // straight below the target
    expect(Array.from(out.subarray(3))).toEqual(before);
    const self = new SceneMotion([oriented([key([1, 1, 1])], 'linear', { mode: 'look-at', target: 'obj', bank: 0 })]);
    self.evaluate(0, out);
    expect(out.every(Number.isFinite)).toBe(true);
  });

  it('objects may look at each other', () => {
    const a = oriented([key([0, 0, 0])], 'linear', { mode: 'look-at', target: 'b', bank: 0 }, false, 'a');
    const b = oriented([key([5, 0, 0])], 'linear', { mode: 'look-at', target: 'a', bank: 0 }, false, 'b');
    const sm = new SceneMotion([a, b]);
    const out = new Float64Array(14);
    sm.evaluate(0, out);
    expect(angle(rotateByQ(out, 3, [1, 0, 0]), [1, 0, 0])).toBeLessThan(1e-12);
    expect(angle(rotateByQ(out, 10, [1, 0, 0]), [-1, 0, 0])).toBeLessThan(1e-12);
  });
});

describe('cameras: fov per key', () => {
  it('is interpolated in the segment time fraction (a dolly zoom is two keys), held during holds', () => {
    const cam: SceneObject = { ...makeObject([key([0, 0, 0], { fov: 30 }), key([4, 0, 0], { fov: 90, hold: 1 })], 'linear'), type: 'camera' };
    const sm = new SceneMotion([cam]);
    expect(sm.fovAt(0, 0)).toBe(30);
    expect(sm.fovAt(0, 1)).toBeCloseTo(45, 12);
    expect(sm.fovAt(0, 4.5)).toBe(90);
    expect(sm.isCamera(0)).toBe(true);
    expect(HOT_STRIDE).toBeGreaterThan(0);
  });
});

describe('the per-frame shortcuts agree with the library functions (issue 12 performance)', () => {
  it('sinSmall and cosSmall match Math.sin and Math.cos to rounding on |x| ≤ 0.8 (dense sweep and fast-check)', () => {
    let worst = 0;
    for (let i = 0; i <= 1_600_000; i++) {
      const x = -0.8 + i * 1e-6;
      worst = Math.max(worst, Math.abs(sinSmall(x) - Math.sin(x)), Math.abs(cosSmall(x) - Math.cos(x)));
    }
    expect(worst).toBeLessThanOrEqual(2.3e-16);
    fc.assert(fc.property(fc.double({ min: -0.8, max: 0.8, noNaN: true }), (x) => {
      expect(Math.abs(sinSmall(x) - Math.sin(x))).toBeLessThanOrEqual(2.3e-16);
      expect(Math.abs(cosSmall(x) - Math.cos(x))).toBeLessThanOrEqual(2.3e-16);
    }), { numRuns: 2000 });
  });

  const AXES = ['+x', '-x', '+y', '-y', '+z', '-z'] as const;
  const VEC: Record<(typeof AXES)[number], V3> = { '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] };
  const axesArb = fc.tuple(fc.constantFrom(...AXES), fc.constantFrom(...AXES)).filter(([f, u]) => f[1] !== u[1]);
  const coord = fc.double({ min: -20, max: 20, noNaN: true });

  it('look-at: the local forward axis points at the target and up is world +Y made orthogonal, turned by the roll, for any direction and axes', () => {
    // Directions all round, those straight behind (−x, the heading ±180°) included.
    const dirArb = fc.oneof(fc.tuple(coord, coord, coord), fc.tuple(fc.double({ min: -20, max: -0.1, noNaN: true }), coord, fc.double({ min: -1e-9, max: 1e-9, noNaN: true })));
    fc.assert(fc.property(fc.tuple(coord, coord, coord), dirArb, axesArb, fc.double({ min: -360, max: 360, noNaN: true }), (from, dir, [forward, up], roll) => {
      const to: V3 = [from[0] + dir[0], from[1] + dir[1], from[2] + dir[2]];
      const ref = referenceLookAt(from, to, (roll * Math.PI) / 180);
      if (ref === undefined || Math.hypot(...dir) < 1e-6) return;
      const sm = new SceneMotion([oriented([key(from, { roll })], 'linear', { mode: 'look-at', target: to, forward, up, bank: 0 })]);
      const out = new Float64Array(7);
      sm.evaluate(0, out);
      expect(Math.abs(Math.hypot(out[3]!, out[4]!, out[5]!, out[6]!) - 1)).toBeLessThan(1e-14);
      expect(angle(rotateByQ(out, 3, VEC[forward]), ref.t)).toBeLessThan(1e-9);
      expect(angle(rotateByQ(out, 3, VEC[up]), ref.r)).toBeLessThan(1e-9);
    }), { numRuns: 300 });
  });

  it('bank: the banked frame is the unbanked one turned about forward by φ = bank · atan(v² κ / 9.81) within 1e-9, κ from the path, for any axes', () => {
    // Keys all at one speed, so v is that speed exactly; κ = Q″ · (forward × up of the unbanked frame) / |Q′|².
    // Coordinates in hundredths (fast-check's doubles crowd near 0, where nothing banks).
    const at = fc.integer({ min: -2000, max: 2000 }).map((v) => v / 100);
    const keysArb = fc.array(fc.tuple(at, at, at), { minLength: 3, maxLength: 6 });
    let banked = 0;
    fc.assert(fc.property(keysArb, fc.integer({ min: 50, max: 800 }).map((v) => v / 100), fc.integer({ min: 0, max: 100 }).map((v) => v / 100), axesArb,
      fc.constantFrom<PathInterpolation>('catmull-rom', 'natural', 'centripetal'), fc.double({ min: 0.02, max: 0.98, noNaN: true }),
      (points, speed, bank, [forward, up], path, frac) => {
        const keys = points.map((p) => key(p, { speed }));
        const withBank = new SceneMotion([oriented(keys, path, { mode: 'path', forward, up, bank })]);
        const flat = new SceneMotion([oriented(keys, path, { mode: 'path', forward, up, bank: 0 })]);
        const t = frac * withBank.durationSec;
        const a = engineFrame(withBank, t), b = engineFrame(flat, t);
        if (a.hold) return;
        const bent = bankOfFrames(withBank, a, b, VEC[forward], VEC[up]);
        if (bent === undefined) return;
        const { kappa, turned, f } = bent;
        const cap = (80 * Math.PI) / 180;
        const phi = Math.max(-cap, Math.min(cap, bank * Math.atan((speed * speed * kappa) / 9.81)));
        expect(angle(rotateByQ(a.out, 3, VEC[forward]), f)).toBeLessThan(1e-9);
        expect(Math.abs(turned - phi)).toBeLessThan(1e-9);
        if (Math.abs(phi) > 0.01) banked++;
      }), { numRuns: 150 });
    expect(banked).toBeGreaterThan(20); // about a third of the runs bank by more than 0.01 rad
  });

  it('bank with changing speeds and either ease: φ from the engine\'s speed at that moment, within 2e-6 rad (the bank is fitted at the object\'s arc length)', () => {
    // v is the numeric derivative of the engine's exact distance; κ as above. The fit takes v where the
    // object is (its arc length s(u)), which differs from v at the frame's time by the arc-length
    // pieces' error times the acceleration: well below 2e-6 rad on these paths.
    const at = fc.integer({ min: -1000, max: 1000 }).map((v) => v / 100);
    const keysArb = fc.array(fc.tuple(at, at, at, fc.integer({ min: 50, max: 800 }).map((v) => v / 100)), { minLength: 3, maxLength: 5 });
    let banked = 0;
    fc.assert(fc.property(keysArb, fc.integer({ min: 1, max: 100 }).map((v) => v / 100), fc.constantFrom<'linear' | 'smooth'>('linear', 'smooth'),
      fc.constantFrom<PathInterpolation>('catmull-rom', 'natural', 'centripetal'), fc.double({ min: 0.02, max: 0.98, noNaN: true }),
      (points, bank, ease, path, frac) => {
        const keys = points.map(([x, y, z, speed]) => key([x, y, z], { speed }));
        const object = (b: number): SceneObject => ({ ...oriented(keys, path, { mode: 'path', bank: b }), interpolation: { path, rotation: 'euler', closed: false, ease } });
        const withBank = new SceneMotion([object(bank)]), flat = new SceneMotion([object(0)]);
        const t = frac * withBank.durationSec;
        const a = engineFrame(withBank, t), b = engineFrame(flat, t);
        if (a.hold) return;
        const bent = bankOfFrames(withBank, a, b, [1, 0, 0], [0, 1, 0]);
        if (bent === undefined) return;
        const { kappa, turned } = bent;
        const m = withBank.motion(0), dt = 1e-5 * withBank.durationSec;
        const v = (distanceAtSec(m, t + dt) - distanceAtSec(m, t - dt)) / (2 * dt);
        const cap = (80 * Math.PI) / 180;
        const phi = Math.max(-cap, Math.min(cap, bank * Math.atan((v * v * kappa) / 9.81)));
        expect(Math.abs(turned - phi)).toBeLessThan(2e-6);
        if (Math.abs(phi) > 0.01) banked++;
      }), { numRuns: 80 });
    expect(banked).toBeGreaterThan(10);
  });

  it('fits the bank into the twist on almost all of a random path, so a banked frame skips the direct formula there; never a NaN', () => {
    for (let seed = 1; seed <= 12; seed++) {
      const object = oriented(random(seed), 'catmull-rom', { mode: 'path', bank: 0.5 });
      const m = prepareMotion(object);
      const p = prepareOrientation(object, m)!;
      expect(p.intervals.every(Number.isFinite)).toBe(true);
      expect(bankFittedShare(p)).toBeGreaterThan(0.9);
      expect(bankFittedShare(prepareOrientation({ ...object, orientation: { mode: 'path', bank: 0 } }, m)!)).toBe(0);
    }
  });
});
