// Paths, keyframe markers and tangent lines, each one shared buffer for all objects, so their draw
// calls do not grow with the scene. Paths come from the engine's own motion (samplePath), so what
// is drawn is what plays.
import {
  BufferAttribute, BufferGeometry, DynamicDrawUsage, LineBasicMaterial, LineSegments, Points, PointsMaterial,
} from 'three';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { KEY_STRIDE } from '../core/motion/prepared-motion.ts';
import { keyTangent, samplePath, segmentCount } from '../core/motion/query.ts';
import { samplePathValues, valueRange } from '../core/motion/path-values.ts';
import type { SceneMotion } from '../core/motion/scene-motion.ts';
import type { ListSplice } from '../core/model/list-splice.ts';
import { CURRENT_KEY_COLOR, MARKER_COLOR, PATH_COLOR, SELECTED_PATH_COLOR, TANGENT_COLOR } from './colors.ts';
import { rampColor, rampPosition } from './path-colors.ts';
import { pathPoints, samplePaths, samplesPerSegment } from './path-samples.ts';
import type { PathColoring } from './view-session.ts';

export type ShowKeyframes = 'active' | 'all' | 'none';

/**
 * Paths sampled elsewhere (the loading worker, with path-samples.ts) for exactly these motions:
 * `positions` and `index` become the path buffers as they are.
 */
export interface SampledPaths {
  readonly motions: readonly PreparedMotion[];
  readonly samples: number;
  readonly positions: Float32Array;
  readonly index: Uint32Array;
}

function growable(itemSize: number): BufferAttribute {
  const a = new BufferAttribute(new Float32Array(itemSize * 64), itemSize);
  a.setUsage(DynamicDrawUsage);
  return a;
}

/** A larger copy of `attr` (room for at least `numbers`, twice that); the whole of it is uploaded once. */
function grownAttribute(attr: BufferAttribute, numbers: number, itemSize: number): BufferAttribute {
  const old = attr.array as Float32Array | Uint32Array;
  const array = old instanceof Float32Array ? new Float32Array(numbers * 2) : new Uint32Array(numbers * 2);
  array.set(old);
  const next = new BufferAttribute(array, itemSize);
  next.setUsage(DynamicDrawUsage);
  return next;
}

function ensure(geometry: BufferGeometry, name: string, items: number, itemSize: number): Float32Array {
  const attr = geometry.getAttribute(name) as BufferAttribute;
  if (attr.count >= items) return attr.array as Float32Array;
  const next = new BufferAttribute(new Float32Array(Math.max(items * 2, 64) * itemSize), itemSize);
  next.setUsage(DynamicDrawUsage);
  geometry.setAttribute(name, next);
  return next.array as Float32Array;
}

export class OverlayLayer {
  readonly paths: LineSegments;
  readonly selectedPath: LineSegments;
  readonly markers: Points;
  readonly currentKey: Points;
  readonly tangents: LineSegments;
  private pathStart = new Uint32Array(0); // first index-buffer entry of object i's path
  private pathCount = new Uint32Array(0);
  private pointStart = new Uint32Array(0); // first point of object i's path in the position buffer
  private pointCount = new Uint32Array(0);
  private samples = 0;
  /** Objects laid out, points and index entries in use (the draw range), and of those entries the ones in holes. */
  private laidOut = 0;
  private pointsUsed = 0;
  private indicesUsed = 0;
  private holeIndices = 0;
  /**
   * Path attributes whose whole content is still to be uploaded: three uploads only the update
   * ranges when there are any, so a range added then would leave the rest of the buffer unsent.
   */
  private readonly wholePending = new WeakSet<BufferAttribute>();
  private readonly tangent = new Float64Array(3);
  /** Per marker: the object and key it stands for (for picking). */
  private markerObject = new Uint32Array(0);
  private markerKey = new Uint32Array(0);
  private markerTotal = 0;
  /** Counts marker rebuilds, so the picker knows when to rebuild its index. */
  markerVersion = 0;
  private offered: SampledPaths | undefined;
  /** View ▸ Colour paths by: the value at each path point (laid out as the positions) and its range. */
  private coloring: PathColoring = 'none';
  private values = new Float32Array(0);
  private range = { min: 0, max: 0 };

