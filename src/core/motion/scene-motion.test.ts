import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { listSplice, type ListSplice } from '../model/list-splice.ts';
import type { SceneObject } from '../model/types.ts';
import { POSE_STRIDE, SceneMotion, keyArrivalSec, prepareMotion } from './index.ts';
import { ensureAllPieces } from './pieces.ts';
import { SEG_LENGTH, SEG_STRIDE } from './prepared-motion.ts';

const objects = (): SceneObject[] => [
  makeObject([key([0, 0, 0]), key([10, 0, 0]), key([10, 0, 10]), key([0, 5, 10])], 'catmull-rom', 'euler', 'a'),
  makeObject([key([0, 0, 0], { speed: 4 }), key([0, 20, 0], { speed: 4 })], 'linear', 'quaternion', 'b'),
];

describe('SceneMotion', () => {
  it('lasts as long as its longest object and evaluates every object', () => {
    const scene = new SceneMotion(objects());
    expect(scene.count).toBe(2);
    expect(scene.durationSec).toBeCloseTo(Math.max(scene.motion(0).durationSec, 5), 12);
    const out = new Float32Array(2 * POSE_STRIDE);
    scene.evaluate(1e9, out);
    expect(Array.from(out.slice(0, 3))).toEqual([0, 5, 10]);
    expect(Array.from(out.slice(POSE_STRIDE, POSE_STRIDE + 3))).toEqual([0, 20, 0]);
  });

  it('re-prepares only what changed, and gives what a fresh preparation gives', () => {
    const list = objects();
    const scene = new SceneMotion(list);
    const untouched = scene.motion(1);
    const edited = { ...list[0]!, keyframes: list[0]!.keyframes.map((k, i) => (i === 3 ? { ...k, position: [1, 6, 11] as const } : k)) };
    const next = [edited, list[1]!];
    scene.sync(next);
    expect(scene.motion(1)).toBe(untouched);
    const fresh = prepareMotion(edited);
    ensureAllPieces(scene.motion(0));
    ensureAllPieces(fresh);
    expect(Array.from(scene.motion(0).pieceShape)).toEqual(Array.from(fresh.pieceShape));
    expect(Array.from(scene.motion(0).storedPieces)).toEqual(Array.from(fresh.storedPieces));
    expect(Array.from(scene.motion(0).seg)).toEqual(Array.from(fresh.seg));
    // Only the segments whose shape the moved key touches got new arc-length tables.
    expect(scene.motion(0).rebuiltSegments).toBeLessThan(3);
    expect(scene.motion(0).seg[0 * SEG_STRIDE + SEG_LENGTH]).toBe(prepareMotion(list[0]!).seg[SEG_LENGTH]);
  });

  it('moving one key of a long catmull-rom path rebuilds only the four segments around it', () => {
    const keys = Array.from({ length: 20 }, (_, i) => key([i * 3, Math.sin(i) * 4, Math.cos(i * 0.5) * 6]));
    const object = makeObject(keys, 'catmull-rom', 'euler', 'long');
    const scene = new SceneMotion([object]);
    expect(scene.motion(0).rebuiltSegments).toBe(19);
    const moved = { ...object, keyframes: keys.map((k, i) => (i === 10 ? { ...k, position: [30, 1, 0.5] as const } : k)) };
    scene.sync([moved]);
    expect(scene.motion(0).rebuiltSegments).toBe(4); // segments 8–11 use key 10 or its tangent
    const speedOnly = { ...moved, keyframes: moved.keyframes.map((k, i) => (i === 5 ? { ...k, speed: 7 } : k)) };
    scene.sync([speedOnly]);
    expect(scene.motion(0).rebuiltSegments).toBe(0); // timing changed, shape did not
  });

  it('follows inserts, deletes and reorders by id, and playback picks up edits at once', () => {
    const list = objects();
    const scene = new SceneMotion(list);
    const out = new Float32Array(3 * POSE_STRIDE);
    scene.evaluate(1, out);
    const c = makeObject([key([7, 7, 7])], 'linear', 'euler', 'c');
    scene.sync([list[1]!, c, list[0]!]);
    expect(scene.count).toBe(3);
    scene.evaluate(1, out);
    expect(out[1]).toBeCloseTo(4, 5); // b moved 4 units up in 1 s
    expect(Array.from(out.slice(POSE_STRIDE, POSE_STRIDE + 3))).toEqual([7, 7, 7]);
    scene.sync([c]);
    scene.evaluate(1, out);
    expect(Array.from(out.slice(0, 3))).toEqual([7, 7, 7]);
  });

  it('evaluateObject writes the same pose as evaluate, for that object only', () => {
    const scene = new SceneMotion(objects());
    const a = new Float32Array(2 * POSE_STRIDE), b = new Float32Array(2 * POSE_STRIDE).fill(-1);
    for (const t of [0, 0.7, 2.2, 3.9, 50]) {
      scene.evaluate(t, a);
      scene.evaluateObject(0, t, b);
      expect(Array.from(b.slice(0, POSE_STRIDE))).toEqual(Array.from(a.slice(0, POSE_STRIDE)));
    }
    expect(b[POSE_STRIDE]).toBe(-1);
  });

  it('plays backward as well as forward (hot records reload in both directions)', () => {
    const scene = new SceneMotion(objects());
    const fwd: number[] = [], back: number[] = [];
    const out = new Float64Array(2 * POSE_STRIDE);
    const steps = 200, d = scene.durationSec;
    for (let k = 0; k <= steps; k++) {
      scene.evaluate((d * k) / steps, out);
      fwd.push(out[0]!, out[2]!, out[3]!);
    }
    for (let k = steps; k >= 0; k--) {
      scene.evaluate((d * k) / steps, out);
      back.unshift(out[0]!, out[2]!, out[3]!);
    }
    expect(back).toEqual(fwd);
  });

  it('adding and deleting objects keeps every other preparation and plays as a fresh preparation does', () => {
    const make = (i: number) => makeObject([key([i, 0, 0]), key([i + 5, 2, i % 3]), key([i, 4, 6])], 'catmull-rom', 'euler', `o${i}`);
    let list = Array.from({ length: 40 }, (_, i) => make(i));
    const scene = new SceneMotion(list);
    const out = new Float64Array(200 * POSE_STRIDE), want = new Float64Array(200 * POSE_STRIDE);
    scene.evaluate(1.3, out); // every hot record loaded, so a kept record that went stale would show
    let seed = 7;
    const rnd = (n: number) => ((seed = (seed * 1103515245 + 12345) % 2147483648) % n);
    for (let step = 0; step < 80; step++) {
      const before = list.map((o, i) => [o, scene.motion(i)] as const);
      const at = rnd(list.length + 1);
      const op = rnd(4);
      if (op === 0 || list.length < 2) list = [...list.slice(0, at), make(1000 + step), ...list.slice(at)];
      else if (op === 1) list = list.filter((_, i) => i !== at % list.length);
      else if (op === 2) { const i = at % list.length; list = [...list.slice(0, i), list[(i + 1) % list.length]!, ...list.slice(i + 1)].filter((o, j, all) => all.indexOf(o) === j); }
      else list = [...list.slice(at), ...list.slice(0, at)]; // a rotation: every object moves
      scene.sync(list);
      for (const [o, m] of before) {
        const i = list.indexOf(o);
        if (i >= 0) expect(scene.motion(i)).toBe(m); // kept, not prepared again
      }
      const t = (step % 17) * 0.4;
      scene.evaluate(t, out);
      const fresh = new SceneMotion(list);
      fresh.evaluate(t, want);
      expect(Array.from(out.subarray(0, list.length * POSE_STRIDE))).toEqual(Array.from(want.subarray(0, list.length * POSE_STRIDE)));
      expect(scene.durationSec).toBe(fresh.durationSec);
    }
  });

  it('the scene\'s duration follows every edit: the longest object deleted, made shorter in place, added, or changed with others moved in the same sync', () => {
    // Object i lasts about (i + 1) · 5 s: the last one is the longest.
    const make = (id: string, length: number) => makeObject([key([0, 0, 0], { speed: 1 }), key([length, 0, 0], { speed: 1 })], 'linear', 'euler', id);
    let list = Array.from({ length: 12 }, (_, i) => make(`o${i}`, (i + 1) * 5));
    const scene = new SceneMotion(list);
    const check = (what: string) => expect(scene.durationSec, what).toBe(new SceneMotion(list).durationSec);
    const longest = () => list.reduce((best, o, i) => (scene.motion(i).durationSec > scene.motion(best).durationSec ? i : best), 0);
    const edits: [string, () => SceneObject[], ListSplice | undefined][] = [
      ['the longest deleted', () => list.filter((_, i) => i !== longest()), undefined],
      ['the longest made shorter in place', () => list.map((o, i) => (i === longest() ? make(o.id, 1) : o)), undefined],
      ['a longer one added', () => [...list.slice(0, 3), make('long', 500), ...list.slice(3)], { head: 3, removed: 0, inserted: 1, tail: list.length - 3 }],
      ['a shorter one added', () => [...list.slice(0, 2), make('short', 2), ...list.slice(2)], { head: 2, removed: 0, inserted: 1, tail: list.length - 2 }],
      ['the longest made shorter while two others swap', () => {
        const i = longest(), next = list.map((o, k) => (k === i ? make(o.id, 3) : o));
        const a = (i + 2) % next.length, b = (i + 3) % next.length;
        [next[a], next[b]] = [next[b]!, next[a]!];
        return next;
      }, undefined],
      ['a shorter one deleted', () => list.filter((o) => o.id !== 'short'), undefined],
      ['the new longest deleted', () => { const i = longest(); return list.filter((_, k) => k !== i); }, undefined],
    ];
    for (const [what, next, known] of edits) {
      const before = list;
      list = next();
      scene.sync(list, known ?? (list.length !== before.length ? listSplice(before, list) : undefined));
      check(what);
    }
  });

  describe('oriented objects and cameras across adds, deletes, moves and edits', () => {
    // A mix of every kind whose preparation lives beside the motion: path mode, look-at at another
    // object (by id), look-at at a fixed point, cameras with a fov per key, and plain objects.
    const kinds = (i: number, rev = 0): SceneObject => {
      // Rolls and fovs that differ per key, so a wrong hot record (another object's segment) shows.
      const keys = [
        key([i, 0, 0], { speed: 3, fov: 30 + (i % 5) * 10, roll: i % 7 }), key([i + 5 + rev, 2, i % 3], { fov: 70, roll: 40 }),
        key([i, 4 + rev, 6], { speed: 2, fov: 40, roll: -20 }),
      ];
      const base = makeObject(keys, 'catmull-rom', 'euler', `o${i}`);
      switch (i % 6) {
        case 0: return { ...base, orientation: { mode: 'path', bank: 0.5 } };
        case 1: return { ...base, orientation: { mode: 'look-at', target: `o${(i * 7 + rev) % 40}`, bank: 0 } };
        case 2: return { ...base, type: 'camera', orientation: { mode: 'look-at', target: `o${(i + 3) % 40}`, bank: 0 } };
        case 3: return { ...base, type: 'camera' };
        case 4: return { ...base, orientation: { mode: 'look-at', target: [0, 20, i], bank: 0 } };
        default: return base;
      }
    };
    const targetOf = (o: SceneObject) => (typeof o.orientation?.target === 'string' ? o.orientation.target : undefined);

    it('plays, poses one object and gives fovs as a fresh preparation does', () => {
      let list = Array.from({ length: 40 }, (_, i) => kinds(i));
      const scene = new SceneMotion(list);
      const out = new Float64Array(200 * POSE_STRIDE), want = new Float64Array(200 * POSE_STRIDE), one = new Float64Array(200 * POSE_STRIDE);
      scene.evaluate(1.3, out);
      let seed = 11;
      // The high bits of the generator: its low bits repeat after a few steps.
      const rnd = (n: number) => Math.floor(((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * n);
      let dangling = 0;
      for (let step = 0; step < 160; step++) {
        const at = rnd(list.length + 1);
        const op = rnd(6);
        if (op === 0 || list.length < 4) list = [...list.slice(0, at), kinds(40 + step), ...list.slice(at)];
        else if (op === 1) list = list.filter((_, i) => i !== at % list.length);
        else if (op === 2) { const i = at % list.length, j = rnd(list.length); const moved = list.filter((_, k) => k !== i); moved.splice(j, 0, list[i]!); list = moved; }
        else if (op === 3) list = [...list.slice(at), ...list.slice(0, at)];
        else if (op === 4) {
          // An edit in place: the same id, other keys (and another target for a look-at).
          const i = at % list.length, n = Number(list[i]!.id.slice(1));
          list = list.map((o, k) => (k === i ? { ...kinds(n, 1 + step), id: o.id } : o));
        } else {
          // Undo of a delete: an object that went comes back, its old targets with it.
          const gone = Array.from({ length: 40 + step }, (_, n) => n).filter((n) => !list.some((o) => o.id === `o${n}`));
          if (gone.length > 0) list = [...list.slice(0, at), kinds(gone[rnd(gone.length)]!), ...list.slice(at)];
        }
        scene.sync(list);
        const t = (step % 13) * 0.45;
        scene.evaluate(t, out);
        const fresh = new SceneMotion(list);
        fresh.evaluate(t, want);
        const ids = new Set<string>(list.map((o) => o.id));
        for (let i = 0; i < list.length; i++) {
          const o = list[i]!, p = i * POSE_STRIDE;
          const target = targetOf(o);
          // A look-at object whose target went keeps its last orientation, which a fresh preparation has not seen.
          const to = target !== undefined && !ids.has(target) ? (dangling++, 3) : POSE_STRIDE;
          expect(Array.from(out.subarray(p, p + to)), `${o.id} at ${t}, step ${step}`).toEqual(Array.from(want.subarray(p, p + to)));
          expect(scene.isOriented(i)).toBe(fresh.isOriented(i));
          expect(scene.isCamera(i)).toBe(fresh.isCamera(i));
          if (o.type === 'camera') expect(scene.fovAt(i, t)).toBe(fresh.fovAt(i, t));
        }
        const k = rnd(list.length);
        scene.evaluateObject(k, t, one);
        const pk = k * POSE_STRIDE;
        const target = targetOf(list[k]!);
        const to = target !== undefined && !ids.has(target) ? 3 : POSE_STRIDE;
        expect(Array.from(one.subarray(pk, pk + to))).toEqual(Array.from(want.subarray(pk, pk + to)));
        expect(scene.durationSec).toBe(fresh.durationSec);
      }
      expect(dangling).toBeGreaterThan(0); // the fuzz did delete targets
    });

    it('a look-at object keeps its last orientation when its target is deleted, follows it again when it comes back, wherever both move', () => {
      const target = makeObject([key([10, 2, 0], { speed: 2 }), key([10, 2, 10], { speed: 2 })], 'linear', 'euler', 'target');
      const eye: SceneObject = { ...makeObject([key([0, 0, 0]), key([0, 0, 5])], 'linear', 'euler', 'eye'), orientation: { mode: 'look-at', target: 'target', bank: 0 } };
      const cam: SceneObject = { ...makeObject([key([0, 1, 0], { fov: 20 }), key([0, 1, 8], { fov: 80 })], 'linear', 'euler', 'cam'), type: 'camera', orientation: { mode: 'look-at', target: 'target', bank: 0 } };
      const filler = (n: number, prefix: string) => Array.from({ length: n }, (_, i) => makeObject([key([i, 0, 0]), key([i, 3, 0])], 'linear', 'euler', `${prefix}${i}`));
      const scene = new SceneMotion([eye, cam, target]);
      const out = new Float64Array(100 * POSE_STRIDE);
      scene.evaluate(1, out);
      const eyeAt1 = Array.from(out.subarray(3, 7)), camAt1 = Array.from(out.subarray(10, 14));
      // Delete the target and put objects before both: the two keep their orientation from t = 1.
      let list = [...filler(5, 'f'), eye, ...filler(3, 'g'), cam];
      scene.sync(list);
      scene.evaluate(2, out);
      expect(Array.from(out.subarray(5 * POSE_STRIDE + 3, 6 * POSE_STRIDE))).toEqual(eyeAt1);
      expect(Array.from(out.subarray(9 * POSE_STRIDE + 3, 10 * POSE_STRIDE))).toEqual(camAt1);
      expect(scene.fovAt(9, 2)).toBe(new SceneMotion([cam]).fovAt(0, 2));
      // The target comes back first in the list: both aim at it again, as a fresh preparation does.
      list = [target, ...list];
      scene.sync(list);
      const fresh = new SceneMotion(list), want = new Float64Array(100 * POSE_STRIDE);
      for (const t of [0.5, 3, 6]) {
        scene.evaluate(t, out);
        fresh.evaluate(t, want);
        expect(Array.from(out.subarray(0, list.length * POSE_STRIDE))).toEqual(Array.from(want.subarray(0, list.length * POSE_STRIDE)));
        expect(scene.fovAt(10, t)).toBe(fresh.fovAt(10, t));
      }
    });
  });

  it('a hold is written once into the buffer the last frame wrote, and whatever else runs in between, every frame shows what a fresh scene shows', () => {
    // Holds between the keys, a camera (fovAt), a `path` and a `look-at` object beside the typed ones.
    const held = (id: string, dx: number): SceneObject => makeObject(
      [key([dx, 0, 0], { hold: 0.5 }), key([dx + 4, 1, 0], { hold: 1.5, rotation: [0, 90, 0] }), key([dx + 4, 1, 6], { rotation: [30, 0, 10] })],
      'catmull-rom', 'euler', id,
    );
    const base: SceneObject[] = [
      held('h0', 0), held('h1', 10),
      { ...held('p', 20), orientation: { mode: 'path', bank: 0.5 } },
      { ...held('l', 30), orientation: { mode: 'look-at', target: [0, 50, 200], bank: 0 } },
      { ...held('cam', 40), type: 'camera' },
    ];
    // Times anywhere, and often inside one of the three holds (at key 0, at key 1, after the end).
    const first = new SceneMotion(base).motion(0);
    const time = fc.oneof(
      fc.double({ min: 0, max: first.durationSec + 1, noNaN: true }),
      fc.constantFrom(0.25, keyArrivalSec(first, 1) + 0.5, keyArrivalSec(first, 1) + 1.2, first.durationSec + 0.5),
    );
    const op = fc.oneof(
      fc.record({ kind: fc.constant('frame' as const), t: time, other: fc.boolean() }),
      fc.record({ kind: fc.constant('object' as const), i: fc.integer({ min: 0, max: 4 }), t: time, other: fc.boolean() }),
      fc.record({ kind: fc.constant('fov' as const), t: time }),
      fc.record({ kind: fc.constant('edit' as const), i: fc.integer({ min: 0, max: 4 }), hold: fc.double({ min: 0, max: 2, noNaN: true }) }),
      // Objects added or deleted before others: their places in the buffer move, their hot records stay in their slots.
      fc.record({ kind: fc.constant('add' as const), i: fc.integer({ min: 0, max: 9 }) }),
      fc.record({ kind: fc.constant('delete' as const), i: fc.integer({ min: 0, max: 9 }) }),
    );
    fc.assert(fc.property(fc.array(op, { minLength: 1, maxLength: 40 }), (ops) => {
      let list = base.slice();
      const scene = new SceneMotion(list);
      const room = (base.length + ops.length) * POSE_STRIDE;
      const a = new Float32Array(room), b = new Float32Array(room);
      let added = 0;
      for (const o of ops) {
        if (o.kind === 'frame') {
          const out = o.other ? b : a;
          scene.evaluate(o.t, out);
          const fresh = new Float32Array(list.length * POSE_STRIDE);
          new SceneMotion(list).evaluate(o.t, fresh);
          expect(Array.from(out.subarray(0, list.length * POSE_STRIDE))).toEqual(Array.from(fresh));
        } else if (o.kind === 'add') {
          const at = o.i % (list.length + 1);
          list = [...list.slice(0, at), held(`n${added++}`, 50 + added), ...list.slice(at)];
          scene.sync(list);
        } else if (o.kind === 'delete') {
          // The camera (fovAt) and the look-at object stay, so the other ops keep their meaning.
          const at = o.i % list.length;
          if (list.length > 5 && list[at]!.type !== 'camera' && list[at]!.orientation === undefined) {
            list = list.filter((_, i) => i !== at);
            scene.sync(list);
          }
        } else if (o.kind === 'object') {
          scene.evaluateObject(o.i % list.length, o.t, o.other ? b : a);
        } else if (o.kind === 'fov') {
          expect(scene.fovAt(list.findIndex((x) => x.type === 'camera'), o.t)).toBe(50);
        } else {
          list = list.map((x, i) => (i === o.i % list.length ? { ...x, keyframes: x.keyframes.map((k, j) => (j === 1 ? { ...k, hold: o.hold } : k)) } : x));
          scene.sync(list);
        }
      }
    }), { numRuns: 200 });
  });
});
