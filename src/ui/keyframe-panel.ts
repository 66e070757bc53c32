// The keyframe window (thesis fig. 2.4): the current key's number, position, rotation, speed,
// tangent length and hold; path and rotation interpolation; which keyframes the view shows;
// and the keyframe buttons below.
import { ARRIVAL_RANGE, FIELD_RANGES, keyFieldValue, type FieldName } from '../core/edit/fields.ts';
import { TYPE_COLOR_HEX } from '../core/model/colors.ts';
import type { Ease, PathInterpolation, RotationInterpolation } from '../core/model/types.ts';
import { keyArrivalSec, keySpeed, keySpeedFrom } from '../core/motion/query.ts';
import type { ShowKeyframes } from '../viewport/overlays.ts';
import { command } from './commands.ts';
import { visibleText } from './display-text.ts';
import { h, uniqueId } from './dom.ts';
import { icon } from './icons.ts';
import { keepFocusAboveBar } from './keep-clear.ts';
import type { EditorApi, ShellApi } from './editor-api.ts';
import { createColorField } from './color-field.ts';
import { createModelFields } from './model-fields.ts';
import { createNumberField, type NumberField } from './number-field.ts';
import { isMixed, selectedKeyframes } from './selected-keys.ts';
import { createOrientationFields } from './orientation-fields.ts';

const FIELDS: readonly { field: FieldName; label: string; step: number; unit?: string }[] = [
  { field: 'positionX', label: 'Position X', step: 0.5 },
  { field: 'positionY', label: 'Position Y', step: 0.5 },
  { field: 'positionZ', label: 'Position Z', step: 0.5 },
  { field: 'rotationX', label: 'Rotation X', step: 5, unit: '°' },
  { field: 'rotationY', label: 'Rotation Y', step: 5, unit: '°' },
  { field: 'rotationZ', label: 'Rotation Z', step: 5, unit: '°' },
];

