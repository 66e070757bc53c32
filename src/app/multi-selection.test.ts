// Multi-selection and the dope sheet's drags in time, through TestEditor (issue 13, editor part B).
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const k = (position: Vec3Tuple, speed = 1): Keyframe => ({ ...defaultKeyframe(position), speed });

/** Straight paths at speed 1: Cube 1 keys at 0, 10, 20 s; Sphere 1 at 0, 5 s (speed 2); Cone 1 at 0, 4 s. */
function scene(): SceneDocument {
  const linear = { path: 'linear', rotation: 'euler' } as const;
  return createScene([
    { ...createObject('cube', 'cube-1', 'Cube 1', [k([0, 0, 0]), k([10, 0, 0]), k([10, 0, 10])]), interpolation: linear },
    { ...createObject('sphere', 'sphere-1', 'Sphere 1', [k([0, 0, 0], 2), k([0, 10, 0], 2)]), interpolation: linear },
    { ...createObject('cone', 'cone-1', 'Cone 1', [k([0, 0, 0]), k([4, 0, 0])]), interpolation: linear },
  ]);
}

const editor = () => new TestEditor(scene());
const close = (a: number[], b: number[]) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, 9));

describe('multi-selection: objects', () => {
  it('Ctrl-click adds and removes objects; Shift-click takes a range; the selection is ids and {object, key} pairs', () => {
    const e = editor();
    e.ctrlSelect(2);
    expect(e.session.selection).toEqual({ objects: ['cube-1', 'cone-1'], keys: [{ object: 'cube-1', key: 0 }] });
    e.ctrlSelect(0);
    expect(e.session.selection.objects).toEqual(['cone-1']);
    expect(e.selected?.id).toBe('cone-1');
    e.select(0).shiftSelect(2);
    expect(e.session.selection.objects).toEqual(['cube-1', 'sphere-1', 'cone-1']);
    e.select(1);
    expect(e.session.selection.objects).toEqual(['sphere-1']);
  });

  it('a box in the view selects the objects in it, or adds them', () => {
    const e = editor();
    e.boxObjects([1, 2]);
    expect(e.session.selection.objects).toEqual(['sphere-1', 'cone-1']);
    e.select(0).boxObjects([2], true);
    expect(e.session.selection.objects).toEqual(['cube-1', 'cone-1']);
    e.boxObjects([]);
    expect(e.session.selection.objects).toEqual([]);
  });

  it('Delete deletes every selected object as one undo step', () => {
    const e = editor();
    e.ctrlSelect(2).deleteSelection();
    expect(e.objects.map((o) => o.id)).toEqual(['sphere-1']);
    e.undo();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1', 'sphere-1', 'cone-1']);
    expect(e.lastSaid).toBe('Undo Delete 2 objects');
  });

  it('the gizmo moves every selected object together (each one\'s key at the playhead), one undo step', () => {
    const e = editor();
    e.ctrlSelect(2);
    e.drag('move', [{ position: [1, 0, 0] }, { position: [2, 3, 0] }]);
    expect(e.objects[0]!.keyframes[0]!.position).toEqual([2, 3, 0]);
    expect(e.objects[2]!.keyframes[0]!.position).toEqual([2, 3, 0]);
    expect(e.objects[1]!.keyframes[0]!.position).toEqual([0, 0, 0]);
    e.undo();
    expect(e.objects[2]!.keyframes[0]!.position).toEqual([0, 0, 0]);
    expect(e.objects[0]!.keyframes[0]!.position).toEqual([0, 0, 0]);
  });
});

