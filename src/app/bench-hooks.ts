// Only with ?bench in the address: what `npm run bench:viewport` needs to measure the frame.
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { Keyframe, PrimitiveType, SceneObject } from '../core/model/types.ts';
import type { Editor } from './editor.ts';

const TYPES: readonly PrimitiveType[] = ['cube', 'sphere', 'cone'];

export interface BenchResult {
  objects: number;
  frames: number;
  jsMsPerFrame: number;
  jsMsPerFrameP95: number;
  /** Of which: evaluating the poses and writing the instance matrices. */
  updateMs: number;
  /** Of which: three.js' render call (scene traversal, uniform and buffer uploads, GL calls). */
  renderMs: number;
  drawCalls: number;
  triangles: number;
}

declare global {
  interface Window {
    inbetweenBench?: { load(n: number): void; measure(frames: number): Promise<BenchResult> };
  }
}

/** n objects of 8 catmull-rom keys with varied speeds, spread over the grid. */
function benchScene(n: number) {
  const objects: SceneObject[] = [];
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let i = 0; i < n; i++) {
    const keys: Keyframe[] = [];
    const cx = rnd() * 90 - 45, cz = rnd() * 90 - 45;
    for (let k = 0; k < 8; k++) {
      keys.push({ ...defaultKeyframe([cx + rnd() * 10 - 5, rnd() * 8, cz + rnd() * 10 - 5]), speed: 1 + rnd() * 9, rotation: [0, k * 45, 0] });
    }
    objects.push(createObject(TYPES[i % 3] as PrimitiveType, `o-${i}`, `Object ${i}`, keys));
  }
  return createScene(objects);
}

export function installBenchHooks(editor: Editor): void {
  window.inbetweenBench = {
    load: (n) => {
      editor.load(benchScene(n));
      editor.setShowKeyframes('all');
    },
    measure: (frames) => new Promise((resolve) => {
      const times: number[] = [];
      const viewport = editor.viewport;
      const render = viewport.frame.bind(viewport);
      let renderMs = 0;
      viewport.frame = () => {
        const r0 = performance.now();
        const drawn = render();
        renderMs += performance.now() - r0;
        return drawn;
      };
      editor.play();
      const step = () => {
        const t0 = performance.now();
        editor.frame(t0);
        times.push(performance.now() - t0);
        if (times.length === 5) renderMs = 0;
        if (times.length < frames) requestAnimationFrame(step);
        else {
          editor.pause();
          viewport.frame = render;
          const info = editor.viewport.renderer.info.render;
          const sorted = times.slice(5).sort((a, b) => a - b);
          const mean = sorted.reduce((a, b) => a + b, 0) / sorted.length;
          resolve({
            objects: editor.doc.objects.length, frames: sorted.length, jsMsPerFrame: mean,
            jsMsPerFrameP95: sorted[Math.floor(sorted.length * 0.95)] ?? mean,
            updateMs: mean - renderMs / sorted.length, renderMs: renderMs / sorted.length,
            drawCalls: info.calls, triangles: info.triangles,
          });
        }
      };
      requestAnimationFrame(step);
    }),
  };
}
