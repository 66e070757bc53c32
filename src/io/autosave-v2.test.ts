// Version 2 in the autosave: the scene settings (background, exportHelpers) and per-key scale and
// colour come back from a restore, and a change of a setting alone is written.
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../../test-support/records.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { Autosave } from './autosave.ts';
import { checkRestored, openAutosaveDb, readAutosave } from './autosave-db.ts';

const info = { fileName: 'scene.inbetween.json', dirty: true };
const open: Autosave[] = [];
afterEach(() => { for (const a of open.splice(0)) a.close(); });

async function saveAndRestore(a: Autosave, f: IDBFactory, doc: SceneDocument): Promise<SceneDocument> {
  const n = a.stats.committed;
  a.schedule(doc, info);
  a.flush();
  const t0 = Date.now();
  while (a.stats.committed <= n) {
    if (Date.now() - t0 > 10_000) throw new Error('save did not commit');
    await new Promise((r) => setTimeout(r, 1));
  }
  // readAutosave gives the stored records, or (in the autosave work merged beside this one) an
  // object that holds them as `stored`: this test reads either.
  const read: unknown = await readAutosave(await openAutosaveDb(f));
  const stored = (typeof read === 'object' && read !== null && 'stored' in read ? read.stored : read) as Parameters<typeof checkRestored>[0] | string;
  if (typeof stored === 'string') throw new Error(stored);
  const r = checkRestored(stored);
  if (r === 'unreadable') throw new Error(r);
  return r.doc;
}

describe('autosave, version 2', () => {
  it('restores background, exportHelpers and the keys\' scale and colour; a settings change alone is saved', async () => {
    const f = new IDBFactory();
    const a = await Autosave.open({ indexedDB: f, delayMs: 5, watchPage: false });
    if (!a) throw new Error('no autosave');
    open.push(a);
    const object = createObject('cone', 'c', 'c', [{ ...defaultKeyframe([0, 0, 0]), scale: 2, color: '#123456' }, defaultKeyframe([3, 0, 0])]);
    const doc: SceneDocument = { ...createScene([object]), background: '#ffffff', exportHelpers: true };
    expect(await saveAndRestore(a, f, doc)).toEqual(doc);
    const plainer: SceneDocument = { ...doc, background: '#000000' };
    expect((await saveAndRestore(a, f, plainer)).background).toBe('#000000');
  });
});
