// The autosave against fake-indexeddb: a complete IndexedDB in memory (Node has none).
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../../test-support/records.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import fc from 'fast-check';
import { Autosave, diffObjects, type AutosaveStatus } from './autosave.ts';
import { checkRestored, HEADER_KEY, META, OBJECTS, openAutosaveDb, readAutosave, storedFrom, type Header } from './autosave-db.ts';

const info = { fileName: 'scene.inbetween.json', dirty: true };
const open: Autosave[] = [];

async function autosave(factory: IDBFactory): Promise<Autosave> {
  const a = await Autosave.open({ indexedDB: factory, delayMs: 5, watchPage: false });
  if (!a) throw new Error('no autosave');
  open.push(a);
  return a;
}

afterEach(() => {
  for (const a of open.splice(0)) a.close();
});

const object = (id: string, x = 0): SceneObject => createObject('cube', id, id, [defaultKeyframe([x, 0, 0])]);
const scene = (objects: SceneObject[], extra?: SceneDocument['extra']): SceneDocument => ({ ...createScene(objects), fps: 30, ...(extra ? { extra } : {}) });

/** Waits until `a` has committed `n` saves in all. */
async function committed(a: Autosave, n: number): Promise<void> {
  const t0 = Date.now();
  while (a.stats.committed < n) {
    if (Date.now() - t0 > 10_000) throw new Error(`only ${a.stats.committed} of ${n} saves committed`);
    await new Promise((r) => setTimeout(r, 1));
  }
}

async function save(a: Autosave, doc: SceneDocument, i = info): Promise<void> {
  const n = a.stats.committed;
  a.schedule(doc, i);
  a.flush();
  await committed(a, n + 1);
}

/** The raw records in the store, by key. */
async function raw(factory: IDBFactory): Promise<{ objects: Map<string, unknown>; header: Record<string, unknown> | undefined }> {
  const db = await openAutosaveDb(factory);
  const tx = db.transaction([OBJECTS, META], 'readonly');
  const get = <T>(r: IDBRequest<T>) => new Promise<T>((resolve, reject) => { r.onsuccess = () => resolve(r.result); r.onerror = () => reject(r.error ?? new Error('the request failed')); });
  const [keys, values, header] = await Promise.all([
    get(tx.objectStore(OBJECTS).getAllKeys() as IDBRequest<string[]>), get(tx.objectStore(OBJECTS).getAll() as IDBRequest<unknown[]>), get(tx.objectStore(META).get(HEADER_KEY) as IDBRequest<unknown>),
  ]);
  db.close();
  return { objects: new Map(keys.map((k, i) => [k, values[i]])), header: header as Record<string, unknown> | undefined };
}

async function put(factory: IDBFactory, store: string, key: string, value: unknown): Promise<void> {
  const db = await openAutosaveDb(factory);
  const tx = db.transaction([store], 'readwrite');
  tx.objectStore(store).put(value, key);
  await new Promise<void>((resolve, reject) => { tx.oncomplete = () => resolve(); tx.onerror = () => reject(tx.error ?? new Error('the transaction failed')); });
  db.close();
}

