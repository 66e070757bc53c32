// The object list: a virtualised listbox (only the visible rows exist, so 10,000 objects stay
// fast). Type marker in the thesis' colours, rename by double-click or F2, delete from the
// right-click menu or with Delete. Names are set with textContent, never parsed as markup, and
// shown through visibleText in a <bdi> (display-text.ts): a right-to-left override cannot turn the
// rows around.
import { LIMITS } from '../core/model/schema.ts';
import type { SceneObject } from '../core/model/types.ts';
import { visibleText, nameElement } from './display-text.ts';
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';
import { handleMenuKey, type MenuHost } from './menu-keyboard.ts';

const ROW_HEIGHT = 26;
const OVERSCAN = 6;

export interface ObjectList {
  startRename(): void;
}

export function createObjectList(root: HTMLElement, api: EditorApi): ObjectList {
  const heading = h('h2', { class: 'panel-title', id: 'objects-title' }, 'Objects');
  const list = h('div', {
    class: 'object-list', role: 'listbox', 'aria-label': 'Objects', tabindex: 0, 'aria-multiselectable': 'true',
  });
  const spacer = h('div', { class: 'object-spacer', role: 'presentation' });
  const empty = h('p', { class: 'object-empty' }, 'No objects yet. Add a cube, sphere or cone from the toolbar.');
  list.append(spacer);
  root.append(heading, list, empty);

  let rendered: { from: number; to: number; doc: unknown; selected: unknown; sizes: number } = { from: 0, to: 0, doc: undefined, selected: undefined, sizes: -1 };
  /** The other selected objects (Ctrl/Shift-click), by id; empty when one is selected. */
  let others = new Set<string>();
  let renaming: { index: number; input: HTMLInputElement } | undefined;
  let contextMenu: HTMLElement | undefined;

  const objects = (): readonly SceneObject[] => api.doc.objects;

  const render = (force = false) => {
    const all = objects();
    const n = all.length;
    empty.hidden = n > 0;
    spacer.style.height = `${n * ROW_HEIGHT}px`;
    const top = list.scrollTop;
    const height = list.clientHeight || 300;
    const from = Math.max(0, Math.floor(top / ROW_HEIGHT) - OVERSCAN);
    const to = Math.min(n, Math.ceil((top + height) / ROW_HEIGHT) + OVERSCAN);
    const sel = api.selection;
    if (!force && rendered.from === from && rendered.to === to && rendered.doc === all && rendered.selected === sel && rendered.sizes === api.modelSizesVersion) return;
    rendered = { from, to, doc: all, selected: sel, sizes: api.modelSizesVersion };
    others = sel.objects.length > 1 ? new Set(sel.objects) : new Set();
    const rows: HTMLElement[] = [];
    for (let i = from; i < to; i++) rows.push(row(all[i] as SceneObject, i));
    spacer.replaceChildren(...rows);
    if (renaming && renaming.index >= from && renaming.index < to) {
      const label = spacer.querySelector(`[data-index="${renaming.index}"] .object-name`);
      label?.replaceWith(renaming.input);
    }
    const current = api.selectedIndex;
    // Only a row that exists can be the active descendant (the others are not rendered).
    if (current >= from && current < to) list.setAttribute('aria-activedescendant', `object-option-${current}`);
    else list.removeAttribute('aria-activedescendant');
  };

  const row = (o: SceneObject, i: number): HTMLElement => {
    const selected = i === api.selectedIndex || others.has(o.id);
    const name = nameElement(o.name, 'object-name');
    const option = h('div', {
      class: `object-row${selected ? ' selected' : ''}`, role: 'option', id: `object-option-${i}`,
      'aria-selected': String(selected), 'aria-setsize': objects().length, 'aria-posinset': i + 1,
      'data-index': i, title: `${visibleText(o.name)} (${o.type}, ${o.keyframes.length} keyframe${o.keyframes.length === 1 ? '' : 's'})`,
    }, h('span', { class: `type-marker ${o.type}`, 'aria-hidden': 'true' }), name,
    h('span', { class: 'object-type' }, o.type), ...modelSize(i));
    option.setAttribute('aria-label', o.name);
    option.style.top = `${i * ROW_HEIGHT}px`;
    return option;
  };

  /** A model's triangles and megabytes beside its type (issue 15 §1). */
  const modelSize = (i: number): HTMLElement[] => {
    const size = api.modelSize(i);
    return size === undefined ? [] : [h('span', { class: 'object-size' }, size)];
  };

  const indexOf = (target: EventTarget | null): number => {
    const el = target instanceof HTMLElement ? target.closest<HTMLElement>('[role=option]') : null;
    return el ? Number(el.dataset.index) : -1;
  };

  const scrollIntoView = (i: number) => {
    const top = i * ROW_HEIGHT;
    if (top < list.scrollTop) list.scrollTop = top;
    else if (top + ROW_HEIGHT > list.scrollTop + list.clientHeight) list.scrollTop = top + ROW_HEIGHT - list.clientHeight;
  };

  const startRename = (index = api.selectedIndex) => {
    const o = objects()[index];
    if (!o) return;
    finishRename(false);
    scrollIntoView(index);
    const input = h('input', { class: 'rename-input', type: 'text', 'aria-label': 'Object name', maxlength: LIMITS.maxNameLength, dir: 'auto' });
    input.value = o.name;
    renaming = { index, input };
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') { e.preventDefault(); finishRename(true); list.focus(); }
      else if (e.key === 'Escape') { e.preventDefault(); finishRename(false); list.focus(); }
    });
    input.addEventListener('blur', () => finishRename(true));
    input.addEventListener('click', (e) => e.stopPropagation());
    input.addEventListener('dblclick', (e) => e.stopPropagation());
    render(true);
    input.focus();
    input.select();
  };

  const finishRename = (commit: boolean) => {
    const r = renaming;
    if (!r) return;
    renaming = undefined;
    if (commit && r.input.value !== objects()[r.index]?.name) api.renameObject(r.index, r.input.value);
    render(true);
  };

  const closeContextMenu = () => {
    contextMenu?.remove();
    contextMenu = undefined;
  };

  const openContextMenu = (index: number, x: number, y: number) => {
    closeContextMenu();
    const item = (label: string, run: () => void) => {
      const b = h('button', { type: 'button', role: 'menuitem', class: 'menu-item', tabindex: -1 }, h('span', { class: 'menu-label' }, label));
      // Focus goes back to the list, not to the page's body with the menu gone (Rename then takes it).
      b.addEventListener('click', (e) => { e.stopPropagation(); closeContextMenu(); list.focus(); run(); });
      return b;
    };
    const menu = h('div', { class: 'menu context-menu', role: 'menu', 'aria-label': 'Object' },
      item('Rename object', () => startRename(index)),
      item('Delete object', () => api.deleteObject(index)));
    menu.style.left = `${x}px`;
    menu.style.top = `${y}px`;
    // The menu bar's keys (menu-keyboard.ts): ↑ ↓ Home End, a letter; Escape and Tab close it.
    const host: MenuHost = { neighbour: () => undefined, closeAll: () => { closeContextMenu(); list.focus(); } };
    menu.addEventListener('keydown', (e) => {
      if (!handleMenuKey(e, menu, host)) return;
      e.preventDefault();
      e.stopPropagation();
    });
    document.body.append(menu);
    contextMenu = menu;
    menu.querySelector<HTMLElement>('[role=menuitem]')?.focus();
  };

  list.addEventListener('scroll', () => render());
  list.addEventListener('click', (e) => {
    const i = indexOf(e.target);
    if (i < 0) return;
    // Ctrl (⌘) adds or removes one object, Shift takes the range from the first selected.
    if (e.ctrlKey || e.metaKey) api.extendObjectSelection(i, 'toggle');
    else if (e.shiftKey) api.extendObjectSelection(i, 'range');
    else api.selectObject(i);
  });
  list.addEventListener('dblclick', (e) => {
    const i = indexOf(e.target);
    if (i >= 0) startRename(i);
  });
  list.addEventListener('contextmenu', (e) => {
    const i = indexOf(e.target);
    if (i < 0) return;
    e.preventDefault();
    api.selectObject(i);
    openContextMenu(i, e.clientX, e.clientY);
  });
  list.addEventListener('keydown', (e) => {
    if (e.target !== list) return;
    const n = objects().length;
    const sel = api.selectedIndex;
    let next: number;
    if (e.key === 'ArrowDown') next = Math.min(n - 1, sel + 1);
    else if (e.key === 'ArrowUp') next = Math.max(0, sel - 1);
    else if (e.key === 'Home') next = 0;
    else if (e.key === 'End') next = n - 1;
    else if (e.key === 'PageDown') next = Math.min(n - 1, sel + Math.max(1, Math.floor(list.clientHeight / ROW_HEIGHT)));
    else if (e.key === 'PageUp') next = Math.max(0, sel - Math.max(1, Math.floor(list.clientHeight / ROW_HEIGHT)));
    else if (e.key === 'ContextMenu' && sel >= 0) {
      const r = list.getBoundingClientRect();
      openContextMenu(sel, r.left + 20, r.top + (sel * ROW_HEIGHT - list.scrollTop) + ROW_HEIGHT);
      e.preventDefault();
      return;
    } else return;
    e.preventDefault();
    e.stopPropagation();
    if (next >= 0) {
      api.selectObject(next);
      scrollIntoView(next);
    }
  });
  document.addEventListener('click', closeContextMenu);

  api.onChange((c) => {
    if (c.doc || c.selection) {
      if (c.selection && api.selectedIndex >= 0) scrollIntoView(api.selectedIndex);
      render();
    }
  });
  new ResizeObserver(() => render(true)).observe(list);
  render(true);
  return { startRename: () => startRename() };
}
