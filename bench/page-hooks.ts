// Only with ?bench in the address: what `npm run bench:viewport` needs to measure the frame.
// The app loads this file with a dynamic import, so Vite puts it in a chunk of its own and the
// product's entry chunk carries none of it (e2e/bundle.e2e.test.ts checks the built files).
import { Raycaster, Vector2 } from 'three';
import { FRAME_SPANS, type Editor } from '../src/app/editor.ts';
import { REBUILD_KEYS, type Viewport } from '../src/viewport/viewport.ts';
import { diffObjects } from '../src/io/autosave.ts';
import type { ListSplice } from '../src/core/model/list-splice.ts';
import { viewportScene } from './scenes.ts';

export interface BenchResult {
  objects: number;
  frames: number;
  /** Whole frame: player, poses, instance matrices, UI notices and the render call. */
  jsMsPerFrame: number;
  jsMsPerFrameP95: number;
  /** Of which: the engine's SceneMotion.evaluate for every object. */
  evaluateMs: number;
  /** Of which: three.js' render call (scene traversal, buffer uploads, GL calls). */
  renderMs: number;
  /** The rest: instance matrices from the poses, player, UI notices. */
  otherMs: number;
  drawCalls: number;
  triangles: number;
}

/** Rebuilds of every key marker (the viewport's `viewport rebuild keys` spans) per document change. */
export interface RebuildResult {
  objects: number;
  /** Typed values (Enter in a field): one undo step each. */
  edits: number;
  rebuildsPerEdit: number;
  /** Moves of a slider drag: each replaces the last, one undo step in all. */
  moves: number;
  rebuildsPerMove: number;
}

/** Milliseconds per pointer position over the view: what a hover or a click costs. */
export interface PickResult {
  objects: number;
  probes: number;
  /** Ours: BVH over the objects and the markers, then the exact test of a few candidates. */
  pickMs: number;
  /** The same, with every object moved before each probe (as while playing: a refit each time). */
  pickMovingMs: number;
  /** three.js Raycaster.intersectObject on each InstancedMesh: every instance, every probe. */
  threeRaycastMs: number;
  /** Probes where both found the same object (they should agree). */
  agree: number;
}

/** Main-thread milliseconds of one edit (median of several), at one scene size, nothing drawn. */
export interface EditCostResult {
  objects: number;
  rounds: number;
  /** The editor's own work for each edit: document, motion, poses, path buffers, pick index, panels. */
  addMs: number;
  deleteMs: number;
  renameMs: number;
  undoMs: number;
  redoMs: number;
  /** What the autosave's next save works out for that edit (diffObjects), on top. */
  autosaveDiffMs: number;
}

declare global {
  interface Window {
    inbetweenBench?: {
      load(n: number): void;
      measure(frames: number, render?: boolean): Promise<BenchResult>;
      pick(probes: number): PickResult;
      rebuilds(edits: number): RebuildResult;
      edits(n: number, rounds: number, load?: boolean): Promise<EditCostResult>;
      /** Runs the frame loop without drawing for `frames` animation frames (the ?bench page has none of its own). */
      advance(frames: number): Promise<void>;
      /**
       * The motion's work ahead handed to the worker since the page opened (app/tables-ahead.ts):
       * tables and pieces sent, entries answered, pieces a waiting record took, the workers' milliseconds
       * on them, and (`found`) the pieces the frames took from those derived ahead, here or there
       * (SceneMotion.piecesFoundAhead); undefined without workers.
       */
      workAhead(): { tables: number; pieces: number; answered: number; filled: number; workerMs: number; found: number } | undefined;
    };
  }
}

/** The frame loop's spans (editor.ts FRAME_SPANS) while `run` goes on, summed by name. */
function spanTotals(): { take(): Map<string, number> } {
  const totals = new Map<string, number>();
  const add = (list: PerformanceEntryList) => {
    for (const e of list) totals.set(e.name, (totals.get(e.name) ?? 0) + e.duration);
  };
  const observer = new PerformanceObserver((list) => add(list.getEntries()));
  observer.observe({ type: 'measure' });
  return {
    take: () => {
      add(observer.takeRecords());
      observer.disconnect();
      return totals;
    },
  };
}