describe('Autosave', () => {
  it('writes everything once, then only the objects that changed', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene([object('a'), object('b'), object('c')]);
    await save(a, doc);
    expect(a.stats.lastWritten).toBe(3);
    const moved = object('b', 5);
    await save(a, { ...doc, objects: [doc.objects[0]!, moved, doc.objects[2]!] });
    expect(a.stats.lastWritten).toBe(1);
    expect(a.stats.lastDeleted).toBe(0);
    expect((await raw(f)).objects.get('b')).toEqual(moved);
  });

  it('deletes the records of removed objects', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene([object('a'), object('b'), object('c')]);
    await save(a, doc);
    await save(a, { ...doc, objects: [doc.objects[0]!, doc.objects[2]!] });
    expect(a.stats.lastWritten).toBe(0);
    expect(a.stats.lastDeleted).toBe(1);
    const r = await raw(f);
    expect([...r.objects.keys()].sort()).toEqual(['a', 'c']);
    expect(r.header?.['order']).toEqual(['a', 'c']);
  });

  it('rewrites the header when order or metadata change, and only then', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const [x, y] = [object('x'), object('y')];
    const doc = scene([x, y]);
    await save(a, doc);
    // Mark the stored header: a save that does not rewrite it leaves the mark.
    await put(f, META, HEADER_KEY, { ...(await raw(f)).header, mark: 1 });
    await save(a, { ...doc, objects: [object('x', 1), y] });
    expect((await raw(f)).header?.['mark']).toBe(1);
    for (const [what, next, nextInfo] of [
      ['order', { ...doc, objects: [y, x] }, info],
      ['fps', { ...doc, objects: [y, x], fps: 60 }, info],
      ['extra', { ...doc, objects: [y, x], fps: 60, extra: { note: 'n' } }, info],
      ['file name', { ...doc, objects: [y, x], fps: 60 }, { fileName: 'other.inbetween.json', dirty: true }],
      ['unsaved flag', { ...doc, objects: [y, x], fps: 60 }, { fileName: 'other.inbetween.json', dirty: false }],
    ] as const) {
      await put(f, META, HEADER_KEY, { ...(await raw(f)).header, mark: 1 });
      await save(a, next, nextInfo);
      const h = (await raw(f)).header;
      expect(h?.['mark'], what).toBeUndefined();
      expect(h?.['order'], what).toEqual(next.objects.map((o) => o.id));
      expect(h?.['fps'], what).toBe(next.fps);
      expect(h?.['fileName'], what).toBe(nextInfo.fileName);
      expect(h?.['dirty'], what).toBe(nextInfo.dirty);
    }
  });

  it('a restore gives back exactly the saved document and session, and the next save writes nothing', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene([
      { ...object('a'), extra: { colour: '#f80', tags: ['x', { deep: [1, 2] }] } },
      { ...object('b', 3), keyframes: [{ ...object('b').keyframes[0]!, extra: { label: 'start' } }, { position: [1, 2, 3], rotation: [10, 20, 30], speed: 0.5, tangent: 2, hold: 1.5 }] },
    ], { author: 'me' });
    await save(a, doc, { fileName: 'mine.inbetween.json', dirty: false });
    const b = await autosave(f);
    const r = await b.restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(doc);
    expect(r.fileName).toBe('mine.inbetween.json');
    expect(r.dirty).toBe(false);
    await save(b, r.doc, { fileName: 'mine.inbetween.json', dirty: false });
    expect(b.stats.lastWritten).toBe(0);
    expect(b.stats.lastDeleted).toBe(0);
  });

  it('says none when nothing was saved, and how many objects are stored', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    await expect(a.restore()).resolves.toBe('none');
    expect(await a.storedObjects()).toBe(0);
    await save(a, scene([object('a'), object('b')]));
    expect(await a.storedObjects()).toBe(2);
  });

  it('refuses damaged records: missing, wrongly shaped, out of range, cyclic, a broken header', async () => {
    const damage: [string, (f: IDBFactory) => Promise<void>][] = [
      ['a missing object', (f) => put(f, META, HEADER_KEY, { format: 'inbetween.scene', version: 1, fps: 30, order: ['a', 'gone'], fileName: 'x', dirty: true })],
      ['keyframes that are not a list', (f) => put(f, OBJECTS, 'a', { ...object('a'), keyframes: 5 })],
      ['a speed out of range', (f) => put(f, OBJECTS, 'a', { ...object('a'), keyframes: [{ ...object('a').keyframes[0]!, speed: -1 }] })],
      ['a NaN position', (f) => put(f, OBJECTS, 'a', { ...object('a'), keyframes: [{ ...object('a').keyframes[0]!, position: [Number.NaN, 0, 0] }] })],
      ['a cyclic extra', (f) => { const c: Record<string, unknown> = {}; c['self'] = c; return put(f, OBJECTS, 'a', { ...object('a'), extra: { c } }); }],
      ['a header without order', (f) => put(f, META, HEADER_KEY, { format: 'inbetween.scene', version: 1, fps: 30 })],
      ['a header that is text', (f) => put(f, META, HEADER_KEY, 'header')],
      ['a newer version', (f) => put(f, META, HEADER_KEY, { format: 'inbetween.scene', version: 99, fps: 30, order: ['a'], fileName: 'x', dirty: true })],
    ];
    for (const [what, spoil] of damage) {
      const f = new IDBFactory();
      const a = await autosave(f);
      await save(a, scene([object('a')]));
      await spoil(f);
      const b = await autosave(f);
      expect(await b.restore(), what).toBe('unreadable');
    }
  });

  it('records the header does not name are kept out of the restore and cleared by the next save', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    await save(a, scene([object('a')]));
    await put(f, OBJECTS, 'stray', object('stray'));
    const b = await autosave(f);
    const r = await b.restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects.map((o) => o.id)).toEqual(['a']);
    expect(r.leftovers).toBe(true);
    await save(b, r.doc);
    expect([...(await raw(f)).objects.keys()]).toEqual(['a']);
  });

  it('a big save is cut into slices in one transaction and lands whole', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene(Array.from({ length: 4000 }, (_, i) => object(`o${i}`, i)));
    await save(a, doc);
    expect(a.stats.lastWritten).toBe(4000);
    expect(a.stats.lastSlices).toBeGreaterThan(1);
    const { stored } = await readAutosave(await openAutosaveDb(f));
    if (typeof stored === 'string') throw new Error(stored);
    const r = checkRestored(stored);
    if (r === 'unreadable') throw new Error(r);
    expect(r.doc).toEqual(doc);
  });

  it('a change while a sliced save runs is written after it; leaving the page writes the latest at once', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene(Array.from({ length: 3000 }, (_, i) => object(`o${i}`, i)));
    a.schedule(doc, info);
    a.flush();
    const edited = { ...doc, objects: [object('o0', -1), ...doc.objects.slice(1)] };
    a.schedule(edited, info);
    a.flush(); // still running: waits
    expect(a.stats.saves).toBe(1);
    await committed(a, 2);
    expect(a.stats.lastWritten).toBe(1);
    expect((await raw(f)).objects.get('o0')).toEqual(edited.objects[0]);

    // Leaving the page during a sliced save: it is dropped and the latest state written in one go.
    const b = await autosave(new IDBFactory());
    const big = scene(Array.from({ length: 3000 }, (_, i) => object(`p${i}`, i)));
    b.schedule(big, info);
    b.flush();
    const later = { ...big, objects: big.objects.slice(1) };
    b.schedule(later, info);
    b.flush(true);
    await committed(b, 1);
    await new Promise((r) => setTimeout(r, 20));
    const r = await b.restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(later);
  });

  it('leaving the page writes once: pagehide, visibilitychange and beforeunload after it do not write it again', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene(Array.from({ length: 3000 }, (_, i) => object(`o${i}`, i)));
    a.schedule(doc, info);
    a.flush(true);
    a.flush(true);
    a.flush(true);
    expect(a.stats.saves).toBe(1);
    await committed(a, 1);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(doc);
  });

  it('after another tab saved newer work, this tab writes nothing until the user keeps its work as a new copy', async () => {
    const f = new IDBFactory();
    const one = await autosave(f);
    const doc = scene([object('a'), object('b')]);
    await save(one, doc);
    const two = await autosave(f);
    const theirs = await two.restore();
    if (typeof theirs === 'string') throw new Error(theirs);
    const statuses: string[] = [];
    one.onStatus = (s) => statuses.push(s.kind);
    await save(two, scene([object('z')]));
    await new Promise((r) => setTimeout(r, 20)); // the broadcast arrives
    expect(statuses).toEqual(['conflict']);
    expect(one.inConflict).toBe(true);
    const mine = { ...doc, objects: [object('a', 2), doc.objects[1]!] };
    one.schedule(mine, info);
    one.flush(true); // even leaving the page does not write over the other tab's work
    await new Promise((r) => setTimeout(r, 30));
    expect(one.stats.committed).toBe(1);
    expect((await raw(f)).header?.['order']).toEqual(['z']);
    // Keep mine: the other tab's work is put aside as a copy, this tab's written whole.
    const n = one.stats.committed;
    one.keepMine(mine, info);
    await committed(one, n + 1);
    expect(one.stats.lastWritten).toBe(2);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(mine);
    const copies = await one.copies();
    const kept = copies.filter((c) => c.id.startsWith('copy-'));
    expect(kept).toHaveLength(1);
    const copy = Autosave.checkCopy(kept[0]!);
    if (copy === 'unreadable') throw new Error(copy);
    expect(copy.doc.objects.map((o) => o.id)).toEqual(['z']);
  });

  it('the generation is checked inside the write: two tabs writing at once, the second is stopped', async () => {
    const f = new IDBFactory();
    const one = await autosave(f);
    const two = await autosave(f);
    const mine = scene([object('a')]), theirs = scene([object('b'), object('c')]);
    one.schedule(mine, info);
    two.schedule(theirs, info);
    one.flush();
    two.flush(); // same tick: no broadcast can have arrived
    await committed(one, 1);
    await new Promise((r) => setTimeout(r, 30));
    expect(two.stats.committed).toBe(0);
    expect(two.inConflict).toBe(true);
    expect((await raw(f)).header?.['order']).toEqual(['a']);
    expect((await raw(f)).header?.['fileName']).toBe(info.fileName);
    // Reload their work: this tab reads the store and saves on top of it from then on.
    two.dropMine();
    const r = await two.restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(mine);
    await save(two, { ...mine, objects: [object('a', 9)] });
    expect((await raw(f)).objects.get('a')).toEqual(object('a', 9));
  });

  it('leaving the page while another tab\'s newer work is stored keeps this tab\'s work in its own copy', async () => {
    const f = new IDBFactory();
    const one = await autosave(f);
    const two = await autosave(f);
    await save(two, scene([object('theirs')]));
    const mine = scene([object('mine', 4)]);
    one.schedule(mine, info);
    one.flush();
    await new Promise((r) => setTimeout(r, 30));
    expect(one.inConflict).toBe(true);
    one.flush(true);
    await new Promise((r) => setTimeout(r, 30));
    const copies = await two.copies();
    expect(copies.map((c) => c.id)).toEqual([one.tab]);
    const c = Autosave.checkCopy(copies[0]!);
    if (c === 'unreadable') throw new Error(c);
    expect(c.doc).toEqual(mine);
    // Opening that copy later swaps it with the autosave: neither is lost.
    const n = two.stats.committed;
    two.keepMine(c.doc, c, copies[0]!.id);
    await committed(two, n + 1);
    const left = await two.copies();
    expect(left).toHaveLength(1);
    expect(Autosave.checkCopy(left[0]!)).toMatchObject({ doc: { objects: [{ id: 'theirs' }] } });
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(mine);
  });

  it('a store cleared under the tab (site data deleted) is no other tab\'s work: the next save writes whole', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc = scene([object('a'), object('b')]);
    await save(a, doc);
    const db = await openAutosaveDb(f);
    const tx = db.transaction([OBJECTS, META], 'readwrite');
    tx.objectStore(OBJECTS).clear();
    tx.objectStore(META).clear();
    await new Promise<void>((resolve) => { tx.oncomplete = () => resolve(); });
    db.close();
    await save(a, { ...doc, objects: [doc.objects[0]!, object('b', 1)] });
    expect(a.inConflict).toBe(false);
    expect(a.stats.lastWritten).toBe(2);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects.map((o) => o.id)).toEqual(['a', 'b']);
  });

  it('an autosave of the version-1 layout (no generation, no copies) is restored and saved on without loss', async () => {
    const f = new IDBFactory();
    const doc = scene([object('a', 1), object('b', 2)]);
    await new Promise<void>((resolve, reject) => {
      const req = f.open('inbetween-autosave', 1);
      req.onupgradeneeded = () => { req.result.createObjectStore(OBJECTS); req.result.createObjectStore(META); };
      req.onsuccess = () => {
        const db = req.result;
        const tx = db.transaction([OBJECTS, META], 'readwrite');
        for (const o of doc.objects) tx.objectStore(OBJECTS).put(o, o.id);
        tx.objectStore(META).put({ format: doc.format, version: doc.version, fps: doc.fps, order: ['a', 'b'], fileName: 'old.inbetween.json', dirty: true }, HEADER_KEY);
        tx.oncomplete = () => { db.close(); resolve(); };
        tx.onabort = () => reject(tx.error ?? new Error('the transaction was aborted'));
      };
      req.onerror = () => reject(req.error ?? new Error('the database did not open'));
    });
    const a = await autosave(f);
    const r = await a.restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(doc);
    expect(r.fileName).toBe('old.inbetween.json');
    await save(a, { ...r.doc, objects: [r.doc.objects[0]!, object('b', 7)] });
    expect(a.stats.lastWritten).toBe(1);
    expect(a.inConflict).toBe(false);
    const again = await (await autosave(f)).restore();
    if (typeof again === 'string') throw new Error(again);
    expect(again.doc.objects[1]).toEqual(object('b', 7));
  });

  it('while edits keep coming faster than the delay, a save still starts within the longest wait', async () => {
    const f = new IDBFactory();
    const a = await Autosave.open({ indexedDB: f, delayMs: 60, maxWaitMs: 150, watchPage: false });
    if (!a) throw new Error('no autosave');
    open.push(a);
    const t0 = Date.now();
    let i = 0;
    const saved: number[] = [];
    while (Date.now() - t0 < 900) {
      a.schedule(scene([object('a', i++)]), info);
      await new Promise((r) => setTimeout(r, 20)); // one edit every 20 ms, never 60 ms of quiet
      if (saved.length < a.stats.committed) saved.push(Date.now() - t0);
    }
    // Six or so saves in 900 ms; the old debounce saved nothing until the edits stopped.
    expect(a.stats.committed).toBeGreaterThanOrEqual(3);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects[0]!.keyframes[0]!.position[0]).toBeGreaterThan(0);
    // And a quiet moment still saves after the delay alone.
    await committed(a, a.stats.committed + 1);
  });

  it('a failed write says why, keeps the state, retries, and says when saving works again', async () => {
    const f = new IDBFactory();
    const a = await Autosave.open({ indexedDB: f, delayMs: 5, watchPage: false });
    if (!a) throw new Error('no autosave');
    open.push(a);
    const statuses: AutosaveStatus[] = [];
    a.onStatus = (s) => statuses.push(s);
    await save(a, scene([object('a')]));
    const db = await openAutosaveDb(f);
    const storeProto = Object.getPrototypeOf(db.transaction([OBJECTS], 'readonly').objectStore(OBJECTS)) as { put: IDBObjectStore['put'] };
    db.close();
    const realPut = storeProto.put;
    storeProto.put = function () { throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); };
    const latest = scene([object('a', 5), object('b')]);
    try {
      a.schedule(latest, info);
      await new Promise((r) => setTimeout(r, 50));
      expect(statuses).toEqual([{ kind: 'failing', reason: 'the browser\'s storage is full', retryInMs: 1000 }]);
      expect(a.stats.failed).toBe(1);
      a.schedule(scene([object('a', 6)]), info); // edits go on meanwhile: kept, not written yet
      const stillSaved = await (await autosave(f)).restore();
      expect(stillSaved).toMatchObject({ doc: { objects: [{ id: 'a' }] } });
      await new Promise((r) => setTimeout(r, 1100)); // the first retry fails too, the next waits 2 s
      expect(statuses.map((s) => s.kind)).toEqual(['failing', 'failing']);
      expect(statuses[1]).toMatchObject({ retryInMs: 2000 });
    } finally {
      storeProto.put = realPut;
    }
    const n = a.stats.committed;
    await committed(a, n + 1);
    expect(statuses.at(-1)).toEqual({ kind: 'ok' });
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects.map((o) => o.keyframes[0]!.position[0])).toEqual([6]);
  });

  it('a transaction the browser aborts counts as a failure too, and storage that does not open says why', async () => {
    const f = new IDBFactory();
    const a = await Autosave.open({ indexedDB: f, delayMs: 5, watchPage: false });
    if (!a) throw new Error('no autosave');
    open.push(a);
    const statuses: AutosaveStatus[] = [];
    a.onStatus = (s) => statuses.push(s);
    const db = await openAutosaveDb(f);
    const txProto = Object.getPrototypeOf(db.transaction([OBJECTS], 'readonly')) as { objectStore: IDBTransaction['objectStore'] };
    db.close();
    const realStore = txProto.objectStore;
    let aborts = 1;
    txProto.objectStore = function (this: IDBTransaction, name: string) {
      const s = realStore.call(this, name);
      if (this.mode === 'readwrite' && aborts-- > 0) queueMicrotask(() => this.abort());
      return s;
    };
    try {
      a.schedule(scene([object('a')]), info);
      await new Promise((r) => setTimeout(r, 50));
    } finally {
      txProto.objectStore = realStore;
    }
    expect(statuses[0]).toMatchObject({ kind: 'failing', reason: 'the browser aborted the write' });
    await committed(a, 1);
    expect(statuses.at(-1)).toEqual({ kind: 'ok' });

    const refusing = { open: () => { throw new DOMException('The operation is insecure.', 'SecurityError'); } } as unknown as IDBFactory;
    await expect(Autosave.start({ indexedDB: refusing, watchPage: false })).resolves.toEqual({
      unavailable: 'the browser does not allow this page to store data (private browsing, or site data switched off)',
    });
  });
  it('another tab\'s save heard during a sliced save still makes a dropped save write whole', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const d0 = scene([object('a'), object('b')]);
    await save(a, d0);
    a.schedule(scene(Array.from({ length: 6000 }, (_, i) => object(`o${i}`, i))), info);
    a.flush(); // sliced: still running below
    // Meanwhile another tab deletes 'a' (its transaction waits for a's) and says so.
    const db = await openAutosaveDb(f);
    const tx = db.transaction([OBJECTS], 'readwrite');
    tx.objectStore(OBJECTS).delete('a');
    const other = new Promise<void>((resolve) => { tx.oncomplete = () => resolve(); });
    const channel = new BroadcastChannel('inbetween-autosave');
    channel.postMessage('saved');
    await new Promise((r) => setTimeout(r, 20));
    expect(a.stats.committed).toBe(1); // the sliced save is still running
    const d2 = { ...d0, objects: [d0.objects[0]!, object('b', 3)] };
    a.schedule(d2, info);
    a.flush(true); // leaving the page: the sliced save is dropped
    await other;
    await committed(a, 2);
    channel.close();
    db.close();
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc).toEqual(d2);
  });
});

