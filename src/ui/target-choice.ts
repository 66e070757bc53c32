// The look-at Target of the keyframe window (SPEC §7 "Target"): a searchable choice, since one
// <option> per object is unusable and heavy at 100,000 objects. An ARIA combobox (WAI-ARIA APG's
// "list autocomplete" pattern): type part of an object's name (or id) and the list under the field
// offers the matches, at most MAX_TARGET_OPTIONS of them, and always "Point (X, Y, Z)" last. Arrow
// keys move through the list, Enter or a click takes the option, Escape closes the list and shows
// what is stored again; leaving the field without choosing changes nothing.
import type { SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { visibleText } from './display-text.ts';
import { h, uniqueId } from './dom.ts';

/** The most objects one refresh of the list offers (the rest are found by typing more). */
export const MAX_TARGET_OPTIONS = 200;
export const POINT_LABEL = 'Point (X, Y, Z)';

/** What the choice stands for: an object (by id) or a fixed point. */
export type TargetPick = { readonly id: string } | 'point';

export interface TargetMatches {
  /** Indices into the objects, in document order, at most `limit` of them. */
  readonly indices: readonly number[];
  /** How many matched in all. */
  readonly total: number;
}

/** Lower-cased names and ids, kept per object list (documents are immutable, so the list's identity says when). */
const searchText = new WeakMap<readonly SceneObject[], readonly string[]>();

function textsOf(objects: readonly SceneObject[]): readonly string[] {
  let texts = searchText.get(objects);
  if (!texts) {
    texts = objects.map((o) => `${o.name}\u0000${o.id}`.toLowerCase());
    searchText.set(objects, texts);
  }
  return texts;
}

/**
 * The objects whose name or id holds `query` (case does not matter; an empty query matches all),
 * leaving out the object `self` (an object looking at itself is allowed in the file, but not
 * offered) unless it is the `current` target.
 */
export function targetMatches(objects: readonly SceneObject[], query: string, self: string | undefined, current: string | undefined, limit = MAX_TARGET_OPTIONS): TargetMatches {
  const q = query.trim().toLowerCase();
  const texts = textsOf(objects);
  const indices: number[] = [];
  let total = 0;
  for (let i = 0; i < objects.length; i++) {
    const id = objects[i]!.id;
    if (id === self && id !== current) continue;
    if (q !== '' && !texts[i]!.includes(q)) continue;
    total++;
    if (indices.length < limit) indices.push(i);
  }
  return { indices, total };
}

export interface TargetChoice {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /** Shows the stored target (an object id, or a point) of object `self`; `fresh`: another object now feeds it. */
  set(objects: readonly SceneObject[], self: string | undefined, target: string | Vec3Tuple | undefined, fresh: boolean): void;
  clear(): void;
}

/** `pick` stores the choice; a message refuses it and shows beside the field. */
export function createTargetChoice(label: string, pick: (value: TargetPick) => string | undefined): TargetChoice {
  const id = uniqueId('target');
  const listId = `${id}-list`, errorId = `${id}-error`, moreId = `${id}-more`;
  const input = h('input', {
    id, type: 'text', role: 'combobox', autocomplete: 'off', spellcheck: 'false', class: 'number-input target-input',
    'aria-autocomplete': 'list', 'aria-expanded': 'false', 'aria-controls': listId, 'aria-describedby': `${errorId} ${moreId}`,
  });
  const list = h('ul', { id: listId, role: 'listbox', class: 'target-list', 'aria-label': label, hidden: true });
  const more = h('span', { id: moreId, class: 'field-hint target-more' }, '');
  const error = h('span', { class: 'field-error', id: errorId, role: 'status', 'aria-live': 'polite' });
  const element = h('div', { class: 'field target-choice' },
    h('label', { for: id }, label), h('span', { class: 'field-input' }, input, list), error, more);

  let objects: readonly SceneObject[] = [];
  let self: string | undefined;
  let current: string | undefined;
  let shown = '';
  /** What `shown` was found from (so a refresh with nothing new looks nothing up). */
  let shownFor: { objects: readonly SceneObject[]; target: string | undefined } | undefined;
  /** What each listed option stands for, in list order. */
  let picks: TargetPick[] = [];
  let active = -1;

  const say = (message: string | undefined) => {
    error.textContent = message === undefined ? '' : visibleText(message);
    element.classList.toggle('invalid', message !== undefined);
    if (message === undefined) input.removeAttribute('aria-invalid');
    else input.setAttribute('aria-invalid', 'true');
  };
  const close = () => {
    list.hidden = true;
    list.replaceChildren();
    picks = [];
    active = -1;
    more.textContent = '';
    input.setAttribute('aria-expanded', 'false');
    input.removeAttribute('aria-activedescendant');
  };
  const setActive = (i: number) => {
    const items = list.children;
    items[active]?.setAttribute('aria-selected', 'false');
    active = i;
    const item = items[i];
    if (!item) { input.removeAttribute('aria-activedescendant'); return; }
    item.setAttribute('aria-selected', 'true');
    input.setAttribute('aria-activedescendant', item.id);
    item.scrollIntoView?.({ block: 'nearest' });
  };
  /** The list for what is typed: bounded, so a big scene builds no more than MAX_TARGET_OPTIONS + 1 options. */
  const open = (query: string) => {
    const found = targetMatches(objects, query, self, current);
    picks = [...found.indices.map((i) => ({ id: objects[i]!.id })), 'point'];
    const labels = [...found.indices.map((i) => visibleText(objects[i]!.name)), POINT_LABEL];
    list.replaceChildren(...labels.map((text, i) => h('li', { id: `${listId}-${i}`, role: 'option', 'aria-selected': 'false', class: 'target-option' }, text)));
    const hidden = found.total - found.indices.length;
    more.textContent = found.total === 0 && query.trim() !== '' ? `No object's name holds "${visibleText(query.trim())}"`
      : hidden > 0 ? `${found.indices.length} of ${found.total} objects listed: type more of the name` : '';
    list.hidden = false;
    input.setAttribute('aria-expanded', 'true');
    setActive(0);
  };
  const choose = (i: number) => {
    const p = picks[i];
    if (p === undefined) return;
    close();
    // What is stored already is not stored again (a point picked again would start over).
    const same = p === 'point' ? current === undefined : p.id === current;
    if (!same) say(pick(p));
    input.value = shown;
    input.select();
  };

  input.addEventListener('input', () => open(input.value));
  // Focus selects the name shown, so typing replaces it; the click that focused must not put the
  // caret back (its mouseup would).
  let focusing = false;
  input.addEventListener('focus', () => { input.select(); focusing = true; });
  input.addEventListener('mouseup', (e) => { if (focusing) e.preventDefault(); focusing = false; });
  input.addEventListener('keydown', () => { focusing = false; });
  input.addEventListener('keydown', (e) => {
    const opened = !list.hidden;
    if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      if (!opened) { open(e.altKey || input.value === shown ? '' : input.value); return; }
      const n = picks.length;
      setActive(((active + (e.key === 'ArrowDown' ? 1 : -1)) % n + n) % n);
    } else if (e.key === 'Enter' && opened) {
      e.preventDefault();
      choose(active);
    } else if (e.key === 'Escape' && (opened || input.value !== shown)) {
      // Only the list closes: the key goes no further (it would cancel a drag or leave the panel).
      e.preventDefault();
      e.stopPropagation();
      close();
      input.value = shown;
      input.select();
    }
  });
  // A press on the list would take the focus from the field (and close the list) before the click.
  list.addEventListener('mousedown', (e) => e.preventDefault());
  list.addEventListener('click', (e) => {
    const item = (e.target as Element).closest('[role="option"]');
    if (item) choose([...list.children].indexOf(item));
  });
  input.addEventListener('blur', () => {
    close();
    input.value = shown;
  });

  return {
    element, input,
    set(list, selfId, target, fresh) {
      objects = list;
      self = selfId;
      current = typeof target === 'string' ? target : undefined;
      // The target's name is looked up only when the objects or the target changed.
      if (shownFor?.objects !== list || shownFor.target !== current) {
        shownFor = { objects: list, target: current };
        shown = current === undefined ? POINT_LABEL : visibleText(list.find((o) => o.id === current)?.name ?? current);
      }
      if (fresh) say(undefined);
      // What the user is typing stays; the list follows the new objects at the next key.
      if (document.activeElement !== input || input.getAttribute('aria-expanded') !== 'true') input.value = shown;
    },
    clear: () => say(undefined),
  };
}
