// Adding or deleting an object samples only that object's path: the shared buffers then draw
// exactly the lines a full rebuild draws, and the selected path is still that object's lines.
import type { BufferAttribute } from 'three';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import { listSplice } from '../core/model/list-splice.ts';
import type { SceneObject } from '../core/model/types.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { OverlayLayer } from './overlays.ts';

const make = (i: number, keys = 2 + (i % 3)): SceneObject =>
  makeObject(Array.from({ length: keys }, (_, k) => key([i + k * 3, k % 2, i % 5 + k])), i % 2 ? 'linear' : 'catmull-rom', 'euler', `o${i}`);

/** The non-degenerate lines of a range of the index buffer, as point pairs (order-free). */
function lines(layer: OverlayLayer, geometry = layer.paths.geometry): string[] {
  const pos = (layer.paths.geometry.getAttribute('position') as BufferAttribute).array;
  const idx = layer.paths.geometry.getIndex()!.array;
  const { start, count } = geometry.drawRange;
  const out: string[] = [];
  const p = (i: number) => `${pos[i * 3]},${pos[i * 3 + 1]},${pos[i * 3 + 2]}`;
  for (let e = start; e < start + Math.min(count, idx.length - start); e += 2) {
    if (idx[e] !== idx[e + 1]) out.push(`${p(idx[e]!)}-${p(idx[e + 1]!)}`);
  }
  return out.sort();
}

describe('OverlayLayer.splicePaths', () => {
  it('after adding and deleting objects draws what sampling every path draws, without sampling them', () => {
    let list = Array.from({ length: 30 }, (_, i) => make(i));
    const motion = new SceneMotion(list);
    const layer = new OverlayLayer();
    layer.rebuildPaths(motion);
    let spliced = 0;
    let seed = 3;
    const rnd = (n: number) => ((seed = (seed * 1103515245 + 12345) % 2147483648) % n);
    for (let step = 0; step < 60; step++) {
      const before = list;
      const at = rnd(list.length + 1);
      list = rnd(2) === 0 || list.length < 5 ? [...list.slice(0, at), make(100 + step), ...list.slice(at)] : list.filter((_, i) => i !== at % list.length);
      motion.sync(list);
      if (layer.splicePaths(motion, listSplice(before, list))) spliced++;
      else layer.rebuildPaths(motion);
      const fresh = new OverlayLayer();
      fresh.rebuildPaths(motion);
      expect(lines(layer)).toEqual(lines(fresh));
      const sel = rnd(list.length);
      layer.selectPath(sel);
      fresh.selectPath(sel);
      expect(lines(layer, layer.selectedPath.geometry)).toEqual(lines(fresh, fresh.selectedPath.geometry));
    }
    // Most edits only touched their own object's lines; the others packed the buffers again.
    expect(spliced).toBeGreaterThan(40);
  });

  it('sends only the added path to the GPU once the buffers are there', () => {
    const list = Array.from({ length: 50 }, (_, i) => make(i));
    const motion = new SceneMotion(list);
    const layer = new OverlayLayer();
    layer.rebuildPaths(motion);
    const positions = layer.paths.geometry.getAttribute('position') as BufferAttribute;
    positions.onUploadCallback(); // what the renderer does after sending the whole buffer
    (layer.paths.geometry.getIndex() as BufferAttribute).onUploadCallback();
    positions.clearUpdateRanges();
    const added = make(500, 4);
    const next = [...list.slice(0, 20), added, ...list.slice(20)];
    motion.sync(next);
    expect(layer.splicePaths(motion, listSplice(list, next))).toBe(true);
    expect(layer.paths.geometry.getAttribute('position')).toBe(positions);
    const sent = positions.updateRanges.reduce((n, r) => n + r.count, 0);
    expect(sent).toBe((3 * 24 + 1) * 3); // 3 segments of 24 samples and the last key, xyz each
  });

  it('refuses a long run and a change of the sample count, so a rebuild does those', () => {
    const list = Array.from({ length: 150 }, (_, i) => make(i));
    const motion = new SceneMotion(list.slice(0, 10));
    const layer = new OverlayLayer();
    layer.rebuildPaths(motion);
    motion.sync(list);
    expect(layer.splicePaths(motion, listSplice(list.slice(0, 10), list))).toBe(false);
    const big = Array.from({ length: 200 }, (_, i) => make(i));
    motion.sync(big);
    layer.rebuildPaths(motion);
    const more = [...big, make(999)]; // 201 objects: 12 samples per segment instead of 24
    motion.sync(more);
    expect(layer.splicePaths(motion, listSplice(big, more))).toBe(false);
  });
});
