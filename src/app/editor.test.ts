// Every editor action through TestEditor: the real Editor, no DOM, no WebGL.
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, SceneDocument, Vec3Tuple } from '../core/model/types.ts';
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

describe('TestEditor: objects', () => {
  it('starts with the first object selected on its first key', () => {
    const e = editor();
    expect(e.selected?.name).toBe('Cube 1');
    expect(e.currentKey).toBe(0);
    expect(e.session.selection).toEqual({ objects: ['cube-1'], keys: [{ object: 'cube-1', key: 0 }] });
  });

  it('adds a cube under the orbit target, on the ground, selected; Undo takes it away', () => {
    const e = editor();
    e.view.orbitTarget = [3.4, 7, -2.6];
    e.addCube();
    expect(e.objects).toHaveLength(3);
    expect(e.selected).toMatchObject({ id: 'cube-2', name: 'Cube 2', type: 'cube' });
    expect(e.key?.position).toEqual([3, 0, -3]);
    e.undo();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1', 'sphere-1']);
    expect(e.lastSaid).toBe('Undo Add Cube 2');
  });

  it('adds spheres and cones with their own names', () => {
    const e = new TestEditor().addSphere().addCone().addSphere();
    expect(e.objects.map((o) => o.name)).toEqual(['Sphere 1', 'Cone 1', 'Sphere 2']);
    expect(e.selectedIndex).toBe(2);
  });

  it('deletes an object, says so, selects its neighbour; Undo brings it back', () => {
    const e = editor().select(1).deleteObject();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1']);
    expect(e.said).toContain('Deleted Sphere 1');
    expect(e.selected?.id).toBe('cube-1');
    e.undo();
    expect(e.objects).toHaveLength(2);
  });

  it('deleting the last object leaves nothing selected', () => {
    const e = new TestEditor(createScene([createObject('cone', 'cone-1')])).deleteObject();
    expect(e.objects).toHaveLength(0);
    expect(e.selectedIndex).toBe(-1);
    expect(e.session.selection).toEqual({ objects: [], keys: [] });
  });

  it('renames; Undo restores the old name', () => {
    const e = editor().rename('Hero');
    expect(e.selected?.name).toBe('Hero');
    e.undo();
    expect(e.selected?.name).toBe('Cube 1');
  });

  it('selecting an object takes the key it last reached at the playhead', () => {
    const e = editor().seek(12).select(0);
    expect(e.currentKey).toBe(1); // Cube 1 reaches key 2 at 10 s
    e.select(1);
    expect(e.currentKey).toBe(1); // Sphere 1 arrives at 5 s
    expect(e.session.selection.keys).toEqual([{ object: 'sphere-1', key: 1 }]);
  });

  it('duplicates the selected object beside it, as one undo step', () => {
    const e = editor().duplicate();
    expect(e.objects).toHaveLength(3);
    expect(e.selectedIndex).toBe(2);
    expect(e.selected?.id).not.toBe('cube-1');
    expect(e.selected?.keyframes).toHaveLength(3);
    e.undo();
    expect(e.objects).toHaveLength(2);
  });

  it('copies the selected object as scene text and pastes it back as a new object', () => {
    const e = editor().select(1).copy();
    expect(e.clipboard).toContain('"sphere-1"');
    expect(e.lastSaid).toBe('Copied Sphere 1');
    e.paste();
    expect(e.refusal).toBeUndefined();
    expect(e.objects).toHaveLength(3);
    expect(e.selected?.type).toBe('sphere');
    expect(e.selected?.id).not.toBe('sphere-1');
  });

  it('refuses pasted text that is not a scene, saying where, and changes nothing', () => {
    const e = editor().paste('{"format":"inbetween.scene","version":1,"fps":25,"objects":[{"id":"a","type":"cube","keyframes":[{"position":[0,0,0],"rotation":[0,0,0],"speed":-2}]}]}');
    expect(e.refusal).toMatch(/^Nothing pasted: the clipboard text is not an Inbetween scene\./);
    expect(e.refusal).toContain('objects[0].keyframes[0].speed');
    expect(e.objects).toHaveLength(2);
    expect(e.editor.canUndo).toBe(false);
  });

  it('a scene without objects pastes nothing, with a message', () => {
    const e = editor().paste(JSON.stringify({ format: 'inbetween.scene', version: 1, fps: 25, objects: [] }));
    expect(e.refusal).toBe('Nothing pasted: the scene on the clipboard has no objects.');
  });
});

