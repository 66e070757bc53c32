import { describe, expect, it } from 'vitest';
import { GUTTER_W, RowAxis, ZOOM_PER_PX, nearestTime, pastThreshold, seekTime, snapSeconds, timeSpan, valueToY, wheelAction, yToValue } from './time-layout.ts';
import { TimeView } from './time-view.ts';

/** 100 px per second from x = GUTTER_W + 100 at 0 s: a view that is not fitted, for exact numbers. */
const view = () => {
  const v = new TimeView(GUTTER_W);
  v.setWidth(GUTTER_W + 1000);
  v.setDuration(10);
  v.pxPerSec = 100;
  v.startSec = -1;
  return v;
};

describe('RowAxis', () => {
  const rows = new RowAxis(24, 22);

  it('puts rows under the header and finds the row under a point, scrolled', () => {
    expect(rows.rowTop(0, 0)).toBe(24);
    expect(rows.rowTop(3, 30)).toBe(24 + 66 - 30);
    expect(rows.rowAt(23.9, 0, 5)).toBe(-1); // the ruler
    expect(rows.rowAt(24, 0, 5)).toBe(0);
    expect(rows.rowAt(24 + 22, 0, 5)).toBe(1);
    expect(rows.rowAt(24 + 5, 30, 5)).toBe(1); // 30 px scrolled: row 1 begins at 24 - 8
    expect(rows.rowAt(24 + 5 * 22, 0, 5)).toBe(-1); // below the last row
  });

  it('names the rows in view and none when there are none', () => {
    expect(rows.visible(0, 24 + 3 * 22, 100)).toEqual({ first: 0, last: 3 });
    expect(rows.visible(44, 100, 100)).toEqual({ first: 2, last: 5 });
    expect(rows.visible(0, 500, 2)).toEqual({ first: 0, last: 1 });
    const none = rows.visible(0, 500, 0);
    expect(none.last).toBeLessThan(none.first);
  });

  it('gives the rows a box touches, dragged either way, clamped to the rows there are', () => {
    expect(rows.rowsBetween(30, 80, 0, 10)).toEqual({ first: 0, last: 2 });
    expect(rows.rowsBetween(80, 30, 0, 10)).toEqual({ first: 0, last: 2 });
    expect(rows.rowsBetween(0, 2000, 0, 10)).toEqual({ first: 0, last: 9 }); // from over the ruler
    expect(rows.rowsBetween(30, 40, 22, 10)).toEqual({ first: 1, last: 1 });
  });

  it('scrolls just enough to show a row whole', () => {
    const h = 24 + 4 * 22; // four rows fit
    expect(rows.revealScroll(2, 0, h)).toBe(0);
    expect(rows.revealScroll(5, 0, h)).toBe(6 * 22 - 4 * 22);
    expect(rows.revealScroll(1, 100, h)).toBe(22);
    expect(rows.spacerHeight(10, h)).toBe(24 + 220 - h);
    expect(rows.spacerHeight(1, h)).toBe(0);
  });
});

describe('value axis', () => {
  it('maps 0 to the bottom and max to the top, and back', () => {
    expect(valueToY(0, 50, 18, 118)).toBe(118);
    expect(valueToY(50, 50, 18, 118)).toBe(18);
    expect(valueToY(25, 50, 18, 118)).toBe(68);
    expect(yToValue(valueToY(12.5, 50, 18, 118), 50, 18, 118)).toBeCloseTo(12.5, 12);
    expect(yToValue(40, 50, 18, 18)).toBe(0); // no height: 0, not NaN
  });
});

