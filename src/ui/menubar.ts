// The menu bar: File, Edit, Object, View, Help (WAI-ARIA menubar pattern, shortcuts beside entries).
import { command, type Command } from './commands.ts';
import { h } from './dom.ts';
import type { EditorApi, ShellApi } from './editor-api.ts';
import { handleMenuKey, menuItems, openSubmenu, setSubmenuOpen, type MenuHost } from './menu-keyboard.ts';

/** A command's label, '-' for a separator line, or a submenu. */
type Entry = string | { readonly label: string; readonly items: readonly Entry[] };

const MENUS: readonly { label: string; items: readonly Entry[] }[] = [
  { label: 'File', items: ['new', 'open', 'import-model', 'fit-imports', '-', 'save', 'save-as', '-', 'scene-settings', '-', { label: 'Export', items: ['export-json', '-', 'export-video', 'export-glb', 'export-gltf', 'export-png'] }] },
  { label: 'Edit', items: ['undo', 'redo', '-', 'rename', 'delete-object', '-', 'duplicate', 'copy', 'paste', '-', 'fit-duration'] },
  { label: 'Object', items: ['add-cube', 'add-sphere', 'add-cone', 'add-camera', '-', 'add-key', 'delete-key', 'prev-key', 'next-key', '-', 'scale-keys', 'ease-linear', 'ease-smooth', '-', 'translate', 'rotate'] },
  {
    label: 'View',
    items: [
      { label: 'Show keyframes', items: ['show-active', 'show-all', 'show-none'] },
      '-',
      { label: 'Camera', items: ['view-front', 'view-right', 'view-back', 'view-left', '-', 'tilt-up', 'tilt-down', 'view-level', 'view-30', 'view-60', 'view-top'] },
      'reset-view', 'frame-selected', 'frame-all', 'look-through', 'below-ground', '-', { label: 'Time display', items: ['time-seconds', 'time-frames', 'time-timecode'] }, '-', 'wireframe', 'frame-ticks', { label: 'Colour paths by', items: ['colour-none', 'colour-speed', 'colour-acceleration'] }, '-', 'focus-view',
    ],
  },
  { label: 'Help', items: ['manual', 'shortcuts', '-', 'about'] },
];

export function createMenubar(root: HTMLElement, api: EditorApi, shell: ShellApi): void {
  root.setAttribute('role', 'menubar');
  root.setAttribute('aria-label', 'Menu bar');
  const tops: HTMLButtonElement[] = [];
  let open: { button: HTMLButtonElement; menu: HTMLElement } | undefined;
  // Where focus was before the menu bar took it: a command chosen in a menu gives it back there
  // (a dialog it opens returns it there too), instead of dropping it on the page's body.
  let returnFocus: HTMLElement | undefined;
  document.addEventListener('focusin', (e) => {
    const t = e.target;
    if (t instanceof HTMLElement && !root.contains(t) && !t.closest('.menu')) returnFocus = t;
  });
  const giveFocusBack = (fallback: HTMLElement | undefined) => {
    const to = returnFocus?.isConnected && !returnFocus.matches(':disabled') ? returnFocus : fallback;
    to?.focus();
  };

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
        const sub = h('button', { class: 'menu-item submenu', role: 'menuitem', 'aria-haspopup': 'menu', 'aria-expanded': 'false', type: 'button', tabindex: -1 },
          h('span', { class: 'menu-check' }), h('span', { class: 'menu-label' }, entry.label), h('span', { class: 'menu-key' }, '▸'));
        const wrap = h('div', { class: 'submenu-wrap' }, sub);
        const child = buildMenu(entry.items, entry.label);
        child.classList.add('sub');
        wrap.append(child);
        sub.addEventListener('click', (e) => {
          e.stopPropagation();
          // Enter or Space (detail 0) open it and go in, as → does; a click toggles it.
          if (e.detail === 0) openSubmenu(sub);
          else setSubmenuOpen(sub, !wrap.classList.contains('open'));
        });
        menu.append(wrap);
      }
    }
    menu.addEventListener('keydown', (e) => {
      if (!handleMenuKey(e, menu, host)) return;
      e.preventDefault();
      e.stopPropagation();
    });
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
    }, h('span', { class: 'menu-check', 'aria-hidden': 'true' }, checkable && c.checked?.(api) ? '✓' : ''), // aria-checked says it
    h('span', { class: 'menu-label' }, c.label), h('span', { class: 'menu-key' }, c.shortcut ?? ''));
    item.addEventListener('click', (e) => {
      e.stopPropagation();
      if (!enabled) return;
      const bar = open?.button;
      close();
      giveFocusBack(bar);
      c.run(api, shell);
    });
    return item;
  };

  const show = (button: HTMLButtonElement, items: readonly Entry[], focusFirst: boolean, focusLast = false) => {
    close();
    const menu = buildMenu(items, button.textContent ?? '');
    const r = button.getBoundingClientRect();
    menu.style.left = `${r.left}px`;
    menu.style.top = `${r.bottom}px`;
    document.body.append(menu);
    button.setAttribute('aria-expanded', 'true');
    open = { button, menu };
    if (focusFirst) menu.querySelector<HTMLElement>('[role^=menuitem]')?.focus();
    else if (focusLast) menuItems(menu).at(-1)?.focus();
  };

  const host: MenuHost = {
    neighbour: (step) => {
      const at = open ? tops.indexOf(open.button) : -1;
      const next = tops[(at + step + tops.length) % tops.length];
      if (!next) return;
      moveTo(next);
      show(next, MENUS[tops.indexOf(next)]?.items ?? [], true);
    },
    closeAll: () => {
      const button = open?.button;
      close();
      button?.focus();
    },
  };

  // One button of the bar is in the Tab order: the one last focused (roving tabindex).
  const moveTo = (button: HTMLButtonElement) => {
    for (const t of tops) t.tabIndex = t === button ? 0 : -1;
    button.focus();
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
        moveTo(next);
        if (open) show(next, MENUS[tops.indexOf(next)]?.items ?? [], true);
        e.preventDefault();
      } else if (e.key === 'Home' || e.key === 'End') {
        moveTo(tops[e.key === 'Home' ? 0 : tops.length - 1] as HTMLButtonElement);
        e.preventDefault();
        e.stopPropagation(); // not the view's Home
      } else if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
        show(button, m.items, e.key === 'ArrowDown', e.key === 'ArrowUp');
        e.preventDefault();
      } else if (e.key === 'Escape' && open) {
        close();
        e.preventDefault();
      }
    });
    tops.push(button);
    root.append(button);
  });

  // Menus are rebuilt each time they open, so their checks and enabled states are always current.
  document.addEventListener('click', close);
  document.addEventListener('keydown', (e) => { if (e.key === 'Escape') close(); });
}
