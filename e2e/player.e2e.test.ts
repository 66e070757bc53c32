// A user plays the demo: play, pause, resume, play backward, stop, rewind, forward, scrub, and
// choosing a key moves the playhead to the moment its object gets there.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { button, changedPixels, expectNoErrors, field, openEditor, scene, state, time, typeValue, viewPixels } from './helpers.ts';

let b: Browser;
let errors: string[];
const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

const duration = (p: Browser['page']) =>
  p.evaluate(() => Number.parseFloat(document.querySelector('#timeline .duration')?.textContent ?? 'NaN'));

describe('the player', () => {
  it('plays in real time and the objects move on screen', async () => {
    const p = b.page;
    await button(p, 'Play').click();
    expect(await state(p)).toBe('playing');
    const t0 = await time(p);
    const a = await viewPixels(p);
    await wait(700);
    const b2 = await viewPixels(p);
    const t1 = await time(p);
    expect(t1 - t0).toBeGreaterThan(0.3);
    expect(t1 - t0).toBeLessThan(3);
    expect(changedPixels(a, b2)).toBeGreaterThan(3);
  });

  it('pauses where it is and resumes exactly there', async () => {
    const p = b.page;
    await button(p, 'Pause').click();
    expect(await state(p)).toBe('paused');
    const t = await time(p);
    const still = await viewPixels(p);
    await wait(400);
    expect(await time(p)).toBe(t);
    expect(changedPixels(still, await viewPixels(p))).toBe(0);
    await button(p, 'Play').click();
    const resumed = await time(p);
    expect(resumed).toBeGreaterThanOrEqual(t);
    expect(resumed - t).toBeLessThan(0.3);
    await wait(300);
    expect(await time(p)).toBeGreaterThan(t);
  });

  it('plays backward toward 0', async () => {
    const p = b.page;
    await button(p, 'Play backward').click();
    expect(await state(p)).toBe('playing-backward');
    const t0 = await time(p);
    await wait(400);
    expect(await time(p)).toBeLessThan(t0);
  });

  it('stops at 0, rewinds and forwards to the ends', async () => {
    const p = b.page;
    await button(p, 'Stop').click();
    expect(await state(p)).toBe('stopped');
    expect(await time(p)).toBe(0);
    await button(p, 'Forward').click();
    const d = await duration(p);
    expect(d).toBeGreaterThan(5);
    expect(await time(p)).toBeCloseTo(d, 1);
    await button(p, 'Rewind').click();
    expect(await time(p)).toBe(0);
  });

  it('scrubbing moves the playhead and the objects', async () => {
    const p = b.page;
    const before = await viewPixels(p);
    await p.getByRole('slider', { name: 'Playhead' }).fill('5000');
    const d = await duration(p);
    expect(await time(p)).toBeCloseTo(d / 2, 1);
    expect(changedPixels(before, await viewPixels(p))).toBeGreaterThan(3);
    expect(await p.locator('#timeline .time').textContent()).toBe(`${(d / 2).toFixed(2)} s`);
  });

  it('choosing a key moves the playhead to when its object reaches it', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    await typeValue(p, 'Keyframe number', '1');
    expect(await time(p)).toBe(0);
    await button(p, 'Next keyframe').click();
    const t2 = await time(p);
    expect(t2).toBeGreaterThan(0);
    // Entering the same key again brings the playhead back to it.
    await p.getByRole('slider', { name: 'Playhead' }).fill('9000');
    await typeValue(p, 'Keyframe number', '2');
    expect(await time(p)).toBe(t2);
    await button(p, 'Next keyframe').click();
    expect(await time(p)).toBeGreaterThan(t2);
    // The cube passes key 2 with hold 0 at t2; with a hold the next arrival moves later.
    const t3 = await time(p);
    await button(p, 'Previous keyframe').click();
    await typeValue(p, 'Hold', '2');
    await button(p, 'Next keyframe').click();
    expect(await time(p)).toBeCloseTo(t3 + 2, 5);
  });

  it('edits apply live during playback', async () => {
    const p = b.page;
    await button(p, 'Play').click();
    await typeValue(p, 'Speed', '20');
    expect(await state(p)).toBe('playing');
    expect((await scene(p)).objects[0]?.keyframes[2]?.speed).toBe(20);
    await button(p, 'Stop').click();
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('20');
    expectNoErrors(errors);
  });
});
