// Issue 10, A: after an edit of the current key the object is on that key (the playhead follows
// the key's new arrival, also during a drag and after undo); a field's error goes when another
// key or object feeds it; Undo and Redo follow the history after drags.
import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from 'vitest';
import { Vector3 } from 'three';
import { evaluatePose } from '../src/core/motion/evaluate.ts';
import { prepareMotion } from '../src/core/motion/prepare.ts';
import { keyArrivalSec } from '../src/core/motion/query.ts';
import type { SceneObject } from '../src/core/model/types.ts';
import { launch, type Browser } from './browser.ts';
import { toScreen, viewCamera } from './view-camera.ts';
import { button, expectNoErrors, field, frames, openEditor, openSceneFile, scene, time, typeValue, type SceneJson } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});
beforeEach(async () => {
  await button(b.page, 'Stop').click();
});

const cube = async (): Promise<SceneJson['objects'][number]> => {
  const o = (await scene(b.page)).objects.find((x) => x.id === 'cube-1');
  if (!o) throw new Error('no cube');
  return o;
};

/**
 * Where the motion engine puts the cube at the playhead (what the view draws), the arrival of
 * key `k` and that key's position, all read from the page as it is now.
 */
async function cubeAtPlayhead(k: number): Promise<{ drawn: number[]; key: number[]; t: number; arrival: number }> {
  const o = await cube();
  const t = await time(b.page);
  const m = prepareMotion(o as unknown as SceneObject);
  const pose = new Float64Array(7);
  evaluatePose(m, t, pose, 0);
  return { drawn: [pose[0]!, pose[1]!, pose[2]!], key: o.keyframes[k]!.position, t, arrival: keyArrivalSec(m, k) };
}

async function expectOnKey(k: number): Promise<void> {
  const { drawn, key, t, arrival } = await cubeAtPlayhead(k);
  expect(t).toBeCloseTo(arrival, 6);
  expect(Math.hypot(drawn[0]! - key[0]!, drawn[1]! - key[1]!, drawn[2]! - key[2]!)).toBeLessThan(1e-3);
}

async function selectCubeKey(oneBased: number): Promise<void> {
  const p = b.page;
  await p.getByRole('option', { name: 'Cube 1' }).click();
  const f = field(p, 'Keyframe number');
  await f.fill(String(oneBased));
  await f.press('Enter');
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  await frames(p);
}

/** TransformControls' handle size at `at` (its own formula; our gizmo size is 0.8). */
async function gizmoScale(at: Vector3): Promise<number> {
  const { camera } = await viewCamera(b.page);
  return (at.distanceTo(camera.position) * Math.min(1.9 * Math.tan((Math.PI * camera.fov) / 360), 7) * 0.8) / 4;
}

async function press(x: number, y: number): Promise<void> {
  await b.page.mouse.move(x, y);
  await frames(b.page);
  await b.page.mouse.down();
}

async function moveTo(x0: number, y0: number, x: number, y: number): Promise<void> {
  for (let i = 1; i <= 10; i++) await b.page.mouse.move(x0 + ((x - x0) * i) / 10, y0 + ((y - y0) * i) / 10);
}

/** Sends the playhead to the end, away from every key but the last. */
async function playheadToEnd(): Promise<void> {
  await b.page.getByRole('application', { name: '3D view' }).focus();
  await b.page.keyboard.press('Shift+ArrowRight');
}

