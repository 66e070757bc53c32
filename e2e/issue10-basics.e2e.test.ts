// Issue 10, the basics a user of this field expects (items 8, 10, 11, 12): frame selected and
// frame all, duplicate / copy / paste through the real clipboard, frame ticks on the path, and
// the small things (status bar, Pause button, export dialog, manual links, first view, orbit).
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PerspectiveCamera, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { validateSceneJson } from '../src/core/model/index.ts';
import { POSE_STRIDE, SceneMotion, samplePath } from '../src/core/motion/index.ts';
import { HOME_POSITION } from '../src/viewport/camera-keys.ts';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, openEditor, openSceneFile, options, scene, time, type SceneJson } from './helpers.ts';

type Page = Browser['page'];
type Camera = { position: number[]; target: number[]; fov: number };
type Vec = [number, number, number];

let b: Browser;
let errors: string[];

beforeAll(async () => {
  b = await launch();
  await b.context.grantPermissions(['clipboard-read', 'clipboard-write']);
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

const camera = (p: Page): Promise<Camera> => p.evaluate(() => window.inbetween.getCamera());
const view = (p: Page) => p.getByRole('application', { name: '3D view' });
const status = (p: Page) => p.locator('#status');

async function viewBox(p: Page) {
  const box = await view(p).boundingBox();
  if (!box) throw new Error('no view');
  return box;
}

function motionOf(json: SceneJson): SceneMotion {
  const r = validateSceneJson(json);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return new SceneMotion(r.scene.objects);
}

/** Points along the paths of the objects at `indices`, from the engine (as the view draws them). */
function pathPoints(json: SceneJson, indices: readonly number[]): Vec[] {
  const motion = motionOf(json);
  const out: Vec[] = [];
  for (const i of indices) {
    const m = motion.motion(i);
    const buf = new Float64Array(((m.keyCount - 1) * 16 + 1) * 3);
    const n = samplePath(m, 16, buf, 0);
    for (let k = 0; k < n; k++) out.push([buf[3 * k]!, buf[3 * k + 1]!, buf[3 * k + 2]!]);
  }
  return out;
}

function threeCamera(c: Camera, aspect: number): PerspectiveCamera {
  const cam = new PerspectiveCamera(c.fov, aspect, 0.1, 2000);
  cam.position.fromArray(c.position);
  cam.lookAt(new Vector3(c.target[0], c.target[1], c.target[2]));
  cam.updateMatrixWorld();
  return cam;
}

/** Normalised device coordinates (−1 … 1 inside the view) of world points through the view's camera. */
async function ndc(p: Page, points: readonly Vec[]): Promise<[number, number][]> {
  const box = await viewBox(p);
  const cam = threeCamera(await camera(p), box.width / box.height);
  return points.map((q) => { const v = new Vector3(...q).project(cam); return [v.x, v.y]; });
}

/** The extent of projected points: [minX, maxX, minY, maxY] in NDC. */
function extent(pts: readonly [number, number][]): [number, number, number, number] {
  const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
  return [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
}

const direction = (c: Camera): Vector3 =>
  new Vector3(c.position[0]! - c.target[0]!, c.position[1]! - c.target[1]!, c.position[2]! - c.target[2]!).normalize();

/** Records the camera in every animation frame for `ms` while `act` runs (a key press). */
async function recordCamera(p: Page, act: () => Promise<void>, ms = 1200): Promise<Camera[]> {
  await p.evaluate(() => {
    const w = window as unknown as { camLog: Camera[]; camRec: boolean };
    w.camLog = [];
    w.camRec = true;
    const step = () => { if (!w.camRec) return; w.camLog.push(window.inbetween.getCamera()); requestAnimationFrame(step); };
    requestAnimationFrame(step);
  });
  await act();
  await p.waitForTimeout(ms);
  return p.evaluate(() => {
    const w = window as unknown as { camLog: Camera[]; camRec: boolean };
    w.camRec = false;
    return w.camLog;
  });
}

async function menu(p: Page, top: string, item: RegExp) {
  await p.getByRole('menuitem', { name: top, exact: true }).click();
  await p.getByRole('menu').getByRole(/Show frame ticks|Allow camera/.test(item.source) ? 'menuitemcheckbox' : 'menuitem', { name: item }).click();
}

describe('the first view', () => {
  it('shows every path of the demo at 1280×800', async () => {
    const p = b.page;
    const json = await scene(p);
    const pts = await ndc(p, pathPoints(json, json.objects.map((_, i) => i)));
    const [x0, x1, y0, y1] = extent(pts);
    expect(Math.max(Math.abs(x0), Math.abs(x1), Math.abs(y0), Math.abs(y1)), `NDC extent ${[x0, x1, y0, y1].map((v) => v.toFixed(2)).join(',')}`).toBeLessThan(0.97);
  });
});

describe('frame selected and frame all (item 8)', () => {
  it('F flies the camera in steps to fit the selected path, keeping its direction', async () => {
    const p = b.page;
    await options(p).filter({ hasText: 'Sphere 1' }).click();
    await view(p).focus();
    for (let i = 0; i < 8; i++) await p.keyboard.press('ArrowDown'); // far away
    for (let i = 0; i < 6; i++) await p.keyboard.press('ArrowRight'); // and off to the side
    const before = await camera(p);
    const log = await recordCamera(p, () => p.keyboard.press('f'));
    const after = await camera(p);
    expect(direction(after).dot(direction(before))).toBeGreaterThan(0.99999);
    // It flies: frames between the start and the end, every one looking the same way.
    const dist = (c: Camera) => new Vector3(...(c.target as Vec)).distanceTo(new Vector3(...(after.target as Vec)));
    const between = log.filter((c) => dist(c) > 0.01 && dist(c) < dist(before) - 0.01);
    expect(between.length).toBeGreaterThanOrEqual(2);
    for (const c of log) expect(direction(c).dot(direction(before))).toBeGreaterThan(0.99999);
    // The sphere's path is inside the view and fills a good part of it.
    const [x0, x1, y0, y1] = extent(await ndc(p, pathPoints(await scene(p), [1])));
    for (const v of [x0, x1, y0, y1]) expect(Math.abs(v)).toBeLessThan(1);
    expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(1.2);
  });

  it('numpad . frames the selection too, and deletes nothing', async () => {
    const p = b.page;
    await view(p).focus();
    for (let i = 0; i < 6; i++) await p.keyboard.press('ArrowDown');
    await p.keyboard.press('NumpadDecimal');
    await p.waitForTimeout(800);
    expect((await scene(p)).objects).toHaveLength(3);
    const [x0, x1, y0, y1] = extent(await ndc(p, pathPoints(await scene(p), [1])));
    for (const v of [x0, x1, y0, y1]) expect(Math.abs(v)).toBeLessThan(1);
    expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(1.2);
  });

  it('Shift+F and View ▸ Frame all fit every path; Home still resets the view', async () => {
    const p = b.page;
    await view(p).focus();
    for (let i = 0; i < 10; i++) await p.keyboard.press('ArrowUp'); // close in on one spot
    const before = await camera(p);
    await p.keyboard.press('Shift+F');
    await p.waitForTimeout(800);
    const json = await scene(p);
    const all = json.objects.map((_, i) => i);
    let [x0, x1, y0, y1] = extent(await ndc(p, pathPoints(json, all)));
    for (const v of [x0, x1, y0, y1]) expect(Math.abs(v)).toBeLessThan(1);
    expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(1.2);
    expect(direction(await camera(p)).dot(direction(before))).toBeGreaterThan(0.99999);

    for (let i = 0; i < 10; i++) await p.keyboard.press('ArrowUp');
    await menu(p, 'View', /^Frame all/);
    await p.waitForTimeout(800);
    [x0, x1, y0, y1] = extent(await ndc(p, pathPoints(json, all)));
    for (const v of [x0, x1, y0, y1]) expect(Math.abs(v)).toBeLessThan(1);

    await view(p).focus();
    await p.keyboard.press('Home');
    const home = (await camera(p)).position;
    HOME_POSITION.forEach((v, i) => expect(home[i]).toBeCloseTo(v, 6));
  });
});

describe('duplicate, copy and paste (item 10)', () => {
  const ids = async (p: Page) => (await scene(p)).objects.map((o) => o.id);

  it('Ctrl+D duplicates the selected object beside it with a unique name; one undo step each', async () => {
    const p = b.page;
    await options(p).filter({ hasText: 'Cube 1' }).click();
    const original = (await scene(p)).objects[0]!;
    await p.keyboard.press('Control+d');
    await p.keyboard.press('Control+d');
    const objects = (await scene(p)).objects;
    expect(objects.map((o) => [o.id, o.name])).toEqual([
      ['cube-1', 'Cube 1'], ['sphere-1', 'Sphere 1'], ['cone-1', 'Cone 1'], ['cube-2', 'Cube 2'], ['cube-3', 'Cube 3'],
    ]);
    // The copies fan out (2, 0, 2) apart instead of stacking; everything else is the original's.
    for (const [copy, step] of [[objects[3]!, 1], [objects[4]!, 2]] as const) {
      expect(copy.interpolation).toEqual(original.interpolation);
      expect(copy.keyframes).toEqual(original.keyframes.map((k) => ({ ...k, position: [k.position[0]! + 2 * step, k.position[1], k.position[2]! + 2 * step] })));
    }
    await expect(options(p).filter({ hasText: 'Cube 3' }).getAttribute('aria-selected')).resolves.toBe('true');
    await expect(status(p).textContent()).resolves.toBe('Duplicate Cube 2');
    await p.keyboard.press('Control+z');
    expect(await ids(p)).toEqual(['cube-1', 'sphere-1', 'cone-1', 'cube-2']);
    await p.keyboard.press('Control+z');
    expect(await ids(p)).toEqual(['cube-1', 'sphere-1', 'cone-1']);
  });

  it('Ctrl+C puts the object on the clipboard as scene JSON; Ctrl+V pastes a copy as one undo step', async () => {
    const p = b.page;
    await options(p).filter({ hasText: 'Sphere 1' }).click();
    await p.keyboard.press('Control+c');
    const text = await p.evaluate(() => navigator.clipboard.readText());
    const clip = JSON.parse(text) as SceneJson & { format: string; version: number };
    const sphere = (await scene(p)).objects[1]!;
    expect(clip.format).toBe('inbetween.scene');
    expect(clip.objects).toEqual([sphere]);

    await p.keyboard.press('Control+v');
    const objects = (await scene(p)).objects;
    expect(objects.map((o) => o.id)).toEqual(['cube-1', 'sphere-1', 'cone-1', 'sphere-2']);
    expect(objects[3]!.name).toBe('Sphere 2');
    expect(objects[3]!.keyframes[0]!.position).toEqual([sphere.keyframes[0]!.position[0]! + 2, sphere.keyframes[0]!.position[1], sphere.keyframes[0]!.position[2]! + 2]);
    await p.keyboard.press('Control+z');
    expect(await ids(p)).toEqual(['cube-1', 'sphere-1', 'cone-1']);
  });

  it('text from elsewhere (a version 1 file, as from a text editor) pastes as it is', async () => {
    const p = b.page;
    const file = {
      format: 'inbetween.scene', version: 1, fps: 30,
      objects: [{ id: 'plane', name: 'Plane', type: 'cone', keyframes: [{ position: [40, 3, 0], speed: 5 }, { position: [44, 3, 0] }] }],
    };
    await p.evaluate((t) => navigator.clipboard.writeText(t), JSON.stringify(file));
    await options(p).filter({ hasText: 'Cube 1' }).click();
    await p.keyboard.press('Control+v');
    const pasted = (await scene(p)).objects[3]!;
    expect([pasted.id, pasted.name, pasted.type]).toEqual(['plane', 'Plane', 'cone']);
    expect(pasted.keyframes.map((k) => k.position)).toEqual([[40, 3, 0], [44, 3, 0]]);
    expect(pasted.keyframes[1]!.speed).toBe(1); // the file's default, filled in by the reader
    await p.keyboard.press('Control+z');
  });

  it('bad text gets a message that says where, and the scene stays as it was', async () => {
    const p = b.page;
    const before = await scene(p);
    const bad = { format: 'inbetween.scene', version: 1, objects: [{ id: 'x', type: 'cube', keyframes: [{ position: [0, 0, 0], speed: -2 }] }] };
    for (const [text, says] of [[JSON.stringify(bad), 'objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got -2)'], ['hello', 'not valid JSON']] as const) {
      await p.evaluate((t) => navigator.clipboard.writeText(t), text);
      await options(p).filter({ hasText: 'Cube 1' }).click();
      await p.keyboard.press('Control+v');
      const dialog = p.getByRole('dialog', { name: 'Nothing pasted' });
      await expect(dialog.textContent()).resolves.toContain(says);
      await dialog.getByRole('button', { name: 'Close' }).click();
      expect(await scene(p)).toEqual(before);
    }
  });

  it('a middle-button press (Linux pastes the primary selection) pastes no objects', async () => {
    const p = b.page;
    const before = await scene(p);
    await p.evaluate((t) => navigator.clipboard.writeText(t), JSON.stringify(before));
    const box = await viewBox(p);
    await p.mouse.click(box.x + 40, box.y + 40, { button: 'middle' });
    const sheet = (await p.getByRole('application', { name: 'Dope sheet' }).boundingBox())!;
    await p.mouse.move(sheet.x + 300, sheet.y + 40);
    await p.mouse.down({ button: 'middle' });
    await p.mouse.move(sheet.x + 260, sheet.y + 40, { steps: 3 });
    await p.mouse.up({ button: 'middle' });
    await p.waitForTimeout(200);
    expect(await p.getByRole('dialog').count()).toBe(0);
    expect(await scene(p)).toEqual(before);
  });

  it('Ctrl+V in a text field pastes text into the field, not objects', async () => {
    const p = b.page;
    await p.evaluate(() => navigator.clipboard.writeText('7'));
    const f = p.getByRole('spinbutton', { name: 'Position X', exact: true });
    await f.fill('');
    await f.focus();
    await p.keyboard.press('Control+v');
    await expect(f.inputValue()).resolves.toBe('7');
    await p.keyboard.press('Escape');
    expect((await scene(p)).objects).toHaveLength(3);
  });
});

describe('the small things (item 12)', () => {
  it('the status bar says what was just done and clears a few seconds later', async () => {
    const p = b.page;
    await options(p).filter({ hasText: 'Cube 1' }).click();
    await p.keyboard.press('Shift+C');
    const name = (await scene(p)).objects.at(-1)!.name;
    expect(name).toMatch(/^Cube \d+$/);
    await expect(status(p).textContent()).resolves.toBe(`Add ${name}`);
    await p.keyboard.press('Control+z');
    await expect(status(p).textContent()).resolves.toBe(`Undo Add ${name}`);
    await p.waitForFunction(() => document.getElementById('status')?.textContent === '', undefined, { timeout: 15_000 });
  });

  it('choosing a key, or jumping to the end, does not light the Pause button', async () => {
    const p = b.page;
    await button(p, 'Stop').click();
    await options(p).filter({ hasText: 'Cube 1' }).click();
    await button(p, 'Next keyframe').click();
    expect(await time(p)).toBeGreaterThan(0);
    const lit = () => button(p, 'Pause').evaluate((e) => e.classList.contains('active'));
    expect(await lit()).toBe(false);
    await button(p, 'Forward').click();
    expect(await lit()).toBe(false);
    await button(p, 'Play backward').click();
    await button(p, 'Pause').click();
    expect(await lit()).toBe(true); // Pause itself still lights it
    await button(p, 'Stop').click();
  });

  it('the in-app manual renders its links, and they go to the heading', async () => {
    const p = b.page;
    await p.keyboard.press('F1');
    const dialog = p.getByRole('dialog', { name: 'User manual' });
    await expect(dialog.textContent()).resolves.not.toContain('](#');
    const link = dialog.getByRole('link', { name: 'The timeline' }).first();
    await link.click();
    const heading = dialog.getByRole('heading', { name: 'The timeline', exact: true });
    await expect(heading.evaluate((e) => e === document.activeElement)).resolves.toBe(true);
    // In the dialog's visible part, below its sticky title bar.
    const box = (await dialog.boundingBox())!;
    const head = (await dialog.locator('.dialog-head').boundingBox())!;
    const h = (await heading.boundingBox())!;
    expect(h.y).toBeGreaterThanOrEqual(head.y + head.height - 1);
    expect(h.y + h.height).toBeLessThanOrEqual(box.y + box.height);
    expect(h.y).toBeLessThan(box.y + box.height / 2); // scrolled to, not merely somewhere in view
    expect(p.url()).not.toContain('#');
    // The manual starts with what a user does, and says how to export.
    const intro = await dialog.locator('.dialog-body').evaluate((body) => {
      const text: string[] = [];
      for (const el of Array.from(body.children)) { if (el.tagName === 'H3') break; text.push(el.textContent ?? ''); }
      return text.join(' ');
    });
    expect(intro).not.toContain('npm');
    await expect(dialog.getByRole('heading', { name: /^Export/ }).count()).resolves.toBeGreaterThan(0);
    await dialog.getByRole('button', { name: 'Close' }).click();
  });

  it('the video export dialog says Close when it is done', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'File', exact: true }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const dialog = p.getByRole('dialog', { name: 'Export video' });
    await dialog.getByLabel('Format').selectOption('avi');
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill('32');
    await dialog.getByLabel('Height').fill('32');
    await expect(dialog.getByRole('button', { name: 'Cancel' }).count()).resolves.toBe(1);
    await Promise.all([p.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
    await expect.poll(() => dialog.getByRole('status').textContent()).toMatch(/^Done/);
    await expect(dialog.getByRole('button', { name: 'Cancel' }).count()).resolves.toBe(0);
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(await p.getByRole('dialog').count()).toBe(0);
  });

  it('orbiting turns 0.4° per pixel, and stays above the ground unless allowed', async () => {
    const p = b.page;
    await view(p).focus();
    await p.keyboard.press('Home');
    const box = await viewBox(p);
    const drag = async (dx: number, dy: number) => {
      const [x, y] = [box.x + 40, box.y + 40];
      await p.mouse.move(x, y);
      await p.mouse.down();
      for (let i = 1; i <= 12; i++) await p.mouse.move(x + (dx * i) / 12, y + (dy * i) / 12);
      await p.mouse.up();
    };
    const azimuth = (c: Camera) => (Math.atan2(c.position[0]! - c.target[0]!, c.position[2]! - c.target[2]!) * 180) / Math.PI;
    const a0 = azimuth(await camera(p));
    await drag(120, 0);
    const turned = Math.abs(azimuth(await camera(p)) - a0);
    expect(turned).toBeGreaterThan(44);
    expect(turned).toBeLessThan(52);
    // Dragging up tilts the camera down toward the ground: it stops at the level of its target.
    await drag(0, -400);
    expect((await camera(p)).position[1]).toBeGreaterThanOrEqual(0);
    await menu(p, 'View', /Allow camera below ground/);
    await drag(0, -200);
    expect((await camera(p)).position[1]).toBeLessThan(-1);
    await menu(p, 'View', /Allow camera below ground/);
    expect((await camera(p)).position[1]).toBeGreaterThanOrEqual(0);
    await view(p).focus();
    await p.keyboard.press('Home');
  });
});

describe('frame ticks (item 11)', () => {
  /** Whether the view shows a frame-tick pink pixel within 2 px of each screen point. */
  async function pinkAt(p: Page, points: readonly [number, number][]): Promise<boolean[]> {
    await p.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    return p.evaluate((pts) => {
      const gl = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
      const c = document.createElement('canvas');
      [c.width, c.height] = [gl.width, gl.height];
      const ctx = c.getContext('2d', { willReadFrequently: true })!;
      ctx.drawImage(gl, 0, 0);
      const sx = gl.width / gl.clientWidth, sy = gl.height / gl.clientHeight;
      return pts.map(([x, y]) => {
        const d = ctx.getImageData(Math.round(x * sx) - 2, Math.round(y * sy) - 2, 5, 5).data;
        for (let i = 0; i < d.length; i += 4) if (d[i]! > 200 && d[i + 1]! < 160 && d[i + 2]! > 170) return true;
        return false;
      });
    }, points);
  }

  // A cube that speeds up from 1 to 7 units/s on a straight path, at 5 fps: 31 frames, the dots
  // closer together at the slow start than at the fast end.
  const FILE = {
    format: 'inbetween.scene', version: 1, fps: 5,
    objects: [
      { id: 'cube-1', name: 'Cube 1', type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
        keyframes: [{ position: [-12, 1, 0], speed: 1 }, { position: [12, 1, 0], speed: 7 }] },
      { id: 'sphere-1', name: 'Sphere 1', type: 'sphere', keyframes: [{ position: [-10, 2, -14], speed: 3 }, { position: [10, 2, -14], speed: 3 }] },
    ],
  };

  it('View ▸ Show frame ticks puts a dot on the selected path at each frame of the scene fps', async () => {
    const p = b.page;
    const dir = mkdtempSync(join(tmpdir(), 'inbetween-ticks-'));
    const file = join(dir, 'ticks.inbetween.json');
    writeFileSync(file, JSON.stringify(FILE));
    await openSceneFile(p, file);
    rmSync(dir, { recursive: true, force: true });
    await options(p).filter({ hasText: 'Cube 1' }).click();
    await view(p).focus();
    await p.keyboard.press('f'); // the cube's path across the view
    await p.waitForTimeout(800);

    const json = await scene(p);
    const motion = motionOf(json);
    const frames = Math.floor(motion.motion(0).durationSec * 5) + 1;
    expect(frames).toBe(31);
    const pose = new Float32Array(2 * POSE_STRIDE);
    const world: Vec[] = [];
    for (let f = 0; f < frames; f++) {
      motion.evaluate(f / 5, pose);
      world.push([pose[0]!, pose[1]!, pose[2]!]);
    }
    const box = await viewBox(p);
    const screen = (await ndc(p, world)).map(([x, y]) => [((x + 1) / 2) * box.width, ((1 - y) / 2) * box.height] as [number, number]);
    const gap = (i: number) => Math.hypot(screen[i + 1]![0] - screen[i]![0], screen[i + 1]![1] - screen[i]![1]);
    expect(gap(frames - 2)).toBeGreaterThan(4 * gap(0)); // what the dots are for: spacing shows speed

    expect((await pinkAt(p, screen)).filter(Boolean).length).toBe(0);
    await menu(p, 'View', /Show frame ticks/);
    const on = await pinkAt(p, screen);
    expect(on.filter(Boolean).length, `${on.filter(Boolean).length} of ${frames} frames`).toBe(frames);
    // Half way between two frames far apart there is no dot: the dots mark frames, not the path.
    const mids: [number, number][] = [];
    for (let i = 0; i < frames - 1; i++) if (gap(i) > 12) mids.push([(screen[i]![0] + screen[i + 1]![0]) / 2, (screen[i]![1] + screen[i + 1]![1]) / 2]);
    expect(mids.length).toBeGreaterThan(5);
    expect((await pinkAt(p, mids)).filter(Boolean).length).toBe(0);
    // The sphere selected: the dots follow the selection.
    await options(p).filter({ hasText: 'Sphere 1' }).click();
    expect((await pinkAt(p, screen)).filter(Boolean).length).toBe(0);
    await options(p).filter({ hasText: 'Cube 1' }).click();
    expect((await pinkAt(p, screen)).filter(Boolean).length).toBe(frames);
    await menu(p, 'View', /Show frame ticks/);
    expect((await pinkAt(p, screen)).filter(Boolean).length).toBe(0);
    expectNoErrors(errors);
  });
});
