import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DocumentStore, type Draft } from './store.ts';
import { validateSceneJson } from '../model/validate.ts';
import { toSceneJson } from '../model/write.ts';
import { standstillProblem } from '../model/standstill.ts';
import { addObject, deleteObject, renameObject, setKeyframe, patchKeyframe } from './commands.ts';
import { createObject, createScene, key } from '../../../test-support/records.ts';
import type { ObjectId } from '../model/types.ts';

const id = (s: string) => s as ObjectId;

describe('DocumentStore', () => {
  it('undoes and redoes one transaction', () => {
    const s = new DocumentStore(createScene());
    const start = s.doc;
    addObject(s, createObject('cube', 'a'));
    expect(s.doc.objects.map((o) => o.id)).toEqual(['a']);
    expect(s.undo()).toBe(true);
    expect(s.doc.objects).toEqual([]);
    expect(s.doc).toEqual(start);
    expect(s.redo()).toBe(true);
    expect(s.doc.objects.map((o) => o.id)).toEqual(['a']);
  });

  it('keeps untouched records by identity', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a'), createObject('cube', 'b')]));
    const b = s.doc.objects[1];
    renameObject(s, id('a'), 'A');
    expect(s.doc.objects[1]).toBe(b);
  });

  it('records nothing for a change that changes nothing', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    expect(renameObject(s, id('a'), 'a')).toBe(false);
    expect(s.canUndo).toBe(false);
  });

  it('a new edit clears the redo stack', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    renameObject(s, id('a'), 'x');
    s.undo();
    expect(s.canRedo).toBe(true);
    renameObject(s, id('a'), 'y');
    expect(s.canRedo).toBe(false);
  });

  it('holds at least 200 steps', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    for (let i = 1; i <= 250; i++) setKeyframe(s, id('a'), 0, { speed: i });
    let steps = 0;
    while (s.undo()) steps++;
    expect(steps).toBeGreaterThanOrEqual(200);
    expect(s.doc.objects[0]?.keyframes[0]?.speed).toBe(steps === 250 ? 1 : 250 - steps);
  });

  it('forgets the oldest steps past its limit', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]), 3);
    for (let i = 1; i <= 5; i++) setKeyframe(s, id('a'), 0, { speed: i });
    let steps = 0;
    while (s.undo()) steps++;
    expect(steps).toBe(3);
    expect(s.doc.objects[0]?.keyframes[0]?.speed).toBe(2);
  });

  it('a drag is one temporary transaction, replaced on each move and committed once', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const seen: number[] = [];
    s.subscribe((d) => seen.push(d.objects[0]?.keyframes[0]?.position[0] ?? NaN));
    const g = s.beginGesture('Move key');
    for (let x = 1; x <= 10; x++) g.update((d) => patchKeyframe(d, id('a'), 0, { position: [x, 0, 0] }));
    g.commit();
    expect(seen).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(s.undoLabel).toBe('Move key');
    s.undo();
    expect(s.doc.objects[0]?.keyframes[0]?.position[0]).toBe(0);
    expect(s.canUndo).toBe(false);
    s.redo();
    expect(s.doc.objects[0]?.keyframes[0]?.position[0]).toBe(10);
  });

  it('cancelling a gesture restores the document and records nothing', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const before = s.doc;
    const g = s.beginGesture('Move key');
    g.update((d) => patchKeyframe(d, id('a'), 0, { position: [5, 0, 0] }));
    g.cancel();
    expect(s.doc).toBe(before);
    expect(s.canUndo).toBe(false);
  });

  it('a transaction during a gesture commits the gesture first', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const g = s.beginGesture('Move key');
    g.update((d) => patchKeyframe(d, id('a'), 0, { position: [5, 0, 0] }));
    renameObject(s, id('a'), 'b');
    g.update((d) => patchKeyframe(d, id('a'), 0, { position: [9, 0, 0] }));
    expect(s.doc.objects[0]?.keyframes[0]?.position[0]).toBe(5);
    s.undo();
    s.undo();
    expect(s.doc.objects[0]?.keyframes[0]?.position[0]).toBe(0);
    expect(s.doc.objects[0]?.name).toBe('a');
  });

  it('reset replaces the document and forgets the history', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    deleteObject(s, id('a'));
    s.reset(createScene([createObject('cube', 'z')]));
    expect(s.canUndo).toBe(false);
    expect(s.doc.objects[0]?.id).toBe('z');
  });

  it('fuzz: undoing everything returns the start, redoing everything the end', () => {
    const op = fc.oneof(
      fc.record({ t: fc.constant('add' as const), at: fc.nat(10) }),
      fc.record({ t: fc.constant('del' as const), at: fc.nat(10) }),
      fc.record({ t: fc.constant('edit' as const), at: fc.nat(10), x: fc.integer({ min: -50, max: 50 }) }),
      fc.record({ t: fc.constant('undo' as const) }),
      fc.record({ t: fc.constant('redo' as const) }),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 60 }), (ops) => {
        const s = new DocumentStore(createScene([createObject('cube', 'o0'), createObject('cube', 'o1')]));
        const start = s.doc;
        let next = 2;
        for (const o of ops) {
          const objects = s.doc.objects;
          const target = objects.length ? objects[('at' in o ? o.at : 0) % objects.length] : undefined;
          if (o.t === 'add') addObject(s, createObject('sphere', `o${next}`, `o${next++}`, [key([next, 0, 0])]), o.at % (objects.length + 1));
          else if (o.t === 'del' && target) deleteObject(s, target.id);
          else if (o.t === 'edit' && target) setKeyframe(s, target.id, 0, { position: [o.x, 1, 2] });
          else if (o.t === 'undo') s.undo();
          else if (o.t === 'redo') s.redo();
        }
        const end = s.doc;
        let steps = 0;
        while (s.undo()) steps++;
        expect(s.doc.objects).toEqual(start.objects);
        for (let i = 0; i < steps; i++) s.redo();
        expect(s.doc.objects).toEqual(end.objects);
      }),
      { numRuns: 200 },
    );
  });
});

