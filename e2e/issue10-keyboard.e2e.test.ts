// Issue 10, A3 and B: the keyboard. Ctrl+Shift+V leaves a field alone; every menu and submenu
// works by keyboard (WAI-ARIA menu pattern) and gives focus back; Ctrl+Shift+E exports video;
// focus is never hidden (the 3D view's ring, the sticky key buttons); the numpad acts as in
// Blender and never deletes; the status bar says what a delete removed.
import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { OrthographicCamera, PerspectiveCamera, Plane, Raycaster, Vector2, Vector3 } from 'three';
import { syncOrthographic } from '../src/viewport/projection.ts';
import { launch, type Browser } from './browser.ts';
import { button, changedPixels, expectNoErrors, field, frames, openEditor, scene, viewPixels } from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch({ width: 1280, height: 800 });
  await b.context.grantPermissions(['clipboard-read', 'clipboard-write']);
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});
beforeEach(async () => {
  await b.page.keyboard.press('Escape');
});

const view = (p: Page) => p.getByRole('application', { name: '3D view' });
const focused = (p: Page) => p.evaluate(() => {
  const a = document.activeElement as HTMLElement | null;
  return a?.getAttribute('aria-label') ?? a?.id ?? a?.textContent ?? a?.tagName ?? '';
});
const focusedText = (p: Page) => p.evaluate(() => (document.activeElement?.querySelector('.menu-label')?.textContent ?? document.activeElement?.textContent ?? '').trim());
const camera = (p: Page) => p.evaluate(() => window.inbetween.getCamera());

/** A key as the numpad sends it with NumLock on (a trusted event through the DevTools protocol). */
async function numpadDigit(p: Page, digit: string, ctrl = false): Promise<void> {
  const cdp = await p.context().newCDPSession(p);
  const base = {
    key: digit, code: `Numpad${digit}`, windowsVirtualKeyCode: 96 + Number(digit), location: 3, modifiers: ctrl ? 2 : 0,
  };
  await cdp.send('Input.dispatchKeyEvent', { type: 'rawKeyDown', ...base });
  await cdp.send('Input.dispatchKeyEvent', { type: 'char', ...base, text: ctrl ? undefined : digit });
  await cdp.send('Input.dispatchKeyEvent', { type: 'keyUp', ...base });
  await cdp.detach();
}

async function openMenu(p: Page, name: string): Promise<void> {
  await p.getByRole('menuitem', { name, exact: true }).focus();
  await p.keyboard.press('Enter');
}

describe('Ctrl+Shift+V in a field (issue 10, item 3)', () => {
  it('leaves the field\'s value as it was and moves focus to the 3D view', async () => {
    const p = b.page;
    await p.evaluate(() => navigator.clipboard.writeText('77'));
    const f = field(p, 'Position X');
    const value = await f.inputValue();
    expect(value).not.toBe('');
    await f.focus();
    await f.selectText();
    await p.keyboard.press('Control+Shift+V');
    await expect(f.inputValue()).resolves.toBe(value);
    await expect(focused(p)).resolves.toBe('3D view');
    expect(JSON.stringify(await scene(p))).not.toContain('77');
  });

  it('the shortcut sheet says that it works in fields and takes the place of paste as plain text', async () => {
    const p = b.page;
    await view(p).focus();
    await p.keyboard.press('?');
    const row = p.getByRole('row').filter({ hasText: 'Focus 3D view' });
    await expect(row.textContent()).resolves.toMatch(/Ctrl\+Shift\+V.*text fields too.*paste as plain text/);
    await expect(p.getByRole('row').filter({ hasText: 'Video…' }).textContent()).resolves.toContain('Ctrl+Shift+E');
    await p.keyboard.press('Escape');
  });
});

