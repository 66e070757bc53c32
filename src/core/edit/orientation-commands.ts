// Version 2's orientation edits (issue 12 §3): the object's orientation record (mode, look-at
// target, forward and up axes, bank), each change one transaction. The rules the file checks on
// reading (orientation-check.ts) are checked here first, so the editor never holds a scene it could
// not save: look-at always has a target, and the up axis never lies along the forward axis.
import type { Axis, ObjectId, Orientation, SceneObject, Vec3Tuple } from '../model/types.ts';
import type { FieldRange } from './fields.ts';
import type { DocumentStore } from './store.ts';

export type OrientationPatch = Partial<Pick<Orientation, 'mode' | 'target' | 'forward' | 'up' | 'bank'>>;

/** The Bank field's range (orientation.bank). */
export const BANK_RANGE: FieldRange = { min: 0, max: 1 };

/** The orientation an object has when its file says none (mode keys, bank 0). */
export const NO_ORIENTATION: Orientation = Object.freeze({ mode: 'keys', bank: 0 });

/** A message when `patch` would make an orientation the file format refuses; undefined when it is fine. */
export function orientationProblem(object: SceneObject, next: Orientation): string | undefined {
  if (!(next.bank >= 0 && next.bank <= 1)) return 'Bank must be a number from 0 to 1';
  if (object.type !== 'camera') {
    const f = next.forward ?? '+x', u = next.up ?? '+y';
    if (f[1] === u[1]) return `The up axis must not lie along the forward axis (${u} with forward ${f})`;
  }
  if (Array.isArray(next.target) && !next.target.every((v) => Number.isFinite(v))) return 'The target point must be three numbers';
  return undefined;
}

/**
 * Look-at needs a target: the first other object, or the origin in a scene without one. Chosen once,
 * when look-at is first picked; the target stays in the record when the mode changes again.
 */
export function defaultTarget(objects: readonly SceneObject[], self: SceneObject): string | Vec3Tuple {
  const other = objects.find((o) => o.id !== self.id);
  return other ? other.id : [0, 0, 0];
}

/** Changes the object's orientation as one undo step; returns a message when refused (nothing changes then). */
export function setOrientation(store: DocumentStore, id: ObjectId, patch: OrientationPatch): string | undefined {
  const object = store.doc.objects.find((o) => o.id === id);
  if (!object) return undefined;
  const old = object.orientation ?? NO_ORIENTATION;
  let next: Orientation = { ...old, ...patch };
  if (next.mode === 'look-at' && next.target === undefined) next = { ...next, target: defaultTarget(store.doc.objects, object) };
  const problem = orientationProblem(object, next);
  if (problem !== undefined) return problem;
  if (sameOrientation(old, next)) return undefined;
  store.transact(label(patch), (d) => d.update(object.id, (o) => ({ ...o, orientation: next })));
  return store.refusal;
}

function label(patch: OrientationPatch): string {
  if (patch.mode !== undefined) return 'Orientation';
  if (patch.target !== undefined) return 'Target';
  if (patch.bank !== undefined) return 'Bank';
  return 'Axes';
}

function sameOrientation(a: Orientation, b: Orientation): boolean {
  return a.mode === b.mode && a.forward === b.forward && a.up === b.up && a.bank === b.bank && sameTarget(a.target, b.target);
}

function sameTarget(a: string | Vec3Tuple | undefined, b: string | Vec3Tuple | undefined): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
  return a === b;
}

/** The axes a user may pick, in the order the file format lists them. */
export const AXIS_CHOICES: readonly Axis[] = ['+x', '-x', '+y', '-y', '+z', '-z'];