describe('TestEditor: keyframes', () => {
  it('choosing a key moves the playhead to its arrival, clamped to the keys there are', () => {
    const e = editor().selectKey(2);
    expect(e.currentKey).toBe(2);
    expect(e.timeSec).toBeCloseTo(20);
    e.selectKey(9);
    expect(e.currentKey).toBe(2);
    e.selectKey(-1);
    expect(e.currentKey).toBe(0);
    expect(e.timeSec).toBe(0);
  });

  it('adds a key after the current one and makes it current; Undo removes it', () => {
    const e = editor().selectKey(1).addKey();
    expect(e.selected?.keyframes).toHaveLength(4);
    expect(e.currentKey).toBe(2);
    e.undo();
    expect(e.selected?.keyframes).toHaveLength(3);
  });

  it('deletes the current key and says which; the last key of an object stays', () => {
    const e = editor().selectKey(1).deleteKey();
    expect(e.selected?.keyframes.map((x) => x.position)).toEqual([[0, 0, 0], [10, 0, 10]]);
    expect(e.said).toContain('Deleted keyframe 2 of Cube 1');
    const one = new TestEditor(createScene([createObject('cube', 'cube-1')])).deleteKey();
    expect(one.selected?.keyframes).toHaveLength(1);
    expect(one.editor.canUndo).toBe(false);
  });

  it('sets a field of the current key; editing it takes the playhead to the key', () => {
    const e = editor().selectKey(2).seek(3).setField('speed', 4);
    expect(e.refusal).toBeUndefined();
    expect(e.key?.speed).toBe(4);
    // Segment 2 is now 10 units at (1 + 4) / 2: 4 s, after the first segment's 10 s.
    expect(e.timeSec).toBeCloseTo(14);
    e.setField('positionY', 2);
    expect(e.key?.position).toEqual([10, 2, 10]);
  });

  it('refuses a value that would stop the object for ever, with the reason, and keeps the old one', () => {
    const e = editor().selectKey(1).setField('speed', 0);
    expect(e.key?.speed).toBe(0); // 0 + 1 still ends
    e.selectKey(0).setField('speed', 0);
    expect(e.refusal).toMatch(/would never arrive/);
    expect(e.key?.speed).toBe(1);
  });

  it('fluent: add a cube, a key, a speed, and undo the speed', () => {
    const e = new TestEditor().addCube().addKey().setField('speed', 4).undo();
    expect(e.selected?.keyframes).toHaveLength(2);
    expect(e.key?.speed).toBe(1);
    expect(e.lastSaid).toBe('Undo Edit keyframe');
  });

  it('lists the arrival times of the selected object\'s keys', () => {
    const times = (e: TestEditor) => e.editor.keyTimes().map((t) => Math.round(t * 1e6) / 1e6);
    expect(times(editor())).toEqual([0, 10, 20]);
    expect(times(editor().select(1))).toEqual([0, 5]);
  });

  it('when an edit shortens the motion, the playhead stays within it', () => {
    const e = editor().forward();
    expect(e.timeSec).toBeCloseTo(20);
    e.selectKey(2).deleteKey();
    expect(e.timeSec).toBeCloseTo(10);
  });

  it('undoing an edit of the current key takes the playhead to the key\'s arrival again', () => {
    const e = editor().selectKey(2).setField('speed', 4).seek(1).undo();
    expect(e.key?.speed).toBe(1);
    expect(e.timeSec).toBeCloseTo(20);
  });

  it('a key\'s scale reaches the view as the object\'s look; without one the view gets none', () => {
    const e = editor();
    expect(e.view.looks).toBeUndefined();
    e.setField('scale', 2);
    expect(e.key?.scale).toBe(2);
    expect(e.view.looks?.[0]).toBeCloseTo(2);
  });

  it('a slider drag shows every value and is one undo step', () => {
    const e = editor().slide('tangent', 1.5, 2, 2.5);
    expect(e.key?.tangent).toBe(2.5);
    e.undo();
    expect(e.key?.tangent).toBe(1);
    expect(e.editor.canUndo).toBe(false);
  });

  it('sets the key colour; refuses what is not #rrggbb', () => {
    const e = editor().setColor('#FFAA00');
    expect(e.key?.color).toBe('#ffaa00');
    e.setColor('orange');
    expect(e.refusal).toBe('Must be a colour #rrggbb');
    expect(e.key?.color).toBe('#ffaa00');
  });

  it('sets the interpolation of the selected object', () => {
    const e = editor().setInterpolation({ path: 'catmull-rom' });
    expect(e.selected?.interpolation.path).toBe('catmull-rom');
  });

  it('sets the scene settings as one undo step', () => {
    const e = editor().setSceneSettings({ fps: 30, background: '#102030', exportHelpers: true });
    expect(e.doc).toMatchObject({ fps: 30, background: '#102030', exportHelpers: true });
    expect(e.view.background).toBe('#102030');
    expect(e.view.fps).toBe(30);
    e.undo();
    expect(e.doc.fps).toBe(25);
  });
});

