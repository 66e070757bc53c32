// The document store: the one place the scene document changes. Each change is a transaction of
// recorded diffs (history.ts); undo and redo replay them backwards and forwards. A gesture (a drag)
// is a temporary transaction that is replaced on every move and committed once (Theatre.js).
import { spliceBetween, spliceOfChanges, type ListSplice } from '../model/list-splice.ts';
import type { ObjectId, SceneDocument, SceneObject } from '../model/types.ts';
import { applyChanges, invertChanges, type Change, type DocumentMeta, type Transaction } from './history.ts';
import { LookTargets } from './look-targets.ts';

export const DEFAULT_HISTORY_LIMIT = 500;

/**
 * Told of every new document. `splice`: where the object lists differ, worked out from the
 * recorded changes (no pass over the list); undefined for a reset, where anything may differ.
 */
export type StoreListener = (doc: SceneDocument, previous: SceneDocument, splice: ListSplice | undefined) => void;

/** Vets an edit (see DocumentStore); `splice` says where the object lists differ. */
export type StoreInvariant = (next: SceneDocument, previous: SceneDocument, splice: ListSplice) => string | undefined;

/** Builds the changes of one transaction against the document as it stands. */
export class Draft {
  readonly changes: Change[] = [];
  private objects: SceneObject[];
  private meta: DocumentMeta;

  /**
   * `lookers`: the objects of `doc` looking at an id, when the store keeps that index (else every
   * object is read on a remove).
   */
  constructor(doc: SceneDocument, private readonly lookers?: (id: ObjectId) => Iterable<ObjectId>) {
    this.objects = doc.objects.slice();
    const { objects: _objects, ...meta } = doc;
    this.meta = meta;
  }

  get doc(): SceneDocument {
    return { ...this.meta, objects: this.objects };
  }

  get objectList(): readonly SceneObject[] {
    return this.objects;
  }

  /**
   * Where object `id` is; `at`, where the caller believes it is (the editor knows the selected
   * object's place), is tried first, so an edit at 100,000 objects does not search the list.
   */
  indexOf(id: ObjectId, at = -1): number {
    if (this.objects[at]?.id === id) return at;
    return this.objects.findIndex((o) => o.id === id);
  }

  get(id: ObjectId, at?: number): SceneObject | undefined {
    return this.objects[this.indexOf(id, at)];
  }

  insert(index: number, object: SceneObject): void {
    const at = Math.max(0, Math.min(index, this.objects.length));
    this.objects.splice(at, 0, object);
    this.changes.push({ kind: 'insert', index: at, object });
  }

  remove(id: ObjectId, at?: number): SceneObject | undefined {
    const index = this.indexOf(id, at);
    if (index < 0) return undefined;
    const object = this.objects[index] as SceneObject;
    this.objects.splice(index, 1);
    this.changes.push({ kind: 'remove', index, object });
    // An object that looked at this one now looks at the point where it started: a look-at target
    // that names no object would make the scene unreadable (objects[i].orientation.target).
    const point = object.keyframes[0]?.position;
    if (point === undefined) return object;
    const retarget = (o: SceneObject | undefined) => {
      if (o?.orientation?.target !== id) return;
      this.update(o.id, (x) => ({ ...x, orientation: { ...x.orientation!, target: [point[0], point[1], point[2]] } }));
    };
    if (!this.lookers) {
      for (const o of this.objects) retarget(o);
      return object;
    }
    // Those that looked at it before this draft, and those this draft changed (they may look at it now).
    const candidates = new Set<ObjectId>(this.lookers(id));
    for (const c of this.changes) if (c.kind === 'insert') candidates.add(c.object.id); else if (c.kind === 'update') candidates.add(c.after.id);
    for (const other of candidates) retarget(this.get(other));
    return object;
  }

  /** Replaces an object's record with what `fn` returns; a no-op when `fn` returns the same record. */
  update(id: ObjectId, fn: (object: SceneObject) => SceneObject, at?: number): void {
    const index = this.indexOf(id, at);
    if (index < 0) return;
    const before = this.objects[index] as SceneObject;
    const after = fn(before);
    if (after === before) return;
    this.objects[index] = after;
    this.changes.push({ kind: 'update', index, before, after });
  }

  setMeta(fn: (meta: DocumentMeta) => DocumentMeta): void {
    const before = this.meta;
    const after = fn(before);
    if (after === before) return;
    this.meta = after;
    this.changes.push({ kind: 'meta', before, after });
  }
}

export interface Gesture {
  /** Replaces whatever this gesture changed so far with what `fn` does to the document before it. */
  update(fn: (draft: Draft) => void): void;
  /** Keeps the current result as one undo step. */
  commit(): void;
  /** Rolls back to the document before the gesture (Escape). */
  cancel(): void;
}

/** A transaction in the history, numbered so that the state after it can be named (`position`). */
interface Step extends Transaction {
  readonly serial: number;
}

export class DocumentStore {
  private current: SceneDocument;
  private readonly undoStack: Step[] = [];
  private readonly redoStack: Step[] = [];
  private readonly listeners = new Set<StoreListener>();
  private readonly historyListeners = new Set<() => void>();
  /** Who looks at whom, kept up with every document (a delete finds its lookers without a scan). */
  private readonly looks = new LookTargets();
  private gesture: { label: string; base: SceneDocument; changes: Change[]; serial: number; splice: ListSplice } | undefined;
  /** Serials are never reused, so a state that left the history can never be named again. */
  private nextSerial = 1;
  /** The position of the state below the oldest step (the document as reset, or after a forgotten step). */
  private basePosition = 0;

  /** Why the last transaction was refused by the invariant (undefined after one that was taken). */
  refusal: string | undefined;

