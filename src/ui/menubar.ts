// The menu bar: File, Edit, Object, View, Help (WAI-ARIA menubar pattern, shortcuts beside entries).
import { command, type Command } from './commands.ts';
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';

type Entry = string | '-' | { readonly label: string; readonly items: readonly Entry[] };

const MENUS: readonly { label: string; items: readonly Entry[] }[] = [
  { label: 'File', items: ['new', 'open', '-', 'save', 'save-as', '-', 'scene-settings', '-', { label: 'Export', items: ['export-json', '-', 'export-video', 'export-glb', 'export-gltf', 'export-png'] }] },
  { label: 'Edit', items: ['undo', 'redo', '-', 'rename', 'delete-object'] },
  { label: 'Object', items: ['add-cube', 'add-sphere', 'add-cone', '-', 'add-key', 'delete-key', 'prev-key', 'next-key', '-', 'translate', 'rotate'] },
  {
    label: 'View',
    items: [
      { label: 'Show keyframes', items: ['show-active', 'show-all', 'show-none'] },
      '-',
      { label: 'Camera', items: ['view-front', 'view-right', 'view-back', 'view-left', '-', 'tilt-up', 'tilt-down', 'view-level', 'view-30', 'view-60', 'view-top'] },
      'reset-view', '-', { label: 'Time display', items: ['time-seconds', 'time-frames', 'time-timecode'] }, '-', 'wireframe', '-', 'focus-view',
    ],
  },
  { label: 'Help', items: ['manual', 'shortcuts', '-', 'about'] },
];

export function createMenubar(root: HTMLElement, api: EditorApi): void {
  root.setAttribute('role', 'menubar');
  root.setAttribute('aria-label', 'Menu bar');
  const tops: HTMLButtonElement[] = [];
  let open: { button: HTMLButtonElement; menu: HTMLElement } | undefined;

  const close = () => {
    if (!open) return;
    open.menu.remove();
    open.button.setAttribute('aria-expanded', 'false');
    open = undefined;
  };

  const buildMenu = (items: readonly Entry[], label: string): HTMLElement => {
    const menu = h('div', { class: 'menu', role: 'menu', 'aria-label': label });
    for (const entry of items) {
      if (entry === '-') {
        menu.append(h('div', { role: 'separator', class: 'menu-sep' }));
      } else if (typeof entry === 'string') {
        menu.append(menuItem(command(entry)));
      } else {
        const sub = h('button', { class: 'menu-item submenu', role: 'menuitem', 'aria-haspopup': 'menu', type: 'button', tabindex: -1 },
          h('span', { class: 'menu-check' }), h('span', { class: 'menu-label' }, entry.label), h('span', { class: 'menu-key' }, '▸'));
        const wrap = h('div', { class: 'submenu-wrap' }, sub);
        const child = buildMenu(entry.items, entry.label);
        child.classList.add('sub');
        wrap.append(child);
        sub.addEventListener('click', (e) => { e.stopPropagation(); wrap.classList.toggle('open'); });
        menu.append(wrap);
      }
    }
    menu.addEventListener('keydown', (e) => menuKeys(e, menu));
    return menu;
  };

  const menuItem = (c: Command): HTMLElement => {
    const checkable = c.checked !== undefined;
    const enabled = c.enabled ? c.enabled(api) : true;
    const item = h('button', {
      class: 'menu-item', type: 'button', tabindex: -1,
      role: checkable ? 'menuitemcheckbox' : 'menuitem',
      'aria-checked': checkable ? String(c.checked?.(api) ?? false) : undefined,
      'aria-disabled': enabled ? undefined : 'true',
      'aria-keyshortcuts': c.shortcut,
    }, h('span', { class: 'menu-check' }, checkable && c.checked?.(api) ? '✓' : ''),
    h('span', { class: 'menu-label' }, c.label), h('span', { class: 'menu-key' }, c.shortcut ?? ''));
    item.addEventListener('click', (e) => {
      e.stopPropagation();
      if (!enabled) return;
      close();
      c.run(api);
    });
    return item;
  };

  const show = (button: HTMLButtonElement, items: readonly Entry[], focusFirst: boolean) => {
    close();
    const menu = buildMenu(items, button.textContent ?? '');
    const r = button.getBoundingClientRect();
    menu.style.left = `${r.left}px`;
    menu.style.top = `${r.bottom}px`;
    document.body.append(menu);
    button.setAttribute('aria-expanded', 'true');
    open = { button, menu };
    if (focusFirst) menu.querySelector<HTMLElement>('[role^=menuitem]')?.focus();
  };

  MENUS.forEach((m, i) => {
    const button = h('button', { class: 'menubar-item', role: 'menuitem', 'aria-haspopup': 'menu', 'aria-expanded': 'false', type: 'button', tabindex: i === 0 ? 0 : -1 }, m.label);
    button.addEventListener('click', (e) => {
      e.stopPropagation();
      if (open?.button === button) close();
      else show(button, m.items, e.detail === 0);
    });
    button.addEventListener('mouseenter', () => { if (open && open.button !== button) show(button, m.items, false); });
    button.addEventListener('keydown', (e) => {
      if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
        const next = tops[(i + (e.key === 'ArrowRight' ? 1 : tops.length - 1)) % tops.length] as HTMLButtonElement;
        next.focus();
        if (open) show(next, MENUS[tops.indexOf(next)]?.items ?? [], true);
        e.preventDefault();
      } else if (e.key === 'ArrowDown') {
        show(button, m.items, true);
        e.preventDefault();
      }
    });
    tops.push(button);
    root.append(button);
  });

  const menuKeys = (e: KeyboardEvent, menu: HTMLElement) => {
    const items = [...menu.querySelectorAll<HTMLElement>(':scope > [role^=menuitem], :scope > .submenu-wrap > [role^=menuitem]')];
    const at = items.indexOf(document.activeElement as HTMLElement);
    if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      const d = e.key === 'ArrowDown' ? 1 : items.length - 1;
      items[(at + d) % items.length]?.focus();
      e.preventDefault();
      e.stopPropagation();
    } else if (e.key === 'Escape') {
      const button = open?.button;
      close();
      button?.focus();
      e.preventDefault();
      e.stopPropagation();
    }
  };

  // Menus are rebuilt each time they open, so their checks and enabled states are always current.
  document.addEventListener('click', close);
  document.addEventListener('keydown', (e) => { if (e.key === 'Escape') close(); });
}