  constructor() {
    const pathGeometry = new BufferGeometry();
    pathGeometry.setAttribute('position', growable(3));
    pathGeometry.setIndex(new BufferAttribute(new Uint32Array(128), 1));
    this.paths = new LineSegments(pathGeometry, new LineBasicMaterial({ color: PATH_COLOR, transparent: true, opacity: 0.75 }));
    this.paths.name = 'paths';

    // Shares the path buffers and draws only the selected object's range.
    const selected = new BufferGeometry();
    // Transparent like the other paths, so it is drawn after them and stays on top.
    this.selectedPath = new LineSegments(selected, new LineBasicMaterial({ color: SELECTED_PATH_COLOR, transparent: true }));
    this.selectedPath.name = 'selected-path';
    this.selectedPath.renderOrder = 2;

    const markerGeometry = new BufferGeometry();
    markerGeometry.setAttribute('position', growable(3));
    this.markers = new Points(markerGeometry, new PointsMaterial({ color: MARKER_COLOR, size: 7, sizeAttenuation: false }));
    this.markers.name = 'markers';

    const currentGeometry = new BufferGeometry();
    currentGeometry.setAttribute('position', growable(3));
    this.currentKey = new Points(currentGeometry, new PointsMaterial({ color: CURRENT_KEY_COLOR, size: 13, sizeAttenuation: false, depthTest: false }));
    this.currentKey.name = 'current-key';
    this.currentKey.renderOrder = 3;

    const tangentGeometry = new BufferGeometry();
    tangentGeometry.setAttribute('position', growable(3));
    this.tangents = new LineSegments(tangentGeometry, new LineBasicMaterial({ color: TANGENT_COLOR }));
    this.tangents.name = 'tangents';

    for (const o of [this.paths, this.selectedPath, this.markers, this.currentKey, this.tangents]) o.frustumCulled = false;
  }

  /** The next rebuildPaths takes these buffers instead of sampling, if they are for its motions. */
  offerPaths(paths: SampledPaths): void {
    this.offered = paths;
  }

  /** Re-samples every path from the prepared motion into the shared line buffer. */
  rebuildPaths(motion: SceneMotion): void {
    const offered = this.offered;
    this.offered = undefined;
    if (offered && this.takePaths(motion, offered)) return;
    const n = motion.count;
    const s = samplesPerSegment(n);
    const { points, indices } = this.layout(motion, s);
    const geometry = this.paths.geometry;
    const pos = ensure(geometry, 'position', points, 3);
    let index = geometry.getIndex() as BufferAttribute;
    if (index.count < indices) {
      index = new BufferAttribute(new Uint32Array(Math.max(indices * 2, 128)), 1);
      geometry.setIndex(index);
    }
    // The same sampling the loading worker does (path-samples.ts), so the two always agree.
    samplePaths(Array.from({ length: n }, (_, i) => motion.motion(i)), s, 0, pos, 0, index.array as Uint32Array, 0);
    // The whole buffers go up, not only the last edit's ranges.
    this.uploadWhole(geometry.getAttribute('position') as BufferAttribute);
    this.uploadWhole(index);
    geometry.setDrawRange(0, indices);
    const sel = this.selectedPath.geometry;
    sel.setAttribute('position', geometry.getAttribute('position'));
    sel.setIndex(index);
    this.recolor(motion, undefined);
  }

