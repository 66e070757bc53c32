import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { objectArb } from '../../../test-support/arbitraries.ts';
import type { ObjectId, SceneObject } from '../model/types.ts';
import type { PreparedMotion } from './prepared-motion.ts';
import { HOT_STRIDE, clearHotRecord, evaluateWithHot } from './evaluate.ts';
import { ensureAllPieces } from './pieces.ts';
import { prepareMotion } from './prepare.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';
import { PIECE_STRIDE } from '../timing/inverse-table.ts';
import { packMotions, preparePacked, unpackMotions } from './transfer.ts';

const poses = (scene: SceneMotion, t: number) => {
  const out = new Float64Array(scene.count * POSE_STRIDE);
  scene.evaluate(t, out);
  return Array.from(out);
};

describe('packMotions / unpackMotions', () => {
  it('gives back every array and number bit for bit, and structured clone keeps it so', () => {
    fc.assert(fc.property(fc.array(objectArb(1, 8), { minLength: 0, maxLength: 6 }), (objects) => {
      const motions = objects.map((o) => prepareMotion(o));
      // Some with every arc-length piece built, some with none (pieces are built on entry).
      motions.forEach((m, i) => { if (i % 2 === 0) ensureAllPieces(m); });
      const packed = structuredClone(packMotions(motions));
      const back = unpackMotions(packed, objects);
      back.forEach((m, i) => {
        const o = motions[i]!;
        expect(m.source).toBe(objects[i]);
        for (const k of ['keyCount', 'rotation', 'pathLength', 'fitTolerance', 'durationSec', 'rebuiltSegments'] as const) expect(m[k]).toBe(o[k]);
        for (const k of ['keyPose', 'tangents', 'seg', 'pieceShape', 'storedPieces', 'speedSolved', 'ease'] as const) expect(Array.from(m[k])).toEqual(Array.from(o[k]));
      });
    }));
  });

  it('a motion sent with only some pieces built (at t = 0, as the loading worker does) builds the rest where it lands, and plays as one prepared there', () => {
    fc.assert(fc.property(fc.array(objectArb(2, 8), { minLength: 1, maxLength: 5 }), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 20 }), (objects, seeds) => {
      const sent = objects.map((o) => prepareMotion(o));
      const hot = new Float64Array(objects.length * HOT_STRIDE);
      const scratch = new Float64Array(POSE_STRIDE);
      sent.forEach((m, i) => { clearHotRecord(hot, i * HOT_STRIDE); evaluateWithHot(m, 0, hot, i * HOT_STRIDE, scratch, 0); });
      const scene = new SceneMotion();
      scene.adopt(objects, unpackMotions(structuredClone(packMotions(sent)), objects), structuredClone(hot));
      const reference = new SceneMotion(objects);
      const duration = reference.durationSec;
      for (const x of [...seeds, ...seeds.map((y) => 1 - y)]) expect(poses(scene, x * duration * 1.1)).toEqual(poses(reference, x * duration * 1.1));
      for (let i = 0; i < objects.length; i++) {
        ensureAllPieces(scene.motion(i));
        ensureAllPieces(reference.motion(i));
        expect(Array.from(scene.motion(i).pieceShape)).toEqual(Array.from(reference.motion(i).pieceShape));
        expect(Array.from(scene.motion(i).storedPieces)).toEqual(Array.from(reference.motion(i).storedPieces));
      }
    }), { numRuns: 60 });
  });

  it('an unpacked motion keeps its views: pieces built into one stay there, and no other motion sees them', () => {
    const objects = fc.sample(objectArb(3, 6), 3);
    const back = unpackMotions(structuredClone(packMotions(objects.map((o) => prepareMotion(o)))), objects);
    const [first, second] = back as [PreparedMotion, PreparedMotion];
    expect(first.seg).toBe(first.seg); // one view, made on the first read
    const before = Array.from(second.storedPieces);
    ensureAllPieces(first); // replaces first.storedPieces where its segments need stored pieces
    const built = first.storedPieces;
    expect(first.storedPieces).toBe(built);
    expect(Array.from(first.pieceShape).every((code) => code !== 0)).toBe(true);
    expect(Array.from(second.storedPieces)).toEqual(before);
    expect(Array.from(second.pieceShape).every((code) => code === 0)).toBe(true);
  });

  it('preparePacked: motions prepared straight into the buffers pack to what packMotions gives, bit for bit, also after some pieces were built', () => {
    fc.assert(fc.property(fc.array(objectArb(1, 8), { minLength: 0, maxLength: 6 }), fc.nat(), (objects, seed) => {
      const { motions, pack } = preparePacked(objects);
      const plain = objects.map((o) => prepareMotion(o));
      motions.forEach((m, i) => {
        for (const k of ['keyCount', 'rotation', 'pathLength', 'fitTolerance', 'durationSec', 'rebuiltSegments'] as const) expect(m[k]).toBe(plain[i]![k]);
        for (const k of ['keyPose', 'tangents', 'seg', 'pieceShape', 'storedPieces', 'speeds', 'speedSolved', 'ease'] as const) expect(Array.from(m[k])).toEqual(Array.from(plain[i]![k]));
      });
      // Pieces built before the hand-over (a shape written in place, or pieces stored: copied).
      if (seed % 2 === 1) motions.forEach((m, i) => { if (i % 2 === 0) { ensureAllPieces(m); ensureAllPieces(plain[i]!); } });
      const packed = pack(), reference = packMotions(plain);
      expect(packed.count).toBe(reference.count);
      expect(Array.from(packed.ints)).toEqual(Array.from(reference.ints));
      expect(Array.from(packed.bytes)).toEqual(Array.from(reference.bytes));
      expect(Array.from(packed.floats)).toEqual(Array.from(reference.floats));
    }));
    // A motion that stored pieces before the hand-over (rare: a segment no shape gives) is copied.
    const objects = fc.sample(objectArb(3, 5), 3);
    const { motions, pack } = preparePacked(objects);
    const plain = objects.map((o) => prepareMotion(o));
    const stored = Float64Array.from({ length: 1 + PIECE_STRIDE }, (_, k) => (k === 0 ? 1 : k / 7));
    motions[1]!.storedPieces = stored;
    plain[1]!.storedPieces = stored;
    const packed = pack(), reference = packMotions(plain);
    expect(Array.from(packed.floats)).toEqual(Array.from(reference.floats));
    expect(Array.from(packed.ints)).toEqual(Array.from(reference.ints));
  });

  it('refuses motions that do not fit their objects', () => {
    const a = objectArb(2, 2);
    const [o1, o2] = fc.sample(a, 2) as [SceneObject, SceneObject];
    const packed = packMotions([prepareMotion(o1)]);
    expect(() => unpackMotions(packed, [o1, o2])).toThrow(RangeError);
    expect(() => unpackMotions(packed, [{ ...o1, keyframes: [...o1.keyframes, ...o1.keyframes] }])).toThrow(/keys/);
  });
});

