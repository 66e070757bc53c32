// Building ahead of the playhead (ahead.ts): the segments the playhead enters next get their
// pieces before it enters them, in the play direction, within the time it is given; and a motion
// built ahead plays bit for bit as one built on entry.
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import type { SceneObject } from '../model/types.ts';
import { AHEAD_STEP_SEC, AHEAD_STEP_SEC_ELSEWHERE, SegmentsAhead } from './ahead.ts';
import { hasPieces } from './pieces.ts';
import { SEG_START, SEG_STRIDE, type PreparedMotion } from './prepared-motion.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';
import type { SegmentBuilder } from './tables-elsewhere.ts';

/** A builder elsewhere that only records what it is given (nothing gets built). */
function recorder(): SegmentBuilder & { taken: { m: PreparedMotion; k: number }[]; flushes: number } {
  const r = { taken: [] as { m: PreparedMotion; k: number }[], flushes: 0, ready: true,
    take: (m: PreparedMotion, k: number) => { r.taken.push({ m, k }); },
    flush: () => { r.flushes++; } };
  return r;
}

/** Objects of 6 keys whose keys are reached at different times (speeds differ per object). */
const objects = (n: number): SceneObject[] => Array.from({ length: n }, (_, o) => makeObject(
  Array.from({ length: 6 }, (_, i) => key([i * 3 + o, Math.sin(i * 1.7 + o) * 5, Math.cos(i * 0.9) * 6], { speed: 2 + ((i + o) % 4) })),
  'catmull-rom', 'euler', `o${o}`));

/** Segment k of m is travelled somewhere in [a, b]. */
const overlaps = (m: PreparedMotion, k: number, a: number, b: number) => {
  const start = m.seg[k * SEG_STRIDE + SEG_START]!;
  const end = k + 2 < m.keyCount ? m.seg[(k + 1) * SEG_STRIDE + SEG_START]! : m.durationSec;
  return start <= b && end >= a;
};
const segments = (motion: SceneMotion) => Array.from({ length: motion.count }, (_, i) => motion.motion(i))
  .flatMap((m) => Array.from({ length: m.keyCount - 1 }, (_, k) => ({ m, k })));
const always = () => true;
/** How far ahead the tests ask for (s). */
const REACH = 1;

