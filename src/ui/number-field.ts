// A number field that takes its value on Enter or when it loses focus. A value that is not a
// number or out of range is refused with a message beside the field and never stored.
import { parseFieldValue, type FieldRange } from '../core/edit/fields.ts';
import { visibleLines } from './display-text.ts';
import { formatNumber, h, uniqueId } from './dom.ts';

/** What a field shows where the selected keys' values differ. */
export const MIXED = '—';

export interface NumberField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /**
   * Shows the model's value. A different value, or `fresh` (another object or key now feeds the
   * field), replaces refused text and clears its message: the message was about a value gone.
   */
  set(value: number | undefined, fresh?: boolean): void;
  /**
   * Several selected keys differ here: the field shows MIXED ("—"); a value typed then is
   * committed even when it equals `value` (it goes to all of them). set() ends it.
   */
  setMixed(value: number, fresh?: boolean): void;
  setEnabled(on: boolean): void;
  /** Changes the accepted range (the key number's maximum follows the number of keys). */
  setRange(range: FieldRange): void;
  /** Shown but not typed into (a value derived from others: a speed solved for a pin). */
  setReadOnly(on: boolean): void;
  /** A refusal that came from elsewhere (a toggle beside the field), shown as a typed one's is. */
  showMessage(message: string): void;
}

export interface NumberFieldOptions {
  readonly label: string;
  readonly range: FieldRange;
  readonly step: number;
  readonly integer?: boolean;
  readonly unit?: string;
  /** Commit on Enter even when the value did not change (the key number: jump to the key again). */
  readonly commitSame?: boolean;
  /** Stores the value; a returned message refuses it and shows beside the field. */
  commit(value: number): string | undefined | void;
}

export function createNumberField(o: NumberFieldOptions): NumberField {
  const id = uniqueId('field');
  const errorId = `${id}-error`;
  const input = h('input', {
    id, type: 'text', inputmode: 'decimal', role: 'spinbutton', autocomplete: 'off', spellcheck: 'false',
    class: 'number-input', 'aria-valuemin': o.range.min, 'aria-valuemax': o.range.max, 'aria-describedby': errorId,
  });
  const error = h('span', { class: 'field-error', id: errorId, role: 'status', 'aria-live': 'polite' });
  const element = h('div', { class: 'field' },
    h('label', { for: id }, o.label),
    h('span', { class: 'field-input' }, input, o.unit ? h('span', { class: 'unit', 'aria-hidden': 'true' }, o.unit) : null),
    error);
  let stored: number | undefined;
  let mixed = false;
  let range = o.range;
  const shown = () => (mixed ? MIXED : stored === undefined ? '' : formatNumber(stored));

  const showError = (message: string) => {
    error.textContent = visibleLines(message); // a refusal may quote the object's name
    input.setAttribute('aria-invalid', 'true');
    element.classList.add('invalid');
  };
  const clearError = () => {
    error.textContent = '';
    input.removeAttribute('aria-invalid');
    element.classList.remove('invalid');
  };

  const commit = (enter = false): boolean => {
    if (stored === undefined || input.disabled || input.readOnly) return true;
    const text = input.value;
    if (text === shown() || (mixed && text.trim() === '')) {
      if (mixed) input.value = MIXED;
      clearError();
      if (enter && o.commitSame) o.commit(stored);
      return true;
    }
    const parsed = parseFieldValue(text, range);
    if (!parsed.ok) { showError(parsed.message); return false; }
    if (o.integer && !Number.isInteger(parsed.value)) { showError('Must be a whole number'); return false; }
    clearError();
    if (mixed || parsed.value !== stored || (enter && o.commitSame)) {
      const refusal = o.commit(parsed.value);
      if (typeof refusal === 'string') { showError(refusal); return false; }
    }
    return true;
  };

  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      if (commit(true)) input.select();
    } else if (e.key === 'Escape') {
      e.preventDefault();
      clearError();
      if (stored !== undefined) input.value = shown();
      input.select();
    } else if ((e.key === 'ArrowUp' || e.key === 'ArrowDown') && stored !== undefined && !input.readOnly && !mixed) {
      e.preventDefault();
      const d = (e.key === 'ArrowUp' ? 1 : -1) * o.step * (e.shiftKey ? 10 : 1);
      const next = Math.min(range.max, Math.max(range.min, Math.round((stored + d) * 1e6) / 1e6));
      clearError();
      // A range open at its minimum (scale) stops short of it instead of storing it.
      if (next !== stored && (range.exclusiveMin !== true || next > range.min)) o.commit(next);
    }
  });
  input.addEventListener('blur', () => {
    // Leaving a bad value keeps the message but shows the stored value again: it was not taken.
    if (!commit() && stored !== undefined) input.value = shown();
  });

  return {
    element, input,
    set(value, fresh = false) {
      const replaced = fresh || value !== stored || mixed;
      mixed = false;
      stored = value;
      const text = value === undefined ? '' : formatNumber(value);
      if (replaced) clearError();
      if (document.activeElement !== input || !element.classList.contains('invalid')) input.value = text;
      input.removeAttribute('aria-valuetext');
      if (value === undefined) input.removeAttribute('aria-valuenow');
      else input.setAttribute('aria-valuenow', String(value));
    },
    setMixed(value, fresh = false) {
      const replaced = fresh || !mixed;
      mixed = true;
      stored = value;
      if (replaced) clearError();
      if (document.activeElement !== input || !element.classList.contains('invalid')) input.value = MIXED;
      input.removeAttribute('aria-valuenow');
      input.setAttribute('aria-valuetext', 'mixed');
    },
    setRange(r) {
      range = r;
      input.setAttribute('aria-valuemin', String(r.min));
      input.setAttribute('aria-valuemax', String(r.max));
    },
    setEnabled(on) {
      input.disabled = !on;
      if (!on) clearError();
    },
    setReadOnly(on) {
      input.readOnly = on;
      element.classList.toggle('derived', on);
    },
    showMessage: showError,
  };
}