describe('time hit-testing', () => {
  it('seeks to the second under x, within the scene', () => {
    const v = view();
    expect(seekTime(v, GUTTER_W + 350, 10)).toBeCloseTo(2.5, 12);
    expect(seekTime(v, GUTTER_W, 10)).toBe(0);
    expect(seekTime(v, GUTTER_W + 5000, 10)).toBe(10);
  });

  it('gives the seconds a box covers, dragged either way', () => {
    const v = view();
    const a = timeSpan(v, GUTTER_W + 300, GUTTER_W + 150);
    expect(a.fromSec).toBeCloseTo(0.5, 12);
    expect(a.toSec).toBeCloseTo(2, 12);
  });

  it('finds the nearest time within the radius, the later one on a tie, none beyond', () => {
    const v = view();
    const times = [0, 1, 1, 3];
    expect(nearestTime(v, GUTTER_W + 100 + 4, times, 7)).toBe(0);
    expect(nearestTime(v, GUTTER_W + 200, times, 7)).toBe(2); // two keys at 1 s: the one drawn on top
    expect(nearestTime(v, GUTTER_W + 100 + 150, times, 7)).toBe(-1);
    expect(nearestTime(v, GUTTER_W + 400 + 7, times, 7)).toBe(3);
    expect(nearestTime(v, GUTTER_W + 400 + 7.5, times, 7)).toBe(-1);
  });

  it('snaps a dragged time to whole frames or milliseconds, and never gives NaN', () => {
    expect(snapSeconds(0.1234, 25)).toBe(0.12);
    expect(snapSeconds(0.1234, 1000)).toBe(0.123);
    expect(snapSeconds(Number.NaN, 25)).toBe(0);
    expect(snapSeconds(1, 0)).toBe(0);
  });
});

describe('pastThreshold', () => {
  it('turns a press into a drag only past the distance, along the drag\'s own axis', () => {
    const from = { x: 100, y: 50 };
    expect(pastThreshold(from, { x: 103.9, y: 90 }, 4, 'x')).toBe(false); // a hold drag ignores up and down
    expect(pastThreshold(from, { x: 96, y: 50 }, 4, 'x')).toBe(true);
    expect(pastThreshold(from, { x: 130, y: 53 }, 4, 'y')).toBe(false); // a speed drag ignores sideways
    expect(pastThreshold(from, { x: 100, y: 46 }, 4, 'y')).toBe(true);
    expect(pastThreshold(from, { x: 103, y: 52 }, 4, 'both')).toBe(false);
    expect(pastThreshold(from, { x: 103, y: 54 }, 4, 'both')).toBe(true);
  });
});

describe('wheelAction', () => {
  const w = (over: Partial<Parameters<typeof wheelAction>[0]>) => ({ x: 500, y: 100, dx: 0, dy: 100, zoomKey: false, shift: false, ...over });

  it('in the rows: a plain wheel scrolls, Ctrl or the ruler zooms, Shift or sideways pans', () => {
    expect(wheelAction(w({}), 'rows', 24)).toEqual({ kind: 'scroll' });
    expect(wheelAction(w({ zoomKey: true }), 'rows', 24)).toEqual({ kind: 'zoom', x: 500, factor: Math.exp(-100 * ZOOM_PER_PX) });
    expect(wheelAction(w({ y: 10 }), 'rows', 24)).toMatchObject({ kind: 'zoom' });
    expect(wheelAction(w({ shift: true }), 'rows', 24)).toEqual({ kind: 'pan', dx: -100 });
    expect(wheelAction(w({ dx: 40, dy: 10 }), 'rows', 24)).toEqual({ kind: 'pan', dx: -40 });
    // Ctrl wins over Shift in the rows.
    expect(wheelAction(w({ zoomKey: true, shift: true }), 'rows', 24)).toMatchObject({ kind: 'zoom' });
  });

  it('in the plot: the wheel zooms, Shift or sideways pans, never scrolls', () => {
    expect(wheelAction(w({}), 'plot', 0)).toMatchObject({ kind: 'zoom' });
    expect(wheelAction(w({ zoomKey: true, shift: true }), 'plot', 0)).toEqual({ kind: 'pan', dx: -100 });
    expect(wheelAction(w({ dx: -30, dy: 5 }), 'plot', 0)).toEqual({ kind: 'pan', dx: 30 });
  });

  it('zooms around the pointer, but never around a point in the name column', () => {
    expect(wheelAction(w({ x: 20, zoomKey: true }), 'rows', 24)).toMatchObject({ kind: 'zoom', x: GUTTER_W });
    expect(wheelAction(w({ dy: -100 }), 'plot', 0)).toMatchObject({ factor: Math.exp(100 * ZOOM_PER_PX) });
  });
});
