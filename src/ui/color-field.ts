// A colour field for the keyframe window (version 2's per-key `color`): the browser's colour picker,
// named by the label, beside a text field for `#rrggbb` that refuses anything else with a message,
// as the number fields do. Both take their value on change (the picker when it closes, the text
// on Enter or when it loses focus), so one pick is one undo step.
import { h, uniqueId } from './dom.ts';

export interface ColorField {
  readonly element: HTMLElement;
  readonly picker: HTMLInputElement;
  readonly text: HTMLInputElement;
  set(value: string | undefined): void;
  setEnabled(on: boolean): void;
}

const HEX = /^#?([0-9a-fA-F]{6})$/;

export function createColorField(o: { label: string; commit(value: string): string | undefined }): ColorField {
  const id = uniqueId('color');
  const errorId = `${id}-error`;
  const picker = h('input', { id, type: 'color', class: 'color-input', 'aria-describedby': errorId });
  const text = h('input', {
    type: 'text', class: 'color-text', autocomplete: 'off', spellcheck: 'false', maxlength: 7,
    'aria-label': `${o.label} hex`, 'aria-describedby': errorId,
  });
  const error = h('span', { class: 'field-error', id: errorId, role: 'status', 'aria-live': 'polite' });
  const element = h('div', { class: 'field' },
    h('label', { for: id }, o.label), h('span', { class: 'field-input' }, picker, text), error);
  let stored: string | undefined;

  const showError = (message: string) => {
    error.textContent = message;
    text.setAttribute('aria-invalid', 'true');
    element.classList.add('invalid');
  };
  const clearError = () => {
    error.textContent = '';
    text.removeAttribute('aria-invalid');
    element.classList.remove('invalid');
  };
  const take = (value: string): boolean => {
    const m = HEX.exec(value.trim());
    if (!m) {
      showError(`Not a colour: ${value.trim().slice(0, 40)} (use #rrggbb)`);
      return false;
    }
    const hex = `#${(m[1] as string).toLowerCase()}`;
    clearError();
    if (hex === stored) return true;
    const refusal = o.commit(hex);
    if (typeof refusal === 'string') { showError(refusal); return false; }
    return true;
  };

  picker.addEventListener('change', () => take(picker.value));
  text.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      if (take(text.value)) text.select();
    } else if (e.key === 'Escape') {
      e.preventDefault();
      clearError();
      text.value = stored ?? '';
    }
  });
  text.addEventListener('blur', () => {
    if (stored !== undefined && text.value !== stored && !take(text.value)) text.value = stored;
  });

  return {
    element, picker, text,
    set(value) {
      stored = value;
      picker.value = value ?? '#000000';
      if (document.activeElement !== text || !element.classList.contains('invalid')) {
        text.value = value ?? '';
        clearError();
      }
    },
    setEnabled(on) {
      picker.disabled = text.disabled = !on;
      if (!on) clearError();
    },
  };
}