describe('TestEditor: what the view reports', () => {
  it('a click on an object selects it; on a marker selects that object and key', () => {
    const e = editor().pickObject(1);
    expect(e.selected?.id).toBe('sphere-1');
    e.pickKey(0, 2);
    expect(e.selected?.id).toBe('cube-1');
    expect(e.currentKey).toBe(2);
    expect(e.timeSec).toBeCloseTo(20);
  });

  it('a drag moves the current key, rounded to thousandths, as one undo step', () => {
    const e = editor().selectKey(1).drag('move', [{ position: [11.12345, 1, 0] }, { position: [12.00049, 2.0006, -1] }]);
    expect(e.key?.position).toEqual([12, 2.001, -1]);
    e.undo();
    expect(e.key?.position).toEqual([10, 0, 0]);
    expect(e.editor.canUndo).toBe(false);
  });

  it('a rotate drag and a tangent drag change their fields', () => {
    const e = editor().drag('rotate', [{ rotation: [0, 45.00001, 0] }]).drag('tangent', [{ tangent: 2 }]);
    expect(e.key?.rotation).toEqual([0, 45, 0]);
    expect(e.key?.tangent).toBe(2);
  });

  it('Escape during a drag puts the key back and says so', () => {
    const e = editor().selectKey(1).drag('move', [{ position: [20, 0, 0] }], false);
    expect(e.key?.position).toEqual([20, 0, 0]);
    e.escape();
    expect(e.key?.position).toEqual([10, 0, 0]);
    expect(e.view.calls).toContain('cancelDrag');
    expect(e.lastSaid).toBe('Drag cancelled');
    expect(e.editor.canUndo).toBe(false);
  });

  it('Escape without a drag does nothing', () => {
    const e = editor();
    expect(e.editor.cancelDrag()).toBe(false);
    expect(e.view.calls).not.toContain('cancelDrag');
  });

  it('a double-click on the path inserts a key there, current', () => {
    const e = editor().insertOnPath(0, 0.5);
    expect(e.selected?.keyframes).toHaveLength(4);
    expect(e.currentKey).toBe(1);
    expect(e.key?.position[0]).toBeCloseTo(5, 0);
    e.undo();
    expect(e.selected?.keyframes).toHaveLength(3);
  });

  it('an insertion off the path\'s segments is ignored', () => {
    const e = editor().insertOnPath(5, 0.5);
    expect(e.selected?.keyframes).toHaveLength(3);
  });
});

