import { describe, expect, it } from 'vitest';
import { DocumentStore } from './store.ts';
import {
  addObject, deleteKeyframe, insertKeyframe, renameObject, setInterpolation, setKeyframe,
} from './commands.ts';
import { createObject, createScene, key } from '../../../test-support/records.ts';
import type { ObjectId } from '../model/types.ts';

const A = 'a' as ObjectId;

describe('commands', () => {
  it('inserts a key after the current one', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([10, 0, 0])])]));
    insertKeyframe(s, A, 0, key([5, 0, 0]));
    expect(s.doc.objects[0]?.keyframes.map((k) => k.position[0])).toEqual([0, 5, 10]);
    insertKeyframe(s, A, 2, key([20, 0, 0]));
    expect(s.doc.objects[0]?.keyframes.map((k) => k.position[0])).toEqual([0, 5, 10, 20]);
  });

  it('an object keeps at least one key', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([10, 0, 0])])]));
    expect(deleteKeyframe(s, A, 0)).toBe(true);
    expect(deleteKeyframe(s, A, 0)).toBe(false);
    expect(s.doc.objects[0]?.keyframes.length).toBe(1);
  });

  it('one field edit is one undo step', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    setKeyframe(s, A, 0, { speed: 4 });
    setKeyframe(s, A, 0, { hold: 2 });
    s.undo();
    expect(s.doc.objects[0]?.keyframes[0]).toMatchObject({ speed: 4, hold: 0 });
  });

  it('cuts names to 200 characters and keeps markup as plain text', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    renameObject(s, A, '<img src=x onerror=alert(1)>' + 'x'.repeat(300));
    expect(s.doc.objects[0]?.name.length).toBe(200);
    expect(s.doc.objects[0]?.name.startsWith('<img')).toBe(true);
    // Never inside a surrogate pair: the name stays well-formed text.
    renameObject(s, A, `${'x'.repeat(199)}😀 and more`);
    expect(s.doc.objects[0]?.name).toBe('x'.repeat(199));
    renameObject(s, A, `${'x'.repeat(198)}😀 and more`);
    expect(s.doc.objects[0]?.name).toBe(`${'x'.repeat(198)}😀`);
  });

  it('changes interpolation only when it differs', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    expect(setInterpolation(s, A, { path: 'catmull-rom' })).toBe(false);
    expect(setInterpolation(s, A, { path: 'natural' })).toBe(true);
    expect(s.doc.objects[0]?.interpolation).toEqual({ path: 'natural', rotation: 'euler' });
  });

  it('adds at an index', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a'), createObject('cube', 'b')]));
    addObject(s, createObject('cube', 'c'), 1);
    expect(s.doc.objects.map((o) => o.id)).toEqual(['a', 'c', 'b']);
  });
});
