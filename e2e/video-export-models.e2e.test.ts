// File ▸ Export ▸ Video… of a scene with a textured model (issue 15 §3): the export draws the
// model with its material and texture (the export camera sees the model meshes on EXPORT_LAYER),
// and in the decoded frames the model's pixels sit where the engine's position projects through
// the export camera, as the cube's do in video-export.e2e.test.ts.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PerspectiveCamera, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { encodeBase64 } from '../src/core/model/base64.ts';
import { validateSceneJson } from '../src/core/model/index.ts';
import { sha256Hex } from '../src/core/model/sha256.ts';
import { POSE_STRIDE, SceneMotion } from '../src/core/motion/index.ts';
import { sampleFile } from '../src/io/models/model-fixtures.ts';
import { readModel } from '../src/io/models/read-model.ts';
import { launch, type Browser } from './browser.ts';
import { openEditor, openSceneFile } from './helpers.ts';

const W = 160;
const H = 96;
const FPS = 10;
const BACKGROUND = [0x20, 0x20, 0x20] as const;
const dir = mkdtempSync(join(tmpdir(), 'inbetween-video-models-'));
let b: Browser;
let view: { position: number[]; target: number[] };
let scene: Record<string, unknown>;

beforeAll(async () => {
  const read = await readModel([sampleFile('BoxTextured')]);
  if (!read.ok) throw new Error(read.errors.join('\n'));
  scene = {
    format: 'inbetween.scene', version: 2, fps: FPS, background: '#202020',
    objects: [{
      id: 'crate', name: 'Crate', type: 'model', asset: 'box', scale: 6, interpolation: { path: 'linear', rotation: 'euler' },
      keyframes: [{ position: [-9, 0, 0], speed: 18 }, { position: [9, 0, 0], speed: 18 }],
    }],
    assets: [{ id: 'box', name: 'BoxTextured.glb', hash: sha256Hex(read.glb), bytes: encodeBase64(read.glb) }],
  };
  b = await launch({ width: 900, height: 600 });
  await openEditor(b.page, inject('baseUrl'));
  const file = join(dir, 'crate.inbetween.json');
  writeFileSync(file, JSON.stringify(scene));
  const p = b.page;
  await openSceneFile(p, file);
  await p.waitForFunction(() => window.inbetween.getView().modelsReady);
  await p.getByRole('application', { name: '3D view' }).focus();
  await p.keyboard.press('Home');
  for (let i = 0; i < 2; i++) await p.keyboard.press('ArrowUp');
  view = await p.evaluate(() => window.inbetween.getCamera());
});
afterAll(async () => {
  await b?.close();
  rmSync(dir, { recursive: true, force: true });
});

/** Frame `n` as RGB bytes. */
function frame(file: string, n: number): Buffer {
  return execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);
}

/** The pixels that are not the background (no grid or axes in this export): the model's. */
function modelPixels(raw: Buffer): number[] {
  const out: number[] = [];
  for (let i = 0; i < W * H; i++) {
    const d = Math.abs(raw[i * 3]! - BACKGROUND[0]) + Math.abs(raw[i * 3 + 1]! - BACKGROUND[1]) + Math.abs(raw[i * 3 + 2]! - BACKGROUND[2]);
    if (d > 40) out.push(i);
  }
  return out;
}

function engineCentre(t: number): [number, number] {
  const r = validateSceneJson(scene);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  const poses = new Float32Array(POSE_STRIDE);
  new SceneMotion(r.scene.objects).evaluate(t, poses);
  const camera = new PerspectiveCamera(45, W / H, 0.1, 2000);
  camera.position.fromArray(view.position);
  camera.lookAt(new Vector3(view.target[0], view.target[1], view.target[2]));
  camera.updateMatrixWorld();
  const p = new Vector3(poses[0], poses[1], poses[2]).project(camera);
  return [(p.x + 1) / 2, (1 - p.y) / 2];
}

describe('video export with a textured model', () => {
  it('draws the model with its texture where the engine puts it in every checked frame', async () => {
    const p = b.page;
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const dialog = p.getByRole('dialog', { name: 'Export video' });
    await dialog.getByLabel('Format').selectOption('avi');
    await dialog.getByLabel('Size').selectOption('custom');
    await dialog.getByLabel('Width').fill(String(W));
    await dialog.getByLabel('Height').fill(String(H));
    const [download] = await Promise.all([p.waitForEvent('download'), dialog.getByRole('button', { name: 'Export' }).click()]);
    const file = join(dir, 'out.avi');
    await download.saveAs(file);
    await dialog.getByRole('button', { name: 'Close' }).click();
    for (const n of [0, 3, 10]) {
      const raw = frame(file, n);
      const px = modelPixels(raw);
      expect(px.length, `frame ${n}: model pixels`).toBeGreaterThan(20);
      let sx = 0, sy = 0;
      for (const i of px) { sx += i % W; sy += Math.floor(i / W); }
      const [x, y] = [sx / px.length / W, sy / px.length / H];
      const [ex, ey] = engineCentre(n / FPS);
      expect(Math.abs(x - ex), `frame ${n} x: ${x.toFixed(3)} vs ${ex.toFixed(3)}`).toBeLessThan(0.08);
      expect(Math.abs(y - ey) * H / W, `frame ${n} y: ${y.toFixed(3)} vs ${ey.toFixed(3)}`).toBeLessThan(0.08);
      // The texture: BoxTextured's logo puts strongly different colours on one face, which a lit
      // single-colour material would not (its faces differ in brightness only).
      const hues = new Set<string>();
      for (const i of px) {
        const [r, g, bl] = [raw[i * 3]!, raw[i * 3 + 1]!, raw[i * 3 + 2]!];
        const max = Math.max(r, g, bl), min = Math.min(r, g, bl);
        if (max - min > 40) hues.add(r === max ? 'r' : g === max ? 'g' : 'b');
        else hues.add('grey');
      }
      console.log(`frame ${n}: ${px.length} model pixels at (${x.toFixed(3)}, ${y.toFixed(3)}), engine (${ex.toFixed(3)}, ${ey.toFixed(3)}); colours ${[...hues].join(' ')}`);
      expect(hues.size, `frame ${n}: colours of the textured model`).toBeGreaterThanOrEqual(2);
      // The logo's blue (a cube stand-in would be the cube's red, an untextured box one colour).
      expect(hues.has('b'), `frame ${n}: the texture's blue`).toBe(true);
    }
  });
});