describe('TestEditor: history', () => {
  it('undo and redo say what they replay', () => {
    const e = editor().rename('A').rename('B').undo();
    expect(e.selected?.name).toBe('A');
    expect(e.lastSaid).toBe('Undo Rename');
    e.redo();
    expect(e.selected?.name).toBe('B');
    expect(e.lastSaid).toBe('Redo Rename');
  });

  it('undo with nothing to undo changes nothing', () => {
    const e = editor().undo();
    expect(e.objects).toHaveLength(2);
    expect(e.notices).toHaveLength(0);
  });
});

describe('TestEditor: player', () => {
  it('plays in real time and poses the objects; stops at the end, paused', () => {
    const e = editor().play().tick(16).tick(500, 4);
    expect(e.state).toBe('playing');
    expect(e.timeSec).toBeCloseTo(1);
    expect(e.view.poses[0]).toBeCloseTo(1, 1); // Cube 1's x at 1 s, speed 1
    e.tick(250, 100);
    expect(e.state).toBe('paused');
    expect(e.timeSec).toBeCloseTo(20);
  });

  it('loops when Loop is on', () => {
    const e = editor().setLoop(true).forward().play().tick(16).tick(250, 4);
    expect(e.editor.loop).toBe(true);
    expect(e.state).toBe('playing');
    expect(e.timeSec).toBeCloseTo(1);
  });

  it('plays backward toward 0; pause keeps the playhead; stop returns to 0', () => {
    const e = editor().seek(5).playBackward().tick(16).tick(250, 4);
    expect(e.state).toBe('playing-backward');
    expect(e.timeSec).toBeCloseTo(4);
    e.pause().tick(250, 4);
    expect(e.state).toBe('paused');
    expect(e.timeSec).toBeCloseTo(4);
    e.stop();
    expect(e.state).toBe('stopped');
    expect(e.timeSec).toBe(0);
  });

  it('toggles between play and pause; rewind and forward jump to the ends', () => {
    const e = editor().togglePlay();
    expect(e.state).toBe('playing');
    e.togglePlay();
    expect(e.state).toBe('paused');
    e.forward();
    expect(e.timeSec).toBeCloseTo(20);
    e.rewind();
    expect(e.timeSec).toBe(0);
  });

  it('seeks within the motion and poses the objects there', () => {
    const e = editor().seek(100);
    expect(e.timeSec).toBeCloseTo(20);
    e.seek(-3);
    expect(e.timeSec).toBe(0);
    e.seek(15);
    expect(e.view.poses[0]).toBeCloseTo(10, 3);
  });

  it('the session says the player runs while it plays (the view hides the gizmo then)', () => {
    const e = editor().play();
    expect(e.session.playing).toBe(true);
    e.pause();
    expect(e.session.playing).toBe(false);
  });

  it('a frame while stopped only draws', () => {
    const e = editor().clearLog().tick(16, 3);
    expect(e.view.calls).toEqual(['frame', 'frame', 'frame']);
    expect(e.notices).toHaveLength(0);
  });
});