  /**
   * Where each object's path goes in the shared buffers at `s` samples per segment (its first
   * point and index entry, and how many); returns the totals.
   */
  private layout(motion: SceneMotion, s: number): { points: number; indices: number } {
    const n = motion.count;
    if (this.pathStart.length < n) {
      this.pathStart = new Uint32Array(n * 2);
      this.pathCount = new Uint32Array(n * 2);
      this.pointStart = new Uint32Array(n * 2);
      this.pointCount = new Uint32Array(n * 2);
    }
    let p = 0, e = 0;
    for (let i = 0; i < n; i++) {
      const segs = segmentCount(motion.motion(i));
      const points = pathPoints(segs + 1, s);
      this.pathStart[i] = e;
      this.pointStart[i] = p;
      this.pointCount[i] = points;
      this.pathCount[i] = segs * s * 2;
      p += points;
      e += segs * s * 2;
    }
    this.samples = s;
    this.laidOut = n;
    this.pointsUsed = p;
    this.indicesUsed = e;
    this.holeIndices = 0;
    return { points: p, indices: e };
  }

  /** Uses paths sampled elsewhere when they were sampled from exactly `motion`'s objects; else false. */
  private takePaths(motion: SceneMotion, offered: SampledPaths): boolean {
    const n = motion.count;
    const s = offered.samples;
    if (offered.motions.length !== n || s !== samplesPerSegment(n)) return false;
    for (let i = 0; i < n; i++) if (offered.motions[i] !== motion.motion(i)) return false;
    const { points, indices } = this.layout(motion, s);
    if (points * 3 !== offered.positions.length || indices !== offered.index.length) return false;
    const geometry = this.paths.geometry;
    const positions = new BufferAttribute(offered.positions, 3);
    positions.setUsage(DynamicDrawUsage);
    geometry.setAttribute('position', positions);
    const index = new BufferAttribute(offered.index, 1);
    geometry.setIndex(index);
    this.uploadWhole(positions);
    this.uploadWhole(index);
    geometry.setDrawRange(0, indices);
    const sel = this.selectedPath.geometry;
    sel.setAttribute('position', positions);
    sel.setIndex(index);
    this.recolor(motion, undefined);
    return true;
  }

  /**
   * Re-samples only the paths of the objects that changed, in place, when their number of keys
   * did not change (an edit of a key's values); returns false when a full rebuild is needed.
   */
  updatePaths(motion: SceneMotion, changed: readonly number[]): boolean {
    // Declined, an offer stays for the rebuild that follows (which takes it only if it is for these
    // very motions): a file opened over a scene of the same ids and types is every object changed,
    // and dropping the offer here had the page sample 100,000 paths again (~150 ms in the swap).
    if (changed.length > 64 || motion.count > this.pointStart.length) return false;
    for (const i of changed) {
      const segs = segmentCount(motion.motion(i));
      if ((segs > 0 ? segs * this.samples + 1 : 0) !== this.pointCount[i]) return false;
    }
    this.offered = undefined; // an offer is for a whole new scene, never for an edit
    const attr = this.paths.geometry.getAttribute('position') as BufferAttribute;
    const pos = attr.array as Float32Array;
    for (const i of changed) {
      const count = this.pointCount[i]!;
      if (count === 0) continue;
      const start = this.pointStart[i]!;
      samplePath(motion.motion(i), this.samples, pos, start * 3);
      this.uploadRange(attr, start * 3, count * 3);
    }
    this.recolor(motion, changed);
    return true;
  }

