// Autosave: the document kept in IndexedDB, one record per object (keyed by its id) and a small
// header (fps, version, extras, object order, file name, unsaved flag); the layout and the reading
// side are in autosave-db.ts. A save writes only the objects whose record changed since the last
// save: the store's documents are immutable, so a changed object is a different reference. That
// keeps one edit in a 10,000-object scene far below a frame on the main thread (no re-serialising
// the whole scene, as three.js' editor did). A save of many records (the first after opening a big
// file) is cut into slices of a few milliseconds inside one transaction, so it never freezes the
// page and still lands whole or not at all. Models' bytes are stored once per hash (`assets`), when
// a model first appears: an edit to the objects never writes them again.
import { listSplice, spliceThen, type ListSplice } from '../core/model/list-splice.ts';
import type { Asset, SceneDocument, SceneObject } from '../core/model/types.ts';
import {
  ASSETS, checkRestored, COPIES, DB_NAME, GENERATION_KEY, generationOf, HEADER_KEY, headerOf, META, OBJECTS, openAutosaveDb,
  readAutosave, request, storedFrom, type Generation, type Header, type Restored, type SessionInfo, type StoredAsset, type StoredCopy,
} from './autosave-db.ts';

export type { Restored, SessionInfo, StoredCopy } from './autosave-db.ts';

/**
 * A save starts at the latest this long after the first change it holds, however fast the edits
 * come (lodash's debounce `maxWait`): with edits every 200 ms, what a kill can take is this, plus
 * one edit interval, plus the write itself — well under a second.
 */
export const MAX_WAIT_MS = 400;
/** After a failed write the next try waits this long, doubled each time up to RETRY_MAX_MS. */
export const RETRY_FIRST_MS = 1000;
export const RETRY_MAX_MS = 30_000;

/** What the session shows: saving works, saving fails (why, in words), or another tab saved newer work. */
export type AutosaveStatus =
  | { readonly kind: 'ok' }
  | { readonly kind: 'failing'; readonly reason: string; readonly retryInMs: number }
  | { readonly kind: 'conflict' };

/** Why storage refused, in the words of the warning ("Changes are not being saved automatically: …"). */
export function failureReason(e: unknown): string {
  const name = e && typeof e === 'object' && 'name' in e ? String(e.name) : '';
  const message = e instanceof Error || (e && typeof e === 'object' && 'message' in e) ? String(e.message) : '';
  switch (name) {
    case 'QuotaExceededError': return 'the browser\'s storage is full';
    case 'SecurityError': return 'the browser does not allow this page to store data (private browsing, or site data switched off)';
    case 'InvalidStateError': return 'the browser closed the page\'s storage';
    case 'UnknownError': return 'the browser could not write to its storage (the disk may be full or failing)';
    case 'DataCloneError': return 'the scene could not be stored';
    case 'VersionError': return 'a newer version of Inbetween uses the storage in another tab';
    case 'AbortError': case '': return message && name === '' ? `the browser refused the write (${message})` : 'the browser aborted the write';
    default: return `the browser refused the write (${name}${message ? `: ${message}` : ''})`;
  }
}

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
  /** Models whose bytes the last save wrote (only ones not stored yet, by hash). */
  lastAssetsWritten: number;
  /** Saves whose transaction completed. */
  committed: number;
  /** Saves that storage refused (each retry counts). */
  failed: number;
}

export interface AutosaveOptions {
  /** Debounce after the last change (ms). */
  readonly delayMs?: number;
  /** The longest a change waits for its save while changes keep coming (ms). */
  readonly maxWaitMs?: number;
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
  readonly assets: readonly Asset[] | undefined;
  readonly hashes: ReadonlySet<string>;
}

/** 'take-over': the stored session (another tab's) is first put aside as a copy, then this one written whole. */
type WriteMode = { readonly kind: 'normal' } | { readonly kind: 'take-over'; readonly dropCopy?: string };

