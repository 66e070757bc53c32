// A user builds a scene: adds objects, keys and values (good and bad), undoes and redoes,
// renames and deletes objects.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import {
  button, changedPixels, expectNoErrors, field, openEditor, options, scene, state, time, typeValue, viewPixels,
} from './helpers.ts';

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch();
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

describe('the editor', () => {
  it('opens with the demo scene, drawn', async () => {
    const p = b.page;
    const s = await scene(p);
    expect(s.objects.map((o) => o.type)).toEqual(['cube', 'sphere', 'cone']);
    expect(new Set(s.objects.map((o) => o.interpolation.path)).size).toBe(3);
    expect(await options(p).count()).toBe(3);
    expect(await state(p)).toBe('stopped');
    expect(await time(p)).toBe(0);
    const px = await viewPixels(p);
    expect(px.nonBackground).toBeGreaterThan(0.05);
    for (const name of ['File', 'Edit', 'Object', 'View', 'Help']) {
      await expect(p.getByRole('menuitem', { name, exact: true }).count()).resolves.toBe(1);
    }
  });

  it('adds a cube, a sphere and a cone, each selected when added and drawn', async () => {
    const p = b.page;
    const before = await viewPixels(p);
    await button(p, 'Add cube').click();
    await button(p, 'Add sphere').click();
    await button(p, 'Add cone').click();
    const s = await scene(p);
    expect(s.objects.slice(3).map((o) => [o.type, o.name, o.keyframes.length])).toEqual([
      ['cube', 'Cube 2', 1], ['sphere', 'Sphere 2', 1], ['cone', 'Cone 2', 1],
    ]);
    expect(await options(p).count()).toBe(6);
    await expect(p.getByRole('option', { name: 'Cone 2' }).getAttribute('aria-selected')).resolves.toBe('true');
    expect(changedPixels(before, await viewPixels(p))).toBeGreaterThan(0);
  });

  it('adds, navigates and deletes keys; an object keeps at least one', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Cube 2' }).click();
    const keys = async () => (await scene(p)).objects[3]?.keyframes ?? [];
    await button(p, 'Add keyframe').click();
    await button(p, 'Add keyframe').click();
    expect((await keys()).length).toBe(3);
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('3');
    // The new keys continue the path, so it stays visible: not on top of the old ones.
    const [k0, k1, k2] = await keys();
    expect(k1?.position).not.toEqual(k0?.position);
    expect(k2?.position).not.toEqual(k1?.position);
    await button(p, 'Previous keyframe').click();
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('2');
    await button(p, 'Previous keyframe').click();
    await button(p, 'Previous keyframe').click();
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('1');
    await button(p, 'Next keyframe').click();
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('2');
    // Adding between two keys puts the new one on the path between them.
    await button(p, 'Previous keyframe').click();
    await button(p, 'Add keyframe').click();
    const four = await keys();
    expect(four.length).toBe(4);
    expect(four[1]?.position[0]).toBeGreaterThan(four[0]?.position[0] ?? 0);
    expect(four[1]?.position[0]).toBeLessThan(four[2]?.position[0] ?? 0);
    await typeValue(p, 'Keyframe number', '9');
    await expect(p.locator('.field', { has: field(p, 'Keyframe number') }).locator('.field-error').textContent()).resolves.toMatch(/from 1 to 4/);
    await typeValue(p, 'Keyframe number', '4');
    await expect(field(p, 'Position X').inputValue()).resolves.toBe(String(four[3]?.position[0]));
    for (let i = 0; i < 5; i++) await button(p, 'Delete keyframe').click();
    expect((await keys()).length).toBe(1);
    await expect(field(p, 'Keyframe number').inputValue()).resolves.toBe('1');
  });

  it('takes good values on Enter or blur and refuses bad ones with a message', async () => {
    const p = b.page;
    const before = await viewPixels(p);
    await typeValue(p, 'Position X', '7.5');
    expect(changedPixels(before, await viewPixels(p))).toBeGreaterThan(0); // the key and path moved
    await typeValue(p, 'Position Y', '-2');
    await field(p, 'Position Z').fill('3');
    await field(p, 'Rotation Y').focus(); // blur commits Position Z
    await typeValue(p, 'Rotation Y', '90');
    await typeValue(p, 'Speed', '250');
    await typeValue(p, 'Tangent length', '2');
    await field(p, 'Hold').fill('1,5');
    await field(p, 'Hold').blur();
    let k = (await scene(p)).objects[3]?.keyframes[0];
    expect(k).toMatchObject({ position: [7.5, -2, 3], rotation: [0, 90, 0], speed: 250, tangent: 2, hold: 1.5 });

    for (const [name, bad] of [['Speed', '2000'], ['Speed', '-1'], ['Speed', 'fast'], ['Tangent length', '11'], ['Hold', 'NaN'], ['Position X', '1e400'], ['Position X', '']] as const) {
      await typeValue(p, name, bad);
      const message = p.locator('.field', { has: field(p, name) }).locator('.field-error');
      await expect(message.textContent()).resolves.toMatch(/number/i);
      await expect(field(p, name).getAttribute('aria-invalid')).resolves.toBe('true');
      await p.keyboard.press('Escape');
    }
    k = (await scene(p)).objects[3]?.keyframes[0];
    expect(k).toMatchObject({ position: [7.5, -2, 3], speed: 250, tangent: 2, hold: 1.5 });
    expect(JSON.stringify(await scene(p))).not.toMatch(/null|NaN/);

    // The slider offers the thesis' 1–10 beside the field.
    await p.getByRole('slider', { name: 'Velocity (1–10)' }).fill('6');
    expect((await scene(p)).objects[3]?.keyframes[0]?.speed).toBe(6);
    await expect(field(p, 'Speed').inputValue()).resolves.toBe('6');
    // A drag along the slider shows every value at once and is one undo step.
    const box = await p.getByRole('slider', { name: 'Velocity (1–10)' }).boundingBox();
    if (!box) throw new Error('no slider');
    await p.mouse.move(box.x + 3, box.y + box.height / 2);
    await p.mouse.down();
    for (let i = 1; i <= 6; i++) await p.mouse.move(box.x + 3 + (i * (box.width - 6)) / 6, box.y + box.height / 2);
    await p.mouse.up();
    expect((await scene(p)).objects[3]?.keyframes[0]?.speed).toBe(10);
    await button(p, 'Undo').click();
    expect((await scene(p)).objects[3]?.keyframes[0]?.speed).toBe(6);

    await p.getByLabel('Path', { exact: true }).selectOption('natural');
    await p.getByLabel('Rotation interpolation').selectOption('quaternion');
    expect((await scene(p)).objects[3]?.interpolation).toEqual({ path: 'natural', rotation: 'quaternion' });
  });

  it('refuses a speed that would leave two keys apart at speed 0, with a message, and stores nothing', async () => {
    const p = b.page;
    const objects = p.getByRole('listbox', { name: 'Objects' });
    const selected = await objects.getByRole('option', { selected: true }).getAttribute('aria-label');
    const keyBefore = await field(p, 'Keyframe number').inputValue();
    await objects.getByRole('option', { name: 'Cube 1', exact: true }).click();
    await typeValue(p, 'Keyframe number', '1');
    await typeValue(p, 'Speed', '0');
    expect((await scene(p)).objects[0]?.keyframes[0]?.speed).toBe(0);
    await typeValue(p, 'Keyframe number', '2');
    const before = (await scene(p)).objects[0]?.keyframes[1]?.speed;
    await typeValue(p, 'Speed', '0');
    const message = p.locator('.field', { has: field(p, 'Speed') }).locator('.field-error');
    await expect(message.textContent()).resolves.toMatch(/never arrive/);
    await expect(field(p, 'Speed').getAttribute('aria-invalid')).resolves.toBe('true');
    expect((await scene(p)).objects[0]?.keyframes[1]?.speed).toBe(before);
    await p.keyboard.press('Escape');
    await button(p, 'Undo').click(); // key 1 gets its speed back
    expect((await scene(p)).objects[0]?.keyframes[0]?.speed).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    // Leave the selection as the next test expects it.
    await objects.getByRole('option', { name: selected ?? '', exact: true }).click();
    await typeValue(p, 'Keyframe number', keyBefore);
  });

  it('undoes and redoes one field edit per step, with buttons and keys', async () => {
    const p = b.page;
    await typeValue(p, 'Position X', '1');
    await typeValue(p, 'Position X', '2');
    await typeValue(p, 'Position X', '3');
    const x = async () => (await scene(p)).objects[3]?.keyframes[0]?.position[0];
    await button(p, 'Undo').click();
    expect(await x()).toBe(2);
    await button(p, 'Undo').click();
    expect(await x()).toBe(1);
    await button(p, 'Redo').click();
    expect(await x()).toBe(2);
    await expect(field(p, 'Position X').inputValue()).resolves.toBe('2');
    await p.getByRole('listbox', { name: 'Objects' }).focus();
    await p.keyboard.press('Control+z');
    expect(await x()).toBe(1);
    await p.keyboard.press('Control+Shift+z');
    expect(await x()).toBe(2);
    // Undo brings a deleted object back.
    await p.keyboard.press('Delete');
    expect((await scene(p)).objects.length).toBe(5);
    await p.keyboard.press('Control+z');
    expect((await scene(p)).objects[3]?.name).toBe('Cube 2');
  });

  it('renames by double-click and F2; Enter commits, Escape cancels; names stay text', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Sphere 2' }).dblclick();
    const input = p.getByRole('textbox', { name: 'Object name' });
    await input.fill('<img src=x onerror="window.hacked=1">Ball');
    await input.press('Enter');
    const name = '<img src=x onerror="window.hacked=1">Ball';
    await expect(p.getByRole('option', { name, exact: true }).count()).resolves.toBe(1);
    expect((await scene(p)).objects[4]?.name).toBe(name);
    expect(await p.evaluate(() => (window as unknown as { hacked?: number }).hacked)).toBeUndefined();
    expect(await p.locator('#objects-panel img').count()).toBe(0);

    await p.getByRole('option', { name: 'Cone 2' }).click();
    await p.keyboard.press('F2');
    await input.fill('Never');
    await input.press('Escape');
    expect((await scene(p)).objects[5]?.name).toBe('Cone 2');
    await p.keyboard.press('F2');
    await input.fill('Pointy');
    await input.press('Enter');
    expect((await scene(p)).objects[5]?.name).toBe('Pointy');
  });

  it('deletes from the right-click menu and with the Delete key', async () => {
    const p = b.page;
    await p.getByRole('option', { name: 'Pointy' }).click({ button: 'right' });
    await p.getByRole('menuitem', { name: 'Delete' }).click();
    expect((await scene(p)).objects.map((o) => o.name)).not.toContain('Pointy');
    await p.getByRole('option', { name: 'Cube 2' }).click();
    await p.keyboard.press('Delete');
    const names = (await scene(p)).objects.map((o) => o.name);
    expect(names).toEqual(['Cube 1', 'Sphere 1', 'Cone 1', '<img src=x onerror="window.hacked=1">Ball']);
    expect(await options(p).count()).toBe(4);
  });

  it('File ▸ New gives an empty scene', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^New/ }).click();
    await p.getByRole('alertdialog', { name: 'Discard unsaved changes?' }).getByRole('button', { name: 'Discard changes' }).click();
    expect((await scene(p)).objects).toEqual([]);
    expect(await options(p).count()).toBe(0);
    await button(p, 'Add cube').click();
    expect((await scene(p)).objects.map((o) => o.id)).toEqual(['cube-1']);
    expectNoErrors(errors);
  });

  it('Export downloads the scene file, and Open reads it back', async () => {
    const p = b.page;
    await button(p, 'Add sphere').click();
    await typeValue(p, 'Position X', '4');
    const saved = await scene(p);
    const [download] = await Promise.all([
      p.waitForEvent('download'),
      p.keyboard.press('Control+e'),
    ]);
    const path = await download.path();
    const text = readFileSync(path, 'utf8');
    expect(download.suggestedFilename()).toMatch(/\.inbetween\.json$/);
    expect(JSON.parse(text)).toEqual(saved);

    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^New/ }).click();
    await p.getByRole('alertdialog', { name: 'Discard unsaved changes?' }).getByRole('button', { name: 'Discard changes' }).click();
    expect((await scene(p)).objects).toEqual([]);
    const [chooser] = await Promise.all([
      p.waitForEvent('filechooser'),
      p.keyboard.press('Control+o'),
    ]);
    await chooser.setFiles({ name: 'mine.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    // The count comes from what was saved, not from the test before: a retry starts from another scene.
    const count = (saved.objects as unknown[]).length;
    await p.waitForFunction((n) => (window.inbetween.getScene().objects as unknown[]).length === n, count);
    expect(await scene(p)).toEqual(saved);
    await expect(options(p).count()).resolves.toBe(count);
  });

  it('Open refuses a bad file, lists its errors and keeps the scene', async () => {
    const p = b.page;
    const before = await scene(p);
    const bad = JSON.stringify({ format: 'inbetween.scene', version: 1, objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [0, 0, 0], speed: -2 }] }] });
    // Shortcuts wait while a dialog is open (app.ts): none may be left over from the open before, and
    // the scene it opened is saved (else Ctrl+O would ask about unsaved changes first).
    expect(await p.locator('dialog[open]').evaluateAll((ds) => ds.map((d) => d.getAttribute('aria-label') ?? d.textContent))).toEqual([]);
    expect(await p.title()).not.toMatch(/^•/);
    const [chooser] = await Promise.all([p.waitForEvent('filechooser'), p.keyboard.press('Control+o')]);
    await chooser.setFiles({ name: 'bad.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
    const dialog = p.getByRole('dialog', { name: /Could not open bad\.inbetween\.json/ });
    await expect(dialog.textContent()).resolves.toContain('objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got -2)');
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(await scene(p)).toEqual(before);
    expectNoErrors(errors);
  });
});
