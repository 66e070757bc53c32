// Edits cost what they change: at a playhead that stands still, adding, deleting, renaming or
// undoing one object poses that object only, and every pose is still what evaluating the whole
// scene gives.
import { describe, expect, it, vi } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const scene = (n: number) => createScene(Array.from({ length: n }, (_, i) => createObject(
  (['cube', 'sphere', 'cone'] as const)[i % 3]!, `o-${i}`, `Object ${i}`,
  [defaultKeyframe([i, 0, 0]), { ...defaultKeyframe([i, 4, 3 + (i % 4)]), speed: 2 }, defaultKeyframe([i + 2, 1, 6])],
)));

function expectPosesOfWholeScene(t: TestEditor): void {
  const fresh = new SceneMotion(t.objects);
  const want = new Float32Array(t.objects.length * POSE_STRIDE);
  fresh.evaluate(t.timeSec, want);
  expect(Array.from(t.view.poses.subarray(0, want.length))).toEqual(Array.from(want));
}

describe('Editor: edits at a standing playhead pose only what changed', () => {
  it('adds, deletes, renames, undoes and redoes without evaluating every object, and the poses stay right', () => {
    const t = new TestEditor(scene(30));
    t.seek(1.1);
    const evaluateAll = vi.spyOn(t.editor.motion, 'evaluate');
    t.select(12).deleteObject();
    expectPosesOfWholeScene(t);
    t.addCone();
    expectPosesOfWholeScene(t);
    t.select(3).rename('Three');
    expectPosesOfWholeScene(t);
    t.undo().undo().undo();
    expectPosesOfWholeScene(t);
    t.redo().redo();
    expectPosesOfWholeScene(t);
    t.select(0).deleteObject().undo();
    expectPosesOfWholeScene(t);
    expect(evaluateAll).not.toHaveBeenCalled();
  });

  it('evaluates every object again once the playhead has moved', () => {
    const t = new TestEditor(scene(10));
    t.seek(0.5).addCube();
    const evaluateAll = vi.spyOn(t.editor.motion, 'evaluate');
    t.seek(2);
    expect(evaluateAll).toHaveBeenCalledTimes(1);
    t.select(4).deleteObject();
    expectPosesOfWholeScene(t);
  });
});
