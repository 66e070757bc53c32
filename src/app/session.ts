// The session: everything the user changes that is not part of the document and not undoable —
// the selection, the current key, the playhead and the player, the tool mode and the view
// settings. One place holds it; the editor changes it, the view and the panels read it. Every
// change is one notice to each subscriber; changes made inside `batch` are one notice in all.
import type { ObjectId } from '../core/model/types.ts';
import type { TimeDisplay } from '../ui/time-format.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import { DEFAULT_EXPORT_SIZE, type ExportSize, type KeyRef, type PathColoring, type Selection, type SessionChanges, type ToolMode, type ViewSession } from '../viewport/view-session.ts';
import { Player } from './player.ts';

type Listener = (changes: SessionChanges) => void;
type Mutable<T> = { -readonly [K in keyof T]: T[K] };

const NOTHING: Selection = Object.freeze({ objects: Object.freeze([]), keys: Object.freeze([]) });
const SELECTION: SessionChanges = Object.freeze({ selection: true });
const TIME_AND_PLAYER: SessionChanges = Object.freeze({ time: true, player: true });

export class Session implements ViewSession {
  readonly player: Player;
  private sel: Selection = NOTHING;
  private index = -1;
  private key = 0;
  private mode: ToolMode = 'translate';
  private show: ShowKeyframes = 'active';
  private wire = false;
  private ticks = false;
  private belowGround = false;
  private coloring: PathColoring = 'none';
  private display: TimeDisplay;
  private videoSize: ExportSize = DEFAULT_EXPORT_SIZE;
  private readonly listeners = new Set<Listener>();
  private depth = 0;
  private pending: Mutable<SessionChanges> | undefined;
  private readonly settled = new Set<() => void>();

  /** `durationSec`: how long the document's motion lasts (the player's end). */
  constructor(durationSec: () => number, timeDisplay: TimeDisplay = 'seconds') {
    this.player = new Player(durationSec);
    this.display = timeDisplay;
  }

  get selection(): Selection { return this.sel; }
  get selectedId(): ObjectId | undefined { return this.sel.objects[0]; }
  get selectedIndex(): number { return this.index; }
  get currentKey(): number { return this.key; }
  get playing(): boolean { return this.player.playing; }
  get timeSec(): number { return this.player.timeSec; }
  get toolMode(): ToolMode { return this.mode; }
  get showKeyframes(): ShowKeyframes { return this.show; }
  get wireframe(): boolean { return this.wire; }
  get frameTicks(): boolean { return this.ticks; }
  get cameraBelowGround(): boolean { return this.belowGround; }
  get timeDisplay(): TimeDisplay { return this.display; }
  get pathColoring(): PathColoring { return this.coloring; }
  get exportSize(): ExportSize { return this.videoSize; }

  /** Selects the object `id` (at `index` in the document) with its current key; undefined: nothing. */
  select(id: ObjectId | undefined, index: number, key: number): void {
    const i = id === undefined ? -1 : index;
    const k = id === undefined ? 0 : key;
    if (id === this.selectedId && i === this.index && k === this.key && !this.many) return;
    this.sel = id === undefined ? NOTHING : Object.freeze({ objects: Object.freeze([id]), keys: Object.freeze([Object.freeze({ object: id, key: k })]) });
    this.index = i;
    this.key = k;
    this.note(SELECTION);
  }

  /**
   * Several objects and keys: `objects[0]` is the first selected object (at `index`, with its
   * current key `key`), the one the keyframe window and the gizmo show. `keys` is every selected
   * key; the current key is put first when it is missing. Duplicates are dropped.
   */
  selectMany(objects: readonly ObjectId[], keys: readonly KeyRef[], index: number, key: number): void {
    const first = objects[0];
    if (first === undefined) { this.select(undefined, -1, 0); return; }
    const idSet = new Set(objects);
    const seen = new Set<string>();
    const refs: KeyRef[] = [];
    for (const r of [{ object: first, key }, ...keys]) {
      const name = `${r.object}\u0000${r.key}`;
      if (seen.has(name)) continue;
      seen.add(name);
      refs.push(Object.freeze({ object: r.object, key: r.key }));
      idSet.add(r.object);
    }
    const ids = [...idSet];
    if (index === this.index && key === this.key && sameRefs(ids, refs, this.sel)) return;
    this.sel = Object.freeze({ objects: Object.freeze(ids), keys: Object.freeze(refs) });
    this.index = index;
    this.key = key;
    this.note(SELECTION);
  }

