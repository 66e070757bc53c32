// Loading a scene without freezing the page: the work (load-pipeline.ts) runs in a worker and
// arrives in chunks; this side only unpacks them, a few milliseconds each, and reports progress.
// Nothing of the open scene is touched: the caller gets the complete new document and its
// prepared motion at the end and swaps them in at once. Cancelling stops the worker.
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { HOT_STRIDE } from '../core/motion/evaluate.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { unpackMotions } from '../core/motion/transfer.ts';
import type { SampledPaths } from '../viewport/overlays.ts';
import type { SessionInfo } from './autosave-db.ts';
import { runLoad, type DocumentMeta, type LoadMessage, type LoadRequest } from './load-pipeline.ts';

export type { LoadRequest } from './load-pipeline.ts';

export interface LoadedScene {
  readonly kind: 'loaded';
  readonly doc: SceneDocument;
  /** motions[i] is prepared from doc.objects[i]; `hot` holds their hot records at t = 0 (SceneMotion.adopt). */
  readonly motions: readonly PreparedMotion[];
  readonly hot: Float64Array;
  /** The 3D view's path buffers for these motions (Viewport.offerPaths). */
  readonly paths: SampledPaths;
  /** From an autosave: the session it was saved with. */
  readonly session?: SessionInfo & { readonly leftovers: boolean; readonly generation: number };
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
}

/** Collects the pipeline's messages into a document and its motion. */
export class SceneAssembler {
  private meta: DocumentMeta | undefined;
  private session: LoadedScene['session'];
  private count = 0;
  private readonly objects: SceneObject[] = [];
  private readonly motions: PreparedMotion[] = [];
  private hot = new Float64Array(0);
  private samples = 0;
  private pathPositions = new Float32Array(0);
  private pathIndex = new Uint32Array(0);
  private points = 0;
  private indices = 0;

  constructor(private readonly onProgress?: (fraction: number) => void) {}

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
        // With room for objects added after the open (SceneMotion.adopt keeps it): the first add
        // would otherwise copy every hot record into a larger array (35 MB at 100,000 objects).
        this.hot = new Float64Array((m.count + Math.max(16, m.count >> 4)) * HOT_STRIDE);
        this.samples = m.samples;
        this.pathPositions = new Float32Array(m.pathPoints * 3);
        this.pathIndex = new Uint32Array(m.pathIndices);
        return undefined;
      case 'chunk': {
        const at = this.objects.length;
        if (!this.meta || at + m.objects.length > this.count) return { kind: 'failed', message: 'the loader sent more objects than it announced' };
        const motions = unpackMotions(m.motions, m.objects);
        for (let i = 0; i < m.objects.length; i++) {
          this.objects.push(m.objects[i]!);
          this.motions.push(motions[i]!);
        }
        this.hot.set(m.hot, at * HOT_STRIDE);
        this.pathPositions.set(m.pathPositions, this.points * 3);
        this.pathIndex.set(m.pathIndex, this.indices);
        this.points += m.pathPositions.length / 3;
        this.indices += m.pathIndex.length;
        return undefined;
      }
      case 'end': {
        if (!this.meta || this.objects.length !== this.count) return { kind: 'failed', message: `the loader sent ${this.objects.length} of ${this.count} objects` };
        const doc: SceneDocument = { ...this.meta, objects: this.objects };
        const paths: SampledPaths = { motions: this.motions, samples: this.samples, positions: this.pathPositions, index: this.pathIndex };
        return { kind: 'loaded', doc, motions: this.motions, hot: this.hot, paths, ...(this.session ? { session: this.session } : {}) };
      }
      case 'refused': return { kind: 'refused', errors: m.errors };
      case 'none': return { kind: 'none' };
      case 'unreadable': return { kind: 'unreadable' };
      case 'failed': return { kind: 'failed', message: m.message };
    }
  }
}

const yieldToPage = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

export function loadScene(request: LoadRequest, options: LoadOptions = {}): Promise<LoadOutcome> {
  return new Promise((resolve) => {
    const assembler = new SceneAssembler(options.onProgress);
    let settled = false;
    let stop = () => {};
    const finish = (outcome: LoadOutcome) => {
      if (settled) return;
      settled = true;
      stop();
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
      const pause = async () => {
        await yieldToPage();
        if (settled) throw new Error('cancelled'); // stops the pipeline; its message goes nowhere
      };
      void runLoad(request, take, pause);
    };
    if (options.inPage || typeof Worker === 'undefined') return inPage();
    let worker: Worker;
    try {
      worker = new Worker(new URL('./load-worker.ts', import.meta.url), { type: 'module', name: 'scene loader' });
    } catch {
      return inPage();
    }
    let heard = false;
    stop = () => worker.terminate();
    worker.onmessage = (e: MessageEvent<LoadMessage>) => { heard = true; take(e.data); };
    worker.onerror = (e) => {
      e.preventDefault();
      if (heard) return finish({ kind: 'failed', message: e.message || 'the loading worker stopped' });
      // The worker could not start (blocked, or no module workers here): load on the page.
      worker.terminate();
      stop = () => {};
      inPage();
    };
    worker.postMessage(request);
  });
}