describe('SegmentsAhead', () => {
  it('builds every segment the playhead enters within the reach, and none beyond its last step', () => {
    const motion = new SceneMotion(objects(20));
    const t = 1.2;
    expect(new SegmentsAhead().run(motion, t, 1, REACH, always)).toBeGreaterThan(0);
    for (const { m, k } of segments(motion)) {
      if (overlaps(m, k, t, t + REACH)) expect(hasPieces(m, k)).toBe(true);
      if (!overlaps(m, k, t - 1e-9, t + REACH + AHEAD_STEP_SEC)) expect(hasPieces(m, k)).toBe(false);
    }
  });

  it('looks behind the playhead when it plays backward', () => {
    const motion = new SceneMotion(objects(20));
    const t = 5;
    new SegmentsAhead().run(motion, t, -1, REACH, always);
    for (const { m, k } of segments(motion)) {
      if (overlaps(m, k, t - REACH, t)) expect(hasPieces(m, k)).toBe(true);
      if (!overlaps(m, k, t - REACH - AHEAD_STEP_SEC, t + 1e-9)) expect(hasPieces(m, k)).toBe(false);
    }
  });

  it('stops when it has no time left and goes on from there in the next call', () => {
    const motion = new SceneMotion(objects(200));
    const ahead = new SegmentsAhead();
    let asked = 0;
    const first = ahead.run(motion, 1, 1, REACH, () => ++asked <= 2);
    const total = first + ahead.run(motion, 1, 1, REACH, always);
    const want = segments(new SceneMotion(objects(200))).length;
    expect(first).toBeGreaterThan(0);
    expect(total).toBeGreaterThan(first);
    expect(total).toBeLessThan(want);
    for (const { m, k } of segments(motion)) if (overlaps(m, k, 1, 1 + REACH)) expect(hasPieces(m, k)).toBe(true);
    // Inside the span it made sure of, a later call has nothing to do.
    expect(ahead.run(motion, 1, 1, REACH, always)).toBe(0);
  });

  it('after forget(), builds again what an edit threw away', () => {
    const list = objects(5);
    const motion = new SceneMotion(list);
    const ahead = new SegmentsAhead();
    ahead.run(motion, 0, 1, REACH, always);
    const moved = list.map((o) => ({ ...o, keyframes: o.keyframes.map((k) => ({ ...k, position: [k.position[0] + 1, k.position[1], k.position[2]] as const })) }));
    motion.sync(moved);
    ahead.forget();
    expect(ahead.run(motion, 0, 1, REACH, always)).toBeGreaterThan(0);
  });

  it('after an edit of one object (changed, added or deleted), builds that object\'s segments in the span at once and scans no other again', () => {
    const list = objects(40);
    const motion = new SceneMotion(list);
    const ahead = new SegmentsAhead();
    const t = 1.5;
    ahead.run(motion, t, 1, REACH, always);
    const changed = { ...list[7]!, keyframes: list[7]!.keyframes.map((k) => ({ ...k, speed: k.speed + 1 })) };
    const added = makeObject(list[3]!.keyframes.map((k) => ({ ...k, position: [k.position[0], k.position[1] + 2, k.position[2]] as const })), 'catmull-rom', 'euler', 'new');
    const edits: { objects: SceneObject[]; head: number; removed: number; inserted: number }[] = [
      { objects: list.map((o, i) => (i === 7 ? changed : o)), head: 7, removed: 1, inserted: 1 },
      { objects: [...list.slice(0, 12), added, ...list.slice(12)], head: 12, removed: 0, inserted: 1 },
      { objects: list, head: 12, removed: 1, inserted: 0 },
    ];
    let asked = 0;
    for (const edit of edits) {
      motion.sync(edit.objects, { head: edit.head, removed: edit.removed, inserted: edit.inserted, tail: edit.objects.length - edit.head - edit.inserted });
      ahead.spliced(motion, edit.head, edit.removed, edit.inserted);
      for (const { m, k } of segments(motion)) if (overlaps(m, k, t, t + REACH)) expect(hasPieces(m, k)).toBe(true);
      // Nothing is left to build, and no scan of the 40 objects starts again.
      expect(ahead.run(motion, t, 1, REACH, () => (asked++, true))).toBe(0);
    }
    expect(asked).toBe(0);
    // Without spliced (the old way), the same edit set off a scan of every object.
    ahead.forget();
    ahead.run(motion, t, 1, REACH, () => (asked++, true));
    expect(asked).toBeGreaterThanOrEqual(40 / 4);
  });

  it('a scan in progress goes on at its place after an edit before it, and still builds every segment in its window', () => {
    const list = objects(200);
    const motion = new SceneMotion(list);
    const ahead = new SegmentsAhead();
    let asked = 0;
    // One scan's reach, so only its window is built; it stops 36 objects in.
    ahead.run(motion, 1, 1, AHEAD_STEP_SEC, () => ++asked <= 10);
    motion.sync(list.slice(1), { head: 0, removed: 1, inserted: 0, tail: 199 });
    ahead.spliced(motion, 0, 1, 0);
    ahead.run(motion, 1, 1, AHEAD_STEP_SEC, always);
    for (const { m, k } of segments(motion)) if (overlaps(m, k, 1, 1 + AHEAD_STEP_SEC)) expect(hasPieces(m, k)).toBe(true);
  });

  it('changes no pose: frames played with pieces built ahead equal frames built on entry', () => {
    const ahead = new SceneMotion(objects(30)), entry = new SceneMotion(objects(30));
    const builder = new SegmentsAhead();
    const a = new Float32Array(30 * POSE_STRIDE), b = new Float32Array(30 * POSE_STRIDE);
    for (let f = 0; f <= 300; f++) {
      const t = f / 30;
      ahead.evaluate(t, a);
      builder.run(ahead, t, 1, REACH, always);
      entry.evaluate(t, b);
      expect(Array.from(a)).toEqual(Array.from(b));
    }
  });

  it('with a builder elsewhere, hands over each segment within the reach once, forward and backward, over several calls', () => {
    for (const direction of [1, -1] as const) {
      const motion = new SceneMotion(objects(40));
      const ahead = new SegmentsAhead();
      const b = recorder();
      const t = 3.1, reach = 2.5;
      let asked = 0;
      // Stopped every 7 objects and called again, at a playhead that moves inside the span.
      for (let call = 0; call < 200; call++) ahead.run(motion, t + direction * call * 0.001, direction, reach, () => ++asked % 7 !== 0, b);
      const a = direction > 0 ? t : t - reach - AHEAD_STEP_SEC_ELSEWHERE, z = direction > 0 ? t + reach + AHEAD_STEP_SEC_ELSEWHERE : t;
      const keys = b.taken.map(({ m, k }) => `${m.source.id}/${k}`);
      expect(new Set(keys).size).toBe(keys.length);
      for (const { m, k } of segments(motion)) {
        const near = direction > 0 ? overlaps(m, k, t, t + reach) : overlaps(m, k, t - reach, t);
        if (near) expect(keys).toContain(`${m.source.id}/${k}`);
        if (!overlaps(m, k, a - 1e-9, z + 1e-9)) expect(keys).not.toContain(`${m.source.id}/${k}`);
        expect(hasPieces(m, k)).toBe(false);
      }
      expect(b.flushes).toBeGreaterThan(0);
    }
  });
});
