// Version 2 timing in the editor's edits: the object's default ease, a pin refused by the store's
// invariant with the message shown beside the field, and Fit to duration as one store transaction.
import { describe, expect, it } from 'vitest';
import { playabilityProblem } from '../model/playable.ts';
import type { ObjectId } from '../model/types.ts';
import { SceneMotion } from '../motion/scene-motion.ts';
import { setInterpolation, setKeyframe } from './commands.ts';
import { fitToDurationCommand } from './fit-duration.ts';
import { insertOnPath } from './insert-on-path.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { keyArrivalSec } from '../motion/query.ts';
import { DocumentStore } from './store.ts';
import { createObject, createScene, key } from '../../../test-support/records.ts';

const A = 'a' as ObjectId;
const store = () => new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([10, 0, 0]), key([20, 0, 0])])]), undefined,
  (next, previous) => playabilityProblem(next.objects, previous.objects));

describe('timing edits', () => {
  it('sets the object default ease, one undo step', () => {
    const s = store();
    expect(setInterpolation(s, A, { ease: 'smooth' })).toBe(true);
    expect(s.doc.objects[0]!.interpolation.ease).toBe('smooth');
    expect(setInterpolation(s, A, { ease: 'smooth' })).toBe(false);
    s.undo();
    expect(s.doc.objects[0]!.interpolation.ease).toBeUndefined();
  });

  it('pins a key, and refuses a pin that cannot be reached with the located reason', () => {
    const s = store();
    expect(setKeyframe(s, A, 2, { time: 5 })).toBe(true);
    expect(s.doc.objects[0]!.keyframes[2]!.time).toBe(5);
    // 20 units at most at speed 1000: 0.02 s is the earliest.
    expect(setKeyframe(s, A, 2, { time: 0.01 })).toBe(false);
    expect(s.refusal).toBe('Key 3 of a cannot be reached by 0.01 s, the earliest possible is 0.02 s.');
    expect(s.doc.objects[0]!.keyframes[2]!.time).toBe(5);
  });
});

describe('Fit to duration through the store', () => {
  it('is one undo step that makes the scene last the seconds typed', () => {
    const s = store();
    expect(fitToDurationCommand(s, 4)).toBeUndefined();
    expect(Math.abs(new SceneMotion(s.doc.objects).durationSec - 4)).toBeLessThanOrEqual(1e-9);
    s.undo();
    expect(s.doc.objects[0]!.keyframes.map((k) => k.speed)).toEqual([1, 1, 1]);
    expect(fitToDurationCommand(s, -1)).toBe('The duration must be a number of seconds above 0 and at most 86400 (got -1).');
  });
});

describe('a key inserted on the path of a pinned run', () => {
  it('keeps the motion: its typed speed is the one the run’s factor turns into the speed there, and it keeps the segment’s ease', () => {
    const o = createObject('cube', 'a', 'a', [key([0, 0, 0]), key([10, 0, 0], { ease: 'smooth' }), key([20, 0, 0], { time: 4 }), key([30, 0, 0])]);
    const m = prepareMotion(o);
    const r = insertOnPath(o, m, 1, 0.5);
    const inserted = r.keyframes[r.key]!;
    expect(inserted.ease).toBe('smooth');
    const after = prepareMotion({ ...o, keyframes: r.keyframes });
    // The run is solved with factor 5/2 (20 units in 4 s at typed speed 1): the new key's typed speed is about 1, not 2.5.
    expect(inserted.speed).toBeCloseTo(1, 2);
    expect(Math.abs(keyArrivalSec(after, 3) - 4)).toBeLessThanOrEqual(1e-9);
    expect(keyArrivalSec(after, 4)).toBeCloseTo(keyArrivalSec(m, 3), 2);
  });
});