describe('after an edit of the current key the object is on that key (issue 10, item 1)', () => {
  it('typing a position or a speed takes the playhead to the key\'s new arrival', async () => {
    const p = b.page;
    await selectCubeKey(3);
    const before = await time(p);
    await typeValue(p, 'Position X', '14'); // a longer way there: the key is reached later
    expect((await cube()).keyframes[2]!.position).toEqual([14, 2, -14]);
    expect(await time(p)).not.toBeCloseTo(before, 3);
    await expectOnKey(2);
    await typeValue(p, 'Speed', '2');
    await expectOnKey(2);
    await typeValue(p, 'Hold', '1');
    await expectOnKey(2);
  });

  it('undo and redo take the playhead to the key as it is again', async () => {
    const p = b.page;
    await selectCubeKey(3);
    await typeValue(p, 'Position Z', '-20');
    await playheadToEnd();
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[2]!.position[2]).not.toBe(-20);
    await expectOnKey(2);
    await playheadToEnd();
    await button(p, 'Redo').click();
    expect((await cube()).keyframes[2]!.position[2]).toBe(-20);
    await expectOnKey(2);
  });

  it('dragging a key marker keeps the object on the key, while dragging and after', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const start = (await cube()).keyframes[2]!.position;
    const [x, y] = await toScreen(b.page, start);
    await press(x, y);
    await moveTo(x, y, x + 90, y - 30);
    expect((await cube()).keyframes[2]!.position).not.toEqual(start);
    await expectOnKey(2); // live, the button still down
    await p.mouse.up();
    await expectOnKey(2);
    await button(p, 'Undo').click();
    await expectOnKey(2);
  });

  it('the translate gizmo keeps the object on the key, while dragging and after', async () => {
    const p = b.page;
    await selectCubeKey(2);
    await playheadToEnd(); // even from elsewhere: the edit brings the playhead to the key
    const key = (await cube()).keyframes[1]!.position;
    const along = 0.45 * await gizmoScale(new Vector3(key[0], key[1], key[2]));
    const [x, y] = await toScreen(b.page, [key[0]! + along, key[1]!, key[2]!]);
    const [x2, y2] = await toScreen(b.page, [key[0]! + along + 5, key[1]!, key[2]!]);
    await press(x, y);
    await moveTo(x, y, x2, y2);
    expect((await cube()).keyframes[1]!.position[0]).toBeGreaterThan(key[0]! + 2);
    await expectOnKey(1);
    await p.mouse.up();
    await expectOnKey(1);
    await button(p, 'Undo').click();
  });

  it('the rotate gizmo turns the object with the key, from wherever the playhead was', async () => {
    const p = b.page;
    await selectCubeKey(2);
    await button(p, 'Rotate').click();
    await playheadToEnd();
    const before = (await cube()).keyframes[1]!;
    const key = new Vector3(...before.position);
    const r = 0.5 * await gizmoScale(key) * Math.SQRT1_2;
    const [x, y] = await toScreen(b.page, [key.x, key.y + r, key.z + r]);
    const [x2, y2] = await toScreen(b.page, [key.x, key.y + r - 3, key.z + r + 3]);
    await press(x, y);
    await moveTo(x, y, x2, y2);
    await p.mouse.up();
    const after = (await cube()).keyframes[1]!;
    expect(after.rotation).not.toEqual(before.rotation);
    await expectOnKey(1);
    // The drawn turn is the key's: the engine's pose at the playhead against the pose at the key.
    const o = await cube();
    const m = prepareMotion(o as unknown as SceneObject);
    const drawn = new Float64Array(7), atKey = new Float64Array(7);
    evaluatePose(m, await time(p), drawn, 0);
    evaluatePose(m, keyArrivalSec(m, 1), atKey, 0);
    for (let i = 3; i < 7; i++) expect(drawn[i]).toBeCloseTo(atKey[i]!, 6);
    await button(p, 'Undo').click();
    await button(p, 'Translate').click();
  });
});

