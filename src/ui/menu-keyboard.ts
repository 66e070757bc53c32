// The keys inside an open menu, after the WAI-ARIA menu pattern: ↑ ↓ move (wrapping), Home/End
// jump, a letter jumps to the next item starting with it, → opens a submenu and focuses its first
// item (on a plain item it opens the next menu of the bar), ← and Escape close a submenu back to
// its item (in a top menu ← opens the previous menu, Escape closes it), Enter and Space open a
// submenu. Tab closes every menu.

export interface MenuHost {
  /** Opens the menu bar's neighbouring menu (−1: left, 1: right) and focuses its first item. */
  neighbour(step: 1 | -1): void;
  /** Closes every open menu and focuses the menu bar's button of the menu that was open. */
  closeAll(): void;
}

const ITEMS = ':scope > [role^=menuitem], :scope > .submenu-wrap > [role^=menuitem]';

/** The items of one menu, without those of its submenus. */
export function menuItems(menu: HTMLElement): HTMLElement[] {
  return [...menu.querySelectorAll<HTMLElement>(ITEMS)];
}

/** The submenu an item opens, if it opens one. */
function submenuOf(item: HTMLElement): HTMLElement | undefined {
  if (item.getAttribute('aria-haspopup') !== 'menu') return undefined;
  return item.parentElement?.querySelector<HTMLElement>(':scope > .menu.sub') ?? undefined;
}

/** The item that opened a submenu (undefined for a top menu). */
function openerOf(menu: HTMLElement): HTMLElement | undefined {
  if (!menu.classList.contains('sub')) return undefined;
  return menu.parentElement?.querySelector<HTMLElement>(':scope > [role=menuitem]') ?? undefined;
}

export function setSubmenuOpen(item: HTMLElement, open: boolean): void {
  item.parentElement?.classList.toggle('open', open);
  item.setAttribute('aria-expanded', String(open));
}

/** Opens an item's submenu (closing its open siblings) and focuses the submenu's first item. */
export function openSubmenu(item: HTMLElement): void {
  const sub = submenuOf(item);
  if (!sub) return;
  const menu = item.closest<HTMLElement>('[role=menu]');
  if (menu) for (const other of menuItems(menu)) if (other !== item && submenuOf(other)) setSubmenuOpen(other, false);
  setSubmenuOpen(item, true);
  menuItems(sub)[0]?.focus();
}

function label(item: HTMLElement): string {
  return (item.querySelector('.menu-label')?.textContent ?? item.textContent ?? '').trim().toLowerCase();
}

/** The next item after `from` (wrapping) whose label starts with `letter`. */
export function typeAhead(items: readonly HTMLElement[], from: number, letter: string): HTMLElement | undefined {
  const l = letter.toLowerCase();
  for (let i = 1; i <= items.length; i++) {
    const item = items[(from + i + items.length) % items.length] as HTMLElement;
    if (label(item).startsWith(l)) return item;
  }
  return undefined;
}

/** Handles a key pressed in `menu`; returns whether it did something with it. */
export function handleMenuKey(e: KeyboardEvent, menu: HTMLElement, host: MenuHost): boolean {
  const items = menuItems(menu);
  const current = document.activeElement as HTMLElement;
  const at = items.indexOf(current);
  if (at < 0) return false; // the key belongs to a submenu's item: its own menu handled it
  const focus = (i: number) => items[(i + items.length) % items.length]?.focus();
  const opener = openerOf(menu);
  const closeBack = () => {
    if (!opener) return;
    setSubmenuOpen(opener, false);
    opener.focus();
  };
  // Moving within a menu closes the submenu of the item being left.
  const leave = () => { if (submenuOf(current)) setSubmenuOpen(current, false); };
  switch (e.key) {
    case 'ArrowDown': leave(); focus(at + 1); return true;
    case 'ArrowUp': leave(); focus(at - 1); return true;
    case 'Home': leave(); focus(0); return true;
    case 'End': leave(); focus(items.length - 1); return true;
    case 'ArrowRight':
      if (submenuOf(current)) openSubmenu(current);
      else host.neighbour(1);
      return true;
    case 'ArrowLeft':
      if (opener) closeBack();
      else host.neighbour(-1);
      return true;
    case 'Escape':
      if (opener) closeBack();
      else host.closeAll();
      return true;
    case 'Enter':
    case ' ':
      if (!submenuOf(current)) return false; // a command: the button's own click runs it
      openSubmenu(current);
      return true;
    case 'Tab':
      host.closeAll(); // focus goes back to the bar, and Tab goes on from there
      return false;
    default:
      if (e.key.length === 1 && e.key !== ' ' && !e.ctrlKey && !e.metaKey && !e.altKey) {
        leave();
        typeAhead(items, at, e.key)?.focus();
        return true;
      }
      return false;
  }
}