describe('diffObjects', () => {
  it('writes exactly what makes the stored objects the new ones (fuzz over edits, inserts, deletes, moves)', () => {
    const pool = Array.from({ length: 8 }, (_, i) => object(`o${i}`));
    const list = fc.uniqueArray(fc.integer({ min: 0, max: 7 }), { maxLength: 8 });
    const edits = fc.array(fc.boolean(), { minLength: 8, maxLength: 8 });
    fc.assert(fc.property(list, list, edits, (a, b, edited) => {
      const prev = a.map((i) => pool[i]!);
      const next = b.map((i) => (edited[i] ? object(`o${i}`, 1) : pool[i]!));
      const { ops, deleted, sameOrder } = diffObjects(prev, next);
      const store = new Map(prev.map((o) => [o.id as string, o]));
      for (const op of ops) if ('put' in op) store.set(op.put.id, op.put); else store.delete(op.del);
      expect([...store.keys()].sort()).toEqual(next.map((o) => o.id as string).sort());
      for (const o of next) expect(store.get(o.id)).toBe(o);
      expect(ops.filter((op) => 'del' in op)).toHaveLength(deleted);
      // Nothing unchanged is written again.
      for (const op of ops) if ('put' in op) expect(prev).not.toContain(op.put);
      expect(sameOrder).toBe(a.length === b.length && a.every((i, k) => i === b[k]));
    }));
  });
});