  /**
   * Objects were added or removed as one run (listSplice): instead of sampling every path again
   * (140–200 ms at 100,000 objects), a removed object's lines become degenerate (a hole, no
   * fragments) and an added object's path is sampled onto the end of the buffers, so an object's
   * lines stay one range (the selected path) but the buffers are no longer in document order.
   * Only the touched ranges are uploaded. Returns false where a full rebuild is needed: a long
   * run, another sample count, or holes making up half the buffer (the rebuild packs it again).
   */
  splicePaths(motion: SceneMotion, splice: ListSplice): boolean {
    // Paths offered for a whole new scene (an open): the rebuild that follows takes them. Dropping
    // the offer here had the page sample 100,000 paths again (~200 ms) right after the worker did.
    if (this.offered !== undefined) return false;
    // Coloured paths keep a colour per point in document order: those are rebuilt whole.
    if (this.coloring !== 'none') return false;
    const { head, removed, inserted } = splice;
    const n = motion.count;
    const old = this.laidOut;
    if (removed > 64 || inserted > 64 || old !== head + removed + splice.tail || n !== head + inserted + splice.tail) return false;
    if (samplesPerSegment(n) !== this.samples) return false;
    const s = this.samples;
    let addPoints = 0, addIndices = 0, holes = this.holeIndices;
    for (let i = head; i < head + removed; i++) holes += this.pathCount[i] as number;
    for (let i = head; i < head + inserted; i++) {
      const segs = segmentCount(motion.motion(i));
      addPoints += pathPoints(segs + 1, s);
      addIndices += segs * s * 2;
    }
    if (holes * 2 > this.indicesUsed + addIndices) return false;
    const geometry = this.paths.geometry;
    let positions = geometry.getAttribute('position') as BufferAttribute;
    let index = geometry.getIndex() as BufferAttribute;
    const grown = positions.count < this.pointsUsed + addPoints || index.count < this.indicesUsed + addIndices;
    if (positions.count < this.pointsUsed + addPoints) {
      positions = grownAttribute(positions, (this.pointsUsed + addPoints) * 3, 3);
      geometry.setAttribute('position', positions);
    }
    if (index.count < this.indicesUsed + addIndices) {
      index = grownAttribute(index, this.indicesUsed + addIndices, 1);
      geometry.setIndex(index);
    }
    const pos = positions.array as Float32Array, idx = index.array as Uint32Array;
    if (grown) { this.uploadWhole(positions); this.uploadWhole(index); }
    for (let i = head; i < head + removed; i++) {
      const e = this.pathStart[i] as number, count = this.pathCount[i] as number;
      if (count === 0) continue;
      idx.fill(idx[e] as number, e, e + count);
      this.uploadRange(index, e, count);
    }
    this.holeIndices = holes;
    // The per-object tables after the run move to their new places.
    if (this.pathStart.length < n) this.growTables(n);
    for (const table of [this.pathStart, this.pathCount, this.pointStart, this.pointCount]) table.copyWithin(head + inserted, head + removed, old);
    let p = this.pointsUsed, e = this.indicesUsed;
    for (let i = head; i < head + inserted; i++) {
      const m = motion.motion(i);
      const segs = segmentCount(m);
      const points = pathPoints(segs + 1, s);
      this.pointStart[i] = p;
      this.pointCount[i] = points;
      this.pathStart[i] = e;
      this.pathCount[i] = segs * s * 2;
      if (points === 0) continue;
      samplePath(m, s, pos, p * 3);
      for (let k = 0; k < points - 1; k++) { idx[e++] = p + k; idx[e++] = p + k + 1; }
      this.uploadRange(positions, p * 3, points * 3);
      this.uploadRange(index, this.pathStart[i] as number, segs * s * 2);
      p += points;
    }
    this.pointsUsed = p;
    this.indicesUsed = e;
    this.laidOut = n;
    geometry.setDrawRange(0, e);
    const sel = this.selectedPath.geometry;
    sel.setAttribute('position', positions);
    sel.setIndex(index);
    return true;
  }

  /** The whole attribute goes up at the next draw (until then, ranges are not needed). */
  private uploadWhole(attr: BufferAttribute): void {
    attr.clearUpdateRanges();
    this.wholePending.add(attr);
    attr.onUpload(() => { this.wholePending.delete(attr); });
    attr.needsUpdate = true;
  }

  private uploadRange(attr: BufferAttribute, start: number, count: number): void {
    if (!this.wholePending.has(attr)) attr.addUpdateRange(start, count);
    attr.needsUpdate = true;
  }