describe('SceneMotion.adopt', () => {
  it('plays motions prepared elsewhere exactly as sync would, with or without hot records', () => {
    fc.assert(fc.property(fc.array(objectArb(1, 6), { minLength: 1, maxLength: 5 }), fc.double({ min: 0, max: 30, noNaN: true }), (objects, t) => {
      const reference = new SceneMotion(objects);
      const motions = unpackMotions(structuredClone(packMotions(objects.map((o) => prepareMotion(o)))), objects);
      const plain = new SceneMotion();
      plain.adopt(objects, motions);
      // Hot records evaluated at time 0 beforehand (what the loading worker sends along).
      const hot = new Float64Array(objects.length * HOT_STRIDE);
      const scratch = new Float64Array(POSE_STRIDE);
      motions.forEach((m, i) => { clearHotRecord(hot, i * HOT_STRIDE); evaluateWithHot(m, 0, hot, i * HOT_STRIDE, scratch, 0); });
      const warm = new SceneMotion();
      warm.adopt(objects, motions, hot);
      expect(plain.durationSec).toBe(reference.durationSec);
      expect(warm.durationSec).toBe(reference.durationSec);
      for (const time of [0, t, 0]) {
        expect(poses(plain, time)).toEqual(poses(reference, time));
        expect(poses(warm, time)).toEqual(poses(reference, time));
      }
    }));
  });

  it('a later sync keeps the adopted motions of unchanged objects', () => {
    const objects = fc.sample(objectArb(2, 4), 3).map((o, i) => ({ ...o, id: `o${i}` as ObjectId }));
    const scene = new SceneMotion();
    scene.adopt(objects, objects.map((o) => prepareMotion(o)));
    const kept = scene.motion(1);
    scene.sync([objects[0]!, objects[1]!, { ...objects[2]!, name: 'renamed' }]);
    expect(scene.motion(1)).toBe(kept);
    scene.sync(objects.slice(1));
    expect(scene.motion(0)).toBe(kept);
  });

  it('refuses motions that were not prepared from the given objects', () => {
    const objects = fc.sample(objectArb(1, 3), 2);
    const motions = objects.map((o) => prepareMotion(o));
    const scene = new SceneMotion();
    expect(() => scene.adopt(objects, [motions[1]!, motions[0]!])).toThrow(RangeError);
    expect(() => scene.adopt(objects, motions.slice(0, 1))).toThrow(RangeError);
    expect(() => scene.adopt(objects, motions, new Float64Array(HOT_STRIDE))).toThrow(RangeError);
  });
});
