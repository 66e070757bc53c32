// A focused control under a sticky bar is hidden though the browser thinks it is in view (it lies
// inside the scroll box), so Tab would land on something the user cannot see. This scrolls the box
// so that the control clears the bar (the keyframe window's key buttons, sticky at its bottom).

export function keepFocusAboveBar(scroller: HTMLElement, bar: HTMLElement): void {
  scroller.addEventListener('focusin', (e) => {
    const t = e.target;
    if (!(t instanceof HTMLElement) || bar.contains(t)) return;
    const top = bar.getBoundingClientRect().top;
    const bottom = t.getBoundingClientRect().bottom;
    const margin = 4;
    if (bottom > top) scroller.scrollTop += bottom - top + margin;
  });
}
