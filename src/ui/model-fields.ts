// The keyframe panel's Model group (issue 15 §1), shown for a model object only: "Model scale"
// (the object's uniform `scale`, in (0, 1000]; named apart from the per-key "Scale" of the Look
// group, which multiplies it) and the pivot, the model's point the path drives (in its own units).
import { EDITOR_MAX_POSITION } from '../core/edit/fields.ts';
import { LIMITS } from '../core/model/schema.ts';
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { createNumberField } from './number-field.ts';

export function createModelFields(api: EditorApi): { element: HTMLElement; refresh(fresh: boolean): void } {
  const scale = createNumberField({
    label: 'Model scale', range: { min: 0, max: LIMITS.maxScale, exclusiveMin: true }, step: 0.1,
    commit: (v) => api.setModelFields({ scale: v }),
  });
  const axis = (i: 0 | 1 | 2, label: string) => createNumberField({
    label, range: { min: -EDITOR_MAX_POSITION, max: EDITOR_MAX_POSITION }, step: 0.1,
    commit: (v) => {
      const o = api.doc.objects[api.selectedIndex];
      const p: [number, number, number] = [...(o?.pivot ?? [0, 0, 0])];
      p[i] = v;
      return api.setModelFields({ pivot: p });
    },
  });
  const pivot = [axis(0, 'Pivot X'), axis(1, 'Pivot Y'), axis(2, 'Pivot Z')] as const;
  const element = h('fieldset', { class: 'group' }, h('legend', {}, 'Model'), scale.element, ...pivot.map((f) => f.element));
  return {
    element,
    refresh(fresh) {
      const o = api.doc.objects[api.selectedIndex];
      const model = o?.type === 'model';
      element.hidden = !model;
      if (!model) return;
      scale.set(o.scale ?? 1, fresh);
      for (let i = 0; i < 3; i++) pivot[i]!.set(o.pivot?.[i] ?? 0, fresh);
    },
  };
}
