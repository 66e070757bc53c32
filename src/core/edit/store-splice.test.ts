// The store tells its listeners where the object lists differ, worked out from its recorded
// changes (no pass over the list): every place outside that run holds the same record before and
// after, for transactions, undo, redo, gesture moves and a cancel.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../model/factory.ts';
import { listSplice, type ListSplice } from '../model/list-splice.ts';
import type { ObjectId, SceneObject } from '../model/types.ts';
import { DocumentStore } from './store.ts';
import { ObjectIds } from './object-ids.ts';
import { nextObjectId } from '../model/factory.ts';

const obj = (id: string) => createObject('cube', id, id, [defaultKeyframe([0, 0, 0])]);

function expectValid(before: readonly SceneObject[], after: readonly SceneObject[], s: ListSplice | undefined): void {
  expect(s).toBeDefined();
  const { head, tail, removed, inserted } = s!;
  expect(head + removed + tail).toBe(before.length);
  expect(head + inserted + tail).toBe(after.length);
  for (let i = 0; i < head; i++) expect(after[i]).toBe(before[i]);
  for (let i = 1; i <= tail; i++) expect(after[after.length - i]).toBe(before[before.length - i]);
  expect(removed).toBeGreaterThanOrEqual(0);
  expect(inserted).toBeGreaterThanOrEqual(0);
}

type Op = { kind: 'add'; at: number } | { kind: 'remove'; at: number } | { kind: 'rename'; at: number } | { kind: 'many'; at: number }
  | { kind: 'undo' } | { kind: 'redo' } | { kind: 'drag'; at: number; moves: number; cancel: boolean };

const op: fc.Arbitrary<Op> = fc.oneof(
  fc.record({ kind: fc.constant('add' as const), at: fc.nat(40) }),
  fc.record({ kind: fc.constant('remove' as const), at: fc.nat(40) }),
  fc.record({ kind: fc.constant('rename' as const), at: fc.nat(40) }),
  fc.record({ kind: fc.constant('many' as const), at: fc.nat(40) }),
  fc.record({ kind: fc.constant('undo' as const) }),
  fc.record({ kind: fc.constant('redo' as const) }),
  fc.record({ kind: fc.constant('drag' as const), at: fc.nat(40), moves: fc.integer({ min: 1, max: 4 }), cancel: fc.boolean() }),
);

describe('DocumentStore splices', () => {
  it('hands every listener a run outside which both lists hold the same records', () => {
    fc.assert(fc.property(fc.array(op, { maxLength: 30 }), (ops) => {
      const s = new DocumentStore(createScene(Array.from({ length: 12 }, (_, i) => obj(`o${i}`))));
      let seen = 0, next = 0;
      s.subscribe((doc, previous, splice) => { seen++; expectValid(previous.objects, doc.objects, splice); });
      for (const o of ops) {
        const n = s.doc.objects.length;
        const at = n === 0 ? 0 : ('at' in o ? o.at % n : 0);
        const id = s.doc.objects[at]?.id;
        if (o.kind === 'add') s.transact('add', (d) => d.insert(at, obj(`new${next++}`)));
        else if (o.kind === 'remove' && id) s.transact('remove', (d) => void d.remove(id));
        else if (o.kind === 'rename' && id) s.transact('rename', (d) => d.update(id, (x) => ({ ...x, name: `${x.name}!` })));
        else if (o.kind === 'many' && id) {
          // Several places in one transaction: a rename, an insert before it and a remove after it.
          s.transact('many', (d) => {
            d.update(id, (x) => ({ ...x, name: `${x.name}?` }));
            d.insert(0, obj(`new${next++}`));
            const last = d.objectList[d.objectList.length - 1]!.id;
            d.remove(last);
          });
        } else if (o.kind === 'undo') s.undo();
        else if (o.kind === 'redo') s.redo();
        else if (o.kind === 'drag' && id) {
          const g = s.beginGesture('drag');
          for (let m = 0; m < o.moves; m++) g.update((d) => d.update(s.doc.objects[(at + m) % n]!.id, (x) => ({ ...x, name: `${x.name}${m}` })));
          if (o.cancel) g.cancel(); else g.commit();
        }
      }
      return seen >= 0;
    }), { numRuns: 200 });
  });

  it('a run of one object for an add, a delete and their undo and redo at any size', () => {
    const s = new DocumentStore(createScene(Array.from({ length: 1000 }, (_, i) => obj(`o${i}`))));
    const got: ListSplice[] = [];
    s.subscribe((_d, _p, splice) => { if (splice) got.push(splice); });
    s.transact('add', (d) => d.insert(500, obj('x')));
    s.transact('delete', (d) => void d.remove('o10' as ObjectId, 10));
    s.undo();
    s.redo();
    expect(got).toEqual([
      { head: 500, tail: 500, removed: 0, inserted: 1 },
      { head: 10, tail: 990, removed: 1, inserted: 0 },
      { head: 10, tail: 990, removed: 0, inserted: 1 },
      { head: 10, tail: 990, removed: 1, inserted: 0 },
    ]);
  });
});

