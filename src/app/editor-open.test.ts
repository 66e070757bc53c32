// An opened file's swap (file-session.ts): the motion adopted aside and taken over, the poses at
// t = 0 from the loader, only the oriented objects evaluated again. What the editor shows is what
// it would show had it prepared and evaluated the scene itself.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
import { serializeScene } from '../core/model/write.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { loadScene } from '../io/scene-loader.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const k = (position: Vec3Tuple): Keyframe => ({ ...defaultKeyframe(position), speed: 3 });

/** Objects in every orientation mode: keys, follow path, look at another object (later in the list) and at a point. */
function scene(): SceneDocument {
  return createScene([
    { ...createObject('cube', 'plane', 'Plane', [k([0, 1, 0]), k([10, 1, 0]), k([10, 1, 10])]), interpolation: { path: 'catmull-rom', rotation: 'euler' }, orientation: { mode: 'path', bank: 0.5 } },
    { ...createObject('cone', 'eye', 'Eye', [k([0, 0, 0]), k([0, 4, 0])]), orientation: { mode: 'look-at', bank: 0, target: 'ball' } },
    { ...createObject('camera', 'cam', 'Cam', [k([3, 3, 3]), k([4, 3, 3])]), orientation: { mode: 'look-at', bank: 0, target: [0, 0, 0] } },
    { ...createObject('sphere', 'ball', 'Ball', [k([0, 5, 20]), k([5, 5, 20])]), interpolation: { path: 'linear', rotation: 'euler' } },
  ]);
}

describe('Editor: an opened scene swapped in', () => {
  it('shows the poses, duration and motion the editor would build itself, from the loader\'s start poses', async () => {
    const r = await loadScene({ kind: 'text', text: serializeScene(scene()) }, { inPage: true });
    if (r.kind !== 'loaded') throw new Error(r.kind);
    const opened = new TestEditor(createScene([createObject('cube', 'old', 'Old', [k([9, 9, 9])])]));
    const staged = new SceneMotion();
    staged.adopt(r.doc.objects, r.motions, r.hot, r.tables);
    opened.editor.motion.takeFrom(staged);
    opened.editor.load(r.doc, r.poses);

    const itself = new TestEditor(r.doc);
    const n = r.doc.objects.length * 7;
    expect(Array.from(opened.editor.view.poses.subarray(0, n))).toEqual(Array.from(itself.editor.view.poses.subarray(0, n)));
    // The start poses were taken, not evaluated again: the editor kept the loader's buffer.
    expect(opened.editor.view.poses).toBe(r.poses);
    expect(opened.editor.motion.durationSec).toBe(itself.editor.motion.durationSec);
    expect(opened.editor.selection.objects).toEqual(['plane']);
    // It plays as a scene prepared on the page does.
    opened.editor.seek(1.25);
    itself.editor.seek(1.25);
    expect(Array.from(opened.editor.view.poses.subarray(0, n))).toEqual(Array.from(itself.editor.view.poses.subarray(0, n)));
  });
});