  /** Whether more than one object or more than one key is selected. */
  get many(): boolean { return this.sel.objects.length > 1 || this.sel.keys.length > 1; }

  /** The current key of the selected object (the rest of a multi-selection stays). */
  setKey(key: number): void {
    if (!this.many) { this.select(this.selectedId, this.index, key); return; }
    const id = this.selectedId;
    if (id === undefined || key === this.key) return;
    this.selectMany(this.sel.objects, this.sel.keys.filter((r) => !(r.object === id && r.key === this.key)), this.index, key);
  }

  setToolMode(mode: ToolMode): void { if (mode !== this.mode) { this.mode = mode; this.note({ toolMode: true }); } }
  setShowKeyframes(show: ShowKeyframes): void { if (show !== this.show) { this.show = show; this.note({ showKeyframes: true }); } }
  setWireframe(on: boolean): void { if (on !== this.wire) { this.wire = on; this.note({ wireframe: true }); } }
  setFrameTicks(on: boolean): void { if (on !== this.ticks) { this.ticks = on; this.note({ frameTicks: true }); } }
  setCameraBelowGround(on: boolean): void { if (on !== this.belowGround) { this.belowGround = on; this.note({ cameraBelowGround: true }); } }
  setPathColoring(by: PathColoring): void { if (by !== this.coloring) { this.coloring = by; this.note({ pathColoring: true }); } }
  setTimeDisplay(display: TimeDisplay): void { if (display !== this.display) { this.display = display; this.note({ timeDisplay: true }); } }
  setExportSize(width: number, height: number): void {
    if (width === this.videoSize.width && height === this.videoSize.height) return;
    this.videoSize = Object.freeze({ width, height });
    this.note({ exportSize: true });
  }

  /**
   * After the player was driven (play, seek, a frame's tick): the notice for it. `changes` is
   * given by the frame loop as a constant, so a frame allocates nothing.
   */
  playerChanged(changes: SessionChanges = TIME_AND_PLAYER): void {
    this.note(changes);
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Runs `fn`; whatever it changes reaches the subscribers as one notice when it returns. */
  batch<T>(fn: () => T): T {
    this.depth++;
    try {
      return fn();
    } finally {
      if (--this.depth === 0) this.flush();
    }
  }

  whenSettled(fn: () => void): void {
    if (this.depth > 0) this.settled.add(fn);
    else fn();
  }

  private note(changes: SessionChanges): void {
    if (this.depth === 0) {
      for (const l of this.listeners) l(changes);
      return;
    }
    this.pending = Object.assign(this.pending ?? {}, changes);
  }

  /**
   * The end of the outermost batch: one notice, then what waited for the session to settle.
   * Held as one more batch level meanwhile, so what the subscribers ask for also waits (once).
   */
  private flush(): void {
    this.depth = 1;
    try {
      while (this.pending || this.settled.size > 0) {
        const changes = this.pending;
        this.pending = undefined;
        if (changes) for (const l of this.listeners) l(changes);
        const waiting = [...this.settled];
        this.settled.clear();
        for (const fn of waiting) fn();
      }
    } finally {
      this.depth = 0;
    }
  }
}

function sameRefs(ids: readonly ObjectId[], refs: readonly KeyRef[], sel: Selection): boolean {
  if (ids.length !== sel.objects.length || refs.length !== sel.keys.length) return false;
  for (let i = 0; i < ids.length; i++) if (ids[i] !== sel.objects[i]) return false;
  for (let i = 0; i < refs.length; i++) if (refs[i]!.object !== sel.keys[i]!.object || refs[i]!.key !== sel.keys[i]!.key) return false;
  return true;
}