describe('TestEditor: view settings and camera', () => {
  it('tool mode, Show keyframes, wireframe, frame ticks and camera below ground live in the session, one notice each', () => {
    const e = editor().clearLog()
      .setToolMode('rotate').setShowKeyframes('all').setWireframe(true).setFrameTicks(true).setCameraBelowGround(true);
    expect(e.session).toMatchObject({ toolMode: 'rotate', showKeyframes: 'all', wireframe: true, frameTicks: true, cameraBelowGround: true });
    expect(e.editor).toMatchObject({ toolMode: 'rotate', showKeyframes: 'all', wireframe: true, frameTicks: true, cameraBelowGround: true });
    expect(e.notices).toEqual([{ view: true }, { view: true }, { view: true }, { view: true }, { view: true }]);
    expect(e.view.drawn.show).toBe('all');
  });

  it('setting what is already set tells nobody', () => {
    const e = editor().clearLog().setToolMode('translate').setShowKeyframes('active').setWireframe(false);
    expect(e.notices).toHaveLength(0);
  });

  it('the time display is a view setting that rewrites the times', () => {
    const e = editor().clearLog().setTimeDisplay('frames');
    expect(e.editor.timeDisplay).toBe('frames');
    expect(e.notices).toEqual([{ time: true, view: true }]);
    e.setTimeDisplay('seconds');
  });

  it('camera commands go to the view', () => {
    const e = editor().clearLog();
    e.editor.cameraKey('1');
    e.editor.numpadView('top');
    e.editor.toggleProjection();
    e.editor.focusView();
    expect(e.view.calls).toEqual(['cameraKey 1', 'numpadView top', 'toggleProjection', 'focus']);
  });

  it('frames the selected object or all, and says so', () => {
    const e = editor().select(1).frameSelected();
    expect(e.view.framed).toEqual([1]);
    expect(e.lastSaid).toBe('Framed Sphere 1');
    e.frameAll();
    expect(e.view.framed).toBe('all');
    expect(e.lastSaid).toBe('Framed all objects');
  });
});

describe('TestEditor: one notice, one redraw', () => {
  it('an edit of a field redraws the selection once and tells the panels once', () => {
    const e = editor().clearLog().setField('speed', 3);
    expect(e.view.selectionRedraws).toBe(1);
    expect(e.notices).toEqual([{ doc: true, history: true, selection: true, time: true, player: true }]);
  });

  it('each move of a drag redraws the selection once', () => {
    const e = editor().selectKey(1).clearLog().drag('move', [{ position: [11, 0, 0] }, { position: [12, 0, 0] }, { position: [13, 0, 0] }]);
    expect(e.view.selectionRedraws).toBe(3);
  });

  it('adding a key (a new document and a new current key) is one redraw and one notice', () => {
    const e = editor().clearLog().addKey();
    expect(e.view.selectionRedraws).toBe(1);
    expect(e.view.drawn).toMatchObject({ index: 0, key: 1 });
    expect(e.notices).toHaveLength(1);
  });

  it('adding an object, deleting a key, inserting on the path: one redraw each', () => {
    const e = editor();
    for (const act of [() => e.addCone(), () => e.select(0).selectKey(1).clearLog().deleteKey(), () => e.insertOnPath(0, 0.3)]) {
      e.clearLog();
      act();
      expect(e.view.selectionRedraws).toBe(1);
      expect(e.notices).toHaveLength(1);
    }
  });

  it('an edit that moves the selection (delete, undo of an add) is one redraw, of the new selection', () => {
    const e = editor().select(1).clearLog().deleteObject();
    expect(e.view.selectionRedraws).toBe(1);
    expect(e.view.drawn).toMatchObject({ index: 0, key: 0 });
    e.addCone().clearLog().undo();
    expect(e.view.selectionRedraws).toBe(1);
    expect(e.notices).toHaveLength(1);
  });

  it('the view draws the selection that the session holds after an edit moved it', () => {
    const e = editor().select(1).clearLog().select(0).deleteObject();
    expect(e.view.drawn).toMatchObject({ index: 0, key: 0 });
    expect(e.selected?.id).toBe('sphere-1');
  });
});

describe('TestEditor: New and Open', () => {
  it('a loaded document starts stopped at 0 with its first object selected and no history', () => {
    const e = editor().rename('X').play().tick(16).tick(500, 2);
    e.load(createScene([createObject('cone', 'cone-7', 'Cone 7', [k([1, 2, 3]), k([4, 5, 6])])]));
    expect(e.state).toBe('stopped');
    expect(e.timeSec).toBe(0);
    expect(e.selected?.id).toBe('cone-7');
    expect(e.editor.canUndo).toBe(false);
    expect(e.view.calls).toContain('setScene structural');
  });

  it('an empty document selects nothing', () => {
    const e = editor().load(createScene());
    expect(e.selectedIndex).toBe(-1);
    expect(e.editor.keyTimes()).toEqual([]);
  });
});
