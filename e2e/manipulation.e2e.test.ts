// Direct manipulation in the 3D view with the mouse: drag a keyframe marker, the gizmo's axis,
// a tangent handle; pick keys and objects; Shift snaps; Escape cancels; double-click inserts a key
// on the path; the rotate gizmo turns the key and the rotation fields follow.
import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from 'vitest';
import { Plane, Raycaster, Vector2, Vector3 } from 'three';
import { prepareMotion } from '../src/core/motion/prepare.ts';
import { SEG_CUBIC, SEG_STRIDE } from '../src/core/motion/prepared-motion.ts';
import type { SceneObject } from '../src/core/model/types.ts';
import { launch, type Browser } from './browser.ts';
import { toScreen, viewCamera } from './view-camera.ts';
import { button, expectNoErrors, field, frames, openEditor, scene, type SceneJson } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

async function rayAt(x: number, y: number): Promise<Raycaster> {
  const { camera, box } = await viewCamera(b.page);
  const r = new Raycaster();
  r.setFromCamera(new Vector2(((x - box.x) / box.width) * 2 - 1, -((y - box.y) / box.height) * 2 + 1), camera);
  return r;
}

/** Presses at (x, y), moves in steps to (x + dx, y + dy); `release` false keeps the button down. */
async function drag(x: number, y: number, dx: number, dy: number, options: { shift?: boolean; release?: boolean } = {}): Promise<void> {
  const p = b.page;
  await p.mouse.move(x, y);
  await frames(p);
  if (options.shift) await p.keyboard.down('Shift');
  await p.mouse.down();
  for (let i = 1; i <= 10; i++) await p.mouse.move(x + (dx * i) / 10, y + (dy * i) / 10);
  if (options.release !== false) await p.mouse.up();
  if (options.shift) await p.keyboard.up('Shift');
}

/**
 * The fastest drag a hand makes: onto (x, y), press, ten moves to (x2, y2) and release, all in one
 * task of the page, so no frame is drawn between any of them.
 */
async function flick(x: number, y: number, x2: number, y2: number): Promise<void> {
  await b.page.evaluate(({ x, y, x2, y2 }) => {
    const canvas = document.querySelector('#viewport canvas');
    if (!canvas) throw new Error('no canvas');
    const send = (type: string, cx: number, cy: number, button: number, buttons: number) => canvas.dispatchEvent(new PointerEvent(type, {
      clientX: cx, clientY: cy, button, buttons, pointerId: 1, pointerType: 'mouse', isPrimary: true, bubbles: true, cancelable: true, composed: true,
    }));
    send('pointermove', x, y, -1, 0);
    send('pointerdown', x, y, 0, 1);
    for (let i = 1; i <= 10; i++) send('pointermove', x + ((x2 - x) * i) / 10, y + ((y2 - y) * i) / 10, -1, 1);
    send('pointerup', x2, y2, 0, 0);
  }, { x, y, x2, y2 });
}

/**
 * The size TransformControls gives its handles at `at` (its own formula: proportional to the
 * distance from the camera; our gizmo size is 0.8).
 */
async function gizmoScale(at: Vector3): Promise<number> {
  const { camera } = await viewCamera(b.page);
  return (at.distanceTo(camera.position) * Math.min(1.9 * Math.tan((Math.PI * camera.fov) / 360), 7) * 0.8) / 4;
}

/** The cube's key 1 moved 3 units along x from `before` (y and z unchanged); Undo puts it back. */
async function expectMovedAlongXAndUndo(before: readonly number[]): Promise<void> {
  const after = (await cube()).keyframes[1]!.position;
  expect(Math.abs(after[0]! - before[0]! - 3)).toBeLessThan(0.3);
  expect(after[1]).toBe(before[1]);
  expect(after[2]).toBe(before[2]);
  await button(b.page, 'Undo').click();
  expect((await cube()).keyframes[1]!.position).toEqual(before);
}

/**
 * A press on the gizmo's +x arrow at the key (its pick zone runs from 0 to 0.6 of the handle size
 * along +x) and the screen point `units` further along x: [x, y, x2, y2].
 */
async function xArrowDrag(key: readonly number[], units: number): Promise<[number, number, number, number]> {
  const along = 0.45 * await gizmoScale(new Vector3(key[0], key[1], key[2]));
  const [x, y] = await toScreen(b.page, [key[0]! + along, key[1]!, key[2]!]);
  const [x2, y2] = await toScreen(b.page, [key[0]! + along + units, key[1]!, key[2]!]);
  return [x, y, x2, y2];
}

