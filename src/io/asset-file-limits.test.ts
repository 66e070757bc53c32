// A scene file that carries models may pass 64 MB by their base64 text, up to 400 MB in all
// (docs/scene-format.md, "Models: the container"): the editor's read path (load-pipeline.ts, the
// same code the loading worker runs), Save (file-text.ts) and the command line's reader agree.
import { mkdtempSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createScene, defaultKeyframe } from '../core/model/factory.ts';
import { LIMITS } from '../core/model/schema.ts';
import { sha256Hex } from '../core/model/sha256.ts';
import type { Asset, ObjectId, SceneDocument, SceneObject } from '../core/model/types.ts';
import { readSceneFile, readBoundedFile } from '../cli/read-scene.ts';
import { sceneFileText } from './file-text.ts';
import { manyTriangles } from './models/model-fixtures.ts';
import { loadScene } from './scene-loader.ts';

const MB = 2 ** 20;
let doc: SceneDocument;
let text: string;
const dir = mkdtempSync(join(tmpdir(), 'inbetween-asset-limits-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

beforeAll(async () => {
  // Two real GLBs (one mesh each) of about 31 MB: 62 MB of models, 83 MB of base64 text.
  const assets: Asset[] = [];
  for (const triangles of [2_700_000, 2_710_000]) {
    const bytes = await manyTriangles(triangles, 1);
    assets.push({ id: `many-${triangles}`, name: `many-${triangles}.glb`, hash: sha256Hex(bytes), bytes });
  }
  const objects: SceneObject[] = assets.map((a, i) => ({
    id: `m${i}` as ObjectId, name: `Model ${i}`, type: 'model', asset: a.id,
    interpolation: { path: 'catmull-rom', rotation: 'euler' }, keyframes: [defaultKeyframe([i * 3, 0, 0]), defaultKeyframe([i * 3, 2, 0])],
  }));
  doc = { ...createScene(objects), assets };
  const saved = sceneFileText(doc);
  expect(saved.oversized).toBe(false);
  text = saved.text;
}, 120_000);

describe('scene files with models over 64 MB', () => {
  it('Save writes one over 64 MB without calling it oversized, and Open reads it back through the file path, models intact', async () => {
    expect(text.length).toBeGreaterThan(80 * MB);
    const r = await loadScene({ kind: 'file', file: new Blob([text]) }, { inPage: true });
    if (r.kind !== 'loaded') throw new Error(JSON.stringify(r).slice(0, 500));
    expect(r.doc.objects.map((o) => o.asset)).toEqual(doc.assets!.map((a) => a.id));
    expect(r.doc.assets!.map((a) => [a.hash, a.bytes.byteLength])).toEqual(doc.assets!.map((a) => [a.hash, a.bytes.byteLength]));
    // Byte for byte (Buffer.equals: vitest's toEqual walks a 31 MB array entry by entry).
    expect(Buffer.from(r.doc.assets![1]!.bytes).equals(Buffer.from(doc.assets![1]!.bytes))).toBe(true);
  }, 120_000);

  it('the command line reads it too', () => {
    const file = join(dir, 'big-models.inbetween.json');
    writeFileSync(file, text);
    const err: string[] = [];
    const read = readSceneFile(file, { readFile: (p) => readBoundedFile(p), stdout: () => {}, stderr: (l) => err.push(l) });
    expect(err).toEqual([]);
    expect(read?.assets?.map((a) => a.id)).toEqual(doc.assets!.map((a) => a.id));
  }, 60_000);

  it('a file over 64 MB that holds no models is refused with the 64 MB limit', async () => {
    const head = '{"format":"inbetween.scene","version":1,"objects":[],"pad":"', tail = '"}';
    const padded = `${head}${'x'.repeat(70 * MB - head.length - tail.length)}${tail}`;
    const r = await loadScene({ kind: 'file', file: new Blob([padded]) }, { inPage: true });
    expect(r).toEqual({ kind: 'refused', errors: ['(root): the file is too large: more than 64 MB (the limit for a scene file)'] });
  }, 60_000);

  it('a file over 400 MB is refused before a byte is read, with both limits in the message', async () => {
    let read = false;
    const huge = { size: 450 * MB, arrayBuffer: () => { read = true; return Promise.resolve(new ArrayBuffer(0)); } } as unknown as Blob;
    const r = await loadScene({ kind: 'file', file: huge }, { inPage: true });
    expect(r).toEqual({ kind: 'refused', errors: ['(root): the file is too large: 450 MB, more than the 400 MB a scene file with models may have (64 MB without them)'] });
    expect(read).toBe(false);
    const sparse = join(dir, 'sparse.inbetween.json');
    writeFileSync(sparse, '');
    truncateSync(sparse, LIMITS.maxFileBytesWithAssets + 1);
    const err: string[] = [];
    expect(readSceneFile(sparse, { readFile: (p) => readBoundedFile(p), stdout: () => {}, stderr: (l) => err.push(l) })).toBeUndefined();
    expect(err).toEqual([`${sparse}: cannot read the file: larger than 400 MB, the limit for a scene file with models (${LIMITS.maxFileBytesWithAssets + 1} bytes)`]);
  });
});
