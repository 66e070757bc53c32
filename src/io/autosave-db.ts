// The autosave's IndexedDB layout and how it is read back, shared by the editor (autosave.ts) and
// the loading worker (load-pipeline.ts), which restores a big autosave off the main thread.
// One record per object in `objects` (key: its id) and a header in `meta`.
import { toSceneJson } from '../core/model/write.ts';
import { validateSceneJson } from '../core/model/validate.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';

export const DB_NAME = 'inbetween-autosave';
export const OBJECTS = 'objects';
export const META = 'meta';
export const HEADER_KEY = 'header';

export interface SessionInfo {
  readonly fileName: string;
  readonly dirty: boolean;
}

export interface Header extends SessionInfo {
  readonly format: SceneDocument['format'];
  readonly version: number;
  readonly fps: number;
  readonly extra?: SceneDocument['extra'];
  /** Version 2's scene settings, kept only when set. */
  readonly background?: string;
  readonly exportHelpers?: boolean;
  readonly order: readonly string[];
}

/** What the store holds, in the header's order; `leftovers`: records the header does not name. */
export interface StoredAutosave {
  readonly header: Header;
  readonly objects: readonly SceneObject[];
  readonly leftovers: boolean;
}

export interface Restored extends SessionInfo {
  readonly doc: SceneDocument;
  readonly leftovers: boolean;
}

export function openAutosaveDb(factory: IDBFactory): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = factory.open(DB_NAME, 1);
    req.onupgradeneeded = () => {
      const db = req.result;
      if (!db.objectStoreNames.contains(OBJECTS)) db.createObjectStore(OBJECTS);
      if (!db.objectStoreNames.contains(META)) db.createObjectStore(META);
    };
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error('IndexedDB did not open'));
    req.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
  });
}

/** One IndexedDB request as a promise. */
export const request = <T>(r: IDBRequest<T>) => new Promise<T>((resolve, reject) => {
  r.onsuccess = () => resolve(r.result);
  r.onerror = () => reject(r.error ?? new Error('IndexedDB request failed'));
});

/** Reads the stored session in one transaction; 'unreadable' when the header names records that are missing. */
export async function readAutosave(db: IDBDatabase): Promise<StoredAutosave | 'none' | 'unreadable'> {
  const tx = db.transaction([META, OBJECTS], 'readonly');
  const [header, keys, values] = await Promise.all([
    request(tx.objectStore(META).get(HEADER_KEY) as IDBRequest<Header | undefined>),
    request(tx.objectStore(OBJECTS).getAllKeys()),
    request(tx.objectStore(OBJECTS).getAll() as IDBRequest<SceneObject[]>),
  ]);
  if (header === undefined) return 'none';
  if (typeof header !== 'object' || header === null || !Array.isArray(header.order)) return 'unreadable';
  const byId = new Map<string, SceneObject>();
  keys.forEach((k, i) => byId.set(String(k), values[i] as SceneObject));
  const objects: SceneObject[] = [];
  for (const id of header.order) {
    const o = byId.get(String(id));
    if (o === undefined) return 'unreadable'; // an incomplete save: keep what the editor has
    objects.push(o);
  }
  return { header, objects, leftovers: byId.size !== objects.length };
}

/**
 * Checks what was stored like a file (storage is outside the program's control): the records go
 * through the same validator as a file's JSON. Never throws.
 */
export function checkRestored(stored: StoredAutosave): Restored | 'unreadable' {
  const { header, objects } = stored;
  try {
    const raw: SceneDocument = {
      format: header.format, version: header.version, fps: header.fps, objects,
      ...(header.extra ? { extra: header.extra } : {}),
      ...(header.background !== undefined ? { background: header.background } : {}),
      ...(header.exportHelpers !== undefined ? { exportHelpers: header.exportHelpers } : {}),
    };
    const r = validateSceneJson(toSceneJson(raw));
    if (!r.ok) return 'unreadable';
    return { doc: r.scene, fileName: String(header.fileName), dirty: header.dirty === true, leftovers: stored.leftovers };
  } catch {
    return 'unreadable'; // records of the wrong shape (a cycle, a number where a list belongs)
  }
}

/** The header that describes `doc` with this session's file name and unsaved flag. */
export function headerOf(doc: SceneDocument, info: SessionInfo): Header {
  const { format, version, fps, extra, background, exportHelpers } = doc;
  return {
    format, version, fps, ...(extra ? { extra } : {}),
    ...(background !== undefined ? { background } : {}), ...(exportHelpers !== undefined ? { exportHelpers } : {}),
    order: doc.objects.map((o) => o.id), fileName: info.fileName, dirty: info.dirty };
}