describe('field errors (issue 10, item 2)', () => {
  const zField = () => field(b.page, 'Position Z');
  const message = () => b.page.locator('.field', { has: zField() }).locator('.field-error');

  it('the message of a refused value goes when another key is chosen', async () => {
    const p = b.page;
    await selectCubeKey(1);
    await zField().fill('abc');
    await zField().press('Tab');
    await expect(zField().getAttribute('aria-invalid')).resolves.toBe('true');
    await expect(message().textContent()).resolves.not.toBe('');
    await button(p, 'Next keyframe').click();
    await expect(zField().getAttribute('aria-invalid')).resolves.toBeNull();
    await expect(message().textContent()).resolves.toBe('');
    await expect(zField().inputValue()).resolves.toBe(String((await cube()).keyframes[1]!.position[2]));
  });

  it('the message goes when another object is chosen, and when undo replaces the value', async () => {
    const p = b.page;
    await selectCubeKey(1);
    await zField().fill('abc');
    await zField().press('Tab');
    await expect(zField().getAttribute('aria-invalid')).resolves.toBe('true');
    await p.getByRole('option', { name: 'Sphere 1' }).click();
    await expect(zField().getAttribute('aria-invalid')).resolves.toBeNull();
    await expect(message().textContent()).resolves.toBe('');
    // A typed value, then a bad one, then Undo: the model's value replaces the field's.
    await typeValue(p, 'Position Z', '-3');
    await zField().fill('1e999');
    await zField().press('Tab');
    await expect(zField().getAttribute('aria-invalid')).resolves.toBe('true');
    await button(p, 'Undo').click();
    await expect(zField().getAttribute('aria-invalid')).resolves.toBeNull();
    await expect(zField().inputValue()).resolves.toBe('-18');
  });
});

describe('Undo and Redo follow the history (issue 10, item 4)', () => {
  const dimmed = (name: string) => button(b.page, name).evaluate((e) => e.classList.contains('dim'));

  it('after a marker drag Undo looks enabled, and after undoing it Redo does', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const [x, y] = await toScreen(b.page, (await cube()).keyframes[3]!.position);
    await press(x, y);
    await moveTo(x, y, x + 40, y + 30);
    await p.mouse.up();
    await expect(dimmed('Undo')).resolves.toBe(false);
    await button(p, 'Undo').click();
    await expect(dimmed('Redo')).resolves.toBe(false);
  });

  it('after a gizmo drag and after a drag of the speed slider Undo looks enabled', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const key = (await cube()).keyframes[1]!.position;
    const along = 0.45 * await gizmoScale(new Vector3(key[0], key[1], key[2]));
    const [x, y] = await toScreen(b.page, [key[0]! + along, key[1]!, key[2]!]);
    const [x2, y2] = await toScreen(b.page, [key[0]! + along + 3, key[1]!, key[2]!]);
    await press(x, y);
    await moveTo(x, y, x2, y2);
    await p.mouse.up();
    await expect(dimmed('Undo')).resolves.toBe(false);
    await button(p, 'Undo').click();
    const slider = p.getByRole('slider', { name: 'Velocity (1–10)' });
    const box = (await slider.boundingBox())!;
    await press(box.x + box.width * 0.2, box.y + box.height / 2);
    await moveTo(box.x + box.width * 0.2, box.y + box.height / 2, box.x + box.width * 0.7, box.y + box.height / 2);
    await p.mouse.up();
    await expect(dimmed('Undo')).resolves.toBe(false);
    await button(p, 'Undo').click();
    expectNoErrors(errors);
  });
});

describe('loading is not an edit (issue 10, item 1)', () => {
  it('opening a scene is not an edit: it starts stopped at 0, even with the same object id', async () => {
    const p = b.page;
    await selectCubeKey(3);
    await typeValue(p, 'Position X', '15');
    const file = {
      format: 'inbetween.scene', version: 1, fps: 25,
      objects: [{
        id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
        keyframes: [0, 10, 20].map((x) => ({ position: [x, 0, 0], rotation: [0, 0, 0], speed: 5, tangent: 1, hold: 0 })),
      }],
    };
    await openSceneFile(p, { name: 'same-id.inbetween.json', contents: JSON.stringify(file) });
    expect(await time(p)).toBe(0);
    await expect(p.evaluate(() => window.inbetween.getState())).resolves.toBe('stopped');
  });
});
