// A focused control under a sticky bar is hidden though the browser thinks it is in view (it lies
// inside the scroll box). This scrolls the box so that the control clears the bar: the keyframe
// window's key buttons at the bottom, a dialog's title bar at the top.

export function keepFocusClear(scroller: HTMLElement, sticky: HTMLElement, edge: 'top' | 'bottom'): void {
  scroller.addEventListener('focusin', (e) => {
    const t = e.target;
    if (!(t instanceof HTMLElement) || sticky.contains(t)) return;
    const bar = sticky.getBoundingClientRect();
    const r = t.getBoundingClientRect();
    const margin = 4;
    if (edge === 'bottom' && r.bottom > bar.top) scroller.scrollTop += r.bottom - bar.top + margin;
    else if (edge === 'top' && r.top < bar.bottom) scroller.scrollTop -= bar.bottom - r.top + margin;
  });
}
