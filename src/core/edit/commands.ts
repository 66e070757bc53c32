// The editor's document edits, each one transaction (one undo step) on the store.
import { LIMITS } from '../model/schema.ts';
import type { Interpolation, Keyframe, ObjectId, SceneObject } from '../model/types.ts';
import type { Draft, DocumentStore } from './store.ts';


export function addObject(store: DocumentStore, object: SceneObject, index = store.doc.objects.length): void {
  store.transact(`Add ${object.name}`, (d) => d.insert(index, object));
}

/** `at` (here and below): where the caller believes the object is, tried before a search by id. */
export function deleteObject(store: DocumentStore, id: ObjectId, at?: number): boolean {
  return store.transact('Delete object', (d) => void d.remove(id, at));
}

/** Renames an object; names are cut to the file format's 200 characters (never inside a surrogate pair). */
export function renameObject(store: DocumentStore, id: ObjectId, name: string, at?: number): boolean {
  const clean = cutName(name);
  return store.transact('Rename', (d) =>
    d.update(id, (o) => (o.name === clean ? o : { ...o, name: clean }), at),
  );
}

function cutName(name: string): string {
  const max = LIMITS.maxNameLength;
  if (name.length <= max) return name;
  const high = name.charCodeAt(max - 1);
  return name.slice(0, high >= 0xd800 && high <= 0xdbff ? max - 1 : max);
}

export function setInterpolation(store: DocumentStore, id: ObjectId, patch: Partial<Interpolation>): boolean {
  return store.transact('Interpolation', (d) =>
    d.update(id, (o) => {
      const next = { ...o.interpolation, ...patch };
      if (next.path === o.interpolation.path && next.rotation === o.interpolation.rotation && next.ease === o.interpolation.ease
        && next.closed === o.interpolation.closed) return o;
      return { ...o, interpolation: next };
    }),
  );
}

/** Changes fields of one key inside a draft (used by transactions and by drag gestures). */
export function patchKeyframe(draft: Draft, id: ObjectId, key: number, patch: Partial<Keyframe>, at?: number): void {
  draft.update(id, (o) => {
    const old = o.keyframes[key];
    if (!old) return o;
    const next: Keyframe = { ...old, ...patch };
    if (sameKeyframe(old, next)) return o;
    const keyframes = o.keyframes.slice();
    keyframes[key] = next;
    return { ...o, keyframes };
  }, at);
}

export function setKeyframe(store: DocumentStore, id: ObjectId, key: number, patch: Partial<Keyframe>, at?: number): boolean {
  return store.transact('Edit keyframe', (d) => patchKeyframe(d, id, key, patch, at));
}

/** Takes key `key`'s pin away (its `time`), so its speed is the typed one again. */
export function unpinKeyframe(store: DocumentStore, id: ObjectId, key: number): boolean {
  return store.transact('Unpin keyframe', (d) =>
    d.update(id, (o) => {
      const old = o.keyframes[key];
      if (old?.time === undefined) return o;
      const { time: _pin, ...rest } = old;
      const keyframes = o.keyframes.slice();
      keyframes[key] = rest;
      return { ...o, keyframes };
    }),
  );
}

/** Inserts `keyframe` after key `after` (SPEC §1: new keys go after the current one). */
export function insertKeyframe(store: DocumentStore, id: ObjectId, after: number, keyframe: Keyframe): boolean {
  return store.transact('Add keyframe', (d) =>
    d.update(id, (o) => {
      const keyframes = o.keyframes.slice();
      keyframes.splice(Math.max(0, Math.min(after + 1, keyframes.length)), 0, keyframe);
      return { ...o, keyframes };
    }),
  );
}

/** Deletes a key; an object keeps at least one, so deleting the only key does nothing. */
export function deleteKeyframe(store: DocumentStore, id: ObjectId, key: number): boolean {
  return store.transact('Delete keyframe', (d) =>
    d.update(id, (o) => {
      if (o.keyframes.length <= 1 || key < 0 || key >= o.keyframes.length) return o;
      const keyframes = o.keyframes.slice();
      keyframes.splice(key, 1);
      return { ...o, keyframes };
    }),
  );
}

function sameKeyframe(a: Keyframe, b: Keyframe): boolean {
  return (
    a.speed === b.speed && a.tangent === b.tangent && a.hold === b.hold &&
    a.position[0] === b.position[0] && a.position[1] === b.position[1] && a.position[2] === b.position[2] &&
    a.rotation[0] === b.rotation[0] && a.rotation[1] === b.rotation[1] && a.rotation[2] === b.rotation[2] &&
    a.scale === b.scale && a.color === b.color && a.ease === b.ease && a.time === b.time &&
    a.roll === b.roll && a.fov === b.fov
  );
}

/** The scene-level fields (fps, and version 2's background and exportHelpers) as one step. */
export function setSceneMeta(store: DocumentStore, patch: { fps?: number; background?: string; exportHelpers?: boolean }): boolean {
  return store.transact('Scene settings', (d) => d.setMeta((m) => {
    const next = { ...m, ...patch };
    return next.fps === m.fps && next.background === m.background && next.exportHelpers === m.exportHelpers ? m : next;
  }));
}
