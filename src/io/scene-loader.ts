// Loading a scene without freezing the page: the work (load-pipeline.ts) runs in a worker and
// arrives in chunks; this side only unpacks them, a few milliseconds each, and reports progress.
// Nothing of the open scene is touched: the caller gets the complete new document and its
// prepared motion at the end and swaps them in at once. Cancelling stops the worker.
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { HOT_STRIDE } from '../core/motion/evaluate.ts';
import { POSE_STRIDE, prepareObjectTables, type ObjectTables } from '../core/motion/scene-motion.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { unpackMotions } from '../core/motion/transfer.ts';
import { meshOf } from '../viewport/instances.ts';
import type { SampledPaths } from '../viewport/overlays.ts';
import type { SessionInfo } from './autosave-db.ts';
import { CHECK_DONE, chunkObjects, runLoad, type DocumentMeta, type LoadMessage, type LoadRequest } from './load-pipeline.ts';

export type { LoadRequest } from './load-pipeline.ts';

/** What load-worker.ts is started with: the load itself (with ports to its helpers), or a helper's port. */
export type WorkerRequest =
  | { readonly role: 'load'; readonly request: LoadRequest; readonly helpers: readonly MessagePort[] }
  | { readonly role: 'helper'; readonly port: MessagePort };

/**
 * Where an open spends its time, in milliseconds: in the workers (read; check: the loading worker's
 * parse and check of all but the objects' records; the sums over the chunks of checkObjects,
 * prepare, sample and pack, which ran in `workers` workers side by side) and on the page (`page`:
 * taking the chunks in, the sum over all of them; `longestChunk`: the longest of those).
 */
export interface LoadTimes {
  readonly workers: number;
  readonly read: number;
  readonly check: number;
  readonly checkObjects: number;
  readonly prepare: number;
  readonly sample: number;
  readonly pack: number;
  readonly page: number;
  readonly longestChunk: number;
}

export interface LoadedScene {
  readonly kind: 'loaded';
  readonly doc: SceneDocument;
  /**
   * motions[i] is prepared from doc.objects[i]; `hot` holds their hot records at t = 0 and
   * `tables` the rest of what SceneMotion.adopt takes; `poses` the poses at t = 0 before any
   * orientation (Editor.load), with room for added objects as `hot`.
   */
  readonly motions: readonly PreparedMotion[];
  readonly hot: Float64Array;
  readonly tables: ObjectTables;
  readonly poses: Float32Array;
  /** meshOf of each object's type (Viewport.offerPaths): the swap lays out instances without reading the records. */
  readonly kinds: Uint8Array;
  /** The 3D view's path buffers for these motions (Viewport.offerPaths). */
  readonly paths: SampledPaths;
  /** From an autosave: the session it was saved with. */
  readonly session?: SessionInfo & { readonly leftovers: boolean; readonly generation: number };
  readonly times: LoadTimes;
}

export type LoadOutcome =
  | LoadedScene
  | { readonly kind: 'refused'; readonly errors: readonly string[] }
  | { readonly kind: 'none' }
  | { readonly kind: 'unreadable' }
  | { readonly kind: 'cancelled' }
  | { readonly kind: 'failed'; readonly message: string };

export interface LoadOptions {
  /** 0 … 1, as the work goes on. */
  readonly onProgress?: (fraction: number) => void;
  readonly signal?: AbortSignal;
  /** Run on the page instead of a worker (small scenes: no worker to start; or where there are no workers). */
  readonly inPage?: boolean;
  /** Helper workers beside the loading worker (default: one fewer than the cores, at most 3). */
  readonly helpers?: number;
}

/**
 * Collects the pipeline's messages into a document and its motion. Chunks may arrive in any order
 * (from the loading worker and its helpers): each goes to its own place, and the load is over when
 * the loading worker said how many there are and all of them came.
 */
