// The autosave's IndexedDB layout and how it is read back, shared by the editor (autosave.ts) and
// the loading worker (load-pipeline.ts), which restores a big autosave off the main thread.
// One record per object in `objects` (key: its id) and a header in `meta`, beside it in `meta` the
// generation record (which save of the store this is, and which tab wrote it: two tabs never write
// over each other unseen), and in `copies` whole scenes kept aside when two tabs disagreed.
// Models (version 3 of the database): each asset's bytes once in `assets`, keyed by its SHA-256,
// and its id and name in the header; an edit writes no asset bytes, only a new model does.
import { toSceneJson } from '../core/model/write.ts';
import { validateSceneJson } from '../core/model/validate.ts';
import type { Asset, SceneDocument, SceneObject } from '../core/model/types.ts';

export const DB_NAME = 'inbetween-autosave';
export const OBJECTS = 'objects';
export const META = 'meta';
export const COPIES = 'copies';
export const ASSETS = 'assets';
export const HEADER_KEY = 'header';
export const GENERATION_KEY = 'generation';
/** Version 1 had `objects` and `meta` only; version 2 adds `copies`, version 3 `assets` (nothing else moves). */
export const DB_VERSION = 3;

/** An asset's bytes as stored, under its hash. */
export interface StoredAsset {
  readonly hash: string;
  readonly bytes: Uint8Array;
}

/** An asset without its bytes, as the header lists it. */
export type AssetEntry = Omit<Asset, 'bytes'>;

/** Which save of the store holds it now: every save adds one; `tab` is the tab that wrote it. */
export interface Generation {
  readonly generation: number;
  readonly tab: string;
}

/** A whole scene kept aside (the other tab's work, when a tab chose to keep its own). */
export interface StoredCopy {
  readonly id: string;
  /** When it was put aside (ms since 1970). */
  readonly savedAt: number;
  readonly header: Header;
  readonly objects: readonly SceneObject[];
  /** The scene's models, bytes included (a copy is kept whole, apart from the assets store). */
  readonly assets?: readonly Asset[];
}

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
  /** The scene's models, in order, without their bytes (those are in `assets`, by hash). */
  readonly assets?: readonly AssetEntry[];
  readonly order: readonly string[];
}

/** What the store holds, in the header's order; `leftovers`: records the header does not name. */
export interface StoredAutosave {
  readonly header: Header;
  readonly objects: readonly SceneObject[];
  readonly leftovers: boolean;
  /** The generation the store was at when read (0: before the first save of version 2). */
  readonly generation: number;
  /** The header's assets with their bytes. */
  readonly assets?: readonly Asset[];
}

export interface Restored extends SessionInfo {
  readonly doc: SceneDocument;
  readonly leftovers: boolean;
  readonly generation: number;
}

export function openAutosaveDb(factory: IDBFactory): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = factory.open(DB_NAME, DB_VERSION);
    // From version 1 (or nothing): the missing stores are added, the records stay where they are.
    req.onupgradeneeded = () => {
      const db = req.result;
      for (const name of [OBJECTS, META, COPIES, ASSETS]) if (!db.objectStoreNames.contains(name)) db.createObjectStore(name);
    };
    req.onsuccess = () => {
      const db = req.result;
      // A later version opened in another tab: let it upgrade instead of blocking it.
      db.onversionchange = () => db.close();
      resolve(db);
    };
    req.onerror = () => reject(req.error ?? new Error('IndexedDB did not open'));
    req.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
  });
}

/** One IndexedDB request as a promise. */
export const request = <T>(r: IDBRequest<T>) => new Promise<T>((resolve, reject) => {
  r.onsuccess = () => resolve(r.result);
  r.onerror = () => reject(r.error ?? new Error('IndexedDB request failed'));
});

/** The generation in a stored record (0 where there is none, or it is damaged). */
export function generationOf(record: unknown): number {
  const g = record && typeof record === 'object' ? (record as Partial<Generation>).generation : undefined;
  return typeof g === 'number' && Number.isSafeInteger(g) && g >= 0 ? g : 0;
}

