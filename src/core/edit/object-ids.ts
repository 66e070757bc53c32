// The next free id of each type (`cube-7` after `cube-6`) without looking through every id of the
// scene on each Add: nextObjectId over 100,000 ids is a few milliseconds, and an add at 100,000
// objects should cost what it does at 100. The ids that could take part (those starting with a
// type's prefix) are kept per type and follow the document's changes (the run of each splice).
import type { ListSplice } from '../model/list-splice.ts';
import { nextObjectId } from '../model/factory.ts';
import type { ObjectId, ObjectType, SceneObject } from '../model/types.ts';

const TYPES: readonly ObjectType[] = ['cube', 'sphere', 'cone', 'camera', 'model'];
/** Ids a splice's run may bring and take before they are gathered again instead of followed. */
const FOLLOW_RUN = 4096;

export class ObjectIds {
  /** Per type, the ids of the scene with its prefix (`cube-…`); undefined until first asked. */
  private byType: Map<ObjectType, Set<string>> | undefined;
  private objects: readonly SceneObject[] = [];
  /** Per type, the answer while it holds (an add of that type's id or a removal may change it). */
  private readonly next = new Map<ObjectType, { id: ObjectId; name: string }>();

  /**
   * The objects are now `objects`; `splice` says where they differ from the last list (undefined:
   * anywhere, as after an open; the ids are then gathered again on the next ask).
   */
  follow(before: readonly SceneObject[], objects: readonly SceneObject[], splice: ListSplice | undefined): void {
    this.objects = objects;
    if (!splice || splice.removed + splice.inserted > FOLLOW_RUN) {
      // A new document (New, Open, or a run this long: an open over a scene of as many objects):
      // gathered on the first Add (one indexOf per id, a few ms at 100,000), not in this task.
      // Following 100,000 ids out and 100,000 in was 41–54 ms of an open's swap.
      this.next.clear();
      this.byType = undefined;
      return;
    }
    const byType = this.byType;
    if (!byType) return;
    const { head, removed, inserted } = splice;
    for (let i = head; i < head + removed; i++) this.take(byType, before[i]!.id, -1);
    for (let i = head; i < head + inserted; i++) this.take(byType, objects[i]!.id, 1);
  }

  /** The id and name an object of `type` added now gets (as nextObjectId over every id). */
  nextFor(type: ObjectType): { id: ObjectId; name: string } {
    const known = this.next.get(type);
    if (known) return known;
    const byType = this.byType ?? this.gather();
    const found = nextObjectId(type, byType.get(type)!);
    this.next.set(type, found);
    return found;
  }

  private gather(): Map<ObjectType, Set<string>> {
    const byType = new Map<ObjectType, Set<string>>(TYPES.map((t) => [t, new Set<string>()]));
    this.byType = byType;
    // One look at each id: its text before the first '-' names the only type it could count for.
    for (const o of this.objects) {
      const id = o.id, dash = id.indexOf('-');
      if (dash < 0) continue;
      byType.get(id.slice(0, dash) as ObjectType)?.add(id);
    }
    return byType;
  }

  /**
   * An id came (+1) or went (−1): its type's set follows. The type's answer stays unless the id
   * could change it: one at or above the answer's number came, or the highest (the answer's
   * number − 1) went, or an id the number pattern does not read (nextObjectId then decides).
   */
  private take(byType: Map<ObjectType, Set<string>>, id: string, sign: 1 | -1): void {
    for (const t of TYPES) {
      if (!id.startsWith(`${t}-`)) continue;
      const set = byType.get(t)!;
      if (sign > 0) set.add(id);
      else set.delete(id);
      const known = this.next.get(t);
      if (!known) continue;
      const n = numberOf(id, t), answer = numberOf(known.id, t);
      if (n === undefined || answer === undefined || (sign > 0 ? n >= answer : n + 1 === answer)) this.next.delete(t);
    }
  }
}

/** The number of `type-n` (up to 15 digits, as nextObjectId reads it), else undefined. */
function numberOf(id: string, type: ObjectType): number | undefined {
  const digits = id.slice(type.length + 1);
  return digits.length > 0 && digits.length <= 15 && /^\d+$/.test(digits) ? Number(digits) : undefined;
}
