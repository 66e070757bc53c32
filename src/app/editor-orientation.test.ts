// Issue 12 §3 through TestEditor: the keyframe window's orientation controls as editor actions.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const k = (position: Vec3Tuple, rotation: Vec3Tuple = [0, 0, 0]): Keyframe => ({ ...defaultKeyframe(position), rotation, speed: 4 });

/** A plane on a curve (Catmull-Rom through a bend) and a sphere to look at. */
function scene(): SceneDocument {
  return createScene([
    { ...createObject('cube', 'plane', 'Plane', [k([0, 1, 0], [0, 30, 0]), k([10, 1, 0], [0, 60, 0]), k([10, 1, 10])]), interpolation: { path: 'catmull-rom', rotation: 'euler' } },
    { ...createObject('sphere', 'ball', 'Ball', [k([0, 5, 20]), k([5, 5, 20])]), interpolation: { path: 'linear', rotation: 'euler' } },
  ]);
}
const editor = () => new TestEditor(scene());

describe('TestEditor: orientation (issue 12 §3)', () => {
  it('sets follow path as one undo step; Undo brings back mode keys', () => {
    const e = editor().setOrientation({ mode: 'path' });
    expect(e.selected?.orientation).toEqual({ mode: 'path', bank: 0 });
    e.undo();
    expect(e.selected?.orientation).toBeUndefined();
  });

  it('look at picks another object as the target at first, and a point can be chosen instead', () => {
    const e = editor().setOrientation({ mode: 'look-at' });
    expect(e.selected?.orientation).toEqual({ mode: 'look-at', bank: 0, target: 'ball' });
    e.setOrientation({ target: [1, 2, 3] });
    expect(e.selected?.orientation?.target).toEqual([1, 2, 3]);
    e.undo();
    expect(e.selected?.orientation?.target).toBe('ball');
  });

  it('the object then faces its target in the poses', () => {
    const e = editor().setOrientation({ mode: 'look-at', target: [0, 1, 10] });
    // At t = 0 the plane is at (0, 1, 0): its forward +x must point along +z to the target.
    const q = Array.from(e.view.poses.subarray(3, 7));
    const [x, y, z, w] = q as [number, number, number, number];
    // +x rotated by q: first column of the rotation matrix.
    const fx = 1 - 2 * (y * y + z * z), fz = 2 * (x * z - w * y);
    expect(fx).toBeCloseTo(0, 5);
    expect(fz).toBeCloseTo(1, 5);
  });

  it('refuses an up axis along the forward axis, with the reason, and changes nothing', () => {
    const e = editor().setOrientation({ mode: 'path' });
    e.setOrientation({ up: '-x' });
    expect(e.refusal).toMatch(/up axis must not lie along the forward axis/);
    expect(e.selected?.orientation?.up).toBeUndefined();
    e.setOrientation({ forward: '+z', up: '+y' });
    expect(e.refusal).toBeUndefined();
    expect(e.selected?.orientation).toMatchObject({ forward: '+z', up: '+y' });
  });

  it('refuses a bank outside [0, 1]; takes 0.5 as one step', () => {
    const e = editor().setOrientation({ mode: 'path' });
    e.setOrientation({ bank: 2 });
    expect(e.refusal).toBe('Bank must be a number from 0 to 1');
    e.setOrientation({ bank: 0.5 });
    expect(e.selected?.orientation?.bank).toBe(0.5);
    e.undo();
    expect(e.selected?.orientation?.bank).toBe(0);
  });

  it('bank rolls the object into the turn: its up axis tilts off world +Y in the bend', () => {
    const e = editor().setOrientation({ mode: 'path' });
    const tilt = () => {
      e.seek(2.6); // in the bend round (10, 1, 0)
      const [x, , z] = Array.from(e.view.poses.subarray(3, 7)) as [number, number, number, number];
      return 1 - 2 * (x * x + z * z); // world y of the local +y axis
    };
    expect(tilt()).toBeCloseTo(1, 3);
    e.setOrientation({ bank: 1 });
    expect(tilt()).toBeLessThan(0.99);
  });

  it('per key Roll is stored as one step and turns the object about its forward axis', () => {
    const e = editor().setOrientation({ mode: 'path' }).setField('roll', 90);
    expect(e.key?.roll).toBe(90);
    const [x, , z] = Array.from(e.view.poses.subarray(3, 7)) as [number, number, number, number];
    expect(1 - 2 * (x * x + z * z)).toBeCloseTo(0, 5); // local +y now lies flat
    e.undo();
    expect(e.key?.roll).toBeUndefined();
  });

  it('typed rotations are kept but not editable in follow path; back in keys they are as they were', () => {
    const e = editor().setOrientation({ mode: 'path' });
    e.setField('rotationY', 45);
    expect(e.refusal).toMatch(/Rotation is not used/);
    expect(e.key?.rotation).toEqual([0, 30, 0]);
    e.setOrientation({ mode: 'keys' });
    expect(e.key?.rotation).toEqual([0, 30, 0]);
    e.setField('rotationY', 45);
    expect(e.refusal).toBeUndefined();
    expect(e.key?.rotation).toEqual([0, 45, 0]);
  });

  it('Closed path is one undo step and makes the path run back to the first key', () => {
    const e = editor();
    const before = e.editor.durationSec;
    e.setInterpolation({ closed: true });
    expect(e.selected?.interpolation.closed).toBe(true);
    expect(e.editor.motion.motion(0).durationSec).toBeGreaterThan(before + 1);
    e.undo();
    expect(e.selected?.interpolation.closed).toBeUndefined();
  });

  it('a camera key takes a Field of view from 5 to 120 degrees', () => {
    const e = editor();
    e.editor.load(createScene([createObject('camera', 'cam', 'Camera 1', [k([0, 1, 0]), k([5, 1, 0])])]));
    e.setField('fov', 30);
    expect(e.key?.fov).toBe(30);
    expect(e.editor.motion.fovAt(0, 0)).toBeCloseTo(30, 9);
  });

  it('the rotate gizmo on a follow path object drags Roll: one undo step; Escape puts it back', () => {
    const e = editor().setOrientation({ mode: 'path' });
    e.drag('roll', [{ roll: 10 }, { roll: 25.00041 }]);
    expect(e.key?.roll).toBe(25);
    expect(e.key?.rotation).toEqual([0, 30, 0]);
    e.undo();
    expect(e.key?.roll).toBeUndefined();
    e.drag('roll', [{ roll: 60 }], false);
    expect(e.key?.roll).toBe(60);
    e.escape();
    expect(e.key?.roll).toBeUndefined();
    e.undo(); // the cancelled drag left no step: this undoes follow path
    expect(e.selected?.orientation).toBeUndefined();
  });
});
