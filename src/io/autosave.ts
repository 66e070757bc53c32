// Autosave: the document kept in IndexedDB, one record per object (keyed by its id) and a small
// header (fps, version, extras, object order, file name, unsaved flag); the layout and the reading
// side are in autosave-db.ts. A save writes only the objects whose record changed since the last
// save: the store's documents are immutable, so a changed object is a different reference. That
// keeps one edit in a 10,000-object scene far below a frame on the main thread (no re-serialising
// the whole scene, as three.js' editor did). A save of many records (the first after opening a big
// file) is cut into slices of a few milliseconds inside one transaction, so it never freezes the
// page and still lands whole or not at all.
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import {
  checkRestored, DB_NAME, HEADER_KEY, headerOf, META, OBJECTS, openAutosaveDb, readAutosave, request,
  type Header, type Restored, type SessionInfo,
} from './autosave-db.ts';

export type { Restored, SessionInfo } from './autosave-db.ts';

/** Main-thread milliseconds one slice of a big save may take before it lets the page run. */
export const SLICE_MS = 8;

export interface AutosaveStats {
  /** Saves started. */
  saves: number;
  /** Main-thread milliseconds of the last save (diff, structured clone into IndexedDB requests), all its slices together. */
  lastCostMs: number;
  /** The longest single slice of any save so far (what the page waited for at most). */
  longestSliceMs: number;
  /** Slices the last save took. */
  lastSlices: number;
  /** Objects the last save wrote and deleted. */
  lastWritten: number;
  lastDeleted: number;
  /** Saves whose transaction completed. */
  committed: number;
}

export interface AutosaveOptions {
  /** Debounce after the last change (ms). */
  readonly delayMs?: number;
  /** The IndexedDB to use (tests pass an in-memory one); the page's own by default. */
  readonly indexedDB?: IDBFactory;
  /** Write at once when the page is hidden or left (default true where there is a page). */
  readonly watchPage?: boolean;
}

export type Op = { readonly put: SceneObject } | { readonly del: string };

interface Baseline {
  readonly saved: readonly SceneObject[];
  readonly header: Header | undefined;
  readonly unknownStore: boolean;
}

interface Running {
  readonly tx: IDBTransaction;
  readonly doc: SceneDocument;
  readonly info: SessionInfo;
  /** What the store held before this save: true again if the save is dropped (unknown once another tab wrote). */
  before: Baseline;
  /** All its requests are issued (its last slice ran, or it was written in one go): nothing is left to cut short. */
  issued: boolean;
  done: boolean;
}

/** Everything of the header but the order. */
const sameMeta = (h: Header, doc: SceneDocument, info: SessionInfo): boolean =>
  h.fps === doc.fps && h.version === doc.version && h.format === doc.format && h.extra === doc.extra
  && h.background === doc.background && h.exportHelpers === doc.exportHelpers
  && h.fileName === info.fileName && h.dirty === info.dirty;

/**
 * The writes that turn the stored objects `prev` into `next`. An edit keeps the objects where they
 * are, so the lists are first compared place by place (a pointer comparison per object: well under
 * a millisecond at 100,000); only when objects were added, removed or moved are they matched by id.
 */
export function diffObjects(prev: readonly SceneObject[], next: readonly SceneObject[]): { ops: Op[]; deleted: number; sameOrder: boolean } {
  const ops: Op[] = [];
  if (prev.length === next.length) {
    let i = 0;
    for (; i < next.length; i++) {
      const a = prev[i] as SceneObject, b = next[i] as SceneObject;
      if (a === b) continue;
      if (a.id !== b.id) break;
      ops.push({ put: b });
    }
    if (i === next.length) return { ops, deleted: 0, sameOrder: true };
    ops.length = 0;
  }
  const before = new Map<string, SceneObject>();
  for (const o of prev) before.set(o.id, o);
  const ids = new Set<string>();
  for (const o of next) {
    ids.add(o.id);
    if (before.get(o.id) !== o) ops.push({ put: o });
  }
  let deleted = 0;
  for (const o of prev) if (!ids.has(o.id)) { ops.push({ del: o.id }); deleted++; }
  return { ops, deleted, sameOrder: false };
}