/**
 * Reads the stored session in one transaction; 'unreadable' when the header names records that
 * are missing. The generation comes with it (for 'none' and 'unreadable' too).
 */
export async function readAutosave(db: IDBDatabase): Promise<{ stored: StoredAutosave | 'none' | 'unreadable'; generation: number; copies: number }> {
  const tx = db.transaction([META, OBJECTS, COPIES, ASSETS], 'readonly');
  const [header, gen, keys, values, copies, assets] = await Promise.all([
    request(tx.objectStore(META).get(HEADER_KEY) as IDBRequest<Header | undefined>),
    request(tx.objectStore(META).get(GENERATION_KEY) as IDBRequest<unknown>),
    request(tx.objectStore(OBJECTS).getAllKeys()),
    request(tx.objectStore(OBJECTS).getAll() as IDBRequest<SceneObject[]>),
    request(tx.objectStore(COPIES).count()),
    request(tx.objectStore(ASSETS).getAll() as IDBRequest<StoredAsset[]>),
  ]);
  const generation = generationOf(gen);
  return { stored: storedFrom(header, keys, values, generation, assets), generation, copies };
}

/** The session from the raw records of one transaction. */
export function storedFrom(
  header: Header | undefined, keys: readonly IDBValidKey[], values: readonly SceneObject[], generation: number,
  assetRecords: readonly (StoredAsset | Asset)[] = [],
): StoredAutosave | 'none' | 'unreadable' {
  if (header === undefined) return 'none';
  if (typeof header !== 'object' || header === null || !Array.isArray(header.order)) return 'unreadable';
  let assets: Asset[] | undefined;
  if (header.assets !== undefined) {
    if (!Array.isArray(header.assets)) return 'unreadable';
    const byHash = new Map<unknown, Uint8Array>();
    for (const a of assetRecords) if (a && typeof a === 'object' && a.bytes instanceof Uint8Array) byHash.set(a.hash, a.bytes);
    assets = [];
    for (const entry of header.assets as (Omit<Asset, 'bytes'> | null)[]) {
      if (entry === null) return 'unreadable';
      const bytes = byHash.get(entry?.hash);
      if (bytes === undefined) return 'unreadable'; // a model whose bytes are gone: keep what the editor has
      assets.push({ ...entry, bytes });
    }
  }
  const byId = new Map<string, SceneObject>();
  // Objects are stored under their id, a string; a key of another kind still counts (a leftover).
  keys.forEach((k, i) => byId.set(typeof k === 'string' ? k : JSON.stringify(k), values[i]!));
  const objects: SceneObject[] = [];
  for (const id of header.order) {
    const o = byId.get(String(id));
    if (o === undefined) return 'unreadable'; // an incomplete save: keep what the editor has
    objects.push(o);
  }
  return { header, objects, leftovers: byId.size !== objects.length, generation, ...(assets ? { assets } : {}) };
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
      ...(stored.assets !== undefined ? { assets: stored.assets } : {}),
    };
    // The assets go through the file's checks too (base64 and back, the hash): what storage
    // returns is outside the program's control.
    const r = validateSceneJson(toSceneJson(raw));
    if (!r.ok) return 'unreadable';
    return { doc: r.scene, fileName: String(header.fileName), dirty: header.dirty === true, leftovers: stored.leftovers, generation: stored.generation };
  } catch {
    return 'unreadable'; // records of the wrong shape (a cycle, a number where a list belongs)
  }
}

/** The header that describes `doc` with this session's file name and unsaved flag. */
export function headerOf(doc: SceneDocument, info: SessionInfo): Header {
  const { format, version, fps, extra, background, exportHelpers, assets } = doc;
  return {
    format, version, fps, ...(extra ? { extra } : {}),
    ...(background !== undefined ? { background } : {}), ...(exportHelpers !== undefined ? { exportHelpers } : {}),
    ...(assets !== undefined ? { assets: assets.map(assetEntry) } : {}),
    order: doc.objects.map((o) => o.id), fileName: info.fileName, dirty: info.dirty };
}

/** An asset without its bytes (the header's entry). */
export function assetEntry(asset: Asset): AssetEntry {
  const { bytes: _bytes, ...entry } = asset;
  return entry;
}