describe('Draft.remove with the look-at index', () => {
  const looker = (id: string, target: string): SceneObject => ({ ...obj(id), orientation: { mode: 'look-at', target } } as SceneObject);

  it('points every object that looked at the deleted one at its start, also one the same transaction aimed at it', () => {
    const s = new DocumentStore(createScene([obj('t'), looker('a', 't'), obj('b'), obj('c')]));
    s.transact('aim and delete', (d) => {
      d.update('b' as ObjectId, (x) => ({ ...x, orientation: { mode: 'look-at', target: 't' } } as SceneObject));
      d.remove('t' as ObjectId);
    });
    expect(s.doc.objects.map((o) => [o.id, o.orientation?.target])).toEqual([['a', [0, 0, 0]], ['b', [0, 0, 0]], ['c', undefined]]);
    s.undo();
    // The index follows the undo: deleting the target again finds its one looker.
    s.transact('delete', (d) => void d.remove('t' as ObjectId));
    expect(s.doc.objects.map((o) => o.orientation?.target)).toEqual([[0, 0, 0], undefined, undefined]);
  });
});

describe('ObjectIds', () => {
  it('gives what nextObjectId over every id gives, while ids come and go', () => {
    fc.assert(fc.property(fc.array(fc.tuple(fc.boolean(), fc.constantFrom('cube', 'sphere', 'camera'), fc.integer({ min: 1, max: 12 }), fc.boolean()), { maxLength: 40 }), (steps) => {
      const ids = new ObjectIds();
      let objects: SceneObject[] = [obj('cube-3'), obj('a')];
      ids.follow([], objects, undefined);
      for (const [add, type, n, padded] of steps) {
        const before = objects;
        const id = `${type}-${padded ? `00${n}` : n}`;
        if (add && !objects.some((o) => o.id === id)) objects = [...objects.slice(0, 1), obj(id), ...objects.slice(1)];
        else if (!add) objects = objects.filter((o) => o.id !== id);
        ids.follow(before, objects, listSplice(before, objects));
        for (const t of ['cube', 'sphere', 'camera'] as const) expect(ids.nextFor(t)).toEqual(nextObjectId(t, objects.map((o) => o.id)));
      }
    }), { numRuns: 200 });
  });

  it('gives the same after a run too long to follow (a file opened over a scene of as many objects)', () => {
    const ids = new ObjectIds();
    const before = Array.from({ length: 6000 }, (_, i) => obj(`cube-${i + 1}`));
    ids.follow([], before, undefined);
    expect(ids.nextFor('cube')).toEqual(nextObjectId('cube', before.map((o) => o.id)));
    // Every record replaced (new records, the same count): a run of 6,000 out and 6,000 in.
    const after = Array.from({ length: 6000 }, (_, i) => obj(i === 5999 ? 'sphere-9' : `cube-${i + 1}`));
    ids.follow(before, after, listSplice(before, after));
    for (const t of ['cube', 'sphere', 'camera'] as const) expect(ids.nextFor(t)).toEqual(nextObjectId(t, after.map((o) => o.id)));
  });
});