export class Autosave {
  readonly stats: AutosaveStats = { saves: 0, lastCostMs: 0, longestSliceMs: 0, lastSlices: 0, lastWritten: 0, lastDeleted: 0, committed: 0 };
  /** The objects as last written (or adopted): what the store holds, in the header's order. */
  private saved: readonly SceneObject[] = [];
  private savedHeader: Header | undefined;
  /** The store may hold records this tab does not know of: clear it on the next save. */
  private unknownStore = true;
  private pending: { doc: SceneDocument; info: SessionInfo } | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  /** The save whose transaction is still open (sliced saves take a while). */
  private running: Running | undefined;
  /** Tells the other editor tabs that the stored records changed under them. */
  private readonly channel = typeof BroadcastChannel === 'undefined' ? undefined : new BroadcastChannel(DB_NAME);
  private readonly unwatch: () => void;

  private constructor(private readonly db: IDBDatabase, readonly delayMs: number, watchPage: boolean) {
    // Another tab wrote: what this tab believes is stored no longer is, so its next save writes
    // everything (never a diff against records that another tab replaced or deleted).
    if (this.channel) this.channel.onmessage = () => this.forgetBaseline();
    // Leaving the page (or hiding it: a phone may kill it there) writes at once.
    const urgent = () => this.flush(true);
    const hidden = () => { if (document.visibilityState === 'hidden') urgent(); };
    if (watchPage) {
      window.addEventListener('pagehide', urgent);
      document.addEventListener('visibilitychange', hidden);
    }
    this.unwatch = () => {
      if (!watchPage) return;
      window.removeEventListener('pagehide', urgent);
      document.removeEventListener('visibilitychange', hidden);
    };
  }

  static async open(options: AutosaveOptions = {}): Promise<Autosave | undefined> {
    const factory = options.indexedDB ?? (typeof indexedDB === 'undefined' ? undefined : indexedDB);
    if (!factory) return undefined;
    try {
      const watch = options.watchPage ?? typeof window !== 'undefined';
      return new Autosave(await openAutosaveDb(factory), options.delayMs ?? 300, watch);
    } catch {
      return undefined; // private mode or storage disabled: the editor works, without autosave
    }
  }

  /** How many objects the stored session has (0 when there is none): whether a restore is big. */
  async storedObjects(): Promise<number> {
    const header = await request(this.db.transaction([META], 'readonly').objectStore(META).get(HEADER_KEY) as IDBRequest<Partial<Header> | undefined>);
    return header && typeof header === 'object' && Array.isArray(header.order) ? header.order.length : 0;
  }

  /** The last autosaved session, checked like a file; the next save writes only what changes after it. */
  async restore(): Promise<Restored | 'none' | 'unreadable'> {
    const stored = await readAutosave(this.db);
    if (typeof stored === 'string') return stored;
    const r = checkRestored(stored);
    if (r !== 'unreadable') this.adopt(r.doc, r, r.leftovers);
    return r;
  }

  /**
   * Takes `doc` as what the store holds (a restore, here or in the loading worker), without writing:
   * its records are parsed copies whose content equals the stored ones. `leftovers`: the store also
   * holds records the header does not name, so the next save clears it.
   */
  adopt(doc: SceneDocument, info: SessionInfo, leftovers = false): void {
    this.saved = doc.objects;
    this.savedHeader = headerOf(doc, info);
    this.unknownStore = leftovers;
  }