export function createKeyframePanel(root: HTMLElement, api: EditorApi, shell: ShellApi): void {
  const title = h('h2', { class: 'panel-title' }, 'Keyframe');
  const objectName = h('p', { class: 'keyframe-object', dir: 'auto' });

  const keyNumber = createNumberField({
    label: 'Keyframe number', range: { min: 1, max: 100000 }, step: 1, integer: true, commitSame: true,
    commit: (v) => api.selectKey(v - 1),
  });
  const keyCount = h('span', { class: 'key-count' });
  keyNumber.element.querySelector('.field-input')?.append(keyCount);

  const fields = new Map<FieldName, NumberField>();
  const make = (field: FieldName, label: string, step: number, unit?: string) => {
    const f = createNumberField({ label, range: FIELD_RANGES[field], step, unit, commit: (v) => api.setKeyField(field, v) });
    fields.set(field, f);
    return f.element;
  };

  const position = h('fieldset', { class: 'group' }, h('legend', {}, 'Position'));
  const rotation = h('fieldset', { class: 'group' }, h('legend', {}, 'Rotation (degrees)'));
  for (const f of FIELDS) (f.field.startsWith('position') ? position : rotation).append(make(f.field, f.label, f.step, f.unit));

  // Speed: the thesis' 1–10 slider beside a number field that takes the file format's 0–1000.
  const sliderId = uniqueId('speed-slider');
  const slider = h('input', { id: sliderId, type: 'range', min: 1, max: 10, step: 0.5, class: 'speed-slider', 'aria-label': 'Velocity (1–10)', title: 'Speed on the thesis\' scale of 1 to 10' });
  const speed = make('speed', 'Speed', 0.5, 'u/s');
  speed.classList.add('speed-field');
  speed.querySelector('.field-input')?.prepend(slider);
  let sliderGesture = false;
  // One drag of the slider is one undo step.
  slider.addEventListener('input', () => { sliderGesture = true; api.previewKeyField('speed', Number(slider.value)); });
  slider.addEventListener('change', () => { sliderGesture = false; api.commitKeyField(); });
  const motionGroup = h('fieldset', { class: 'group' }, h('legend', {}, 'Motion'),
    speed, make('tangent', 'Tangent length', 0.1), make('hold', 'Hold', 0.5, 's'));

  // Version 2: scale and colour at this key (keys without them show 1 and the type's colour).
  const color = createColorField({ label: 'Color', commit: (v) => api.setKeyColor(v) });
  const look = h('fieldset', { class: 'group' }, h('legend', {}, 'Look'), make('scale', 'Scale', 0.1), color.element);

  const select = (label: string, options: readonly string[], onChange: (v: string) => void) => {
    const id = uniqueId('select');
    const s = h('select', { id });
    for (const o of options) s.append(h('option', { value: o }, o));
    s.addEventListener('change', () => onChange(s.value));
    return { select: s, element: h('div', { class: 'field' }, h('label', { for: id }, label), h('span', { class: 'field-input' }, s)) };
  };
  // A speed solved for a pin is derived: shown, marked, and not typed (the pin decides it).
  const derivedId = uniqueId('speed-derived');
  const derived = h('span', { class: 'field-hint', id: derivedId }, '');
  speed.append(derived);
  const speedInput = fields.get('speed')?.input;
  speedInput?.setAttribute('aria-describedby', `${speedInput.getAttribute('aria-describedby') ?? ''} ${derivedId}`.trim());

  // Version 2 timing: the ease of the segment leaving this key, and its pinned arrival.
  const easeSel = select('Ease', ['linear', 'smooth'], (v) => api.setKeyEase(v as Ease));
  const arrive = createNumberField({ label: 'Arrive at', range: ARRIVAL_RANGE, step: 0.1, unit: 's', commit: (v) => api.setKeyArrival(v) });
  const pinId = uniqueId('pin');
  const pin = h('input', { type: 'checkbox', id: pinId, class: 'pin-toggle', 'aria-label': 'Pin arrival', title: 'Pin: the key arrives at this time; the speeds before it are solved' });
  arrive.element.querySelector('.field-input')?.append(pin, h('label', { for: pinId, class: 'pin-label', 'aria-hidden': 'true' }, 'pin'));
  pin.addEventListener('change', () => {
    const refusal = api.setKeyPinned(pin.checked);
    if (refusal !== undefined) {
      pin.checked = !pin.checked;
      arrive.showMessage(refusal);
    }
  });
  motionGroup.append(easeSel.element, arrive.element);
  const pathSel = select('Path', ['linear', 'catmull-rom', 'natural'], (v) => api.setInterpolation({ path: v as PathInterpolation }));
  const rotSel = select('Rotation interpolation', ['euler', 'quaternion'], (v) => api.setInterpolation({ rotation: v as RotationInterpolation }));
  const interp = h('fieldset', { class: 'group' }, h('legend', {}, 'Interpolation'), pathSel.element, rotSel.element);

  // Version 2: centripetal Catmull-Rom (no cusps); and the path runs on from the last key back to the first.
  pathSel.select.append(h('option', { value: 'centripetal' }, 'centripetal'));
  const closedId = uniqueId('closed');
  const closed = h('input', { id: closedId, type: 'checkbox' });
  closed.addEventListener('change', () => {
    // A refused change leaves the document as it was, and the box with it (the status line says why).
    if (api.setInterpolation({ closed: closed.checked }) !== undefined) closed.checked = !closed.checked;
  });
  interp.append(h('div', { class: 'field check-field' }, h('label', { for: closedId }, 'Closed path'), h('span', { class: 'field-input' }, closed)));

  // Version 2: Orientation, Target, axes, Bank, Roll, Field of view; and while the orientation is
  // follow path or look at, the typed rotations are kept in the file but unused, so read-only.
  const facing = createOrientationFields(api);
  const rotationNote = h('p', { class: 'field-note', hidden: true }, 'Not used while Orientation is follow path or look at: kept for keys mode.');
  rotation.append(rotationNote);

  const radioName = uniqueId('show');
  const show = h('fieldset', { class: 'group show-keyframes', role: 'radiogroup', 'aria-label': 'Show keyframes' }, h('legend', {}, 'Show keyframes'));
  const radios = new Map<ShowKeyframes, HTMLInputElement>();
  for (const [value, label] of [['active', 'Active object'], ['all', 'All objects'], ['none', 'None']] as const) {
    const id = uniqueId('radio');
    const r = h('input', { type: 'radio', name: radioName, id, value });
    r.addEventListener('change', () => { if (r.checked) api.setShowKeyframes(value); });
    radios.set(value, r);
    show.append(h('span', { class: 'radio' }, r, h('label', { for: id }, label)));
  }

  const buttons = h('div', { class: 'key-buttons', role: 'group', 'aria-label': 'Keyframe buttons' });
  const keyButtons = new Map<string, HTMLButtonElement>();
  for (const [id, name, glyph] of [['prev-key', 'Previous keyframe', 'prev'], ['add-key', 'Add keyframe', 'plus'], ['delete-key', 'Delete keyframe', 'minus'], ['next-key', 'Next keyframe', 'next']] as const) {
    const c = command(id);
    const b = h('button', { type: 'button', class: 'key-button', 'aria-label': name, title: `${name} (${c.shortcut ?? ''})` }, icon(glyph));
    b.addEventListener('click', () => c.run(api, shell));
    keyButtons.set(id, b);
    buttons.append(b);
  }

  const model = createModelFields(api);
  const body = h('div', { class: 'keyframe-body' }, keyNumber.element, position, rotation, motionGroup, look, model.element, interp, facing.element);
  root.append(title, objectName, body, show, buttons);
  keepFocusAboveBar(root, buttons);

  let source = '';
  const refresh = () => {
    const o = api.doc.objects[api.selectedIndex];
    const k = o?.keyframes[api.currentKey];
    // Another object or key: the fields' old messages no longer apply.
    const now = o ? `${o.id}\u0000${api.currentKey}` : '';
    const fresh = now !== source;
    source = now;
    objectName.textContent = o ? visibleText(o.name) : 'No object selected';
    objectName.classList.toggle('none', !o);
    keyNumber.setEnabled(!!o);
    keyNumber.set(o ? api.currentKey + 1 : undefined, fresh);
    keyNumber.setRange({ min: 1, max: o?.keyframes.length ?? 1 });
    keyCount.textContent = o ? `of ${o.keyframes.length}` : '';
    color.setEnabled(!!k);
    color.set(o && k ? (k.color ?? TYPE_COLOR_HEX[o.type]) : undefined);
    // Several keys selected: a field where they differ shows "—" (a typed value goes to all).
    const chosen = selectedKeyframes(api.doc, api.selection, api.selectedIndex);
    for (const [name, f] of fields) {
      f.setEnabled(!!k);
      const v = k ? keyFieldValue(k, name) : undefined;
      if (v !== undefined && isMixed(chosen, name)) f.setMixed(v, fresh);
      else f.set(v, fresh);
    }
    // Timing: the speed the engine uses, the ease, and the arrival (pinned or not).
    const m = o && k ? api.motion.motion(api.selectedIndex) : undefined;
    const solved = !!m && keySpeedFrom(m, api.currentKey) === 'solved';
    if (m && solved) fields.get('speed')?.set(keySpeed(m, api.currentKey), fresh);
    fields.get('speed')?.setReadOnly(solved);
    derived.textContent = solved ? 'derived: solved so that the pinned keys arrive on time' : '';
    easeSel.select.disabled = !k;
    if (o && k) easeSel.select.value = k.ease ?? o.interpolation.ease ?? 'linear';
    const pinnable = !!k && api.currentKey > 0;
    arrive.setEnabled(pinnable);
    arrive.set(m ? keyArrivalSec(m, api.currentKey) : undefined, fresh);
    pin.disabled = !pinnable;
    pin.checked = k?.time !== undefined;
    slider.disabled = !k || solved;
    if (k && !sliderGesture) slider.value = String(Math.min(10, Math.max(1, m && solved ? keySpeed(m, api.currentKey) : k.speed)));
    pathSel.select.disabled = rotSel.select.disabled = !o;
    if (o) {
      pathSel.select.value = o.interpolation.path;
      rotSel.select.value = o.interpolation.rotation;
    }
    model.refresh(fresh);
    closed.disabled = !o;
    closed.checked = o?.interpolation.closed === true;
    facing.refresh(o, k, api.doc.objects, fresh);
    const unused = o?.orientation !== undefined && o.orientation.mode !== 'keys';
    rotationNote.hidden = !unused;
    for (const f of FIELDS) if (f.field.startsWith('rotation')) fields.get(f.field)!.input.readOnly = unused;
    for (const [value, r] of radios) r.checked = api.showKeyframes === value;
    for (const [id, b] of keyButtons) {
      const n = o?.keyframes.length ?? 0;
      // Dimmed, not disabled: a click on a button that cannot act simply does nothing.
      b.classList.toggle('dim', !o || (id === 'delete-key' && n <= 1) || (id === 'prev-key' && api.currentKey <= 0) || (id === 'next-key' && api.currentKey >= n - 1));
    }
  };
  api.onChange((c) => { if (c.doc || c.selection || c.view) refresh(); });
  refresh();
}