describe('menus by keyboard (issue 10, item 5)', () => {
  it('File ▸ Export ▸ Video… by arrows: → opens the submenu on its first item, End/Home jump', async () => {
    const p = b.page;
    await openMenu(p, 'File');
    await expect(focusedText(p)).resolves.toBe('New');
    await p.keyboard.press('End');
    await expect(focusedText(p)).resolves.toMatch(/^Export/);
    await p.keyboard.press('ArrowRight');
    await expect(focusedText(p)).resolves.toBe('Scene as JSON…');
    await expect(p.getByRole('menuitem', { name: /^Export/ }).getAttribute('aria-expanded')).resolves.toBe('true');
    await p.keyboard.press('End');
    await expect(focusedText(p)).resolves.toBe('Image (PNG)…');
    await p.keyboard.press('Home');
    await expect(focusedText(p)).resolves.toBe('Scene as JSON…');
    await p.keyboard.press('ArrowDown');
    await expect(focusedText(p)).resolves.toBe('Video…');
    await p.keyboard.press('Enter');
    await expect(p.getByRole('dialog', { name: 'Export video' }).isVisible()).resolves.toBe(true);
    await p.keyboard.press('Escape');
    await expect(p.getByRole('dialog', { name: 'Export video' }).count()).resolves.toBe(0);
  });

  it('a letter jumps to the next item starting with it; ← and Escape close a submenu back to its item', async () => {
    const p = b.page;
    await openMenu(p, 'File');
    await p.keyboard.press('e');
    await expect(focusedText(p)).resolves.toMatch(/^Export/);
    await p.keyboard.press('Enter');
    await expect(focusedText(p)).resolves.toBe('Scene as JSON…');
    await p.keyboard.press('g');
    await expect(focusedText(p)).resolves.toBe('glTF (.glb)…');
    await p.keyboard.press('g');
    await expect(focusedText(p)).resolves.toBe('glTF as JSON (.gltf)…');
    await p.keyboard.press('ArrowLeft');
    await expect(focusedText(p)).resolves.toMatch(/^Export/);
    await expect(p.getByRole('menuitem', { name: /^Export/ }).getAttribute('aria-expanded')).resolves.toBe('false');
    await expect(p.getByRole('menuitem', { name: 'Scene as JSON…' }).isVisible()).resolves.toBe(false);
    await p.keyboard.press('ArrowRight');
    await p.keyboard.press('Escape');
    await expect(focusedText(p)).resolves.toMatch(/^Export/);
    await p.keyboard.press('Escape');
    await expect(p.getByRole('menu').count()).resolves.toBe(0);
    await expect(focusedText(p)).resolves.toBe('File');
  });

  it('View ▸ Show keyframes ▸ and View ▸ Camera ▸ work by keyboard, and → on a plain item opens the next menu', async () => {
    const p = b.page;
    await openMenu(p, 'View');
    await expect(focusedText(p)).resolves.toBe('Show keyframes');
    await p.keyboard.press('ArrowRight');
    await p.keyboard.press('ArrowDown');
    await expect(focusedText(p)).resolves.toBe('Keyframes of all objects');
    await p.keyboard.press('Enter');
    await expect(p.getByRole('radio', { name: 'All objects' }).isChecked()).resolves.toBe(true);
    await openMenu(p, 'View');
    await p.keyboard.press('c');
    await expect(focusedText(p)).resolves.toBe('Camera');
    await p.keyboard.press('ArrowRight');
    await p.keyboard.press('End');
    await expect(focusedText(p)).resolves.toBe('Top view');
    await p.keyboard.press('Enter');
    const c = await camera(p);
    expect(Math.hypot(c.position[0]! - c.target[0]!, c.position[2]! - c.target[2]!)).toBeLessThan(0.1);
    expect(c.position[1]!).toBeGreaterThan(c.target[1]! + 5);
    await openMenu(p, 'View');
    await p.keyboard.press('Home'); // back to Show keyframes ▸ and set Active again
    await expect(focusedText(p)).resolves.toBe('Show keyframes');
    await p.keyboard.press('ArrowRight');
    await p.keyboard.press('Enter');
    await expect(p.getByRole('radio', { name: 'Active object' }).isChecked()).resolves.toBe(true);
    await openMenu(p, 'Edit');
    await p.keyboard.press('ArrowRight'); // Undo has no submenu: on to the Object menu
    await expect(focusedText(p)).resolves.toBe('Cube');
    await expect(p.getByRole('menuitem', { name: 'Object', exact: true }).getAttribute('aria-expanded')).resolves.toBe('true');
    await p.keyboard.press('ArrowLeft');
    await expect(p.getByRole('menuitem', { name: 'Edit', exact: true }).getAttribute('aria-expanded')).resolves.toBe('true');
    await p.keyboard.press('Escape');
  });

  it('the object list\'s context menu follows the same keys and gives focus back to the list', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cone 1' }).click();
    const count = (await scene(p)).objects.length;
    await p.getByRole('listbox', { name: 'Objects' }).focus();
    await p.keyboard.press('ContextMenu');
    await expect(focusedText(p)).resolves.toBe('Rename object');
    await p.keyboard.press('End');
    await expect(focusedText(p)).resolves.toBe('Delete object');
    await p.keyboard.press('r');
    await expect(focusedText(p)).resolves.toBe('Rename object');
    await p.keyboard.press('d');
    await p.keyboard.press('Enter');
    expect((await scene(p)).objects.length).toBe(count - 1);
    await expect(p.evaluate(() => document.activeElement?.getAttribute('role'))).resolves.toBe('listbox');
    await button(p, 'Undo').click();
    expect((await scene(p)).objects.length).toBe(count);
  });

  it('Ctrl+Shift+E opens the video export', async () => {
    const p = b.page;
    await view(p).focus();
    await p.keyboard.press('Control+Shift+E');
    await expect(p.getByRole('dialog', { name: 'Export video' }).isVisible()).resolves.toBe(true);
    await p.keyboard.press('Escape');
  });
});

