// The records of the selected keys (the keyframe window shows "—" where they differ, and a typed
// value goes to all of them: app/editor.ts). Pure: no DOM.
import { keyFieldValue as fieldValue, type FieldName } from '../core/edit/fields.ts';
import type { Keyframe, SceneDocument } from '../core/model/types.ts';
import type { Selection } from '../viewport/view-session.ts';

/** Every selected key's record; empty when at most one key is selected (nothing can be mixed). */
export function selectedKeyframes(doc: SceneDocument, selection: Selection, selectedIndex: number): Keyframe[] {
  if (selection.keys.length < 2) return [];
  const objects = doc.objects;
  const wanted = new Set(selection.keys.map((r) => r.object));
  const byId = new Map<string, readonly Keyframe[]>();
  const first = objects[selectedIndex];
  if (first && wanted.size === 1 && wanted.has(first.id)) byId.set(first.id, first.keyframes);
  else for (let i = 0; i < objects.length && byId.size < wanted.size; i++) if (wanted.has(objects[i]!.id)) byId.set(objects[i]!.id, objects[i]!.keyframes);
  const out: Keyframe[] = [];
  for (const r of selection.keys) {
    const k = byId.get(r.object)?.[r.key];
    if (k) out.push(k);
  }
  return out;
}


/** Whether the keys differ in `field`. */
export function isMixed(keys: readonly Keyframe[], field: FieldName): boolean {
  const first = keys[0];
  if (!first) return false;
  const v = fieldValue(first, field);
  for (let i = 1; i < keys.length; i++) if (fieldValue(keys[i]!, field) !== v) return true;
  return false;
}
