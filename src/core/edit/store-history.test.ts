// Issue 10 item 4: the undo/redo state is announced after every kind of change, so the toolbar
// never keeps Undo dimmed after a drag.
import { describe, expect, it } from 'vitest';
import { DocumentStore } from './store.ts';
import { patchKeyframe, renameObject } from './commands.ts';
import { createObject, createScene, key } from '../../../test-support/records.ts';
import type { ObjectId } from '../model/types.ts';

const id = (s: string) => s as ObjectId;

/** Whether a listener that reads canUndo/canRedo on every notice ends up seeing the truth. */
function watch(s: DocumentStore): { seen: () => [boolean, boolean] } {
  let seen: [boolean, boolean] = [s.canUndo, s.canRedo];
  const look = () => { seen = [s.canUndo, s.canRedo]; };
  s.subscribe(look);
  s.subscribeHistory(look);
  return { seen: () => seen };
}

describe('DocumentStore history notices', () => {
  it('after a committed gesture a listener sees that it can undo', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([5, 0, 0])])]));
    const w = watch(s);
    const g = s.beginGesture('Move keyframe');
    g.update((d) => patchKeyframe(d, id('a'), 1, { position: [6, 0, 0] }));
    expect(w.seen()).toEqual([false, false]); // while dragging nothing can be undone
    g.commit();
    expect(w.seen()).toEqual([true, false]);
    expect(s.canUndo).toBe(true);
  });

  it('after a cancelled gesture the listener sees the state before it again', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([5, 0, 0])])]));
    renameObject(s, id('a'), 'A');
    const w = watch(s);
    const g = s.beginGesture('Move keyframe');
    g.update((d) => patchKeyframe(d, id('a'), 1, { position: [6, 0, 0] }));
    g.cancel();
    expect(w.seen()).toEqual([true, false]);
  });

  it('a gesture that moved nothing still ends with the right state', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a', 'a', [key([0, 0, 0]), key([5, 0, 0])])]));
    renameObject(s, id('a'), 'A');
    const w = watch(s);
    const g = s.beginGesture('Move keyframe');
    expect(w.seen()).toEqual([false, false]);
    g.commit();
    expect(w.seen()).toEqual([true, false]);
  });
});