interface Running {
  readonly tx: IDBTransaction;
  readonly doc: SceneDocument;
  readonly info: SessionInfo;
  /** What the store held before this save: true again if the save is dropped (unknown once another tab wrote). */
  before: Baseline;
  /** All its requests are issued (its last slice ran, or it was written in one go): nothing is left to cut short. */
  issued: boolean;
  /** Written in one go (leaving the page): once its generation is read, everything is issued at once. */
  readonly inOneGo: boolean;
  /** The generation the store has once this save commits. */
  generation: number;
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
 * a millisecond at 100,000); only when objects were added, removed or moved are they matched by id,
 * and then only in the run where the lists differ (one object for an add, a delete or its undo).
 */
export function diffObjects(prev: readonly SceneObject[], next: readonly SceneObject[], known?: ListSplice): { ops: Op[]; deleted: number; sameOrder: boolean } {
  const ops: Op[] = [];
  // `known`: the run where the lists differ, followed from the editor's edits (the store's splices),
  // so not even a pointer per object is compared.
  const fits = known !== undefined && known.head + known.removed + known.tail === prev.length && known.head + known.inserted + known.tail === next.length;
  if (prev.length === next.length) {
    let i = fits ? known.head : 0;
    const end = fits ? known.head + known.inserted : next.length;
    for (; i < end; i++) {
      const a = prev[i] as SceneObject, b = next[i] as SceneObject;
      if (a === b) continue;
      if (a.id !== b.id) break;
      ops.push({ put: b });
    }
    if (i === end) return { ops, deleted: 0, sameOrder: true };
    ops.length = 0;
  }
  // Objects were added, removed or moved: only the run where the lists differ is matched by id
  // (an id in it cannot be among the records both lists share before or after it).
  const { head, removed, inserted } = fits ? known : listSplice(prev, next);
  const before = new Map<string, SceneObject>();
  for (let i = head; i < head + removed; i++) before.set((prev[i] as SceneObject).id, prev[i] as SceneObject);
  const ids = new Set<string>();
  for (let i = head; i < head + inserted; i++) {
    const o = next[i] as SceneObject;
    ids.add(o.id);
    if (before.get(o.id) !== o) ops.push({ put: o });
  }
  let deleted = 0;
  for (const [id] of before) if (!ids.has(id)) { ops.push({ del: id }); deleted++; }
  return { ops, deleted, sameOrder: false };
}

const newTabId = (): string =>
  typeof crypto !== 'undefined' && typeof crypto.randomUUID === 'function' ? crypto.randomUUID() : `${Date.now()}-${Math.random()}`;

export class Autosave {
  readonly stats: AutosaveStats = { saves: 0, lastCostMs: 0, longestSliceMs: 0, lastSlices: 0, lastWritten: 0, lastDeleted: 0, lastAssetsWritten: 0, committed: 0, failed: 0 };
  /** Told when saving starts failing, works again, or another tab saved newer work. */
  onStatus: (status: AutosaveStatus) => void = () => {};
  /** This tab (this page's lifetime): the generation record names the tab that wrote it. */
  readonly tab = newTabId();
  /** The objects as last written (or adopted): what the store holds, in the header's order. */
  private saved: readonly SceneObject[] = [];
  private savedHeader: Header | undefined;
  /** The assets list as last written: the same reference means no model was added or removed. */
  private savedAssets: readonly Asset[] | undefined;
  /** The hashes whose bytes the store holds, as far as this tab knows. */
  private storedHashes: ReadonlySet<string> = new Set();
  /** The store may hold records this tab does not know of: clear it on the next save. */
  private unknownStore = true;
  /** The generation this tab last wrote or read: a stored one that differs is another tab's work. */
  private known = 0;
  /** Another tab saved newer work: nothing is written over it until the user chooses. */
  private conflict = false;
  /** Saving failed this many times in a row (0: it works). */
  private failures = 0;
  private retryTimer: ReturnType<typeof setTimeout> | undefined;
  /** The browser closed the connection (storage cleared, a disk error): reopen before the next write. */
  private lost = false;
  private pending: { doc: SceneDocument; info: SessionInfo } | undefined;
  /**
   * From the objects last written (`from`, which is `saved`) to the latest scheduled (`to`): the
   * run where they differ, followed edit by edit. Undefined when not known (the next save then
   * compares the lists).
   */
  private chain: { from: readonly SceneObject[]; to: readonly SceneObject[]; splice: ListSplice } | undefined;
  /** When the oldest change in `pending` came (performance.now), for the longest wait. */
  private pendingSince: number | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  /** The save whose transaction is still open (sliced saves take a while). */
  private running: Running | undefined;
  /** Tells the other editor tabs that the stored records changed under them. */
  private readonly channel = typeof BroadcastChannel === 'undefined' ? undefined : new BroadcastChannel(DB_NAME);
  private readonly unwatch: () => void;
  private closed = false;

