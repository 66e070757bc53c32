// A bounding-volume hierarchy over points with a common radius, for picking in the 3D view: the
// objects (their centres, radius of the largest primitive) and the keyframe markers (radius 0, hit
// within a few pixels). A pointer move asks for the items near one ray, which visits a few dozen
// nodes instead of every object. No three.js here, so it is tested in Node.
//
// Nodes are stored depth-first in flat arrays: a node's left child is the next node, its right
// child is at `right[node]`. Because children always come after their parent, a refit (the items
// moved, the tree's shape is kept) is one backward pass over the nodes.

const LEAF_SIZE = 8;
/** An item of the tree that was removed by a splice (skipped until the next build). */
const GONE = 0xffffffff;
/** Items added by splices since the build, tested one by one; past this many the tree is built again. */
const MAX_EXTRA = 256;

/** One item near the ray: where along the ray it lies (t) and how far it is from the ray (off). */
export interface RayCandidate {
  item: number;
  t: number;
  off: number;
}

export class PickIndex {
  private centers = new Float64Array(0);
  private count = 0;
  private radius = 0;
  private order = new Uint32Array(0);
  // Per node: min xyz, max xyz.
  private bounds = new Float64Array(0);
  // Per node: first slot in `order` and item count (count 0: internal node), right child.
  private start = new Uint32Array(0);
  private size = new Uint32Array(0);
  private right = new Uint32Array(0);
  private nodes = 0;
  private readonly stack: number[] = [];
  /** Items added since the build (splice), outside the tree. */
  private extra: number[] = [];
  /** Items of the tree removed since the build. */
  private gone = 0;
  /** The places of `order` the tree holds (the count at the build). */
  private built = 0;

  get itemCount(): number {
    return this.count;
  }

  /** Whether enough items came or went since the build that it is worth building again. */
  get worn(): boolean {
    return this.extra.length > MAX_EXTRA || this.gone * 4 > this.count;
  }

  /**
   * Items [head, head + removed) went and `inserted` new ones took their place (an add or a delete
   * of objects, numbered as in the list): the removed leave the tree, the later items are
   * renumbered, the new ones are kept beside the tree until the next build. Their centres come
   * with the next refit. Returns false where the tree must be built again (no room for the centres).
   */
  splice(head: number, removed: number, inserted: number): boolean {
    const count = this.count + inserted - removed;
    if (this.centers.length < count * 3) return false;
    const end = head + removed, delta = inserted - removed;
    const order = this.order;
    for (let s = 0; s < this.built; s++) {
      const item = order[s]!;
      if (item === GONE || item < head) continue;
      if (item < end) { order[s] = GONE; this.gone++; } else order[s] = item + delta;
    }
    const extra: number[] = [];
    for (const item of this.extra) {
      if (item < head) extra.push(item);
      else if (item >= end) extra.push(item + delta);
    }
    for (let i = head; i < head + inserted; i++) extra.push(i);
    this.extra = extra;
    this.centers.copyWithin((head + inserted) * 3, end * 3, this.count * 3);
    this.count = count;
    return true;
  }

  /**
   * Builds the tree over `count` points, xyz at `stride` apart in `source` (e.g. the pose array),
   * each a sphere of `radius`.
   */
  build(source: ArrayLike<number>, stride: number, count: number, radius: number): void {
    this.count = count;
    this.radius = radius;
    // Room for objects added later (splice) without building again.
    if (this.centers.length < count * 3) this.centers = new Float64Array((count + (count >> 3) + 64) * 3);
    if (this.order.length < count) this.order = new Uint32Array(count);
    this.copyCenters(source, stride);
    for (let i = 0; i < count; i++) this.order[i] = i;
    this.extra = [];
    this.gone = 0;
    this.built = count;
    const maxNodes = Math.max(1, 2 * Math.ceil(count / (LEAF_SIZE / 2)));
    if (this.start.length < maxNodes) {
      this.bounds = new Float64Array(maxNodes * 6);
      this.start = new Uint32Array(maxNodes);
      this.size = new Uint32Array(maxNodes);
      this.right = new Uint32Array(maxNodes);
    }
    this.nodes = 0;
    if (count > 0) this.split(0, count);
  }

  /** The items moved (same count, same order): new centres, the tree's shape kept. */
  refit(source: ArrayLike<number>, stride: number): void {
    this.copyCenters(source, stride);
    const b = this.bounds;
    for (let n = this.nodes - 1; n >= 0; n--) {
      const o = n * 6;
      if (this.size[n]! > 0) {
        this.boxOf(this.start[n]!, this.start[n]! + this.size[n]!, o);
        continue;
      }
      const l = (n + 1) * 6, r = this.right[n]! * 6;
      for (let a = 0; a < 3; a++) {
        b[o + a] = Math.min(b[l + a]!, b[r + a]!);
        b[o + 3 + a] = Math.max(b[l + 3 + a]!, b[r + 3 + a]!);
      }
    }
  }