  /**
   * `invariant` vets every edit: a message refuses it (a transaction records nothing, a gesture
   * keeps its last good state), so the document never holds what the motion engine cannot play.
   */
  constructor(
    doc: SceneDocument,
    readonly historyLimit = DEFAULT_HISTORY_LIMIT,
    private readonly invariant: StoreInvariant = () => undefined,
  ) {
    this.current = doc;
    this.looks.follow([], doc.objects, undefined);
  }

  get doc(): SceneDocument {
    return this.current;
  }

  /**
   * Names the current state of the history: undo and redo back to a state give its position
   * again; any other state (a new edit, a gesture in progress, a reset) has a position never seen
   * before. The file session compares it with the position at the last save.
   */
  get position(): number {
    const g = this.gesture;
    if (g && g.changes.length > 0) return g.serial;
    return this.undoStack[this.undoStack.length - 1]?.serial ?? this.basePosition;
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0 && !this.gesture;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0 && !this.gesture;
  }

  get undoLabel(): string | undefined {
    return this.undoStack[this.undoStack.length - 1]?.label;
  }

  /** The step just made: an open gesture's once it changed something, else the newest undo step's. */
  get latestLabel(): string | undefined {
    const g = this.gesture;
    return g && g.changes.length > 0 ? g.label : this.undoLabel;
  }

  get redoLabel(): string | undefined {
    return this.redoStack[this.redoStack.length - 1]?.label;
  }

  subscribe(listener: StoreListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /**
   * Called whenever canUndo or canRedo may have changed without the document changing: a
   * gesture starting, being committed (the end of a drag) or cancelled.
   */
  subscribeHistory(listener: () => void): () => void {
    this.historyListeners.add(listener);
    return () => this.historyListeners.delete(listener);
  }

  /** Runs one transaction; returns false (and records nothing) when it changed nothing. */
  transact(label: string, fn: (draft: Draft) => void): boolean {
    this.commitGesture();
    const draft = new Draft(this.current, (id) => this.looks.lookersOf(id));
    fn(draft);
    if (draft.changes.length === 0) { this.refusal = undefined; return false; }
    const splice = spliceOfChanges(draft.changes, this.current.objects.length);
    this.refusal = this.invariant(draft.doc, this.current, splice);
    if (this.refusal !== undefined) return false;
    this.push({ label, changes: draft.changes, serial: this.nextSerial++ });
    this.setDoc(draft.doc, splice);
    return true;
  }

  /** Starts a gesture: changes show at once, and become one undo step on commit. */
  beginGesture(label: string): Gesture {
    this.commitGesture();
    const length = this.current.objects.length;
    // The run the current move changed against the base (none yet).
    const state = { label, base: this.current, changes: [] as Change[], serial: this.nextSerial++, splice: { head: length, tail: 0, removed: 0, inserted: 0 } };
    this.gesture = state;
    this.historyChanged();
    const live = () => this.gesture === state;
    return {
      update: (fn) => {
        if (!live()) return;
        const draft = new Draft(state.base);
        fn(draft);
        const splice = spliceOfChanges(draft.changes, state.base.objects.length);
        this.refusal = this.invariant(draft.doc, state.base, splice);
        if (this.refusal !== undefined) return;
        // Each move is rebuilt from the base: against the previous move, both runs may differ.
        const between = spliceBetween(state.splice, splice);
        state.changes = draft.changes;
        state.splice = splice;
        this.setDoc(draft.doc, between);
      },
      commit: () => {
        if (live()) this.commitGesture();
      },
      cancel: () => {
        if (!live()) return;
        this.gesture = undefined;
        const length = state.base.objects.length;
        this.setDoc(state.base, spliceBetween(state.splice, { head: length, tail: 0, removed: 0, inserted: 0 }));
        this.historyChanged();
      },
    };
  }

  undo(): boolean {
    this.commitGesture();
    const tx = this.undoStack.pop();
    if (!tx) return false;
    this.redoStack.push(tx);
    const changes = invertChanges(tx.changes);
    this.setDoc(applyChanges(this.current, changes), spliceOfChanges(changes, this.current.objects.length));
    return true;
  }

  redo(): boolean {
    this.commitGesture();
    const tx = this.redoStack.pop();
    if (!tx) return false;
    this.undoStack.push(tx);
    this.setDoc(applyChanges(this.current, tx.changes), spliceOfChanges(tx.changes, this.current.objects.length));
    return true;
  }

  /** Replaces the whole document (New, Open) and forgets the history: that is not an edit. */
  reset(doc: SceneDocument): void {
    this.gesture = undefined;
    this.undoStack.length = 0;
    this.redoStack.length = 0;
    this.basePosition = this.nextSerial++;
    this.setDoc(doc, undefined);
  }

  private commitGesture(): void {
    const g = this.gesture;
    if (!g) return;
    this.gesture = undefined;
    if (g.changes.length > 0) this.push({ label: g.label, changes: g.changes, serial: g.serial });
    this.historyChanged();
  }

  private historyChanged(): void {
    for (const listener of this.historyListeners) listener();
  }

  private push(step: Step): void {
    this.undoStack.push(step);
    // The state after the forgotten step is now the bottom of the history.
    if (this.undoStack.length > this.historyLimit) this.basePosition = (this.undoStack.shift() as Step).serial;
    this.redoStack.length = 0;
  }

  private setDoc(doc: SceneDocument, splice: ListSplice | undefined): void {
    const previous = this.current;
    if (doc === previous) return;
    this.current = doc;
    this.looks.follow(previous.objects, doc.objects, splice);
    for (const listener of this.listeners) listener(doc, previous, splice);
  }
}