  private constructor(private db: IDBDatabase, private readonly factory: IDBFactory, readonly delayMs: number, readonly maxWaitMs: number, watchPage: boolean) {
    this.watchDb();
    // Another tab wrote: what this tab believes is stored no longer is, so its next save writes
    // everything (never a diff against records that another tab replaced or deleted); if that
    // tab's work is newer than what this tab last read or wrote, the user chooses first.
    if (this.channel) {
      this.channel.onmessage = (e: MessageEvent) => {
        const m = e.data as Partial<Generation> | undefined;
        if (m && typeof m === 'object' && m.tab === this.tab) return;
        this.forgetBaseline();
        if (m && typeof m === 'object' && generationOf(m) > this.known) this.raiseConflict();
      };
    }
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

  /** The autosave, or why there is none (private mode, storage switched off or broken), in words. */
  static async start(options: AutosaveOptions = {}): Promise<Autosave | { readonly unavailable: string }> {
    const factory = options.indexedDB ?? (typeof indexedDB === 'undefined' ? undefined : indexedDB);
    if (!factory) return { unavailable: 'this browser has no storage for it (IndexedDB)' };
    try {
      const watch = options.watchPage ?? typeof window !== 'undefined';
      return new Autosave(await openAutosaveDb(factory), factory, options.delayMs ?? 300, options.maxWaitMs ?? MAX_WAIT_MS, watch);
    } catch (e) {
      return { unavailable: failureReason(e) };
    }
  }

  /** The autosave, or undefined where storage cannot be opened. */
  static async open(options: AutosaveOptions = {}): Promise<Autosave | undefined> {
    const a = await Autosave.start(options);
    return a instanceof Autosave ? a : undefined;
  }

  /** How many objects the stored session has (0 when there is none): whether a restore is big. */
  async storedObjects(): Promise<number> {
    const tx = this.db.transaction([META], 'readonly');
    const [header, gen] = await Promise.all([
      request(tx.objectStore(META).get(HEADER_KEY) as IDBRequest<Partial<Header> | undefined>),
      request(tx.objectStore(META).get(GENERATION_KEY) as IDBRequest<unknown>),
    ]);
    // What the restore that follows reads (the worker reports its own when it finds a session).
    this.known = generationOf(gen);
    return header && typeof header === 'object' && Array.isArray(header.order) ? header.order.length : 0;
  }

  /** The last autosaved session, checked like a file; the next save writes only what changes after it. */
  async restore(): Promise<Restored | 'none' | 'unreadable'> {
    const { stored, generation } = await readAutosave(this.db);
    this.known = generation;
    this.conflict = false;
    if (typeof stored === 'string') return stored;
    const r = checkRestored(stored);
    if (r !== 'unreadable') this.adopt(r.doc, r, r.leftovers, r.generation);
    return r;
  }

  /**
   * Takes `doc` as what the store holds (a restore, here or in the loading worker), without writing:
   * its records are parsed copies whose content equals the stored ones. `leftovers`: the store also
   * holds records the header does not name, so the next save clears it. `generation`: the store's, as read.
   */
  adopt(doc: SceneDocument, info: SessionInfo, leftovers = false, generation = this.known): void {
    this.saved = doc.objects;
    this.chain = undefined;
    this.savedHeader = headerOf(doc, info);
    this.savedAssets = doc.assets;
    this.storedHashes = new Set((doc.assets ?? []).map((a) => a.hash));
    this.unknownStore = leftovers;
    this.known = generation;
    this.conflict = false;
  }

  /** Another tab saved newer work and the user has not chosen yet: this tab writes nothing. */
  get inConflict(): boolean { return this.conflict; }

  /**
   * The user chose "Reload their work": this tab's unsaved changes are dropped; the caller loads
   * the stored session (restore(), or the worker and adopt()).
   */
  dropMine(): void {
    this.conflict = false;
    this.pending = undefined;
    this.pendingSince = undefined;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
  }

  /**
   * The user chose "Keep mine as a new copy": in one transaction the stored session (the other
   * tab's work) is put aside in `copies` and this state written whole as the autosave.
   * `dropCopy`: a copy that this state came from (opening a copy), removed in the same transaction.
   */
  keepMine(doc: SceneDocument, info: SessionInfo, dropCopy?: string): void {
    this.conflict = false;
    this.pending = undefined;
    this.pendingSince = undefined;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    this.dropRunning();
    this.write(doc, info, false, { kind: 'take-over', ...(dropCopy ? { dropCopy } : {}) });
  }

  /** The scenes put aside when two tabs disagreed, newest first. */
  async copies(): Promise<StoredCopy[]> {
    const all = await request(this.db.transaction([COPIES], 'readonly').objectStore(COPIES).getAll() as IDBRequest<StoredCopy[]>);
    return all.filter((c) => c && typeof c === 'object' && typeof c.id === 'string').sort((a, b) => b.savedAt - a.savedAt);
  }

  /** A copy checked like a file ('unreadable' when damaged). */
  static checkCopy(copy: StoredCopy): Restored | 'unreadable' {
    // A damaged copy may hold anything; Array.isArray alone would type it any[].
    const objects: readonly SceneObject[] = Array.isArray(copy.objects) ? copy.objects : [];
    const stored = storedFrom(copy.header, objects.map((o) => String(o?.id)), objects, 0, Array.isArray(copy.assets) ? copy.assets : []);
    return typeof stored === 'string' ? 'unreadable' : checkRestored(stored);
  }

  async deleteCopy(id: string): Promise<void> {
    const tx = this.db.transaction([COPIES], 'readwrite');
    tx.objectStore(COPIES).delete(id);
    await new Promise<void>((resolve, reject) => { tx.oncomplete = () => resolve(); tx.onabort = () => reject(tx.error ?? new Error('not deleted')); });
  }

  /** Schedules a save of this state: 300 ms after the last change, and at most MAX_WAIT_MS after the first one not yet saved. */
  schedule(doc: SceneDocument, info: SessionInfo, change?: { previous: readonly SceneObject[]; splice: ListSplice }): void {
    this.follow(doc.objects, change);
    this.pending = { doc, info };
    // Until the user chose (conflict) or storage works again (the retry is on its way), the change waits.
    if (this.conflict || this.failures > 0) return;
    const now = performance.now();
    this.pendingSince ??= now;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), Math.max(0, Math.min(this.delayMs, this.pendingSince + this.maxWaitMs - now)));
  }

  /**
   * Writes what is pending now. While a sliced save is still running, the pending state follows
   * when it completes; `urgent` (the page is going away) instead drops the running save and writes
   * the latest state whole, in one go. While another tab's newer work is stored, the pending state
   * goes to this tab's own copy instead (urgent) or waits for the user's choice.
   */
  flush(urgent = false): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    if (this.conflict) {
      if (urgent && this.pending) this.putAside(this.pending.doc, this.pending.info);
      return;
    }
    const run = this.running;
    if (run && !run.done) {
      if (!urgent) return;
      // The running save is already on its way whole (pagehide, visibilitychange and beforeunload
      // all fire when the page goes: each would otherwise write the scene again).
      if ((run.issued || run.inOneGo) && !this.pending) return;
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
    this.closed = true;
    if (this.timer !== undefined) clearTimeout(this.timer);
    if (this.retryTimer !== undefined) clearTimeout(this.retryTimer);
    this.timer = this.retryTimer = undefined;
    this.unwatch();
    this.channel?.close();
    this.db.close();
  }

  private watchDb(): void {
    this.lost = false;
    const db = this.db;
    db.onclose = () => { if (db === this.db) this.lost = true; };
  }

  private raiseConflict(): void {
    if (this.conflict) return;
    this.conflict = true;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    this.onStatus({ kind: 'conflict' });
  }

  /** A write failed: keep the state, say why, and try again later (1 s, 2 s, 4 s … 30 s). */
  private failed(e: unknown, state: { doc: SceneDocument; info: SessionInfo }): void {
    this.stats.failed++;
    this.forgetBaseline(); // what the store holds is not known for sure: the next try writes whole
    this.pending ??= state;
    this.failures++;
    const retryInMs = Math.min(RETRY_MAX_MS, RETRY_FIRST_MS * 2 ** Math.min(this.failures - 1, 16));
    if (this.retryTimer !== undefined) clearTimeout(this.retryTimer);
    this.retryTimer = setTimeout(() => { this.retryTimer = undefined; void this.retry(); }, retryInMs);
    this.onStatus({ kind: 'failing', reason: failureReason(e), retryInMs });
  }

  private async retry(): Promise<void> {
    if (this.lost) {
      try {
        this.db = await openAutosaveDb(this.factory);
        this.watchDb();
      } catch (e) {
        const p = this.pending;
        if (p) this.failed(e, p);
        return;
      }
    }
    this.flush();
  }

  /**
   * The objects are now `objects`; `change`: the edit from `previous` and where it differs
   * (undefined: not known, as after an open).
   */
  private follow(objects: readonly SceneObject[], change: { previous: readonly SceneObject[]; splice: ListSplice } | undefined): void {
    const c = this.chain;
    if (!change) this.chain = undefined;
    else if (c && c.to === change.previous) this.chain = { from: c.from, to: objects, splice: spliceThen(c.splice, change.splice) };
    else if (change.previous === this.saved) this.chain = { from: this.saved, to: objects, splice: change.splice };
    else this.chain = undefined;
  }

  private forgetBaseline(): void {
    this.saved = [];
    this.chain = undefined;
    this.savedHeader = undefined;
    this.unknownStore = true;
    this.savedAssets = undefined;
    this.storedHashes = new Set();
    // A running save that gets dropped must not bring back what this tab believed before it.
    if (this.running && !this.running.done) this.running.before = { saved: [], header: undefined, unknownStore: true, assets: undefined, hashes: new Set() };
  }

  private restoreBaseline(before: Baseline): void {
    this.saved = before.saved;
    this.chain = undefined;
    this.savedHeader = before.header;
    this.unknownStore = before.unknownStore;
    this.savedAssets = before.assets;
    this.storedHashes = before.hashes;
  }

  /** Aborts the running save: the store keeps what it held before it, and so does the baseline. */
  private dropRunning(): void {
    const run = this.running;
    if (!run || run.done) return;
    run.done = true;
    try {
      run.tx.abort();
      this.restoreBaseline(run.before);
    } catch {
      this.forgetBaseline(); // it had finished meanwhile: the state is not known for sure
    }
  }

  /** This tab's state, while another tab's newer work is the autosave: its own copy, so closing the tab loses nothing. */
  private putAside(doc: SceneDocument, info: SessionInfo): void {
    try {
      const tx = this.db.transaction([COPIES], 'readwrite');
      const copy: StoredCopy = { id: this.tab, savedAt: Date.now(), header: headerOf(doc, info), objects: doc.objects, ...(doc.assets ? { assets: doc.assets } : {}) };
      tx.objectStore(COPIES).put(copy, copy.id);
    } catch {
      // The page is going away and storage refuses: nothing else can be done here.
    }
  }

  private write(doc: SceneDocument, info: SessionInfo, inOneGo: boolean, mode: WriteMode = { kind: 'normal' }): void {
    this.pendingSince = undefined;
    const before: Baseline = { saved: this.saved, header: this.savedHeader, unknownStore: this.unknownStore, assets: this.savedAssets, hashes: this.storedHashes };
    let tx: IDBTransaction;
    try {
      if (this.lost) throw new DOMException('The storage connection was closed', 'InvalidStateError');
      tx = this.db.transaction(mode.kind === 'take-over' ? [META, OBJECTS, ASSETS, COPIES] : [META, OBJECTS, ASSETS], 'readwrite');
    } catch (e) {
      this.failed(e, { doc, info });
      return;
    }
    const run: Running = { tx, doc, info, before, issued: false, inOneGo, generation: this.known, done: false };
    this.running = run;
    this.stats.saves++;
    this.stats.lastSlices = 0;
    const meta = tx.objectStore(META);
    const expected = this.known;

    // The generation is read first, in this transaction: no other tab can write between the check
    // and this save. Another tab's newer work is never written over unseen.
    const genRequest = meta.get(GENERATION_KEY);
    genRequest.onsuccess = () => {
      if (run.done) return;
      const stored = genRequest.result as Partial<Generation> | undefined;
      const gen = generationOf(stored);
      // (No record at all: the store was cleared, there is no other work to keep.)
      if (mode.kind === 'normal' && stored && typeof stored === 'object' && gen !== expected && stored.tab !== this.tab) {
        run.done = true;
        tx.abort();
        this.pending ??= { doc, info };
        this.restoreBaseline(before);
        this.raiseConflict();
        return;
      }
      const next = gen + 1;
      // Not the generation this tab knows (its own earlier save whose end it did not see, a store
      // that was cleared): what the store holds is not known for sure, so it is written whole.
      if (gen !== expected) this.forgetBaseline();
      if (mode.kind === 'take-over') this.putAsideStored(tx, mode.dropCopy, () => { if (!run.done) this.issue(run, inOneGo, next, true); });
      else this.issue(run, inOneGo, next, false);
    };
    tx.oncomplete = () => {
      run.done = true;
      const written = run.generation !== this.known;
      this.known = run.generation;
      this.stats.committed++;
      if (this.failures > 0) {
        this.failures = 0;
        if (this.retryTimer !== undefined) clearTimeout(this.retryTimer);
        this.retryTimer = undefined;
        this.onStatus({ kind: 'ok' });
      }
      const message: Generation = { generation: run.generation, tab: this.tab };
      if (written && !this.closed) this.channel?.postMessage(message);
      if (this.pending && this.timer === undefined && !this.conflict) this.flush();
    };
    tx.onabort = () => {
      if (!run.done) { // failed, not dropped by us: keep the state and try again later
        run.done = true;
        this.failed(tx.error ?? new DOMException('The write was aborted', 'AbortError'), { doc, info });
        return;
      }
      if (this.pending && this.timer === undefined && !this.conflict && this.failures === 0) this.flush();
    };
  }

  /** Reads the stored session inside `tx` and puts it into `copies` (whole, in its order), then `then`. */
  private putAsideStored(tx: IDBTransaction, dropCopy: string | undefined, then: () => void): void {
    const meta = tx.objectStore(META), objects = tx.objectStore(OBJECTS), copies = tx.objectStore(COPIES);
    const header = meta.get(HEADER_KEY), keys = objects.getAllKeys(), values = objects.getAll();
    const assets = tx.objectStore(ASSETS).getAll();
    assets.onsuccess = () => {
      const h = header.result as Header | undefined;
      if (h !== undefined) {
        const stored = storedFrom(h, keys.result, values.result as SceneObject[], 0, assets.result as StoredAsset[]);
        // A damaged session is kept as it is (every record), so nothing of it is lost either.
        const kept = typeof stored === 'string' ? values.result as SceneObject[] : stored.objects;
        const models = typeof stored === 'string' ? undefined : stored.assets;
        const copy: StoredCopy = { id: `copy-${newTabId()}`, savedAt: Date.now(), header: h, objects: kept, ...(models ? { assets: models } : {}) };
        copies.put(copy, copy.id);
      }
      if (dropCopy !== undefined) copies.delete(dropCopy);
      then();
    };
  }

  /** Issues the save's requests, sliced; `whole`: the store is cleared first and everything written. */
  private issue(run: Running, inOneGo: boolean, generation: number, whole: boolean): void {
    const { tx, doc, info } = run;
    const t0 = performance.now();
    const store = tx.objectStore(OBJECTS);
    // Where the store may hold what this tab does not know of, it is cleared and written whole.
    const clear = whole || this.unknownStore;
    if (clear) { store.clear(); tx.objectStore(ASSETS).clear(); this.unknownStore = false; this.storedHashes = new Set(); }
    const assetsChanged = clear || doc.assets !== this.savedAssets;
    const assetsWritten = assetsChanged ? this.writeAssets(tx, doc.assets ?? []) : 0;
    this.savedAssets = doc.assets;
    const c = this.chain;
    const known = !clear && c && c.from === this.saved && c.to === doc.objects ? c.splice : undefined;
    const { ops, deleted, sameOrder } = diffObjects(clear ? [] : this.saved, doc.objects, known);
    const h = clear ? undefined : this.savedHeader;
    const header = h && sameOrder && !assetsChanged && sameMeta(h, doc, info) ? undefined : headerOf(doc, info);
    if (header) this.savedHeader = header;
    this.saved = doc.objects;
    // Later edits are followed from what this save writes.
    this.chain = c?.to === doc.objects ? { from: doc.objects, to: doc.objects, splice: { head: doc.objects.length, tail: 0, removed: 0, inserted: 0 } } : undefined;
    // Nothing differs: the generation stays (another tab is not told of "newer" work that is the same).
    const empty = !clear && ops.length === 0 && !header;
    run.generation = empty ? generation - 1 : generation;
    const stamp: Generation = { generation, tab: this.tab };
    this.stats.lastWritten = ops.length - deleted;
    this.stats.lastDeleted = deleted;
    this.stats.lastAssetsWritten = assetsWritten;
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
        last.onsuccess = () => { if (!run.done) guarded(performance.now()); };
      } else {
        const meta = tx.objectStore(META);
        if (header) meta.put(header, HEADER_KEY);
        if (!empty) meta.put(stamp, GENERATION_KEY);
        run.issued = true;
      }
      const ms = performance.now() - start;
      cost += ms;
      this.stats.lastSlices++;
      this.stats.lastCostMs = cost;
      if (ms > this.stats.longestSliceMs) this.stats.longestSliceMs = ms;
    };
    const guarded = (start: number) => {
      try {
        slice(start);
      } catch (e) {
        // A record storage cannot take (DataCloneError): nothing of this save lands.
        run.done = true;
        try { tx.abort(); } catch { /* it had ended already */ }
        this.failed(e, { doc, info });
      }
    };
    guarded(t0);
  }

  /**
   * Puts the bytes of the models the store does not hold yet (by hash) and deletes those no
   * longer in the scene; returns how many were written. Asset records are content-addressed, so
   * the same model in two scenes or under two ids is one record.
   */
  private writeAssets(tx: IDBTransaction, assets: readonly Asset[]): number {
    const store = tx.objectStore(ASSETS);
    const next = new Set<string>();
    let written = 0;
    for (const a of assets) {
      if (next.has(a.hash)) continue;
      next.add(a.hash);
      if (this.storedHashes.has(a.hash)) continue;
      const record: StoredAsset = { hash: a.hash, bytes: a.bytes };
      store.put(record, a.hash);
      written++;
    }
    for (const h of this.storedHashes) if (!next.has(h)) store.delete(h);
    this.storedHashes = next;
    return written;
  }
}