describe('focus is never lost or hidden (issue 10, item 6)', () => {
  /** The colour of the pixel just inside the left edge of `name` (an application), half-way down. */
  async function edgeColour(p: Page, name = '3D view'): Promise<number[]> {
    await frames(p);
    const box = (await p.getByRole('application', { name }).boundingBox())!;
    const png = await p.screenshot({ clip: { x: box.x, y: box.y + box.height / 2, width: 2, height: 1 } });
    return p.evaluate(async (b64) => {
      const img = new Image(); // (the page's CSP lets images, not fetch, read data: URLs)
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      return [...ctx.getImageData(0, 0, 1, 1).data.slice(0, 3)];
    }, png.toString('base64'));
  }

  it('the 3D view\'s focus ring shows over the canvas', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    const unfocused = await edgeColour(p);
    // As the manual says: Tab until the view is outlined (it comes after the keyframe buttons).
    await button(p, 'Next keyframe').focus();
    await p.keyboard.press('Tab');
    await expect(focused(p)).resolves.toBe('3D view');
    await expect(view(p).evaluate((e) => e.matches(':focus-visible'))).resolves.toBe(true);
    const ring = await edgeColour(p);
    const accent = await p.evaluate(() => getComputedStyle(document.documentElement).getPropertyValue('--accent-2').trim());
    const hex = accent.startsWith('#') && accent.length === 7 ? [1, 3, 5].map((i) => parseInt(accent.slice(i, i + 2), 16)) : undefined;
    expect(ring).not.toEqual(unfocused);
    if (hex) for (let i = 0; i < 3; i++) expect(Math.abs(ring[i]! - hex[i]!)).toBeLessThan(12);
  });

  it('a menu command chosen by keyboard gives focus back to where it was', async () => {
    const p = b.page;
    await view(p).focus();
    await openMenu(p, 'View');
    await p.keyboard.press('w');
    await expect(focusedText(p)).resolves.toBe('Wireframe');
    await p.keyboard.press('Enter');
    await expect(focused(p)).resolves.toBe('3D view');
    const list = p.getByRole('listbox', { name: 'Objects' });
    await list.focus();
    await openMenu(p, 'View');
    await p.keyboard.press('w');
    await p.keyboard.press('Enter'); // wireframe off again
    await expect(p.evaluate(() => document.activeElement?.getAttribute('role'))).resolves.toBe('listbox');
  });

  it('at 1280×800 a control that Tab reaches is not left under the sticky key buttons', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    const panel = p.locator('#keyframe-panel');
    await panel.evaluate((e) => { e.scrollTop = 0; });
    await p.getByRole('combobox', { name: 'Rotation interpolation' }).focus();
    const bar = (await p.getByRole('group', { name: 'Keyframe buttons' }).boundingBox())!;
    const scroller = (await panel.boundingBox())!;
    // Every control Tab reaches on the way to the Show keyframes radios (version 2 added Closed
    // path and the orientation controls between them) comes into view above the bar.
    for (let i = 0; i < 12; i++) {
      await p.keyboard.press('Tab');
      const at = await p.evaluate(() => { const e = document.activeElement as HTMLInputElement; const r = e.getBoundingClientRect(); return { type: e.type, top: r.top, bottom: r.bottom }; });
      expect(at.bottom).toBeLessThanOrEqual(bar.y);
      expect(at.top).toBeGreaterThanOrEqual(scroller.y);
      if (at.type === 'radio') break;
    }
    await expect(p.evaluate(() => (document.activeElement as HTMLInputElement).type)).resolves.toBe('radio');
    for (const name of ['Previous keyframe', 'Add keyframe']) {
      await button(p, name).focus();
      const r = (await button(p, name).boundingBox())!;
      expect(r.y + r.height).toBeLessThanOrEqual(scroller.y + scroller.height + 1);
    }
  });
});

