import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../../../test-support/records.ts';
import type { SceneObject } from '../model/types.ts';
import { COPY_OFFSET, insertCopies, placeCopies } from './copies.ts';
import { DocumentStore } from './store.ts';

const cube = (id: string, name: string, at: [number, number, number] = [0, 0, 0]): SceneObject =>
  createObject('cube', id, name, [defaultKeyframe(at), defaultKeyframe([at[0] + 4, at[1], at[2]])]);

describe('placeCopies', () => {
  it('gives a copy the next free id and name and moves it aside, keeping every other field', () => {
    const original = { ...cube('cube-1', 'Cube 1'), extra: { note: 'kept' } } as SceneObject;
    const [copy] = placeCopies([original, cube('cube-2', 'Cube 2', [9, 9, 9])], [original]);
    expect(copy?.id).toBe('cube-3');
    expect(copy?.name).toBe('Cube 3');
    expect(copy?.keyframes.map((k) => k.position)).toEqual([[2, 0, 2], [6, 0, 2]]);
    expect((copy as unknown as { extra: unknown }).extra).toEqual({ note: 'kept' });
    expect(copy?.keyframes[0]?.speed).toBe(original.keyframes[0]?.speed);
  });

  it('numbers names without a number, and fans repeated copies out instead of stacking them', () => {
    const plane = cube('plane', 'Plane');
    const copies = placeCopies([plane], [plane, plane, plane]);
    expect(copies.map((o) => [o.id, o.name])).toEqual([['plane-2', 'Plane 2'], ['plane-3', 'Plane 3'], ['plane-4', 'Plane 4']]);
    expect(copies.map((o) => o.keyframes[0]?.position)).toEqual([1, 2, 3].map((n) => [COPY_OFFSET[0] * n, 0, COPY_OFFSET[2] * n]));
  });

  it('leaves an object that collides with nothing as it is (a paste into another scene)', () => {
    const o = cube('ship', 'Ship', [5, 1, 5]);
    expect(placeCopies([cube('cube-1', 'Cube 1')], [o])).toEqual([o]);
  });

  it('moves a copy of an object at the edge of the world inwards, so the file still opens', () => {
    const edge = cube('edge', 'Edge', [1e9 - 4, 0, 1e9 - 4]);
    const [copy] = placeCopies([edge], [edge]);
    for (const k of copy?.keyframes ?? []) for (const c of k.position) expect(Math.abs(c)).toBeLessThanOrEqual(1e9);
    expect(copy?.keyframes[0]?.position).toEqual([1e9 - 4 - COPY_OFFSET[0], 0, 1e9 - 4 - COPY_OFFSET[2]]);
  });

  it('never cuts a name inside a surrogate pair to make room for its number', () => {
    const name = `${'y'.repeat(197)}😀`; // 199 UTF-16 units; " 2" leaves room for 198
    const [copy] = placeCopies([cube('e', name)], [cube('e', name)]);
    expect(copy?.name).toBe(`${'y'.repeat(197)} 2`);
  });

  it('keeps ids and names within the format\'s 200 characters', () => {
    const long = cube('x'.repeat(200), 'y'.repeat(200));
    const [copy] = placeCopies([long], [long]);
    expect(copy?.id.length).toBeLessThanOrEqual(200);
    expect(copy?.name.length).toBeLessThanOrEqual(200);
    expect(copy?.id).not.toBe(long.id);
    expect(copy?.name).not.toBe(long.name);
  });
});

describe('insertCopies', () => {
  it('adds all copies as one undo step', () => {
    const store = new DocumentStore(createScene([cube('cube-1', 'Cube 1')]));
    const copies = placeCopies(store.doc.objects, [store.doc.objects[0]!, store.doc.objects[0]!]);
    expect(insertCopies(store, copies, 'Paste 2 objects')).toBe(true);
    expect(store.doc.objects.map((o) => o.id)).toEqual(['cube-1', 'cube-2', 'cube-3']);
    expect(store.undoLabel).toBe('Paste 2 objects');
    store.undo();
    expect(store.doc.objects.map((o) => o.id)).toEqual(['cube-1']);
    expect(store.canUndo).toBe(false);
  });
});