export class SceneAssembler {
  private meta: DocumentMeta | undefined;
  private session: LoadedScene['session'];
  private count = 0;
  private keys = 0;
  private objects: SceneObject[] = [];
  private motions: PreparedMotion[] = [];
  private hot = new Float64Array(0);
  private poses = new Float32Array(0);
  private kinds = new Uint8Array(0);
  private tables: ObjectTables = { looks: [], orients: [], fovs: [] };
  private samples = 0;
  private pathPositions = new Float32Array(0);
  private pathIndex = new Uint32Array(0);
  private placed = 0;
  private chunks = 0;
  private keysIn = 0;
  private expected = -1;
  private times = { workers: 1, read: 0, check: 0, checkObjects: 0, prepare: 0, sample: 0, pack: 0, page: 0, longestChunk: 0 };

  constructor(private readonly onProgress?: (fraction: number) => void, workers = 1) {
    this.times.workers = workers;
  }

  /** Takes one message; returns the outcome once the load is over. */
  take(m: LoadMessage): LoadOutcome | undefined {
    switch (m.type) {
      case 'progress':
        this.onProgress?.(m.fraction);
        return undefined;
      case 'begin':
        this.meta = m.meta;
        this.session = m.session;
        this.count = m.count;
        this.keys = m.keys;
        this.objects = new Array<SceneObject>(m.count);
        this.motions = new Array<PreparedMotion>(m.count);
        // With room for objects added after the open (SceneMotion.adopt keeps it): the first add
        // would otherwise copy every hot record into a larger array (35 MB at 100,000 objects).
        this.hot = new Float64Array((m.count + Math.max(16, m.count >> 4)) * HOT_STRIDE);
        this.poses = new Float32Array((m.count + Math.max(16, m.count >> 4)) * POSE_STRIDE);
        this.kinds = new Uint8Array(m.count);
        this.tables = { looks: new Array<undefined>(m.count), orients: new Array<undefined>(m.count), fovs: new Array<undefined>(m.count) };
        this.samples = m.samples;
        this.pathPositions = new Float32Array(m.pathPoints * 3);
        this.pathIndex = new Uint32Array(m.pathIndices);
        return undefined;
      case 'chunk': {
        const t0 = performance.now();
        const objects = chunkObjects(m.objects);
        const at = m.at;
        if (!this.meta || at + objects.length > this.count || objects.length !== m.motions.count) return { kind: 'failed', message: 'the loader sent objects it had not announced' };
        const motions = unpackMotions(m.motions, objects);
        for (let i = 0; i < objects.length; i++) {
          this.objects[at + i] = objects[i]!;
          this.motions[at + i] = motions[i]!;
          this.kinds[at + i] = meshOf(objects[i]!.type);
        }
        this.hot.set(m.hot, at * HOT_STRIDE);
        this.poses.set(m.poses, at * POSE_STRIDE);
        prepareObjectTables(this.objects, this.motions, at, at + objects.length, this.tables);
        this.pathPositions.set(m.pathPositions, m.point * 3);
        this.pathIndex.set(m.pathIndex, m.line);
        this.placed += objects.length;
        this.chunks++;
        this.keysIn += m.keys;
        const t = this.times;
        t.checkObjects += m.times.check;
        t.prepare += m.times.prepare;
        t.sample += m.times.sample;
        t.pack += m.times.pack;
        const ms = performance.now() - t0;
        t.page += ms;
        t.longestChunk = Math.max(t.longestChunk, ms);
        this.onProgress?.(CHECK_DONE + (1 - CHECK_DONE) * (this.keys === 0 ? 1 : this.keysIn / this.keys));
        return this.outcome();
      }
      case 'end':
        if (!this.meta) return { kind: 'failed', message: 'the loader ended before it began' };
        this.expected = m.chunks;
        this.times.read = m.times.read;
        this.times.check = m.times.check;
        return this.outcome();
      case 'refused': return { kind: 'refused', errors: m.errors };
      case 'none': return { kind: 'none' };
      case 'unreadable': return { kind: 'unreadable' };
      case 'failed': return { kind: 'failed', message: m.message };
    }
  }

