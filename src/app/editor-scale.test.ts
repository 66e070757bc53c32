// Edits cost what they change: at a playhead that stands still, adding, deleting, renaming or
// undoing one object poses that object only, and every pose is still what evaluating the whole
// scene gives.
import { describe, expect, it, vi } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { TestEditor } from '../../test-support/test-editor.ts';
import { Editor } from './editor.ts';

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

/**
 * Objects whose id and type count how often they are read: an edit proportional to what it
 * changes reads a few objects' ids, whatever the scene's size; one that looks through the whole
 * list (a search by id, every id for the next free name, every type) reads thousands.
 */
function countingScene(n: number): { doc: ReturnType<typeof createScene>; reads: () => number; reset: () => void } {
  let reads = 0;
  const objects = scene(n).objects.map((o) => {
    const { id, type, ...rest } = o;
    const counted = { ...rest } as typeof o;
    Object.defineProperty(counted, 'id', { enumerable: true, get: () => { reads++; return id; } });
    Object.defineProperty(counted, 'type', { enumerable: true, get: () => { reads++; return type; } });
    return counted;
  });
  return { doc: createScene(objects), reads: () => reads, reset: () => { reads = 0; } };
}

describe('Editor: an edit of one object reads a few objects, not the whole list', () => {
  it('adds, deletes, renames, undoes and redoes at 3,000 objects reading fewer than 100 ids and types each', () => {
    const c = countingScene(3000);
    const t = new TestEditor(c.doc);
    // The first Add gathers the ids of each type once (ObjectIds); later ones follow the edits.
    t.select(1500).addCube().undo();
    const cost: Record<string, number> = {};
    const measure = (name: string, act: () => void) => { c.reset(); act(); cost[name] = c.reads(); };
    measure('add', () => t.addCube());
    measure('rename', () => t.rename('New name'));
    measure('undo rename', () => t.undo());
    measure('delete', () => t.select(1500).deleteObject());
    measure('undo delete', () => t.undo());
    measure('redo delete', () => t.redo());
    measure('typed speed', () => t.select(10).setField('speed', 3));
    const over = Object.entries(cost).filter(([, reads]) => reads >= 100);
    expect(over).toEqual([]);
    expect(t.objects.length).toBe(3000);
    expect(t.objects.some((o) => o.id === 'cube-1')).toBe(true);
  });
});

describe('Editor: above posesPerTask objects, a standing playhead is posed in slices', () => {
  it('poses the selected object at once, the rest a task at a time, and ends with every pose of the whole scene', () => {
    vi.useFakeTimers();
    const kept = Editor.posesPerTask;
    Editor.posesPerTask = 8;
    try {
      const t = new TestEditor(scene(30));
      const evaluateAll = vi.spyOn(t.editor.motion, 'evaluate');
      const one = vi.spyOn(t.editor.motion, 'evaluateObject');
      t.select(17).seek(1.3);
      expect(evaluateAll).not.toHaveBeenCalled();
      expect(one.mock.calls.map((c) => c[0])).toEqual([17]);
      const want = new Float32Array(30 * POSE_STRIDE);
      new SceneMotion(t.objects).evaluate(1.3, want);
      expect(Array.from(t.view.poses.subarray(17 * POSE_STRIDE, 18 * POSE_STRIDE))).toEqual(Array.from(want.subarray(17 * POSE_STRIDE, 18 * POSE_STRIDE)));
      expect(t.editor.posesSettled).toBe(false);
      const perTask: number[] = [];
      while (!t.editor.posesSettled) {
        one.mockClear();
        vi.advanceTimersToNextTimer();
        perTask.push(one.mock.calls.length);
      }
      expect(perTask).toEqual([8, 8, 8, 6]);
      expectPosesOfWholeScene(t);
      // An edit while slices run starts them again, on the new document.
      t.seek(0.4);
      t.select(3).deleteObject();
      vi.runAllTimers();
      expectPosesOfWholeScene(t);
      expect(evaluateAll).not.toHaveBeenCalled();
      // Playing, the frames are evaluated in the animation frames' slices (below), not here.
      t.editor.play();
      vi.runAllTimers();
      expect(evaluateAll).not.toHaveBeenCalled();
    } finally {
      Editor.posesPerTask = kept;
      vi.useRealTimers();
    }
  });
});

describe('Editor: above posesPerTask objects, a played frame is evaluated in slices', () => {
  it('spreads each frame over animation frames, shows only whole frames, and every one equals the whole scene at its time', () => {
    const keptPoses = Editor.posesPerTask, keptSlice = Editor.playSliceMs;
    // Every slice of 512 objects passes the deadline: a frame of 1,200 objects takes three animation frames.
    Editor.posesPerTask = 8;
    Editor.playSliceMs = 0;
    try {
      // Holds on key 1 of every third object: a hold stands in one of the two buffers the frames
      // alternate between, so each frame must write it again (not skip it as already posed).
      const objects = scene(1200).objects.map((o, i) => (i % 3 === 0 ? { ...o, keyframes: o.keyframes.map((k, j) => (j === 1 ? { ...k, hold: 0.3 } : k)) } : o));
      const t = new TestEditor(createScene(objects));
      const evaluateAll = vi.spyOn(t.editor.motion, 'evaluate');
      const setPoses = vi.spyOn(t.view, 'setPoses');
      t.editor.play();
      setPoses.mockClear();
      const reference = new SceneMotion(t.objects);
      const want = new Float32Array(objects.length * POSE_STRIDE);
      let now = 1000, whole = 0, calls = 0, frameStarts = true;
      const callsPerFrame: number[] = [];
      const times = new Set<number>();
      for (let call = 0; call < 300 && t.state === 'playing'; call++) {
        const before = t.timeSec;
        t.editor.advance((now += 20));
        // The playhead moves only where a frame starts, and waits for it to be whole.
        if (!frameStarts) expect(t.timeSec).toBe(before);
        frameStarts = setPoses.mock.calls.length > 0;
        if (!frameStarts) {
          // Mid-frame: the view keeps the frame before.
          expect(t.editor.posesSettled).toBe(false);
          calls++;
          continue;
        }
        setPoses.mockClear();
        callsPerFrame.push(calls + 1);
        calls = 0;
        whole++;
        times.add(t.timeSec);
        expect(t.editor.posesSettled).toBe(true);
        reference.evaluate(t.timeSec, want);
        expect(Array.from(t.view.poses.subarray(0, want.length))).toEqual(Array.from(want));
      }
      // Three slices per played frame, one per animation frame: 100 frames in 300 calls (fewer once the scene ends).
      expect(whole).toBeGreaterThan(20);
      // Each frame after the first (whose first slice ran in play()) took three animation frames.
      expect(callsPerFrame.slice(1).every((c) => c === 3)).toBe(true);
      expect(times.size).toBe(whole - 1); // the first tick after Play moves the playhead by 0
      // The frames went through the holds of key 1 and past them.
      expect(Math.max(...times)).toBeGreaterThan(2);
      expect(evaluateAll.mock.calls.length).toBeLessThanOrEqual(1); // the end of the scene (standing: evaluated whole above 1,000 objects only with looks)
    } finally {
      Editor.posesPerTask = keptPoses;
      Editor.playSliceMs = keptSlice;
    }
  });
});
