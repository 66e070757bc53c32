// Version 2's orientation controls of the keyframe window (issue 12 §3, names in SPEC §7): the
// object's Orientation (keys / follow path / look at), its look-at Target (another object, or a
// point with X/Y/Z), Forward axis, Up axis and Bank; the current key's Roll and, for cameras, its
// Field of view. A control that does not apply to the object's mode or type is hidden.
import { FIELD_RANGES } from '../core/edit/fields.ts';
import { AXIS_CHOICES, BANK_RANGE } from '../core/edit/orientation-commands.ts';
import type { Axis, Keyframe, OrientationMode, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import { h, uniqueId } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { createNumberField, type NumberField } from './number-field.ts';
import { createTargetChoice } from './target-choice.ts';

const MODES: readonly { value: OrientationMode; label: string }[] = [
  { value: 'keys', label: 'keys' }, { value: 'path', label: 'follow path' }, { value: 'look-at', label: 'look at' },
];
/** The look-at target as a point, or undefined when it names an object (or there is none). */
function pointOf(t: string | Vec3Tuple | undefined): Vec3Tuple | undefined {
  return typeof t === 'string' ? undefined : t;
}

/** A choice with a message beside it, as the number fields have (a refused pick is not stored). */
function choice(label: string, onChange: (value: string) => string | undefined) {
  const id = uniqueId('select');
  const errorId = `${id}-error`;
  const select = h('select', { id, 'aria-describedby': errorId });
  const error = h('span', { class: 'field-error', id: errorId, role: 'status', 'aria-live': 'polite' });
  const element = h('div', { class: 'field' }, h('label', { for: id }, label), h('span', { class: 'field-input' }, select), error);
  let stored = '';
  const say = (message: string | undefined) => {
    error.textContent = message ?? '';
    element.classList.toggle('invalid', message !== undefined);
    if (message === undefined) select.removeAttribute('aria-invalid');
    else select.setAttribute('aria-invalid', 'true');
  };
  select.addEventListener('change', () => {
    const refusal = onChange(select.value);
    say(refusal);
    // Refused: the choice shows what is stored again.
    if (refusal !== undefined) select.value = stored;
  });
  return {
    select, element,
    options(list: readonly { value: string; label: string }[]) {
      const same = list.length === select.options.length && list.every((o, i) => select.options[i]?.value === o.value && select.options[i]?.text === o.label);
      if (same) return;
      select.replaceChildren(...list.map((o) => h('option', { value: o.value }, o.label)));
    },
    set(value: string, fresh: boolean) {
      stored = value;
      select.value = value;
      if (fresh) say(undefined);
    },
    clear: () => say(undefined),
  };
}

export interface OrientationFields {
  /** The object's controls (Orientation, Target, axes, Bank), then the current key's Roll and Field of view. */
  readonly element: HTMLElement;
  refresh(o: SceneObject | undefined, k: Keyframe | undefined, objects: readonly SceneObject[], fresh: boolean): void;
}

export function createOrientationFields(api: EditorApi): OrientationFields {
  const mode = choice('Orientation', (v) => api.setOrientation({ mode: v as OrientationMode }));
  mode.options(MODES);
  const target = createTargetChoice('Target', (v) => {
    if (v !== 'point') return api.setOrientation({ target: v.id });
    const o = api.doc.objects[api.selectedIndex];
    // A point starts where the object it looked at stood at its first key, so the view does not jump.
    const was = o?.orientation?.target;
    const at = typeof was === 'string' ? api.doc.objects.find((x) => x.id === was)?.keyframes[0]?.position : undefined;
    return api.setOrientation({ target: at ?? [0, 0, 0] });
  });
  const forward = choice('Forward axis', (v) => api.setOrientation({ forward: v as Axis }));
  const up = choice('Up axis', (v) => api.setOrientation({ up: v as Axis }));
  const axes = AXIS_CHOICES.map((a) => ({ value: a, label: a }));
  forward.options(axes);
  up.options(axes);

  const point: NumberField[] = [0, 1, 2].map((i) => createNumberField({
    label: `Target ${'XYZ'[i]!}`, range: FIELD_RANGES.positionX, step: 0.5,
    commit: (v) => {
      const t = pointOf(api.doc.objects[api.selectedIndex]?.orientation?.target);
      if (t === undefined) return undefined;
      const next: [number, number, number] = [t[0], t[1], t[2]];
      next[i] = v;
      return api.setOrientation({ target: next });
    },
  }));
  const bank = createNumberField({ label: 'Bank', range: BANK_RANGE, step: 0.1, commit: (v) => api.setOrientation({ bank: v }) });
  const roll = createNumberField({ label: 'Roll', range: FIELD_RANGES.roll, step: 5, unit: '°', commit: (v) => api.setKeyField('roll', v) });
  const fov = createNumberField({ label: 'Field of view', range: FIELD_RANGES.fov, step: 1, unit: '°', commit: (v) => api.setKeyField('fov', v) });

  const element = h('fieldset', { class: 'group orientation-fields' }, h('legend', {}, 'Facing'),
    mode.element, target.element, ...point.map((f) => f.element), forward.element, up.element, bank.element, roll.element, fov.element);

  return {
    element,
    refresh(o, k, objects, fresh) {
      const or = o?.orientation;
      const m = or?.mode ?? 'keys';
      const camera = o?.type === 'camera';
      mode.select.disabled = !o;
      mode.set(m, fresh);
      const t = or?.target;
      const p = pointOf(t);
      // The Target choice lists objects only for what is typed into it (target-choice.ts).
      if (m === 'look-at') target.set(objects, o?.id, t, fresh);
      forward.set(or?.forward ?? '+x', fresh);
      up.set(or?.up ?? '+y', fresh);
      for (let i = 0; i < 3; i++) point[i]!.set(p?.[i], fresh);
      bank.set(or?.bank ?? 0, fresh);
      roll.set(k ? (k.roll ?? 0) : undefined, fresh);
      fov.set(k ? (k.fov ?? DEFAULTS.fovDeg) : undefined, fresh);
      for (const f of [...point, bank, roll, fov]) f.setEnabled(!!k);
      // What applies: cameras always look along -z with +y up; bank is for follow path only.
      const oriented = !!o && m !== 'keys';
      target.element.hidden = m !== 'look-at';
      for (const f of point) f.element.hidden = m !== 'look-at' || p === undefined;
      forward.element.hidden = up.element.hidden = !oriented || camera;
      bank.element.hidden = m !== 'path';
      roll.element.hidden = !oriented;
      fov.element.hidden = !camera;
      // Another object or key: old messages no longer apply.
      if (fresh) for (const c of [mode, target, forward, up]) c.clear();
    },
  };
}