export function installBenchHooks(editor: Editor, viewport: Viewport): void {
  window.inbetweenBench = {
    load: (n) => {
      editor.load(viewportScene(n));
      editor.setShowKeyframes('all');
    },
    // With render = false nothing is drawn, so the software rasteriser (SwiftShader, on the same
    // two cores) does not compete with the page's JS: the figures are the editor's own cost.
    measure: (frames, render = true) => new Promise((resolve) => {
      const WARM = 5;
      const times: number[] = [];
      let spans = spanTotals();
      editor.play();
      const step = () => {
        if (times.length === WARM) { spans.take(); spans = spanTotals(); }
        const t0 = performance.now();
        if (render) editor.frame(t0);
        else editor.advance(t0);
        times.push(performance.now() - t0);
        if (times.length < frames + WARM) {
          requestAnimationFrame(step);
          return;
        }
        editor.pause();
        const totals = spans.take();
        const info = viewport.renderer.info.render;
        const measured = times.slice(WARM);
        const n = measured.length;
        const mean = measured.reduce((x, y) => x + y, 0) / n;
        const sorted = measured.sort((x, y) => x - y);
        const evaluateMs = (totals.get(FRAME_SPANS.evaluate) ?? 0) / n;
        const renderMs = (totals.get(FRAME_SPANS.render) ?? 0) / n;
        resolve({
          objects: editor.doc.objects.length, frames: n, jsMsPerFrame: mean,
          jsMsPerFrameP95: sorted[Math.floor(n * 0.95)] ?? mean,
          evaluateMs, renderMs, otherMs: mean - evaluateMs - renderMs,
          drawCalls: info.calls, triangles: info.triangles,
        });
      };
      requestAnimationFrame(step);
    }),
    // Objects of 3 keys: preparing 100,000 of 8 on the page would take minutes on a slow machine,
    // and what an edit of one object costs should not depend on the others' keys.
    edits: async (n, rounds, load = true) => {
      if (load) {
        editor.load(viewportScene(n, 3));
        editor.setShowKeyframes('active');
      }
      const costs = { add: [] as number[], delete: [] as number[], rename: [] as number[], undo: [] as number[], redo: [] as number[], diff: [] as number[] };
      // The autosave gets each edit's splice from the store (file-session.ts) and diffs with it.
      let splice: ListSplice | undefined;
      const unsubscribe = editor.store.subscribe((_d, _p, s) => { splice = s; });
      const timed = (into: number[], run: () => void) => {
        const before = editor.doc.objects;
        splice = undefined;
        const t0 = performance.now();
        run();
        into.push(performance.now() - t0);
        const t1 = performance.now();
        diffObjects(before, editor.doc.objects, splice);
        costs.diff.push(performance.now() - t1);
      };
      const settle = () => new Promise((resolve) => setTimeout(resolve, 0));
      for (let r = 0; r < rounds; r++) {
        timed(costs.add, () => editor.addObject('cube'));
        await settle();
        timed(costs.rename, () => editor.renameObject(editor.doc.objects.length - 1, `Renamed ${r}`));
        await settle();
        timed(costs.undo, () => editor.undo()); // the rename
        await settle();
        timed(costs.delete, () => editor.deleteObject(Math.floor(n / 2)));
        await settle();
        timed(costs.undo, () => editor.undo()); // the delete: the object comes back in its place
        await settle();
        timed(costs.redo, () => editor.redo());
        await settle();
        timed(costs.undo, () => editor.undo());
        await settle();
      }
      unsubscribe();
      const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)] ?? NaN; };
      return {
        objects: n, rounds, addMs: median(costs.add), deleteMs: median(costs.delete), renameMs: median(costs.rename),
        undoMs: median(costs.undo), redoMs: median(costs.redo), autosaveDiffMs: median(costs.diff),
      };
    },
    workAhead: () => (editor.aheadRequests === undefined ? undefined : { ...editor.aheadRequests.counts, found: editor.motion.piecesFoundAhead }),
    advance: (frames) => new Promise((resolve) => {
      let left = frames;
      const step = (now: number) => {
        editor.advance(now);
        if (--left > 0) requestAnimationFrame(step);
        else resolve();
      };
      requestAnimationFrame(step);
    }),
    rebuilds: (edits) => {
      editor.selectObject(0);
      const count = (run: () => void) => {
        const observer = new PerformanceObserver(() => undefined);
        observer.observe({ type: 'measure' });
        run();
        const n = observer.takeRecords().filter((e) => e.name === REBUILD_KEYS).length;
        observer.disconnect();
        return n;
      };
      // Values that differ from the one before each time, so every call changes the document.
      const speed = editor.doc.objects[0]?.keyframes[editor.currentKey]?.speed ?? 1;
      const typed = count(() => {
        for (let i = 0; i < edits; i++) editor.setKeyField('speed', i % 2 === 0 ? speed + 0.5 : speed);
      });
      const moved = count(() => {
        for (let i = 0; i < edits; i++) editor.previewKeyField('speed', speed + (i + 1) / edits);
        editor.commitKeyField();
      });
      return { objects: editor.doc.objects.length, edits, rebuildsPerEdit: typed / edits, moves: edits, rebuildsPerMove: moved / edits };
    },
    pick: (probes) => {
      const canvas = viewport.renderer.domElement;
      const w = canvas.clientWidth, h = canvas.clientHeight;
      let seed = 777;
      const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
      const points = Array.from({ length: probes }, () => [rnd() * w, rnd() * h] as const);
      editor.seek(editor.durationSec / 3);
      viewport.probe(0, 0); // builds the trees
      const ours: number[] = [];
      let t0 = performance.now();
      for (const [x, y] of points) {
        const hit = viewport.probe(x, y);
        ours.push(hit.kind === 'object' ? hit.index : -1);
      }
      const pickMs = (performance.now() - t0) / probes;
      // Moving: a new playhead before each probe, so every probe refits the object tree.
      let moving = 0;
      for (let i = 0; i < probes; i++) {
        editor.seek((editor.durationSec * i) / probes);
        const [x, y] = points[i] as readonly [number, number];
        const p0 = performance.now();
        viewport.probe(x, y);
        moving += performance.now() - p0;
      }
      editor.seek(editor.durationSec / 3);
      viewport.probe(0, 0);
      const raycaster = new Raycaster();
      const ndc = new Vector2();
      const theirs: number[] = [];
      t0 = performance.now();
      for (const [x, y] of points) {
        ndc.set((x / w) * 2 - 1, -(y / h) * 2 + 1);
        raycaster.setFromCamera(ndc, viewport.camera);
        let best = -1, bestDistance = Infinity;
        for (const mesh of viewport.instanceMeshes) {
          if (mesh.count === 0) continue;
          mesh.boundingSphere = null; // the instances move, so their bounds are stale
          for (const hit of raycaster.intersectObject(mesh, false)) {
            if (hit.instanceId !== undefined && hit.distance < bestDistance) {
              bestDistance = hit.distance;
              best = viewport.objectIndexOf(mesh, hit.instanceId);
            }
          }
        }
        theirs.push(best);
      }
      const threeRaycastMs = (performance.now() - t0) / probes;
      // Ours answers a marker before an object behind it; those probes count as agreeing.
      let agree = 0;
      points.forEach(([x, y], i) => {
        if (ours[i] === theirs[i] || viewport.probe(x, y).kind === 'marker') agree++;
      });
      return { objects: editor.doc.objects.length, probes, pickMs, pickMovingMs: moving / probes, threeRaycastMs, agree };
    },
  };
}
