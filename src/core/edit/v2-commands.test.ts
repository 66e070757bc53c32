// Version 2 edits: a key's scale and colour, the scene settings, and the look of inserted keys.
import { describe, expect, it } from 'vitest';
import { setKeyframe, setSceneMeta } from './commands.ts';
import { FIELD_RANGES, parseFieldValue } from './fields.ts';
import { lookBetween } from './key-look.ts';
import { DocumentStore } from './store.ts';
import { createObject, createScene, key } from '../../../test-support/records.ts';
import type { ObjectId } from '../model/types.ts';

const A = 'a' as ObjectId;

describe('version 2 edits', () => {
  it('a key\'s scale and colour are stored, one undo step each', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    expect(setKeyframe(s, A, 0, { scale: 2 })).toBe(true);
    expect(setKeyframe(s, A, 0, { color: '#102030' })).toBe(true);
    expect(s.doc.objects[0]?.keyframes[0]).toMatchObject({ scale: 2, color: '#102030' });
    s.undo();
    expect(s.doc.objects[0]?.keyframes[0]).toMatchObject({ scale: 2 });
    expect(s.doc.objects[0]?.keyframes[0]?.color).toBeUndefined();
    s.undo();
    expect(s.doc.objects[0]?.keyframes[0]?.scale).toBeUndefined();
  });

  it('the Scale field takes (0, 1000] and refuses 0 with a message', () => {
    expect(parseFieldValue('0.01', FIELD_RANGES.scale)).toEqual({ ok: true, value: 0.01 });
    expect(parseFieldValue('1000', FIELD_RANGES.scale)).toEqual({ ok: true, value: 1000 });
    expect(parseFieldValue('0', FIELD_RANGES.scale)).toEqual({ ok: false, message: 'Must be a number greater than 0 and at most 1000' });
    expect(parseFieldValue('1000.5', FIELD_RANGES.scale).ok).toBe(false);
  });

  it('the scene settings are one undo step; the same values record nothing', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    expect(setSceneMeta(s, { fps: 30, background: '#ffffff', exportHelpers: true })).toBe(true);
    expect([s.doc.fps, s.doc.background, s.doc.exportHelpers]).toEqual([30, '#ffffff', true]);
    expect(setSceneMeta(s, { fps: 30, background: '#ffffff', exportHelpers: true })).toBe(false);
    s.undo();
    expect([s.doc.fps, s.doc.background, s.doc.exportHelpers]).toEqual([25, undefined, undefined]);
  });

  it('a key made between two others takes what the object shows there', () => {
    expect(lookBetween(key([0, 0, 0]), key([1, 0, 0]), 0.5, 'cube')).toEqual({});
    expect(lookBetween({ ...key([0, 0, 0]), scale: 1 }, { ...key([1, 0, 0]), scale: 3 }, 0.25, 'cube')).toEqual({ scale: 1.5 });
    expect(lookBetween({ ...key([0, 0, 0]), color: '#000000' }, { ...key([1, 0, 0]), color: '#ffffff' }, 0.5, 'cube')).toEqual({ color: '#bcbcbc' });
    // An unset neighbour counts with its type's colour.
    expect(lookBetween({ ...key([0, 0, 0]), color: '#d9453b' }, key([1, 0, 0]), 0.5, 'cube')).toEqual({ color: '#d9453b' });
  });
});