  /**
   * Every item whose sphere comes within `tanTolerance · t` of the ray (origin o, unit direction d)
   * at distance t along it: a cone of half-angle atan(tanTolerance) around the ray, widened by the
   * radius. Items behind the origin are skipped. Results go into `out` (reused), unsorted.
   */
  queryRay(o: ArrayLike<number>, d: ArrayLike<number>, tanTolerance: number, out: RayCandidate[]): number {
    let found = 0;
    const ox = o[0]!, oy = o[1]!, oz = o[2]!, dx = d[0]!, dy = d[1]!, dz = d[2]!;
    const b = this.bounds, c = this.centers, r = this.radius;
    const test = (item: number) => {
      const px = c[item * 3]! - ox, py = c[item * 3 + 1]! - oy, pz = c[item * 3 + 2]! - oz;
      const t = px * dx + py * dy + pz * dz;
      if (t < -r) return;
      const off = Math.sqrt(Math.max(0, px * px + py * py + pz * pz - t * t));
      if (off > r + tanTolerance * Math.max(0, t)) return;
      const slot = out[found];
      if (slot) {
        slot.item = item; slot.t = t; slot.off = off;
      } else out.push({ item, t, off });
      found++;
    };
    for (const item of this.extra) test(item);
    if (this.nodes === 0) return found;
    const stack = this.stack;
    stack.length = 0;
    stack.push(0);
    while (stack.length > 0) {
      const n = stack.pop()!;
      const bo = n * 6;
      // Widen the box by what the cone can reach at the box's far side.
      const hx = (b[bo + 3]! - b[bo]!) / 2, hy = (b[bo + 4]! - b[bo + 1]!) / 2, hz = (b[bo + 5]! - b[bo + 2]!) / 2;
      const cx = b[bo]! + hx, cy = b[bo + 1]! + hy, cz = b[bo + 2]! + hz;
      const far = Math.hypot(cx - ox, cy - oy, cz - oz) + Math.hypot(hx, hy, hz);
      const grow = r + tanTolerance * far;
      if (!rayHitsBox(ox, oy, oz, dx, dy, dz, cx, cy, cz, hx + grow, hy + grow, hz + grow)) continue;
      const count = this.size[n]!;
      if (count === 0) {
        stack.push(this.right[n]!, n + 1);
        continue;
      }
      for (let s = this.start[n]!, end = s + count; s < end; s++) {
        const item = this.order[s]!;
        if (item !== GONE) test(item);
      }
    }
    return found;
  }

  private copyCenters(source: ArrayLike<number>, stride: number): void {
    const c = this.centers;
    for (let i = 0; i < this.count; i++) {
      c[i * 3] = source[i * stride]!;
      c[i * 3 + 1] = source[i * stride + 1]!;
      c[i * 3 + 2] = source[i * stride + 2]!;
    }
  }

  /** Bounds of the items in order[from..to) into bounds[o..o+6). */
  private boxOf(from: number, to: number, o: number): void {
    const b = this.bounds, c = this.centers;
    let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
    for (let s = from; s < to; s++) {
      if (this.order[s] === GONE) continue;
      const i = this.order[s]! * 3;
      const x = c[i]!, y = c[i + 1]!, z = c[i + 2]!;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
      if (z < z0) z0 = z;
      if (z > z1) z1 = z;
    }
    b[o] = x0; b[o + 1] = y0; b[o + 2] = z0; b[o + 3] = x1; b[o + 4] = y1; b[o + 5] = z1;
  }

  /** Makes the node for order[from..to): a leaf, or a split at the median of the longest side. */
  private split(from: number, to: number): number {
    const n = this.nodes++;
    const o = n * 6;
    this.boxOf(from, to, o);
    if (to - from <= LEAF_SIZE) {
      this.start[n] = from;
      this.size[n] = to - from;
      return n;
    }
    const b = this.bounds;
    const ex = b[o + 3]! - b[o]!, ey = b[o + 4]! - b[o + 1]!, ez = b[o + 5]! - b[o + 2]!;
    const axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    const mid = (from + to) >> 1;
    this.select(from, to - 1, mid, axis);
    this.size[n] = 0;
    this.split(from, mid);
    this.right[n] = this.split(mid, to);
    return n;
  }

  /** Quickselect: after it, order[k] holds the item a sort by `axis` would put there. */
  private select(lo: number, hi: number, k: number, axis: number): void {
    const order = this.order, c = this.centers;
    while (hi > lo) {
      const pivot = c[order[(lo + hi) >> 1]! * 3 + axis]!;
      let i = lo, j = hi;
      while (i <= j) {
        while (c[order[i]! * 3 + axis]! < pivot) i++;
        while (c[order[j]! * 3 + axis]! > pivot) j--;
        if (i <= j) {
          const t = order[i]!; order[i] = order[j]!; order[j] = t;
          i++; j--;
        }
      }
      if (k <= j) hi = j;
      else if (k >= i) lo = i;
      else return;
    }
  }
}

/** Slab test: does the ray (from o along d, forward only) meet the box centred at c, half sizes h? */
function rayHitsBox(
  ox: number, oy: number, oz: number, dx: number, dy: number, dz: number,
  cx: number, cy: number, cz: number, hx: number, hy: number, hz: number,
): boolean {
  let tmin = 0, tmax = Infinity;
  const slab = (o: number, d: number, c: number, h: number): boolean => {
    const lo = c - h, hi = c + h;
    if (d === 0) return o >= lo && o <= hi;
    let t0 = (lo - o) / d, t1 = (hi - o) / d;
    if (t0 > t1) { const t = t0; t0 = t1; t1 = t; }
    if (t0 > tmin) tmin = t0;
    if (t1 < tmax) tmax = t1;
    return tmin <= tmax;
  };
  return slab(ox, dx, cx, hx) && slab(oy, dy, cy, hy) && slab(oz, dz, cz, hz);
}
