import { describe, expect, it } from 'vitest';
import { FIT_PAD_PX, MAX_PX_PER_SEC, TimeView, formatTick, niceCeil, rulerStep } from './time-view.ts';

const view = (width = 1000, duration = 10) => {
  const v = new TimeView(100);
  v.setWidth(width);
  v.setDuration(duration);
  return v;
};

describe('TimeView', () => {
  it('fits the whole duration between the pads', () => {
    const v = view();
    expect(v.timeToX(0)).toBeCloseTo(100 + FIT_PAD_PX, 9);
    expect(v.timeToX(10)).toBeCloseTo(1000 - FIT_PAD_PX, 9);
    expect(v.xToTime(v.timeToX(3.7))).toBeCloseTo(3.7, 12);
  });

  it('follows the duration while fitted, not after a zoom; Fit brings it back', () => {
    const v = view();
    v.setDuration(20);
    expect(v.timeToX(20)).toBeCloseTo(1000 - FIT_PAD_PX, 9);
    v.zoomAt(500, 2);
    expect(v.fitted).toBe(false);
    const x5 = v.timeToX(5);
    v.setDuration(30);
    expect(v.timeToX(5)).toBeCloseTo(x5, 9);
    v.fit();
    expect(v.timeToX(30)).toBeCloseTo(1000 - FIT_PAD_PX, 9);
  });

  it('zooms around the pointer and pans by pixels', () => {
    const v = view();
    const t = v.xToTime(400);
    v.zoomAt(400, 3);
    expect(v.xToTime(400)).toBeCloseTo(t, 12);
    expect(v.timeToX(t + 1) - v.timeToX(t)).toBeCloseTo((3 * (900 - 2 * FIT_PAD_PX)) / 10, 6);
    const before = v.timeToX(4);
    v.panBy(50);
    expect(v.timeToX(4)).toBeCloseTo(before + 50, 9);
  });

  it('keeps zoom and pan within limits, never NaN', () => {
    const v = view();
    v.zoomAt(500, 1e12);
    expect(v.pxPerSec).toBe(MAX_PX_PER_SEC);
    v.zoomAt(500, 1e-12);
    expect(v.endSec - v.startSec).toBeCloseTo(80, 6); // 8 durations at most
    v.panBy(1e9);
    expect(v.timeToX(10)).toBeGreaterThan(v.left); // the scene stays partly in view
    v.panBy(-1e9);
    expect(v.timeToX(0)).toBeLessThan(1000);
    v.zoomAt(500, NaN);
    v.setDuration(NaN);
    v.setDuration(0);
    v.setWidth(0);
    for (const n of [v.startSec, v.pxPerSec, v.endSec, v.timeToX(1), v.xToTime(5)]) expect(Number.isFinite(n)).toBe(true);
  });
});

describe('ruler', () => {
  it('picks 1-2-5 steps that leave room for the labels', () => {
    expect(rulerStep(100, 60)).toEqual({ major: 1, minor: 0.2, decimals: 0 });
    expect(rulerStep(40, 60).major).toBe(2);
    expect(rulerStep(40, 60).minor).toBe(0.5);
    expect(rulerStep(1000, 60).major).toBeCloseTo(0.1, 12);
    expect(rulerStep(1000, 60).decimals).toBe(1);
    expect(rulerStep(3000, 60).major).toBeCloseTo(0.02, 12);
    expect(rulerStep(3000, 60).decimals).toBe(2);
    expect(rulerStep(1, 60).major).toBe(100);
    expect(formatTick(1.5, 1)).toBe('1.5 s');
    expect(formatTick(-0.0001, 0)).toBe('0 s');
  });

  it('rounds up to 1-2-5', () => {
    expect([0.7, 1, 1.1, 3, 7, 42, 0, -1, NaN].map(niceCeil)).toEqual([1, 1, 2, 5, 10, 50, 1, 1, 1]);
  });
});