describe('multi-selection: keys', () => {
  it('Shift-click adds keys across objects, the last one current; again removes it', () => {
    const e = editor();
    e.toggleKey(0, 1).toggleKey(1, 1);
    expect(e.session.selection).toEqual({
      objects: ['sphere-1', 'cube-1'],
      keys: [{ object: 'sphere-1', key: 1 }, { object: 'cube-1', key: 1 }, { object: 'cube-1', key: 0 }],
    });
    expect([e.selectedIndex, e.currentKey]).toEqual([1, 1]);
    expect(e.timeSec).toBeCloseTo(5, 9);
    e.toggleKey(1, 1);
    expect(e.session.selection.keys).toEqual([{ object: 'cube-1', key: 1 }, { object: 'cube-1', key: 0 }]);
    expect(e.selectedIndex).toBe(0);
  });

  it('a box selects the keys in it across objects; an edit keeps the selection', () => {
    const e = editor();
    e.boxKeys([{ object: 0, key: 1 }, { object: 1, key: 1 }, { object: 2, key: 1 }]);
    expect(e.session.selection.keys).toHaveLength(3);
    e.setField('hold', 1);
    expect(e.session.selection.keys).toHaveLength(3);
    expect(e.objects.map((o) => o.keyframes[1]!.hold)).toEqual([1, 1, 1]);
    expect(e.lastSaid).toBe('Edit keyframe of 3 keyframes');
    e.undo();
    expect(e.objects.map((o) => o.keyframes[1]!.hold)).toEqual([0, 0, 0]);
  });

  it('a typed speed goes to every selected key, and the slider drag too (one step each)', () => {
    const e = editor();
    e.boxKeys([{ object: 0, key: 0 }, { object: 0, key: 1 }, { object: 2, key: 0 }]);
    e.setField('speed', 4);
    expect([e.objects[0]!.keyframes[0]!.speed, e.objects[0]!.keyframes[1]!.speed, e.objects[0]!.keyframes[2]!.speed, e.objects[2]!.keyframes[0]!.speed]).toEqual([4, 4, 1, 4]);
    e.slide('speed', 5, 6);
    expect(e.objects[2]!.keyframes[0]!.speed).toBe(6);
    e.undo();
    expect(e.objects[2]!.keyframes[0]!.speed).toBe(4);
  });

  it('Delete deletes the selected keys, each object keeping one; one undo step', () => {
    const e = editor();
    e.boxKeys([{ object: 0, key: 1 }, { object: 1, key: 0 }, { object: 1, key: 1 }]);
    e.deleteSelection();
    expect(e.objects[0]!.keyframes.map((x) => x.position)).toEqual([[0, 0, 0], [10, 0, 10]]);
    expect(e.objects[1]!.keyframes.map((x) => x.position)).toEqual([[0, 0, 0]]);
    expect(e.lastSaid).toBe('Delete 2 keyframes');
    e.undo();
    expect(e.objects[0]!.keyframes).toHaveLength(3);
    expect(e.objects[1]!.keyframes).toHaveLength(2);
  });

  it('sets the ease of every selected key', () => {
    const e = editor();
    e.boxKeys([{ object: 0, key: 1 }, { object: 2, key: 0 }]).setSelectedKeysEase('smooth');
    expect(e.objects[0]!.keyframes.map((x) => x.ease)).toEqual([undefined, 'smooth', undefined]);
    expect(e.objects[2]!.keyframes[0]!.ease).toBe('smooth');
    e.undo();
    expect(e.objects[2]!.keyframes[0]!.ease).toBeUndefined();
  });
});

describe('keys in time', () => {
  it('dragging a key pins it to the new time; one undo step', () => {
    const e = editor();
    e.dragKeyTime(0, 1, [12, 14, 15]);
    expect(e.objects[0]!.keyframes[1]!.time).toBe(15);
    close(e.arrivals(0).slice(0, 2), [0, 15]);
    e.undo();
    expect(e.objects[0]!.keyframes[1]!.time).toBeUndefined();
    close(e.arrivals(0), [0, 10, 20]);
    expect(e.editor.canUndo).toBe(false);
  });

  it('Alt-drag moves the key and every later key together', () => {
    const e = editor();
    e.dragKeyTime(0, 1, [8], true);
    close(e.arrivals(0), [0, 8, 18]);
  });

  it('Escape cancels the drag: the document is as before, nothing to undo', () => {
    const e = editor();
    e.dragKeyTime(0, 1, [12, 13], false, false).escape();
    expect(e.objects[0]!.keyframes[1]!.time).toBeUndefined();
    close(e.arrivals(0), [0, 10, 20]);
    expect(e.editor.canUndo).toBe(false);
    expect(e.lastSaid).toBe('Drag cancelled');
  });

  it('a time the pins cannot meet is refused, not stored, and said', () => {
    const e = editor();
    // 10 units in 0.001 s would need a speed far above 1000.
    e.dragKeyTime(0, 1, [12, 0.001]);
    expect(e.refusal).toMatch(/cannot be reached/);
    expect(e.lastSaid).toBe(e.refusal);
    expect(e.objects[0]!.keyframes[1]!.time).toBe(12);
    e.dragKeyTime(0, 0, [3]);
    expect(e.refusal).toMatch(/Key 1 is where the motion starts/);
  });

  it('scales the selected keys in time around the first selected one (typed or dragged), with pins', () => {
    const e = editor();
    e.boxKeys([{ object: 0, key: 1 }, { object: 0, key: 2 }, { object: 1, key: 1 }]);
    e.scaleKeys(2);
    // Around 5 s (Sphere 1's key 2, the first selected): 10 → 15, 20 → 35; 5 stays.
    close(e.arrivals(0), [0, 15, 35]);
    close(e.arrivals(1), [0, 5]);
    expect(e.objects[0]!.keyframes.map((x) => x.time)).toEqual([undefined, 15, 35]);
    e.undo();
    close(e.arrivals(0), [0, 10, 20]);
    e.dragScale([1.5, 0.5]);
    close(e.arrivals(0), [0, 7.5, 12.5]);
    e.undo();
    close(e.arrivals(0), [0, 10, 20]);
    e.scaleKeys(0);
    expect(e.refusal).toBe('The time scale must be a number above 0 (got 0)');
  });
});
