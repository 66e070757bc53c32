// The editor keeps a closed path playable: the segment from the last key back to key 0 may not
// stand still (both speeds 0, keys apart), whether a speed or the Closed path box makes it so.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const k = (position: Vec3Tuple, speed = 4): Keyframe => ({ ...defaultKeyframe(position), speed });

function editor(closed: boolean, lastSpeed: number): TestEditor {
  const o = createObject('cube', 'loop', 'Loop', [k([0, 0, 0], 0), k([4, 0, 0]), k([4, 0, 4]), k([0, 0, 4], lastSpeed)]);
  const object: SceneObject = closed ? { ...o, interpolation: { ...o.interpolation, closed: true } } : o;
  const e = new TestEditor(createScene([object]));
  e.select(0);
  return e;
}

const MESSAGE = 'Keys 4 and 1 of Loop would lie apart with speeds 0 and 0: the object would never arrive '
  + '(its closed path runs on from the last key back to the first). Give one of them a speed above 0.';

describe('a closed path\'s last segment in the editor', () => {
  it('refuses speed 0 on the last key when key 1 has speed 0 too, and changes nothing', () => {
    const e = editor(true, 2);
    const before = e.doc;
    e.selectKey(3).setField('speed', 0);
    expect(e.refusal).toBe(MESSAGE);
    expect(e.doc).toBe(before);
    expect(e.key?.speed).toBe(2);
    expect(Number.isFinite(e.editor.motion.motion(0).durationSec)).toBe(true);
  });

  it('refuses Closed path on an object whose last and first keys both stand still, and says why', () => {
    const e = editor(false, 0);
    const before = e.doc;
    e.setInterpolation({ closed: true });
    expect(e.refusal).toBe(MESSAGE);
    expect(e.doc).toBe(before);
    expect(e.selected?.interpolation.closed).toBeUndefined();
    expect(e.lastSaid).toBe(MESSAGE);
  });

  it('lets the same edits through on an open path', () => {
    const e = editor(false, 2);
    e.selectKey(3).setField('speed', 0);
    expect(e.refusal).toBeUndefined();
    expect(e.key?.speed).toBe(0);
  });
});
