// Paths sampled off the page (the loading worker) are taken as they are, and only for the motions
// they were sampled from.
import type { BufferAttribute } from 'three';
import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../test-support/arbitraries.ts';
import type { ObjectId, SceneObject } from '../core/model/types.ts';
import { listSplice } from '../core/model/list-splice.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { OverlayLayer } from './overlays.ts';
import { pathPoints, samplePaths, samplesPerSegment } from './path-samples.ts';

const objects: SceneObject[] = [
  { ...makeObject([key([0, 0, 0]), key([4, 1, 0]), key([4, 2, 5])]), id: 'a' as ObjectId },
  { ...makeObject([key([1, 1, 1])]), id: 'b' as ObjectId },
  { ...makeObject([key([0, 0, 0]), key([0, 3, 0])], 'linear'), id: 'c' as ObjectId },
];

function sampled(motion: SceneMotion) {
  const s = samplesPerSegment(motion.count);
  const motions = Array.from({ length: motion.count }, (_, i) => motion.motion(i));
  let points = 0, lines = 0;
  for (const m of motions) { points += pathPoints(m.keyCount, s); lines += 2 * (m.keyCount - 1) * s; }
  const positions = new Float32Array(points * 3), index = new Uint32Array(lines);
  samplePaths(motions, s, 0, positions, 0, index, 0);
  return { motions, samples: s, positions, index };
}

const buffers = (layer: OverlayLayer) => {
  const g = layer.paths.geometry;
  return { positions: (g.getAttribute('position') as BufferAttribute).array, index: g.getIndex()!.array, range: g.drawRange.count };
};

describe('OverlayLayer.offerPaths', () => {
  it('takes buffers sampled for exactly these motions, and draws what sampling here draws', () => {
    const motion = new SceneMotion(objects);
    const here = new OverlayLayer();
    here.rebuildPaths(motion);
    const offer = sampled(motion);
    const taken = new OverlayLayer();
    taken.offerPaths(offer);
    taken.rebuildPaths(motion);
    const t = buffers(taken), h = buffers(here);
    expect(t.positions).toBe(offer.positions);
    expect(t.index).toBe(offer.index);
    expect(t.range).toBe(h.range);
    expect(Array.from(t.positions)).toEqual(Array.from(h.positions.slice(0, t.positions.length)));
    expect(Array.from(t.index)).toEqual(Array.from(h.index.slice(0, t.index.length)));
    // The selected path is a range of the same buffers, wherever they came from.
    taken.selectPath(0);
    here.selectPath(0);
    expect(taken.selectedPath.geometry.drawRange).toEqual(here.selectedPath.geometry.drawRange);
  });

  it('ignores an offer for other motions and samples instead', () => {
    const motion = new SceneMotion(objects);
    const offer = sampled(new SceneMotion(objects)); // same content, other preparations
    const layer = new OverlayLayer();
    layer.offerPaths(offer);
    layer.rebuildPaths(motion);
    expect(buffers(layer).positions).not.toBe(offer.positions);
  });
});

describe('an offer at an open that replaces a scene', () => {
  it('survives the splice the view tries first, so the rebuild takes it instead of sampling again', () => {
    const layer = new OverlayLayer();
    const before = new SceneMotion(objects.slice(0, 1));
    layer.rebuildPaths(before);
    const after = new SceneMotion(objects);
    const offer = sampled(after);
    layer.offerPaths(offer);
    // What Viewport.setScene does for a structural change: a splice first, a rebuild if it declines.
    const spliced = layer.splicePaths(after, listSplice(objects.slice(0, 1), objects));
    expect(spliced).toBe(false);
    layer.rebuildPaths(after);
    expect(buffers(layer).positions).toBe(offer.positions);
    expect(buffers(layer).index).toBe(offer.index);
  });

  it('survives the in-place update the view tries when the new scene has the old ids and types (a file opened over itself)', () => {
    // More changed objects than an in-place update takes, all with the old ids and types: the
    // view calls updatePaths with every index (a change that is not structural), which declines.
    const many = Array.from({ length: 80 }, (_, i) => ({ ...objects[i % objects.length]!, id: `m${i}` as ObjectId }));
    const layer = new OverlayLayer();
    layer.rebuildPaths(new SceneMotion(many));
    const reopened = many.map((o) => ({ ...o }));
    const after = new SceneMotion(reopened);
    const offer = sampled(after);
    layer.offerPaths(offer);
    expect(layer.updatePaths(after, reopened.map((_, i) => i))).toBe(false);
    layer.rebuildPaths(after);
    expect(buffers(layer).positions).toBe(offer.positions);
    expect(buffers(layer).index).toBe(offer.index);
  });

  it('is dropped by an edit the view updates in place (it was for a whole new scene)', () => {
    const layer = new OverlayLayer();
    const motion = new SceneMotion(objects);
    layer.rebuildPaths(motion);
    // For these very motions, so a rebuild would take it if it were still offered.
    const offer = sampled(motion);
    layer.offerPaths(offer);
    expect(layer.updatePaths(motion, [0])).toBe(true);
    layer.rebuildPaths(motion);
    expect(buffers(layer).positions).not.toBe(offer.positions);
  });
});
