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
    const candidate = base.slice(0, limit - suffix.length) + suffix;
    if (!used.has(candidate)) return candidate;
  }
}

const firstKey = (o: SceneObject) => o.keyframes[0]?.position;
const sameSpot = (a: Vec3Tuple | undefined, b: Vec3Tuple | undefined) =>
  a !== undefined && b !== undefined && a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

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
  const starts: (Vec3Tuple | undefined)[] = existing.map(firstKey);
  const out: SceneObject[] = [];
  for (const o of incoming) {
    const id = unique(o.id, ids, '-', LIMITS.maxIdLength) as ObjectId;
    const name = unique(o.name, names, ' ', LIMITS.maxNameLength);
    ids.add(id);
    names.add(name);
    const start = firstKey(o);
    let steps = 0;
    let at: Vec3Tuple | undefined = start;
    while (steps < MAX_STEPS && starts.some((s) => sameSpot(s, at))) {
      steps++;
      at = start && [start[0] + COPY_OFFSET[0] * steps, start[1] + COPY_OFFSET[1] * steps, start[2] + COPY_OFFSET[2] * steps];
    }
    const copy = shifted({ ...o, id, name }, [COPY_OFFSET[0] * steps, COPY_OFFSET[1] * steps, COPY_OFFSET[2] * steps]);
    starts.push(firstKey(copy));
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
