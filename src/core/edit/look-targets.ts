// Which objects look at which (version 2's look-at `orientation.target` naming an object id), kept
// up with each edit, so deleting one object at 100,000 does not read every other object to find
// the few that looked at it (store.ts Draft.remove points them at where the target started).
import type { ListSplice } from '../model/list-splice.ts';
import type { ObjectId, SceneObject } from '../model/types.ts';

export class LookTargets {
  /** Target id → the ids of the objects looking at it; undefined until first asked. */
  private byTarget: Map<string, Set<ObjectId>> | undefined;
  private objects: readonly SceneObject[] = [];

  /** The document's objects are now `objects`; `splice`: where they differ from `before` (undefined: anywhere). */
  follow(before: readonly SceneObject[], objects: readonly SceneObject[], splice: ListSplice | undefined): void {
    this.objects = objects;
    if (!splice) {
      // A new document: gathered on the first delete (a look at each object, a few ms at
      // 100,000), not in the open's own task.
      this.byTarget = undefined;
      return;
    }
    const map = this.byTarget;
    if (!map) return;
    const { head, removed, inserted } = splice;
    for (let i = head; i < head + removed; i++) take(map, before[i]!, -1);
    for (let i = head; i < head + inserted; i++) take(map, objects[i]!, 1);
  }

  /** The ids of the objects of the document last followed that look at `id`. */
  lookersOf(id: ObjectId): Iterable<ObjectId> {
    let map = this.byTarget;
    if (!map) {
      map = new Map();
      for (const o of this.objects) take(map, o, 1);
      this.byTarget = map;
    }
    return map.get(id) ?? [];
  }
}

function take(map: Map<string, Set<ObjectId>>, o: SceneObject, sign: 1 | -1): void {
  const target = o.orientation?.target;
  if (typeof target !== 'string') return;
  let set = map.get(target);
  if (sign > 0) {
    if (!set) map.set(target, (set = new Set()));
    set.add(o.id);
  } else if (set) {
    set.delete(o.id);
    if (set.size === 0) map.delete(target);
  }
}
