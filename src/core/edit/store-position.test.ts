// The history position: what the file session compares to tell saved from unsaved work.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { renameObject, setKeyframe } from './commands.ts';
import { DocumentStore } from './store.ts';
import { createObject, createScene } from '../../../test-support/records.ts';
import type { ObjectId } from '../model/types.ts';

const a = 'a' as ObjectId;

describe('DocumentStore.position', () => {
  it('comes back when undo or redo returns to a state', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const p0 = s.position;
    renameObject(s, a, 'x');
    const p1 = s.position;
    expect(p1).not.toBe(p0);
    renameObject(s, a, 'y');
    const p2 = s.position;
    s.undo();
    expect(s.position).toBe(p1);
    s.undo();
    expect(s.position).toBe(p0);
    s.redo();
    s.redo();
    expect(s.position).toBe(p2);
  });

  it('a state with the same content reached by a new edit is a new position', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const p0 = s.position;
    renameObject(s, a, 'x');
    renameObject(s, a, 'a');
    expect(s.doc.objects[0]?.name).toBe('a');
    expect(s.position).not.toBe(p0);
  });

  it('a new edit after undoing past a position makes it unreachable', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    renameObject(s, a, 'x');
    const saved = s.position;
    s.undo();
    renameObject(s, a, 'y');
    const seen = new Set<number>();
    do seen.add(s.position); while (s.undo());
    while (s.redo()) seen.add(s.position);
    expect(seen.has(saved)).toBe(false);
  });

  it('a gesture in progress is a new position; committed it stays; cancelled it returns', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const p0 = s.position;
    const g = s.beginGesture('Move');
    expect(s.position).toBe(p0); // nothing changed yet
    g.update((d) => d.update(a, (o) => ({ ...o, name: 'moving' })));
    const during = s.position;
    expect(during).not.toBe(p0);
    g.cancel();
    expect(s.position).toBe(p0);
    const h = s.beginGesture('Move');
    h.update((d) => d.update(a, (o) => ({ ...o, name: 'moved' })));
    const moving = s.position;
    h.commit();
    expect(s.position).toBe(moving);
    s.undo();
    expect(s.position).toBe(p0);
  });

  it('reset starts a position never seen before', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]));
    const p0 = s.position;
    renameObject(s, a, 'x');
    const p1 = s.position;
    s.reset(createScene([createObject('cube', 'b')]));
    expect([p0, p1]).not.toContain(s.position);
  });

  it('past the history limit, the oldest reachable state keeps its own position', () => {
    const s = new DocumentStore(createScene([createObject('cube', 'a')]), 2);
    const p0 = s.position;
    setKeyframe(s, a, 0, { speed: 2 });
    const p1 = s.position;
    setKeyframe(s, a, 0, { speed: 3 });
    setKeyframe(s, a, 0, { speed: 4 }); // the first step is forgotten
    while (s.undo());
    expect(s.doc.objects[0]?.keyframes[0]?.speed).toBe(2);
    expect(s.position).toBe(p1);
    expect(s.position).not.toBe(p0);
  });

  it('equal positions mean equal documents (fuzz over edits, undo and redo)', () => {
    const op = fc.oneof(
      fc.record({ kind: fc.constant('edit' as const), speed: fc.integer({ min: 1, max: 4 }) }),
      fc.constant({ kind: 'undo' as const }),
      fc.constant({ kind: 'redo' as const }),
    );
    fc.assert(fc.property(fc.array(op, { maxLength: 60 }), fc.integer({ min: 1, max: 8 }), (ops, limit) => {
      const s = new DocumentStore(createScene([createObject('cube', 'a')]), limit);
      const byPosition = new Map<number, string>([[s.position, JSON.stringify(s.doc)]]);
      for (const o of ops) {
        if (o.kind === 'edit') setKeyframe(s, a, 0, { speed: o.speed });
        else if (o.kind === 'undo') s.undo();
        else s.redo();
        const text = JSON.stringify(s.doc);
        const known = byPosition.get(s.position);
        if (known !== undefined && known !== text) return false;
        byPosition.set(s.position, text);
      }
      return true;
    }));
  });
});
