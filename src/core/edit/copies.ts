// Duplicate and paste: copies of objects get ids and names not in use, and are moved aside so
// they do not hide what they were copied from. Every other field of the record (whatever the
// format version carries, unknown fields included) goes along untouched.
import { LIMITS } from '../model/schema.ts';
import type { ObjectId, SceneObject, Vec3Tuple } from '../model/types.ts';
import type { DocumentStore } from './store.ts';

/** How far a copy moves aside, in world units (one grid step along x and z). */
export const COPY_OFFSET: Vec3Tuple = [2, 0, 2];
/** Tries at stepping a copy further aside before it is placed anyway. */
const MAX_STEPS = 1000;

/** `base-N` → `base`, anything else as it is. */
const stem = (s: string, sep: string) => {
  const m = new RegExp(`^(.*?)${sep}(\\d+)$`).exec(s);
  return m?.[1] ? m[1] : s;
};

function unique(wanted: string, used: Set<string>, sep: string, limit: number): string {
  if (!used.has(wanted)) return wanted;
  const base = stem(wanted, sep);
  for (let n = 2; ; n++) {
    const suffix = `${sep}${n}`;
    const candidate = cutAt(base, limit - suffix.length) + suffix;
    if (!used.has(candidate)) return candidate;
  }
}

/** The first `length` UTF-16 units of `text`, never ending in half a surrogate pair. */
function cutAt(text: string, length: number): string {
  const cut = text.slice(0, length);
  const last = cut.charCodeAt(cut.length - 1);
  return last >= 0xd800 && last <= 0xdbff ? cut.slice(0, -1) : cut;
}

/**
 * +1 or −1 per axis: the way a copy of `o` moves aside. Towards −x or −z where moving on +x or +z
 * could carry a key past the ±1e9 a file may hold (the saved file would not open again).
 */
function awayFromEdge(o: SceneObject): Vec3Tuple {
  const reach = MAX_STEPS * Math.max(...COPY_OFFSET);
  const dir = [1, 1, 1];
  for (const k of o.keyframes) {
    for (let a = 0; a < 3; a++) if (k.position[a]! + reach > LIMITS.maxCoordinate) dir[a] = -1;
  }
  return [dir[0]!, dir[1]!, dir[2]!];
}

const spotKey = (p: Vec3Tuple) => `${p[0]},${p[1]},${p[2]}`;

const firstKey = (o: SceneObject) => o.keyframes[0]?.position;
function shifted(o: SceneObject, by: Vec3Tuple): SceneObject {
  if (by[0] === 0 && by[1] === 0 && by[2] === 0) return o;
  return {
    ...o,
    keyframes: o.keyframes.map((k) => ({ ...k, position: [k.position[0] + by[0], k.position[1] + by[1], k.position[2] + by[2]] as const })),
  };
}

/**
 * Copies of `incoming` ready to go into a scene that holds `existing`. An id or name in use gets
 * the next free number (`cube-1` → `cube-2`, `Cube 1` → `Cube 2`, `Plane` → `Plane 2`). A copy
 * whose first key lies where an object (or an earlier copy) starts is moved by COPY_OFFSET, as
 * often as needed, so repeated pastes fan out instead of stacking. An object pasted into a scene
 * where nothing sits there keeps its place.
 */
export function placeCopies(existing: readonly SceneObject[], incoming: readonly SceneObject[]): SceneObject[] {
  const ids = new Set<string>(existing.map((o) => o.id));
  const names = new Set<string>(existing.map((o) => o.name));
  // Where objects start, as text keys: one lookup per step, not a scan of the scene.
  const starts = new Set<string>();
  for (const o of existing) { const p = firstKey(o); if (p) starts.add(spotKey(p)); }
  const out: SceneObject[] = [];
  for (const o of incoming) {
    const id = unique(o.id, ids, '-', LIMITS.maxIdLength) as ObjectId;
    const name = unique(o.name, names, ' ', LIMITS.maxNameLength);
    ids.add(id);
    names.add(name);
    const start = firstKey(o);
    const dir = awayFromEdge(o);
    const step: Vec3Tuple = [COPY_OFFSET[0] * dir[0], COPY_OFFSET[1] * dir[1], COPY_OFFSET[2] * dir[2]];
    let steps = 0;
    while (start && steps < MAX_STEPS && starts.has(spotKey([start[0] + step[0] * steps, start[1] + step[1] * steps, start[2] + step[2] * steps]))) steps++;
    const copy = shifted({ ...o, id, name }, [step[0] * steps, step[1] * steps, step[2] * steps]);
    const at = firstKey(copy);
    if (at) starts.add(spotKey(at));
    out.push(copy);
  }
  return out;
}

/** Adds the copies after the last object, as one transaction (one undo step). */
export function insertCopies(store: DocumentStore, copies: readonly SceneObject[], label: string): boolean {
  return store.transact(label, (d) => {
    for (const o of copies) d.insert(d.objectList.length, o);
  });
}
