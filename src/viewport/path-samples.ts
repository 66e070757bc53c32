// The path overlay's sampling, without three.js: how many points per segment a scene gets, and the
// points and line indices of a run of objects. The overlay layer samples on the page after an
// edit; the loading worker (io/load-pipeline.ts) samples a whole opened scene off the page and
// hands the buffers over (OverlayLayer.offerPaths), so the two must agree: both use this.
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { samplePath, segmentCount } from '../core/motion/query.ts';

/** Fewer samples per segment for huge scenes keeps the buffer (and the rebuild after an edit) small. */
export function samplesPerSegment(objectCount: number): number {
  return objectCount > 20000 ? 4 : objectCount > 2000 ? 6 : objectCount > 200 ? 12 : 24;
}

/** Points a path of `keyCount` keys takes in the buffer (none for a single key). */
export function pathPoints(keyCount: number, samples: number): number {
  return keyCount > 1 ? (keyCount - 1) * samples + 1 : 0;
}

/**
 * Samples the paths of `motions` into positions (xyz per point, from point `firstPoint` of the
 * whole buffer on) and line-segment indices (two per segment, numbered in the whole buffer).
 * Returns the points and index entries written.
 */
export function samplePaths(
  motions: readonly PreparedMotion[], samples: number, firstPoint: number,
  positions: Float32Array, positionOffset: number, index: Uint32Array, indexOffset: number,
): { points: number; indices: number } {
  let p = 0, e = indexOffset;
  for (const m of motions) {
    if (segmentCount(m) === 0) continue;
    const written = samplePath(m, samples, positions, positionOffset + p * 3);
    const base = firstPoint + p;
    for (let k = 0; k < written - 1; k++) {
      index[e++] = base + k;
      index[e++] = base + k + 1;
    }
    p += written;
  }
  return { points: p, indices: e - indexOffset };
}
