// A user looks around: the thesis' camera keys change the view when it has focus and never while
// typing; the keyframe display, wireframe and the menus.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { PerspectiveCamera, Vector3 } from 'three';
import { HOME_POSITION } from '../src/viewport/camera-keys.ts';
import { button, changedPixels, expectNoErrors, field, openEditor, scene, typeValue, viewPixels } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

/** Where a world point is on screen from the starting camera. */
async function screenPoint(p: Browser['page'], point: readonly [number, number, number]): Promise<[number, number]> {
  const box = await p.getByRole('application', { name: '3D view' }).boundingBox();
  if (!box) throw new Error('no view');
  const camera = new PerspectiveCamera(45, box.width / box.height, 0.1, 2000);
  camera.position.set(HOME_POSITION[0], HOME_POSITION[1], HOME_POSITION[2]);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const at = new Vector3(point[0], point[1], point[2]).project(camera);
  return [box.x + ((at.x + 1) / 2) * box.width, box.y + ((1 - at.y) / 2) * box.height];
}

describe('the 3D view', () => {
  it('camera keys change the view when it has focus', async () => {
    const p = b.page;
    const view = p.getByRole('application', { name: '3D view' });
    await view.focus();
    let last = await viewPixels(p);
    for (const key of ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '1', '2', '3', '4', '5', '6', '7', '8', '9', '0', 'Home']) {
      await p.keyboard.press(key);
      const now = await viewPixels(p);
      expect(changedPixels(last, now), key).toBeGreaterThan(20);
      last = now;
    }
  });

  it('Home returns to the starting view', async () => {
    const p = b.page;
    const view = p.getByRole('application', { name: '3D view' });
    await view.focus();
    const home = await viewPixels(p);
    await p.keyboard.press('2');
    await p.keyboard.press('ArrowUp');
    await p.keyboard.press('Home');
    expect(changedPixels(home, await viewPixels(p))).toBe(0);
  });

  it('camera keys do nothing while typing in a field', async () => {
    const p = b.page;
    const before = await viewPixels(p);
    await field(p, 'Position X').focus();
    for (const key of ['ArrowLeft', 'ArrowRight', '1', '5', 'Home']) await p.keyboard.press(key);
    expect(changedPixels(before, await viewPixels(p))).toBe(0);
    await p.keyboard.press('Escape');
  });

  it('the Show keyframes choice and wireframe change what is drawn', async () => {
    const p = b.page;
    const group = p.getByRole('radiogroup', { name: 'Show keyframes' });
    await expect(group.getByRole('radio', { name: 'Active object' }).isChecked()).resolves.toBe(true);
    const active = await viewPixels(p);
    await group.getByRole('radio', { name: 'All objects' }).check();
    const all = await viewPixels(p);
    expect(changedPixels(active, all)).toBeGreaterThan(0);
    await group.getByRole('radio', { name: 'None' }).check();
    expect(changedPixels(all, await viewPixels(p))).toBeGreaterThan(0);
    await group.getByRole('radio', { name: 'Active object' }).check();

    const shaded = await viewPixels(p);
    await p.getByRole('menuitem', { name: 'View' }).click();
    await p.getByRole('menuitemcheckbox', { name: /Wireframe/ }).click();
    expect(changedPixels(shaded, await viewPixels(p))).toBeGreaterThan(0);
    await p.getByRole('application', { name: '3D view' }).focus();
    await p.keyboard.press('Shift+Z');
    expect(changedPixels(shaded, await viewPixels(p))).toBe(0);
  });

  it('dragging the handle moves the current key, and the drag is one undo step', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    await typeValue(p, 'Keyframe number', '1');
    const view = p.getByRole('application', { name: '3D view' });
    await view.focus();
    await p.keyboard.press('Home');
    const [x, y] = await screenPoint(p, [-24, 1, 10]); // key 1 of Cube 1
    await p.mouse.move(x, y);
    await p.mouse.move(x + 1, y);
    await p.mouse.down();
    for (let i = 1; i <= 8; i++) await p.mouse.move(x + 1 + i * 10, y + i * 4);
    await p.mouse.up();
    const key = async () => (await scene(p)).objects[0]?.keyframes[0]?.position;
    const moved = await key();
    expect(moved).not.toEqual([-24, 1, 10]);
    await button(p, 'Undo').click();
    expect(await key()).toEqual([-24, 1, 10]);
    await button(p, 'Redo').click();
    expect(await key()).toEqual(moved);
    await button(p, 'Undo').click();
  });

  it('clicking an object in the view selects it', async () => {
    const p = b.page;
    await b.page.getByRole('button', { name: 'Stop', exact: true }).click();
    await p.getByRole('application', { name: '3D view' }).focus();
    await p.keyboard.press('Home');
    const [x, y] = await screenPoint(p, [-26, 2, -18]); // Sphere 1 at its first key
    await p.mouse.click(x, y);
    await expect(p.getByRole('option', { name: 'Sphere 1' }).getAttribute('aria-selected')).resolves.toBe('true');
  });

  it('menus show their shortcuts, and Help opens the manual', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'Edit' }).click();
    await expect(p.getByRole('menuitem', { name: /Undo/ }).textContent()).resolves.toContain('Ctrl+Z');
    await p.keyboard.press('Escape');
    await p.getByRole('menuitem', { name: 'Help' }).click();
    await p.getByRole('menuitem', { name: /User manual/ }).click();
    const dialog = p.getByRole('dialog', { name: 'User manual' });
    await expect(dialog.getByRole('heading', { name: /Keyboard/ }).count()).resolves.toBeGreaterThan(0);
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(await p.getByRole('dialog').count()).toBe(0);
    expectNoErrors(errors);
  });
});

describe('a big scene', () => {
  it('keeps the object list a virtual listbox with 10,000 objects', async () => {
    const p = b.page;
    await p.goto(`${inject('baseUrl')}?bench`);
    await p.waitForFunction(() => window.inbetweenBench !== undefined);
    const ms = await p.evaluate(() => {
      const t0 = performance.now();
      window.inbetweenBench?.load(10000);
      return performance.now() - t0;
    });
    expect(ms).toBeLessThan(30_000);
    expect(await p.evaluate(() => (window.inbetween.getScene().objects as unknown[]).length)).toBe(10000);
    const list = p.getByRole('listbox', { name: 'Objects' });
    const rendered = await list.getByRole('option').count();
    expect(rendered).toBeGreaterThan(5);
    expect(rendered).toBeLessThan(80);
    await expect(list.getByRole('option').first().getAttribute('aria-setsize')).resolves.toBe('10000');
    await list.focus();
    const t0 = Date.now();
    await p.keyboard.press('End');
    const last = p.getByRole('option', { name: 'Object 9999', exact: true });
    await expect(last.getAttribute('aria-selected')).resolves.toBe('true');
    await p.keyboard.press('ArrowUp');
    await expect(p.getByRole('option', { name: 'Object 9998', exact: true }).getAttribute('aria-selected')).resolves.toBe('true');
    expect(Date.now() - t0).toBeLessThan(3000);
    expect(await list.getByRole('option').count()).toBeLessThan(80);
  });
});