describe('the store invariant', () => {
  it('refuses an edit that would make a segment never end, and a gesture keeps its last good state', () => {
    const cube = createObject('cube', 'c', 'C', [
      { position: [0, 0, 0], rotation: [0, 0, 0], speed: 0, tangent: 1, hold: 0 },
      { position: [5, 0, 0], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 },
    ]);
    const store = new DocumentStore(createScene([cube]), undefined, (n, p) => standstillProblem(n.objects, p.objects));
    const setSpeed = (d: Draft, v: number) => d.update(cube.id, (o) => ({ ...o, keyframes: [o.keyframes[0]!, { ...o.keyframes[1]!, speed: v }] }));
    expect(store.transact('speed 0', (d) => setSpeed(d, 0))).toBe(false);
    expect(store.refusal).toMatch(/never arrive/);
    expect(store.doc.objects[0]!.keyframes[1]!.speed).toBe(1);
    expect(store.canUndo).toBe(false);
    const g = store.beginGesture('drag');
    g.update((d) => setSpeed(d, 3));
    g.update((d) => setSpeed(d, 0));
    expect(store.doc.objects[0]!.keyframes[1]!.speed).toBe(3);
    g.commit();
    expect(store.transact('speed 2', (d) => setSpeed(d, 2))).toBe(true);
    expect(store.refusal).toBeUndefined();
  });
});

describe('deleting a look-at target', () => {
  it('turns the looker\'s target into the point where the target started, so the scene stays readable; undo brings both back', () => {
    const target = createObject('cube', 'target', 'target', [key([3, 4, 5])]);
    const looker = { ...createObject('camera', 'cam', 'cam', [key([0, 0, 0])]), orientation: { mode: 'look-at' as const, target: 'target', bank: 0 } };
    const store = new DocumentStore(createScene([target, looker]));
    store.transact('Delete object', (d) => void d.remove(target.id));
    expect(store.doc.objects).toHaveLength(1);
    expect(store.doc.objects[0]!.orientation?.target).toEqual([3, 4, 5]);
    expect(validateSceneJson(toSceneJson(store.doc)).ok).toBe(true);
    store.undo();
    expect(store.doc.objects.map((o) => o.id)).toEqual(['target', 'cam']);
    expect(store.doc.objects[1]!.orientation?.target).toBe('target');
  });
});