describe('Autosave follows the editor\'s splices', () => {
  /** The list as a proxy counting the places read, so a save that compares every object shows. */
  const counting = (list: SceneObject[], reads: { n: number }): SceneObject[] => new Proxy(list, {
    get: (t, k, r) => { if (typeof k === 'string' && /^\d+$/.test(k)) reads.n++; return Reflect.get(t, k, r) as unknown; },
  });

  it('writes two edits among 3,000 objects reading only the places they changed', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const base = Array.from({ length: 3000 }, (_, i) => object(`o${i}`));
    const doc0 = scene(base);
    await save(a, doc0);
    const reads = { n: 0 };
    const edited = base.slice();
    edited[1200] = object('o1200', 7);
    const doc1 = { ...doc0, objects: counting(edited, reads) };
    a.schedule(doc1, info, { previous: doc0.objects, splice: { head: 1200, tail: 1799, removed: 1, inserted: 1 } });
    // Two edits before one save: their runs join (the places between them are compared too).
    const again = edited.slice();
    again[1210] = object('o1210', 8);
    const doc2 = { ...doc0, objects: counting(again, reads) };
    a.schedule(doc2, info, { previous: doc1.objects, splice: { head: 1210, tail: 1789, removed: 1, inserted: 1 } });
    const n = a.stats.committed;
    reads.n = 0;
    a.flush();
    await committed(a, n + 1);
    expect(reads.n).toBeLessThan(50);
    expect(a.stats.lastWritten).toBe(2);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects[1200]).toEqual(edited[1200]);
    expect(r.doc.objects[1210]).toEqual(again[1210]);
  });

  it('a delete is matched by id in its run only (the header, which lists the order, is rewritten)', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc0 = scene(Array.from({ length: 300 }, (_, i) => object(`o${i}`)));
    await save(a, doc0);
    const doc1 = { ...doc0, objects: doc0.objects.filter((_, i) => i !== 100) };
    a.schedule(doc1, info, { previous: doc0.objects, splice: { head: 100, tail: 199, removed: 1, inserted: 0 } });
    const n = a.stats.committed;
    a.flush();
    await committed(a, n + 1);
    expect([a.stats.lastWritten, a.stats.lastDeleted]).toEqual([0, 1]);
    const r = await (await autosave(f)).restore();
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.objects.map((o) => o.id)).toEqual(doc1.objects.map((o) => o.id));
  });

  it('compares the lists when an edit came without its splice', async () => {
    const f = new IDBFactory();
    const a = await autosave(f);
    const doc0 = scene([object('a'), object('b'), object('c')]);
    await save(a, doc0);
    const doc1 = { ...doc0, objects: [doc0.objects[0]!, object('b', 2), doc0.objects[2]!] };
    a.schedule(doc1, info);
    // The next edit's splice starts from a list the autosave cannot relate to what it wrote.
    const doc2 = { ...doc1, objects: [object('a', 3), ...doc1.objects.slice(1)] };
    a.schedule(doc2, info, { previous: doc1.objects, splice: { head: 0, tail: 2, removed: 1, inserted: 1 } });
    const n = a.stats.committed;
    a.flush();
    await committed(a, n + 1);
    expect(a.stats.lastWritten).toBe(2);
  });
});

describe('storedFrom (the records of one read)', () => {
  const header: Header = { format: 'inbetween.scene', version: 2, fps: 25, order: ['a'], fileName: 'a.inbetween.json', dirty: false };

  it('finds the objects by their string ids, and counts a record under a key of another kind as a leftover', () => {
    const a = createObject('cube', 'a');
    const stored = storedFrom(header, ['a', 7], [a, createObject('cube', 'b')], 3);
    expect(stored).toEqual({ header, objects: [a], leftovers: true, generation: 3 });
    expect(storedFrom(header, ['a'], [a], 0)).toMatchObject({ objects: [a], leftovers: false });
  });
});
