// Autosave: the document kept in IndexedDB, one record per object (keyed by its id) and a small
// header (fps, version, extras, object order, file name, unsaved flag). A save writes only the
// objects whose record changed since the last save: the store's documents are immutable, so a
// changed object is a different reference. That keeps one edit in a 10,000-object scene far below
// a frame on the main thread (no re-serialising the whole scene, as three.js' editor did).
import { parseScene } from '../core/model/validate.ts';
import { serializeScene } from '../core/model/write.ts';
import type { ObjectId, SceneDocument, SceneObject } from '../core/model/types.ts';

const DB_NAME = 'inbetween-autosave';
const OBJECTS = 'objects';
const META = 'meta';
const HEADER_KEY = 'header';

export interface SessionInfo {
  readonly fileName: string;
  readonly dirty: boolean;
}

interface Header extends SessionInfo {
  readonly format: SceneDocument['format'];
  readonly version: number;
  readonly fps: number;
  readonly extra?: SceneDocument['extra'];
  readonly order: readonly string[];
}

export interface Restored extends SessionInfo {
  readonly doc: SceneDocument;
}

export interface AutosaveStats {
  /** Saves written. */
  saves: number;
  /** Main-thread milliseconds of the last save (diff, structured clone into IndexedDB requests). */
  lastCostMs: number;
  /** Objects the last save wrote and deleted. */
  lastWritten: number;
  lastDeleted: number;
  /** Saves whose transaction completed. */
  committed: number;
}

function openDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = indexedDB.open(DB_NAME, 1);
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

const sameOrder = (a: readonly string[], b: readonly SceneObject[]): boolean => {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== (b[i] as SceneObject).id) return false;
  return true;
};

export class Autosave {
  readonly stats: AutosaveStats = { saves: 0, lastCostMs: 0, lastWritten: 0, lastDeleted: 0, committed: 0 };
  private saved = new Map<string, SceneObject>();
  private savedHeader: Header | undefined;
  /** The store may hold records this tab does not know of: clear it on the next save. */
  private unknownStore = true;
  private pending: { doc: SceneDocument; info: SessionInfo } | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  /** Tells the other editor tabs that the stored records changed under them. */
  private readonly channel = typeof BroadcastChannel === 'undefined' ? undefined : new BroadcastChannel(DB_NAME);

  private constructor(private readonly db: IDBDatabase, readonly delayMs: number) {
    // Another tab wrote: what this tab believes is stored no longer is, so its next save writes
    // everything (never a diff against records that another tab replaced or deleted).
    if (this.channel) this.channel.onmessage = () => this.forgetBaseline();
    // Leaving the page (or hiding it: a phone may kill it there) writes at once.
    const flush = () => this.flush();
    window.addEventListener('pagehide', flush);
    document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
  }

  static async open(delayMs = 300): Promise<Autosave | undefined> {
    if (typeof indexedDB === 'undefined') return undefined;
    try {
      return new Autosave(await openDb(), delayMs);
    } catch {
      return undefined; // private mode or storage disabled: the editor works, without autosave
    }
  }

  /** The last autosaved session, checked like a file. */
  async restore(): Promise<Restored | 'none' | 'unreadable'> {
    const tx = this.db.transaction([META, OBJECTS], 'readonly');
    const req = <T>(r: IDBRequest<T>) => new Promise<T>((resolve, reject) => { r.onsuccess = () => resolve(r.result); r.onerror = () => reject(r.error); });
    const [header, keys, values] = await Promise.all([
      req(tx.objectStore(META).get(HEADER_KEY) as IDBRequest<Header | undefined>),
      req(tx.objectStore(OBJECTS).getAllKeys()),
      req(tx.objectStore(OBJECTS).getAll() as IDBRequest<SceneObject[]>),
    ]);
    if (!header) return 'none';
    if (!Array.isArray(header.order)) return 'unreadable';
    const byId = new Map<string, SceneObject>();
    keys.forEach((k, i) => byId.set(String(k), values[i] as SceneObject));
    const objects: SceneObject[] = [];
    for (const id of header.order) {
      const o = byId.get(id);
      if (!o) return 'unreadable'; // an incomplete save: keep what the editor has
      objects.push(o);
    }
    const raw: SceneDocument = { format: header.format, version: header.version, fps: header.fps, objects, ...(header.extra ? { extra: header.extra } : {}) };
    // Checked like any file: storage is outside the program's control.
    const r = parseScene(serializeScene(raw));
    if (!r.ok) return 'unreadable';
    // Keep the stored records as the baseline, so the first save after a restore writes nothing.
    this.saved = new Map(objects.map((o) => [o.id, o]));
    this.savedHeader = header;
    this.unknownStore = byId.size !== objects.length; // leftovers get cleared by the next save
    return { doc: r.scene, fileName: String(header.fileName), dirty: header.dirty === true };
  }

  private forgetBaseline(): void {
    this.saved = new Map();
    this.savedHeader = undefined;
    this.unknownStore = true;
  }

  /**
   * The records the editor works on after restore() are parsed copies; this re-baselines on
   * them without writing (their content equals what is stored).
   */
  adopt(doc: SceneDocument): void {
    this.saved = new Map(doc.objects.map((o) => [o.id, o]));
  }

  /** Schedules a save of this state (debounced: the last change in a burst is written). */
  schedule(doc: SceneDocument, info: SessionInfo): void {
    this.pending = { doc, info };
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Writes what is pending now. */
  flush(): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    const p = this.pending;
    this.pending = undefined;
    if (p) this.write(p.doc, p.info);
  }

  private write(doc: SceneDocument, info: SessionInfo): void {
    const t0 = performance.now();
    const tx = this.db.transaction([META, OBJECTS], 'readwrite');
    const store = tx.objectStore(OBJECTS);
    // Where the store may hold what this tab does not know of, it is cleared and written whole.
    const whole = this.unknownStore;
    if (whole) { store.clear(); this.unknownStore = false; }
    const prev = whole ? new Map<string, SceneObject>() : this.saved;
    const next = new Map<string, SceneObject>();
    let written = 0, deleted = 0;
    for (const o of doc.objects) {
      next.set(o.id, o);
      if (prev.get(o.id) !== o) { store.put(o, o.id); written++; }
    }
    for (const id of prev.keys()) if (!next.has(id as ObjectId)) { store.delete(id); deleted++; }
    const h = whole ? undefined : this.savedHeader;
    const { objects: _o, format, version, fps, extra } = doc;
    if (!h || h.fps !== fps || h.version !== version || h.format !== format || h.extra !== extra
      || h.fileName !== info.fileName || h.dirty !== info.dirty || !sameOrder(h.order, doc.objects)) {
      const header: Header = { format, version, fps, ...(extra ? { extra } : {}), order: doc.objects.map((o) => o.id), fileName: info.fileName, dirty: info.dirty };
      tx.objectStore(META).put(header, HEADER_KEY);
      this.savedHeader = header;
    }
    this.saved = next;
    tx.oncomplete = () => { this.stats.committed++; this.channel?.postMessage('saved'); };
    tx.onerror = () => this.forgetBaseline(); // the next save writes everything
    this.stats.saves++;
    this.stats.lastWritten = written;
    this.stats.lastDeleted = deleted;
    this.stats.lastCostMs = performance.now() - t0;
  }
}
