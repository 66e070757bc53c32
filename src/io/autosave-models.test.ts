// Models in the autosave: each asset's bytes stored once under its hash, never rewritten by an
// edit, and back after a restore.
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, describe, expect, it } from 'vitest';
import { createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { ObjectId, SceneDocument, SceneObject } from '../core/model/types.ts';
import { Autosave } from './autosave.ts';
import { ASSETS, checkRestored, openAutosaveDb, readAutosave, request } from './autosave-db.ts';
import { keepAsset } from './models/import-model.ts';

const info = { fileName: 'scene.inbetween.json', dirty: true };
const open: Autosave[] = [];
afterEach(() => { for (const a of open.splice(0)) a.close(); });

async function saved(a: Autosave, doc: SceneDocument): Promise<void> {
  const n = a.stats.committed;
  a.schedule(doc, info);
  a.flush();
  const t0 = Date.now();
  while (a.stats.committed <= n) {
    if (Date.now() - t0 > 10_000) throw new Error('save did not commit');
    await new Promise((r) => setTimeout(r, 1));
  }
}

async function restored(f: IDBFactory): Promise<SceneDocument | 'none' | 'unreadable'> {
  const db = await openAutosaveDb(f);
  try {
    const { stored } = await readAutosave(db);
    if (typeof stored === 'string') return stored;
    const r = checkRestored(stored);
    return r === 'unreadable' ? r : r.doc;
  } finally {
    db.close();
  }
}

async function storedHashes(f: IDBFactory): Promise<string[]> {
  const db = await openAutosaveDb(f);
  try {
    return (await request(db.transaction([ASSETS], 'readonly').objectStore(ASSETS).getAllKeys())).map(String).sort();
  } finally {
    db.close();
  }
}

const truck = keepAsset([], Uint8Array.from({ length: 200_000 }, (_, i) => (i * 31) & 255), 'Truck.glb').asset;
const van = keepAsset([truck], Uint8Array.from({ length: 1000 }, (_, i) => (i * 7) & 255), 'Van.glb').asset;
const model = (i: number, asset = truck): SceneObject => ({
  id: `m${i}` as ObjectId, name: `Model ${i}`, type: 'model', asset: asset.id, scale: 0.5,
  interpolation: { path: 'catmull-rom', rotation: 'euler' }, keyframes: [defaultKeyframe([i, 0, 0])],
});

async function start(f: IDBFactory): Promise<Autosave> {
  const a = await Autosave.open({ indexedDB: f, delayMs: 5, watchPage: false });
  if (!a) throw new Error('no autosave');
  open.push(a);
  return a;
}

describe('autosave with models', () => {
  it('stores 500 copies of a model once, an edit writes no asset bytes, and a restore brings the models back', async () => {
    const f = new IDBFactory();
    const a = await start(f);
    const doc: SceneDocument = { ...createScene(Array.from({ length: 500 }, (_, i) => model(i))), assets: [truck] };
    await saved(a, doc);
    expect(a.stats.lastAssetsWritten).toBe(1);
    expect(await storedHashes(f)).toEqual([truck.hash]);
    const objects = doc.objects.slice();
    objects[7] = { ...objects[7]!, keyframes: [defaultKeyframe([70, 0, 0])] };
    const edited: SceneDocument = { ...doc, objects };
    await saved(a, edited);
    expect([a.stats.lastWritten, a.stats.lastAssetsWritten]).toEqual([1, 0]);
    const back = await restored(f);
    expect(back).toEqual(edited);
    expect(back !== 'none' && back !== 'unreadable' && back.assets![0]!.bytes).toEqual(truck.bytes);
  });

  it('writes a new model\'s bytes once and drops a model no object uses any more', async () => {
    const f = new IDBFactory();
    const a = await start(f);
    const one: SceneDocument = { ...createScene([model(0)]), assets: [truck] };
    await saved(a, one);
    const two: SceneDocument = { ...createScene([model(0), model(1, van)]), assets: [truck, van] };
    await saved(a, two);
    expect(a.stats.lastAssetsWritten).toBe(1);
    expect(await storedHashes(f)).toEqual([truck.hash, van.hash].sort());
    const vanOnly: SceneDocument = { ...createScene([model(1, van)]), assets: [van] };
    await saved(a, vanOnly);
    expect(await storedHashes(f)).toEqual([van.hash]);
    expect(await restored(f)).toEqual(vanOnly);
  });

  it('a session whose model bytes are gone is unreadable, not restored without them', async () => {
    const f = new IDBFactory();
    const a = await start(f);
    await saved(a, { ...createScene([model(0)]), assets: [truck] });
    const db = await openAutosaveDb(f);
    const tx = db.transaction([ASSETS], 'readwrite');
    tx.objectStore(ASSETS).clear();
    await new Promise((r) => { tx.oncomplete = r; });
    db.close();
    expect(await restored(f)).toBe('unreadable');
  });
});