  private outcome(): LoadOutcome | undefined {
    if (this.expected < 0 || this.chunks < this.expected) return undefined;
    if (!this.meta || this.placed !== this.count || this.chunks !== this.expected) return { kind: 'failed', message: `the loader sent ${this.placed} of ${this.count} objects` };
    const doc: SceneDocument = { ...this.meta, objects: this.objects };
    const paths: SampledPaths = { motions: this.motions, samples: this.samples, positions: this.pathPositions, index: this.pathIndex };
    return { kind: 'loaded', doc, motions: this.motions, hot: this.hot, tables: this.tables, poses: this.poses, kinds: this.kinds, paths, ...(this.session ? { session: this.session } : {}), times: { ...this.times } };
  }
}

const yieldToPage = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** Helper workers for a load: one per core beyond the first, at most 3 (the page needs some time too). */
function helperCount(wanted: number | undefined): number {
  if (wanted !== undefined) return wanted;
  const cores = typeof navigator === 'undefined' ? 1 : navigator.hardwareConcurrency || 1;
  return Math.max(0, Math.min(3, cores - 1));
}

/** The loading worker, or a helper (the URL written out here, where Vite finds the worker to bundle). */
const startWorker = (name: string) => new Worker(new URL('./load-worker.ts', import.meta.url), { type: 'module', name });

export function loadScene(request: LoadRequest, options: LoadOptions = {}): Promise<LoadOutcome> {
  return new Promise((resolve) => {
    let settled = false;
    const stops: (() => void)[] = [];
    let assembler = new SceneAssembler(options.onProgress);
    const finish = (outcome: LoadOutcome) => {
      if (settled) return;
      settled = true;
      for (const stop of stops) stop();
      options.signal?.removeEventListener('abort', cancel);
      resolve(outcome);
    };
    const take = (m: LoadMessage) => {
      if (settled) return;
      let outcome: LoadOutcome | undefined;
      try {
        outcome = assembler.take(m);
      } catch (e) {
        outcome = { kind: 'failed', message: e instanceof Error ? e.message : String(e) };
      }
      if (outcome) finish(outcome);
    };
    const cancel = () => finish({ kind: 'cancelled' });
    if (options.signal?.aborted) return cancel();
    options.signal?.addEventListener('abort', cancel);

    const inPage = () => {
      for (const stop of stops.splice(0)) stop();
      assembler = new SceneAssembler(options.onProgress);
      const pause = async () => {
        await yieldToPage();
        if (settled) throw new Error('cancelled'); // stops the pipeline; its message goes nowhere
      };
      void runLoad(request, take, pause);
    };
    if (options.inPage || typeof Worker === 'undefined') return inPage();
    let worker: Worker;
    try {
      worker = startWorker('scene loader');
    } catch {
      return inPage();
    }
    stops.push(() => worker.terminate());
    // Helpers post their chunks straight here; the loading worker reaches them through a channel.
    const ports: MessagePort[] = [];
    for (let h = 0; h < helperCount(options.helpers); h++) {
      let helper: Worker;
      try {
        helper = startWorker(`scene loader helper ${h + 1}`);
      } catch {
        break; // fewer helpers: the loading worker prepares their share
      }
      stops.push(() => helper.terminate());
      const channel = new MessageChannel();
      helper.onmessage = (e: MessageEvent<LoadMessage>) => { if (e.data.type !== 'progress') take(e.data); };
      helper.onerror = (e) => { e.preventDefault(); finish({ kind: 'failed', message: e.message || 'a loading helper stopped' }); };
      helper.postMessage({ role: 'helper', port: channel.port2 } satisfies WorkerRequest, [channel.port2]);
      ports.push(channel.port1);
    }
    assembler = new SceneAssembler(options.onProgress, ports.length + 1);
    let heard = false;
    worker.onmessage = (e: MessageEvent<LoadMessage>) => { heard = true; take(e.data); };
    worker.onerror = (e) => {
      e.preventDefault();
      if (heard) return finish({ kind: 'failed', message: e.message || 'the loading worker stopped' });
      // The worker could not start (blocked, or no module workers here): load on the page.
      inPage();
    };
    worker.postMessage({ role: 'load', request, helpers: ports } satisfies WorkerRequest, ports);
  });
}