const cube = async (): Promise<SceneJson['objects'][number]> => {
  const o = (await scene(b.page)).objects.find((x) => x.id === 'cube-1');
  if (!o) throw new Error('no cube');
  return o;
};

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

beforeEach(async () => {
  await button(b.page, 'Stop').click();
});

describe('direct manipulation in the 3D view', () => {
  it('dragging a keyframe marker moves that key as far as the pointer went, in the plane facing the camera; one undo step', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const before = (await cube()).keyframes[2]!.position; // not the current key: no gizmo on it
    const [x, y] = await toScreen(b.page, before);
    await drag(x, y, 60, -40);
    // Where the pointer ended, on the plane through the key that faces the camera.
    const { camera } = await viewCamera(b.page);
    const plane = new Plane().setFromNormalAndCoplanarPoint(camera.getWorldDirection(new Vector3()), new Vector3(...before));
    const expected = (await rayAt(x + 60, y - 40)).ray.intersectPlane(plane, new Vector3());
    const after = (await cube()).keyframes[2]!.position;
    expect(expected).not.toBeNull();
    // To the file's three decimals and the pixel's rounding (about 0.05 units at this distance).
    expect(Math.hypot(after[0]! - expected!.x, after[1]! - expected!.y, after[2]! - expected!.z)).toBeLessThan(0.08);
    expect(Math.hypot(after[0]! - before[0]!, after[1]! - before[1]!, after[2]! - before[2]!)).toBeGreaterThan(3);
    // The marker became the current key.
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('3');
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[2]!.position).toEqual(before);
  });

  it('with Shift held the dragged key snaps to the grid', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const [x, y] = await toScreen(b.page, (await cube()).keyframes[3]!.position);
    await drag(x, y, -45, 35, { shift: true });
    const after = (await cube()).keyframes[3]!.position;
    for (const v of after) expect(Math.abs(v / 2 - Math.round(v / 2))).toBeLessThan(1e-9);
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[3]!.position).toEqual([18, 6, 0]);
  });

  it('Escape during a drag puts the key back and leaves nothing to undo', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const undoBefore = await button(p, 'Undo').isDisabled();
    const before = (await cube()).keyframes[2]!.position;
    const [x, y] = await toScreen(b.page, before);
    await drag(x, y, 80, 30, { release: false });
    expect((await cube()).keyframes[2]!.position).not.toEqual(before); // the key follows live
    await p.keyboard.press('Escape');
    expect((await cube()).keyframes[2]!.position).toEqual(before);
    await p.mouse.move(x + 120, y + 50);
    await p.mouse.up();
    expect((await cube()).keyframes[2]!.position).toEqual(before);
    await expect(button(p, 'Undo').isDisabled()).resolves.toBe(undoBefore);
  });

  it('a marker drag ends even when another button is let go last, and the camera orbits again', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const before = (await cube()).keyframes[2]!.position;
    const [x, y] = await toScreen(b.page, before);
    await drag(x, y, 50, 30, { release: false });
    await p.mouse.down({ button: 'right' });
    await p.mouse.up({ button: 'left' });
    await p.mouse.up({ button: 'right' });
    const moved = (await cube()).keyframes[2]!.position;
    expect(moved).not.toEqual(before);
    // An orbit on empty ground (top left of the view) turns the camera: the drag let go of it.
    const box = (await p.getByRole('application', { name: '3D view' }).boundingBox())!;
    const camera = async () => (await p.evaluate(() => window.inbetween.getCamera())).position;
    const from = await camera();
    await drag(box.x + 40, box.y + 40, 120, 0);
    expect(await camera()).not.toEqual(from);
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[2]!.position).toEqual(before);
  });

  it('the gizmo\'s x arrow moves the key along x only', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const before = (await cube()).keyframes[1]!.position;
    const [x, y, x2, y2] = await xArrowDrag(before, 4);
    await drag(x, y, x2 - x, y2 - y);
    const after = (await cube()).keyframes[1]!.position;
    expect(after[0]! - before[0]!).toBeGreaterThan(2);
    expect(after[1]).toBe(before[1]);
    expect(after[2]).toBe(before[2]);
    await button(p, 'Undo').click();
  });

  it('the gizmo\'s x–z square moves the key in that plane only, and with Shift onto the grid', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const before = (await cube()).keyframes[1]!.position;
    const key = new Vector3(...before);
    const corner = 0.15 * await gizmoScale(key); // the square's centre sits at (0.15, 0, 0.15) of the handle size
    const [x, y] = await toScreen(b.page, [key.x + corner, key.y, key.z + corner]);
    const [x2, y2] = await toScreen(b.page, [key.x + corner + 3.3, key.y, key.z + corner + 2.2]);
    await drag(x, y, x2 - x, y2 - y);
    const free = (await cube()).keyframes[1]!.position;
    expect(free[1]).toBe(before[1]);
    expect(Math.abs(free[0]! - before[0]! - 3.3)).toBeLessThan(0.3);
    expect(Math.abs(free[2]! - before[2]! - 2.2)).toBeLessThan(0.3);
    await button(p, 'Undo').click();
    await frames(p);
    await drag(x, y, x2 - x, y2 - y, { shift: true });
    const snapped = (await cube()).keyframes[1]!.position;
    expect(snapped[1]).toBe(before[1]);
    for (const v of [snapped[0]!, snapped[2]!]) expect(Math.abs(v / 2 - Math.round(v / 2))).toBeLessThan(1e-9);
    expect(snapped).not.toEqual(before);
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[1]!.position).toEqual(before);
  });

  it('Escape during a gizmo drag puts the key back too', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const before = (await cube()).keyframes[1]!.position;
    const [x, y, x2, y2] = await xArrowDrag(before, 4);
    await drag(x, y, x2 - x, y2 - y, { release: false });
    expect((await cube()).keyframes[1]!.position[0]).toBeGreaterThan(before[0]! + 2);
    await p.keyboard.press('Escape');
    expect((await cube()).keyframes[1]!.position).toEqual(before);
    await p.mouse.move(x2 + 40, y2);
    await p.mouse.up();
    expect((await cube()).keyframes[1]!.position).toEqual(before);
  });

  // TransformControls found the handle under the pointer and the plane a drag follows where the
  // last frame drawn left them, so a press before the view had drawn the gizmo's latest state
  // started the drag on an old plane and the key went a wrong distance (src/viewport/gizmo.ts).
  it('a gizmo drag that starts in the frame the pointer reached the x arrow and ends before the next one moves the key along x as far as the pointer went', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const before = (await cube()).keyframes[1]!.position;
    // The last frames drawn: the pointer on the y arrow, then away from the gizmo.
    const along = 0.45 * await gizmoScale(new Vector3(...before));
    const [yx, yy] = await toScreen(p, [before[0]!, before[1]! + along, before[2]!]);
    await p.mouse.move(yx, yy);
    await frames(p);
    await p.mouse.move(yx + 200, yy + 150);
    await frames(p);
    const [x, y, x2, y2] = await xArrowDrag(before, 3);
    await flick(x, y, x2, y2);
    await expectMovedAlongXAndUndo(before);
  });

  it('after Ctrl+Z puts the key back under a resting pointer, a drag of the x arrow from there moves the key along x as far as the pointer went', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const before = (await cube()).keyframes[1]!.position;
    const along = 0.45 * await gizmoScale(new Vector3(...before));
    const [yx, yy] = await toScreen(p, [before[0]!, before[1]! + along, before[2]!]);
    const [yx2, yy2] = await toScreen(p, [before[0]!, before[1]! + along + 2, before[2]!]);
    await drag(yx, yy, yx2 - yx, yy2 - yy);
    expect((await cube()).keyframes[1]!.position[1]).toBeGreaterThan(before[1]! + 1.5);
    // The pointer rests where the x arrow will be once the key is back, and is not moved again.
    const [x, y, x2, y2] = await xArrowDrag(before, 3);
    await p.mouse.move(x, y);
    await frames(p);
    await p.keyboard.press('Control+z');
    await frames(p);
    expect((await cube()).keyframes[1]!.position).toEqual(before);
    await p.mouse.down();
    for (let i = 1; i <= 10; i++) await p.mouse.move(x + ((x2 - x) * i) / 10, y + ((y2 - y) * i) / 10);
    await p.mouse.up();
    await expectMovedAlongXAndUndo(before);
  });

  it('dragging the end of a tangent handle changes the key\'s tangent length', async () => {
    const p = b.page;
    await selectCubeKey(2);
    const o = await cube();
    const m = prepareMotion(o as unknown as SceneObject);
    const key = new Vector3(...o.keyframes[1]!.position);
    const t = new Vector3(m.tangents[3], m.tangents[4], m.tangents[5]).divideScalar(3); // drawn from P − m/3 to P + m/3
    const end = key.clone().add(t);
    const [x, y] = await toScreen(b.page, end.toArray());
    const [fx, fy] = await toScreen(b.page, key.clone().addScaledVector(t, 1.6).toArray());
    await drag(x, y, fx - x, fy - y);
    const tangent = (await cube()).keyframes[1]!.tangent;
    expect(tangent).toBeGreaterThan(1.45);
    expect(tangent).toBeLessThan(1.75);
    await expect(field(p, 'Tangent length').inputValue()).resolves.toBe(String(tangent));
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[1]!.tangent).toBe(1);
  });

  it('clicking a marker of another object selects that object and key', async () => {
    const p = b.page;
    const group = p.getByRole('radiogroup', { name: 'Show keyframes' });
    await group.getByRole('radio', { name: 'All objects' }).check();
    await selectCubeKey(1);
    const sphere = (await scene(p)).objects.find((x) => x.id === 'sphere-1')!;
    const [x, y] = await toScreen(b.page, sphere.keyframes[3]!.position);
    await p.mouse.move(x, y);
    await frames(p);
    await p.mouse.click(x, y);
    await expect(p.getByRole('option', { name: 'Sphere 1' }).getAttribute('aria-selected')).resolves.toBe('true');
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('4');
    await group.getByRole('radio', { name: 'Active object' }).check();
  });

  it('hovering an object highlights it and shows a pointer', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const cone = (await scene(p)).objects.find((x) => x.id === 'cone-1')!;
    const [x, y] = await toScreen(b.page, cone.keyframes[0]!.position);
    const cursor = () => p.evaluate(() => document.querySelector<HTMLCanvasElement>('#viewport canvas')!.style.cursor);
    await p.mouse.move(x - 200, y - 200);
    await frames(p, 3);
    const away = await cursor();
    await p.mouse.move(x, y);
    await frames(p, 3);
    expect(away).not.toBe('pointer');
    await expect(cursor()).resolves.toBe('pointer');
  });

  it('double-clicking the path inserts a key there, on the path; undo removes it', async () => {
    const p = b.page;
    await selectCubeKey(1);
    const o = await cube();
    const m = prepareMotion(o as unknown as SceneObject);
    // The middle of segment 2 (key 2 → key 3), from the engine's own cubic.
    const c = m.seg, co = SEG_STRIDE + SEG_CUBIC;
    const at = [0, 1, 2].map((a) => ((c[co + 4 * a]! * 0.5 + c[co + 4 * a + 1]!) * 0.5 + c[co + 4 * a + 2]!) * 0.5 + c[co + 4 * a + 3]!);
    const [x, y] = await toScreen(b.page, at);
    await p.mouse.dblclick(x, y);
    const after = await cube();
    expect(after.keyframes).toHaveLength(6);
    const added = after.keyframes[2]!.position;
    // Within a few pixels' worth of the point clicked.
    expect(Math.hypot(added[0]! - at[0]!, added[1]! - at[1]!, added[2]! - at[2]!)).toBeLessThan(0.6);
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('3');
    await button(p, 'Undo').click();
    expect((await cube()).keyframes).toHaveLength(5);
  });

  it('the rotate gizmo turns the key about its own axis and the rotation fields follow', async () => {
    const p = b.page;
    await selectCubeKey(1);
    await button(p, 'Rotate').click();
    const before = (await cube()).keyframes[0]!;
    const key = new Vector3(...before.position);
    const scale = await gizmoScale(key);
    // The x ring (radius 0.5 of the gizmo's scale, in the key's y–z plane): press on it half-way
    // between the y and z axes (where no other ring passes) and pull along the ring.
    const r = 0.5 * scale * Math.SQRT1_2;
    const [x, y] = await toScreen(b.page, [key.x, key.y + r, key.z + r]);
    const [x2, y2] = await toScreen(b.page, [key.x, key.y + r - 3, key.z + r + 3]);
    await drag(x, y, x2 - x, y2 - y);
    const after = (await cube()).keyframes[0]!;
    expect(Math.abs(after.rotation[0]!)).toBeGreaterThan(5);
    expect(Math.abs(after.rotation[1]!)).toBeLessThan(1e-6);
    expect(Math.abs(after.rotation[2]!)).toBeLessThan(1e-6);
    await expect(field(p, 'Rotation X').inputValue()).resolves.toBe(String(after.rotation[0]));
    await button(p, 'Undo').click();
    expect((await cube()).keyframes[0]!.rotation).toEqual(before.rotation);
    await button(p, 'Translate').click();
    expectNoErrors(errors);
  });
});
