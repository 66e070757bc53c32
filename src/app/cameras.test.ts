// Issue 12 §2 in the editor through TestEditor: Add camera and View ▸ Look through camera.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

describe('TestEditor: cameras', () => {
  it('adds a camera at the orbit target (a unit up), selected, with keys orientation; Undo takes it away', () => {
    const e = new TestEditor(createScene([createObject('cube', 'cube-1', 'Cube 1')]));
    e.view.orbitTarget = [3.4, 0, -2.6];
    e.addCamera();
    expect(e.selected).toMatchObject({ id: 'camera-1', name: 'Camera 1', type: 'camera' });
    expect(e.selected?.keyframes[0]?.position).toEqual([3, 1, -3]);
    expect(e.selected?.orientation).toBeUndefined();
    expect(e.editor.motion.isCamera(1)).toBe(true);
    expect(e.editor.motion.fovAt(1, 0)).toBe(50);
    e.addCamera();
    expect(e.selected?.id).toBe('camera-2');
    e.undo().undo();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1']);
  });

  it('a key added to a camera keeps the field of view of the key it follows', () => {
    const e = new TestEditor(createScene([createObject('camera', 'cam', 'Cam', [{ ...defaultKeyframe([0, 1, 0]), fov: 30 }])]));
    e.select(0).addKey();
    expect(e.selected?.keyframes.map((k) => k.fov)).toEqual([30, 30]);
  });

  it('looks through the selected camera, else the first; again, back to the free view', () => {
    const e = new TestEditor(createScene([
      createObject('cube', 'cube-1', 'Cube 1'), createObject('camera', 'cam-a', 'A'), createObject('camera', 'cam-b', 'B'),
    ]));
    e.select(0).lookThrough();
    expect(e.view.lookingThrough).toBe(1);
    expect(e.editor.lookingThrough).toBe(1);
    expect(e.lastSaid).toBe('Looking through A');
    e.lookThrough();
    expect(e.view.lookingThrough).toBe(-1);
    e.select(2).lookThrough();
    expect(e.view.lookingThrough).toBe(2);
    expect(e.lastSaid).toBe('Looking through B');
  });

  it('says so when the scene has no camera to look through', () => {
    const e = new TestEditor(createScene([createObject('cube', 'cube-1', 'Cube 1')]));
    e.lookThrough();
    expect(e.view.lookingThrough).toBe(-1);
    expect(e.lastSaid).toMatch(/No camera to look through: add one with Object ▸ Add camera/);
  });
});
