// Recorded diffs, in the manner of tldraw: every change to the document is one of three primitive
// changes that carry both sides, so undo applies the same diff backwards and no command needs a
// hand-written inverse.
import type { SceneDocument, SceneObject } from '../model/types.ts';

export type Change =
  | { readonly kind: 'insert'; readonly index: number; readonly object: SceneObject }
  | { readonly kind: 'remove'; readonly index: number; readonly object: SceneObject }
  | { readonly kind: 'update'; readonly index: number; readonly before: SceneObject; readonly after: SceneObject }
  | { readonly kind: 'meta'; readonly before: DocumentMeta; readonly after: DocumentMeta };

/** The document without its objects: what `meta` changes replace. */
export type DocumentMeta = Omit<SceneDocument, 'objects'>;

export interface Transaction {
  readonly label: string;
  readonly changes: readonly Change[];
}

/** Applies one change forwards to a mutable copy of the object array; returns the new meta if it changed. */
export function applyChange(objects: SceneObject[], change: Change): DocumentMeta | undefined {
  switch (change.kind) {
    case 'insert':
      objects.splice(change.index, 0, change.object);
      return undefined;
    case 'remove':
      objects.splice(change.index, 1);
      return undefined;
    case 'update':
      objects[change.index] = change.after;
      return undefined;
    case 'meta':
      return change.after;
  }
}

export function invertChange(change: Change): Change {
  switch (change.kind) {
    case 'insert':
      return { kind: 'remove', index: change.index, object: change.object };
    case 'remove':
      return { kind: 'insert', index: change.index, object: change.object };
    case 'update':
      return { kind: 'update', index: change.index, before: change.after, after: change.before };
    case 'meta':
      return { kind: 'meta', before: change.after, after: change.before };
  }
}

/** Applies a list of changes to a document, producing a new document (records are shared). */
export function applyChanges(doc: SceneDocument, changes: readonly Change[]): SceneDocument {
  if (changes.length === 0) return doc;
  const objects = doc.objects.slice();
  let meta: DocumentMeta | undefined;
  for (const change of changes) meta = applyChange(objects, change) ?? meta;
  return meta ? { ...meta, objects } : { ...doc, objects };
}

export function invertChanges(changes: readonly Change[]): Change[] {
  const out: Change[] = [];
  for (let i = changes.length - 1; i >= 0; i--) out.push(invertChange(changes[i] as Change));
  return out;
}