  private growTables(n: number): void {
    const grow = (a: Uint32Array) => { const b = new Uint32Array(n * 2); b.set(a); return b; };
    this.pathStart = grow(this.pathStart);
    this.pathCount = grow(this.pathCount);
    this.pointStart = grow(this.pointStart);
    this.pointCount = grow(this.pointCount);
  }

  /** View ▸ Colour paths by: every path coloured by the engine's speed or acceleration, or in one colour. */
  setColoring(motion: SceneMotion | undefined, by: PathColoring): void {
    if (by === this.coloring) return;
    this.coloring = by;
    const on = by !== 'none';
    const paths = this.paths.material as LineBasicMaterial, selected = this.selectedPath.material as LineBasicMaterial;
    paths.vertexColors = selected.vertexColors = on;
    paths.color.set(on ? 0xffffff : PATH_COLOR);
    selected.color.set(on ? 0xffffff : SELECTED_PATH_COLOR);
    paths.needsUpdate = selected.needsUpdate = true;
    if (!on) {
      this.values = new Float32Array(0);
      this.range = { min: 0, max: 0 };
      return;
    }
    if (motion) this.recolor(motion, undefined);
  }

  /** The range the legend shows: the smallest and largest value on any path. */
  get colorRange(): { readonly min: number; readonly max: number } {
    return this.range;
  }

  /**
   * The values of the `changed` objects' paths (all when undefined) from the engine, then every
   * point's colour from the range over all paths (an edit can move the range).
   */
  private recolor(motion: SceneMotion, changed: readonly number[] | undefined): void {
    const by = this.coloring;
    if (by === 'none') return;
    const geometry = this.paths.geometry;
    const points = (geometry.getAttribute('position') as BufferAttribute).count;
    const fresh = changed === undefined || this.values.length !== points;
    if (fresh) this.values = new Float32Array(points);
    const n = motion.count;
    const sample = (i: number) => {
      if ((this.pointCount[i] ?? 0) > 0) samplePathValues(motion.motion(i), this.samples, by, this.values, this.pointStart[i] as number);
    };
    if (fresh) for (let i = 0; i < n; i++) sample(i);
    else for (const i of changed) sample(i);
    let used = 0;
    for (let i = 0; i < n; i++) used = Math.max(used, (this.pointStart[i] ?? 0) + (this.pointCount[i] ?? 0));
    const was = this.range;
    this.range = valueRange(this.values, 0, used);
    let color = geometry.getAttribute('color') as BufferAttribute | undefined;
    const { min, max } = this.range;
    if (color && color.count === points && !fresh && min === was.min && max === was.max) {
      // The same range: only the edited paths change colour.
      const rgb = color.array as Float32Array;
      for (const i of changed) {
        const start = this.pointStart[i] as number, count = this.pointCount[i] as number;
        for (let p = start; p < start + count; p++) rampColor(rampPosition(this.values[p]!, min, max), rgb, p * 3);
        color.addUpdateRange(start * 3, count * 3);
      }
      color.needsUpdate = true;
      return;
    }
    if (!color || color.count !== points) {
      color = new BufferAttribute(new Float32Array(points * 3), 3);
      color.setUsage(DynamicDrawUsage);
      geometry.setAttribute('color', color);
      this.selectedPath.geometry.setAttribute('color', color);
    }
    const rgb = color.array as Float32Array;
    for (let p = 0; p < used; p++) rampColor(rampPosition(this.values[p]!, min, max), rgb, p * 3);
    color.clearUpdateRanges();
    color.needsUpdate = true;
  }

  /** The selected object's path in the highlight colour (a range of the shared buffers). */
  selectPath(index: number): void {
    const ok = index >= 0 && index < this.pathStart.length;
    this.selectedPath.visible = ok && (this.pathCount[index] ?? 0) > 0;
    if (ok) this.selectedPath.geometry.setDrawRange(this.pathStart[index]!, this.pathCount[index]!);
  }