describe('the numpad, Delete and the status bar (issue 10, item 7)', () => {
  it('numpad . (which arrives as Delete with NumLock off) does not delete', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    const count = (await scene(p)).objects.length;
    await view(p).focus();
    await p.keyboard.press('NumpadDecimal'); // key "Delete", code NumpadDecimal
    await p.getByRole('listbox', { name: 'Objects' }).focus();
    await p.keyboard.press('NumpadDecimal');
    expect((await scene(p)).objects.length).toBe(count);
  });

  it('the main Delete key deletes, and the status bar says what', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    const count = (await scene(p)).objects.length;
    await view(p).focus();
    await p.keyboard.press('Delete');
    expect((await scene(p)).objects.map((o) => o.name)).not.toContain('Cube 1');
    expect((await scene(p)).objects.length).toBe(count - 1);
    await expect(p.getByRole('status').filter({ hasText: 'Deleted' }).first().textContent()).resolves.toContain('Deleted Cube 1');
    await button(p, 'Undo').click();
    expect((await scene(p)).objects.length).toBe(count);
    await p.getByRole('option', { name: 'Cube 1' }).click();
    await button(p, 'Delete keyframe').click();
    await expect(p.locator('#status').textContent()).resolves.toMatch(/^Deleted keyframe \d of Cube 1$/);
    await button(p, 'Undo').click();
  });

  it('numpad 1, 3 and 7 give front, right and top, with Ctrl the opposite side, NumLock on or off', async () => {
    const p = b.page;
    await view(p).focus();
    const dir = async () => {
      const c = await camera(p);
      const d = [0, 1, 2].map((i) => c.position[i]! - c.target[i]!);
      const n = Math.hypot(...d);
      return d.map((v) => Math.round((v / n) * 100) / 100);
    };
    await numpadDigit(p, '1');
    await expect(dir()).resolves.toEqual([0, 0, 1]);
    await numpadDigit(p, '3');
    await expect(dir()).resolves.toEqual([1, 0, 0]);
    await numpadDigit(p, '7');
    expect((await dir())[1]).toBe(1);
    await numpadDigit(p, '1', true);
    await expect(dir()).resolves.toEqual([0, 0, -1]);
    await numpadDigit(p, '3', true);
    await expect(dir()).resolves.toEqual([-1, 0, 0]);
    await numpadDigit(p, '7', true);
    expect((await dir())[1]).toBe(-1);
    // NumLock off: numpad 7 arrives as Home, numpad 3 as Page Down; they still give top and right.
    await p.keyboard.press('Numpad7');
    expect((await dir())[1]).toBe(1);
    const key = await field(p, 'Keyframe number').inputValue();
    await p.keyboard.press('Numpad3');
    await expect(dir()).resolves.toEqual([1, 0, 0]);
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe(key); // not the next key
    await p.keyboard.press('Home');
  });

  it('numpad 5 switches between perspective and orthographic, and picking and dragging follow', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 1' }).click();
    await view(p).focus();
    // Start from the perspective view (a retry of this test finds the view its first try left).
    if ((await camera(p)).projection === 'orthographic') await p.keyboard.press('Numpad5');
    await p.keyboard.press('Home');
    const perspective = await viewPixels(p);
    await p.keyboard.press('Numpad5'); // NumLock off: "Clear"
    await expect(camera(p).then((c) => c.projection)).resolves.toBe('orthographic');
    expect(changedPixels(perspective, await viewPixels(p))).toBeGreaterThan(50);
    // Where the orthographic view draws a key marker: press there and drag it.
    const box = (await view(p).boundingBox())!;
    const c = await camera(p);
    const persp = new PerspectiveCamera(c.fov, box.width / box.height, c.near, c.far);
    persp.position.fromArray(c.position);
    const target = new Vector3().fromArray(c.target);
    persp.lookAt(target);
    persp.updateMatrixWorld();
    const ortho = new OrthographicCamera();
    syncOrthographic(ortho, persp, target);
    const screen = (v: Vector3): [number, number] => {
      const s = v.clone().project(ortho);
      return [box.x + ((s.x + 1) / 2) * box.width, box.y + ((1 - s.y) / 2) * box.height];
    };
    const o = (await scene(p)).objects.find((x) => x.id === 'cube-1')!;
    const before = new Vector3(...o.keyframes[3]!.position);
    const [x, y] = screen(before);
    await p.mouse.move(x, y);
    await frames(p);
    await p.mouse.down();
    for (let i = 1; i <= 10; i++) await p.mouse.move(x + 5 * i, y - 3 * i);
    await p.mouse.up();
    const after = new Vector3(...(await scene(p)).objects.find((x) => x.id === 'cube-1')!.keyframes[3]!.position);
    const ray = new Raycaster();
    ray.setFromCamera(new Vector2(((x + 50 - box.x) / box.width) * 2 - 1, -((y - 30 - box.y) / box.height) * 2 + 1), ortho);
    const plane = new Plane().setFromNormalAndCoplanarPoint(ortho.getWorldDirection(new Vector3()), before);
    const expected = ray.ray.intersectPlane(plane, new Vector3())!;
    expect(after.distanceTo(before)).toBeGreaterThan(1);
    expect(after.distanceTo(expected)).toBeLessThan(0.1);
    await button(p, 'Undo').click();
    // The gizmo's x arrow (TransformControls sizes it by the orthographic height: 0.8 / 4 of it).
    const key = new Vector3(...(await scene(p)).objects.find((x) => x.id === 'cube-1')!.keyframes[3]!.position);
    const along = 0.45 * (ortho.top - ortho.bottom) * 0.8 / 4;
    const [ax, ay] = screen(key.clone().add(new Vector3(along, 0, 0)));
    const [bx, by] = screen(key.clone().add(new Vector3(along + 3, 0, 0)));
    await p.mouse.move(ax, ay);
    await frames(p);
    await p.mouse.down();
    for (let i = 1; i <= 10; i++) await p.mouse.move(ax + ((bx - ax) * i) / 10, ay + ((by - ay) * i) / 10);
    await p.mouse.up();
    const moved = (await scene(p)).objects.find((x) => x.id === 'cube-1')!.keyframes[3]!.position;
    expect(Math.abs(moved[0]! - key.x - 3)).toBeLessThan(0.3);
    expect([moved[1], moved[2]]).toEqual([key.y, key.z]);
    await button(p, 'Undo').click();
    await view(p).focus();
    const orthographic = await viewPixels(p);
    await p.keyboard.press('Numpad5');
    await expect(camera(p).then((c) => c.projection)).resolves.toBe('perspective');
    expect(changedPixels(orthographic, await viewPixels(p))).toBeGreaterThan(50);
  });

  it('numpad 0 is kept for looking through a camera: it does not turn the view as the 0 key does', async () => {
    const p = b.page;
    await view(p).focus();
    await p.keyboard.press('Home');
    const before = await camera(p);
    await numpadDigit(p, '0');
    await p.keyboard.press('Numpad0'); // NumLock off: Insert
    expect(await camera(p)).toEqual(before);
    await p.keyboard.press('0');
    expect(await camera(p)).not.toEqual(before);
    await p.keyboard.press('Home');
    expectNoErrors(errors);
  });
});