  /** Schedules a save of this state (debounced: the last change in a burst is written). */
  schedule(doc: SceneDocument, info: SessionInfo): void {
    this.pending = { doc, info };
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /**
   * Writes what is pending now. While a sliced save is still running, the pending state follows
   * when it completes; `urgent` (the page is going away) instead drops the running save and writes
   * the latest state whole, in one go.
   */
  flush(urgent = false): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    const run = this.running;
    if (run && !run.done) {
      if (!urgent) return;
      // The running save is already on its way whole (pagehide, visibilitychange and beforeunload
      // all fire when the page goes: each would otherwise write the scene again).
      if (run.issued && !this.pending) return;
      const latest = this.pending ?? { doc: run.doc, info: run.info };
      this.pending = undefined;
      this.dropRunning();
      this.write(latest.doc, latest.info, true);
      return;
    }
    const p = this.pending;
    this.pending = undefined;
    if (p) this.write(p.doc, p.info, urgent);
  }

  /** Closes the database and stops listening (tests; the page keeps its autosave for its lifetime). */
  close(): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    this.unwatch();
    this.channel?.close();
    this.db.close();
  }

  private forgetBaseline(): void {
    this.saved = [];
    this.savedHeader = undefined;
    this.unknownStore = true;
    // A running save that gets dropped must not bring back what this tab believed before it.
    if (this.running && !this.running.done) this.running.before = { saved: [], header: undefined, unknownStore: true };
  }

  /** Aborts the running save: the store keeps what it held before it, and so does the baseline. */
  private dropRunning(): void {
    const run = this.running;
    if (!run || run.done) return;
    run.done = true;
    try {
      run.tx.abort();
      this.saved = run.before.saved;
      this.savedHeader = run.before.header;
      this.unknownStore = run.before.unknownStore;
    } catch {
      this.forgetBaseline(); // it had finished meanwhile: the state is not known for sure
    }
  }

  private write(doc: SceneDocument, info: SessionInfo, inOneGo: boolean): void {
    const t0 = performance.now();
    const before: Baseline = { saved: this.saved, header: this.savedHeader, unknownStore: this.unknownStore };
    const tx = this.db.transaction([META, OBJECTS], 'readwrite');
    const store = tx.objectStore(OBJECTS);
    // Where the store may hold what this tab does not know of, it is cleared and written whole.
    const clear = this.unknownStore;
    if (clear) { store.clear(); this.unknownStore = false; }
    const { ops, deleted, sameOrder } = diffObjects(clear ? [] : this.saved, doc.objects);
    const h = clear ? undefined : this.savedHeader;
    const header = h && sameOrder && sameMeta(h, doc, info) ? undefined : headerOf(doc, info);
    if (header) this.savedHeader = header;
    this.saved = doc.objects;

    const run: Running = { tx, doc, info, before, issued: false, done: false };
    this.running = run;
    this.stats.saves++;
    this.stats.lastWritten = ops.length - deleted;
    this.stats.lastDeleted = deleted;
    this.stats.lastSlices = 0;
    let cost = 0;
    let i = 0;
    // Each slice issues requests for a few milliseconds; the next slice starts from the success of
    // the slice's last request, which keeps the transaction open and lets the page run in between.
    const slice = (start: number) => {
      let last: IDBRequest | undefined;
      while (i < ops.length) {
        const op = ops[i++] as Op;
        last = 'put' in op ? store.put(op.put, op.put.id) : store.delete(op.del);
        if (!inOneGo && (i & 31) === 0 && performance.now() - start > SLICE_MS) break;
      }
      if (i < ops.length && last) {
        last.onsuccess = () => { if (!run.done) slice(performance.now()); };
      } else {
        if (header) tx.objectStore(META).put(header, HEADER_KEY);
        run.issued = true;
      }
      const ms = performance.now() - start;
      cost += ms;
      this.stats.lastSlices++;
      this.stats.lastCostMs = cost;
      if (ms > this.stats.longestSliceMs) this.stats.longestSliceMs = ms;
    };
    slice(t0);
    tx.oncomplete = () => {
      run.done = true;
      this.stats.committed++;
      this.channel?.postMessage('saved');
      if (this.pending && this.timer === undefined) this.flush();
    };
    tx.onabort = () => {
      if (!run.done) this.forgetBaseline(); // failed, not dropped by us: the next save writes everything
      run.done = true;
      if (this.pending && this.timer === undefined) this.flush();
    };
  }
}
