// The editor's timing actions of issue 13 through TestEditor: a key's ease, its pin (Arrive at and
// the Pin arrival toggle), a speed drag cancelled by Escape, Fit to duration, Colour paths by.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import { keySpeed, keySpeedFrom } from '../core/motion/query.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const k = (position: Vec3Tuple, speed = 1): Keyframe => ({ ...defaultKeyframe(position), speed });

/** Straight paths. Cube 1: 3 keys, 10 s per segment (10 units at speed 1); Sphere 1: 2 keys, 5 s. */
function scene(): SceneDocument {
  const linear = { path: 'linear', rotation: 'euler' } as const;
  return createScene([
    { ...createObject('cube', 'cube-1', 'Cube 1', [k([0, 0, 0]), k([10, 0, 0]), k([10, 0, 10])]), interpolation: linear },
    { ...createObject('sphere', 'sphere-1', 'Sphere 1', [k([0, 0, 0], 2), k([0, 10, 0], 2)]), interpolation: linear },
  ]);
}
const editor = () => new TestEditor(scene());

describe('TestEditor: ease', () => {
  it('sets the current key\'s ease, one undo step', () => {
    const e = editor().selectKey(1).setEase('smooth');
    expect(e.key?.ease).toBe('smooth');
    expect(e.lastSaid).toBe('Edit keyframe');
    e.undo();
    expect(e.key?.ease).toBeUndefined();
  });
});

describe('TestEditor: pins', () => {
  it('Arrive at pins the key; its arrival is exact, the speeds before it solved; Undo unpins', () => {
    const e = editor().selectKey(2).arriveAt(4);
    expect(e.refusal).toBeUndefined();
    expect(e.key?.time).toBe(4);
    expect(Math.abs(e.editor.keyTimes()[2]! - 4)).toBeLessThanOrEqual(1e-9);
    const m = e.editor.motion.motion(0);
    expect(keySpeedFrom(m, 1)).toBe('solved');
    expect(keySpeed(m, 1)).toBeCloseTo(5, 9); // 20 units in 4 s from typed speeds 1, 1, 1
    // The playhead follows the edited key.
    expect(e.timeSec).toBeCloseTo(4, 9);
    e.undo();
    expect(e.key?.time).toBeUndefined();
    expect(e.editor.keyTimes()[2]).toBeCloseTo(20, 9);
  });

  it('refuses a pin that cannot be reached, with the reason, and changes nothing', () => {
    const e = editor().selectKey(2).arriveAt(0.01);
    expect(e.refusal).toBe('Key 3 of Cube 1 cannot be reached by 0.01 s, the earliest possible is 0.02 s.');
    expect(e.key?.time).toBeUndefined();
    expect(e.editor.canUndo).toBe(false);
  });

  it('the toggle pins the key where it arrives now (nothing moves) and unpins it', () => {
    const e = editor().selectKey(1).pin(true);
    expect(e.key?.time).toBeCloseTo(10, 9);
    expect(e.editor.keyTimes()[1]).toBeCloseTo(10, 9);
    e.arriveAt(5);
    expect(e.editor.keyTimes()[1]).toBeCloseTo(5, 9);
    e.pin(false);
    expect(e.key?.time).toBeUndefined();
    expect('time' in (e.key ?? {})).toBe(false);
    expect(e.editor.keyTimes()[1]).toBeCloseTo(10, 9);
    expect(e.lastSaid).toBe('Unpin keyframe');
  });

  it('the first key starts at 0 and is never pinned', () => {
    const e = editor().selectKey(0).pin(true).arriveAt(3);
    expect(e.key?.time).toBeUndefined();
    expect(e.editor.canUndo).toBe(false);
  });
});

describe('TestEditor: a speed drag (speed graph)', () => {
  it('shows each speed live and is one undo step', () => {
    const e = editor().selectKey(1).slide('speed', 2, 3, 4);
    expect(e.key?.speed).toBe(4);
    e.undo();
    expect(e.key?.speed).toBe(1);
    expect(e.editor.canUndo).toBe(false);
  });

  it('Escape puts the speed back and leaves no undo step', () => {
    const e = editor().selectKey(1);
    const times = e.editor.keyTimes();
    e.editor.previewKeyField('speed', 3);
    expect(e.editor.keyTimes()[2]).toBeLessThan(times[2]!); // the timing follows during the drag
    e.slideAndCancel('speed', 4);
    expect(e.key?.speed).toBe(1);
    expect(e.editor.keyTimes()).toEqual(times);
    expect(e.editor.canUndo).toBe(false);
    expect(e.lastSaid).toBe('Drag cancelled');
  });
});

describe('TestEditor: Fit to duration', () => {
  it('all objects: the scene lasts the seconds typed, one undo step', () => {
    const e = editor().fitToDuration(5);
    expect(e.refusal).toBeUndefined();
    expect(Math.abs(e.editor.durationSec - 5)).toBeLessThanOrEqual(1e-9);
    for (const x of e.objects[0]!.keyframes) expect(x.speed).toBeCloseTo(4, 9);
    e.undo();
    expect(e.editor.durationSec).toBeCloseTo(20, 9);
  });

  it('the selected objects only; the others keep their speeds', () => {
    const e = editor().select(1).fitToDuration(20, 'selected');
    expect(e.refusal).toBeUndefined();
    for (const x of e.objects[1]!.keyframes) expect(x.speed).toBeCloseTo(0.5, 9);
    expect(Math.abs(e.editor.durationSec - 20)).toBeLessThanOrEqual(1e-9);
    expect(e.objects[0]!.keyframes.map((x) => x.speed)).toEqual([1, 1, 1]);
  });

  it('refuses what cannot be done, with the message, and changes nothing', () => {
    const e = editor().select(1).fitToDuration(10, 'selected');
    expect(e.refusal).toBe('An object that is not scaled lasts 20 s, longer than 10 s.');
    expect(e.editor.canUndo).toBe(false);
    e.fitToDuration(0);
    expect(e.refusal).toMatch(/^The duration must be a number of seconds above 0/);
  });
});

describe('TestEditor: Colour paths by', () => {
  it('is a view setting in the session, one notice, not undoable', () => {
    const e = editor().clearLog().setPathColoring('speed');
    expect(e.session.pathColoring).toBe('speed');
    expect(e.editor.pathColoring).toBe('speed');
    expect(e.notices).toEqual([{ view: true }]);
    e.setPathColoring('speed');
    expect(e.notices).toHaveLength(1);
    expect(e.editor.canUndo).toBe(false);
  });
});