  /** Key markers and tangent lines for the objects `show` asks for; the current key stands out. */
  rebuildKeys(motion: SceneMotion, show: ShowKeyframes, selected: number, currentKey: number): void {
    const n = motion.count;
    const from = show === 'all' ? 0 : selected;
    const to = show === 'all' ? n : show === 'active' && selected >= 0 && selected < n ? selected + 1 : from;
    let keys = 0;
    for (let i = from; i < to; i++) keys += motion.motion(i).keyCount;
    const markerPos = ensure(this.markers.geometry, 'position', keys, 3);
    const tangentPos = ensure(this.tangents.geometry, 'position', keys * 2, 3);
    if (this.markerObject.length < keys) {
      this.markerObject = new Uint32Array(keys * 2);
      this.markerKey = new Uint32Array(keys * 2);
    }
    let k = 0;
    let t = 0;
    for (let i = from; i < to; i++) {
      const m = motion.motion(i);
      const hasTangents = segmentCount(m) > 0;
      for (let j = 0; j < m.keyCount; j++) {
        const x = m.keyPose[j * KEY_STRIDE]!, y = m.keyPose[j * KEY_STRIDE + 1]!, z = m.keyPose[j * KEY_STRIDE + 2]!;
        markerPos[k * 3] = x; markerPos[k * 3 + 1] = y; markerPos[k * 3 + 2] = z;
        this.markerObject[k] = i;
        this.markerKey[k] = j;
        k++;
        if (hasTangents) t = this.writeTangent(m, j, x, y, z, tangentPos, t);
      }
    }
    this.finish(this.markers.geometry, k);
    this.finish(this.tangents.geometry, t);
    this.markerTotal = k;
    this.markerVersion++;
    this.markers.visible = k > 0;
    this.tangents.visible = t > 0;

    const cur = this.currentKey.geometry.getAttribute('position') as BufferAttribute;
    const m = selected >= 0 && selected < n && show !== 'none' ? motion.motion(selected) : undefined;
    if (m && currentKey >= 0 && currentKey < m.keyCount) {
      cur.setXYZ(0, m.keyPose[currentKey * KEY_STRIDE]!, m.keyPose[currentKey * KEY_STRIDE + 1]!, m.keyPose[currentKey * KEY_STRIDE + 2]!);
      cur.needsUpdate = true;
      this.currentKey.geometry.setDrawRange(0, 1);
      this.currentKey.visible = true;
    } else {
      this.currentKey.visible = false;
    }
  }

  /** How many keyframe markers are drawn, their positions (xyz each) and whose they are. */
  get markerCount(): number {
    return this.markerTotal;
  }

  get markerPositions(): Float32Array {
    return (this.markers.geometry.getAttribute('position') as BufferAttribute).array as Float32Array;
  }

  markerOwner(marker: number): { object: number; key: number } {
    return { object: this.markerObject[marker]!, key: this.markerKey[marker]! };
  }

  /** Draws the tangent m as a handle from P − m/3 to P + m/3: the Bézier control points of the Hermite segment. */
  private writeTangent(m: PreparedMotion, j: number, x: number, y: number, z: number, out: Float32Array, t: number): number {
    keyTangent(m, j, this.tangent);
    const tx = this.tangent[0]! / 3, ty = this.tangent[1]! / 3, tz = this.tangent[2]! / 3;
    if (tx === 0 && ty === 0 && tz === 0) return t;
    out[t * 3] = x - tx; out[t * 3 + 1] = y - ty; out[t * 3 + 2] = z - tz;
    out[t * 3 + 3] = x + tx; out[t * 3 + 4] = y + ty; out[t * 3 + 5] = z + tz;
    return t + 2;
  }

  private finish(geometry: BufferGeometry, count: number): void {
    (geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    geometry.setDrawRange(0, count);
  }
}
