import { describe, expect, it } from 'vitest';
import { decodeBase64, encodeBase64 } from './base64.ts';
import { sha256Hex } from './sha256.ts';
import { parseScene, validateObjects, validateSceneHead, validateSceneJson } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

const bytes = Uint8Array.from({ length: 1000 }, (_, i) => (i * 7919) & 255);
const asset = (more: Record<string, unknown> = {}) => ({
  id: 'truck', name: 'Truck.glb', hash: sha256Hex(bytes), bytes: encodeBase64(bytes), ...more,
});
const model = (more: Record<string, unknown> = {}) => ({
  id: 'm', type: 'model', asset: 'truck', keyframes: [{ position: [0, 0, 0] }], ...more,
});
const scene = (objects: unknown[], assets: unknown[] | null = [asset()]) => ({
  format: 'inbetween.scene', version: 2, objects, ...(assets ? { assets } : {}),
});
const errors = (json: unknown) => {
  const r = validateSceneJson(json);
  return r.ok ? [] : r.errors.map(String);
};

describe('models in the scene file (version 2)', () => {
  it('reads a model object and its asset, and writes them back the same', () => {
    const r = validateSceneJson(scene([model({ scale: 0.5, pivot: [0, -1, 0] }), model({ id: 'm2' })]));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const [a] = r.scene.assets!;
    expect(a!.bytes).toEqual(bytes);
    expect(a!.hash).toBe(sha256Hex(bytes));
    expect(r.scene.objects[0]).toMatchObject({ type: 'model', asset: 'truck', scale: 0.5, pivot: [0, -1, 0] });
    const text = serializeScene(r.scene);
    // Two objects, one asset: the bytes are in the file once.
    expect(text.split(encodeBase64(bytes)).length - 1).toBe(1);
    const again = parseScene(text);
    expect(again.ok && again.scene).toEqual(r.scene);
    expect(Object.keys(toSceneJson(r.scene))).toEqual(['format', 'version', 'fps', 'objects', 'assets']);
  });

  it('leaves a scene without models as it was: no assets field, no model fields', () => {
    const r = validateSceneJson(scene([{ id: 'c', type: 'cube', keyframes: [{ position: [0, 0, 0] }] }], null));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const json = toSceneJson(r.scene);
    expect(Object.keys(json)).toEqual(['format', 'version', 'fps', 'objects']);
    expect(Object.keys((json['objects'] as object[])[0]!)).toEqual(['id', 'name', 'type', 'interpolation', 'keyframes']);
  });

  it('says where a model names an asset that is not there, or a hash that does not match', () => {
    expect(errors(scene([model(), model({ id: 'b' }), model({ id: 'c' }), model({ id: 'd', asset: 'van' })]))).toEqual([
      'objects[3].asset: no asset with id "van"',
    ]);
    expect(errors(scene([model()], [asset({ hash: sha256Hex(new Uint8Array(1)) })]))).toEqual([
      `assets[0].hash: does not match its bytes (their SHA-256 is ${sha256Hex(bytes)})`,
    ]);
    expect(errors(scene([model()], [asset({ hash: 'ABC' })]))).toEqual([
      'assets[0].hash: must be a SHA-256 of 64 lower-case hex digits (got "ABC")',
    ]);
    expect(errors(scene([model()], [asset({ bytes: 'abc!' })]))).toEqual([
      'assets[0].bytes: is not base64: character 3 is "!"',
    ]);
    expect(errors(scene([model()], [asset(), asset()]))).toEqual([
      'assets[1].id: "truck" is already the id of assets[0]',
    ]);
  });

  it('refuses a model without an asset, a bad scale or pivot, and model fields on a primitive', () => {
    expect(errors(scene([model({ asset: undefined })]))).toEqual([
      'objects[0].asset: is missing (an object of type "model" names one of the scene\'s assets)',
    ]);
    expect(errors(scene([model({ scale: 0 }), model({ id: 'b', pivot: [0, NaN, 0] })]))).toEqual([
      'objects[0].scale: must be a number greater than 0 and at most 1000 (got 0)',
      'objects[1].pivot[1]: must be a finite number (got NaN)',
    ]);
    expect(errors(scene([{ id: 'c', type: 'cube', asset: 'truck', scale: 2, keyframes: [{ position: [0, 0, 0] }] }]))).toEqual([
      'objects[0].asset: only an object of type "model" has an asset (this one is of type "cube")',
      'objects[0].scale: only an object of type "model" has a scale (this one is of type "cube")',
    ]);
  });

  it('reads a version-1 file unchanged (no model fields appear)', () => {
    const v1 = { format: 'inbetween.scene', version: 1, fps: 25, objects: [{ id: 'a', type: 'sphere', keyframes: [{ position: [1, 2, 3] }] }] };
    const r = validateSceneJson(v1);
    expect(r.ok && r.scene.assets).toBeUndefined();
    expect(r.ok && r.scene.objects[0]).toEqual({ id: 'a', name: 'a', type: 'sphere', interpolation: { path: 'catmull-rom', rotation: 'euler' },
      keyframes: [{ position: [1, 2, 3], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 }] });
  });
});

describe('base64 of asset bytes', () => {
  it('round-trips every length and refuses bad text', () => {
    for (let n = 0; n < 40; n++) {
      const b = bytes.subarray(0, n);
      const text = encodeBase64(b);
      expect(text).toBe(Buffer.from(b).toString('base64'));
      expect(decodeBase64(text)).toEqual(b);
    }
    expect(decodeBase64('abc')).toBe('is not base64: its length (3) is not a multiple of 4');
    expect(decodeBase64('ab=c')).toBe('is not base64: character 2 is "="');
  });
});

describe('the check in parts (the loading workers: validateSceneHead, then validateObjects by chunk)', () => {
  /** Head, then chunks of `size` objects: accepted exactly when validateSceneJson accepts, with its scene. */
  const inParts = (json: unknown, size: number) => {
    const head = validateSceneHead(json);
    if (!head.ok) return { ok: false };
    const objects: readonly unknown[] = head.scene.objects, out: unknown[] = [];
    for (let at = 0; at < objects.length; at += size) {
      const r = validateObjects(objects.slice(at, at + size), at, head.context);
      if (!r.ok) return { ok: false, errors: r.errors.map(String) };
      out.push(...r.objects);
    }
    return { ok: true, scene: { ...head.scene, objects: out } };
  };
  const cube = (id: string, more: Record<string, unknown> = {}) => ({ id, type: 'cube', keyframes: [{ position: [0, 0, 0] }, { position: [4, 0, 0] }], ...more });
  const good = () => [
    cube('a', { orientation: { mode: 'look-at', target: 'e' } }), model(), cube('c'),
    cube('d', { keyframes: [{ position: [0, 0, 0] }, { position: [4, 0, 0], time: 3 }] }), cube('e', { orientation: { mode: 'look-at', target: 'a' } }),
  ];
  const variants: [string, (objects: Record<string, unknown>[]) => void][] = [
    ['valid', () => {}],
    ['a look-at target that names no object', (o) => { o[4]!['orientation'] = { mode: 'look-at', target: 'nobody' }; }],
    ['a model whose asset is missing', (o) => { o[1]!['asset'] = 'bus'; }],
    ['an asset on a cube', (o) => { o[2]!['asset'] = 'truck'; }],
    ['a pin that cannot be met', (o) => { o[3]!['keyframes'] = [{ position: [0, 0, 0], speed: 0.001 }, { position: [4000, 0, 0], time: 0.001, speed: 0.001 }]; }],
    ['an id twice, in different chunks', (o) => { o[4]!['id'] = 'a'; }],
    ['speeds that never arrive', (o) => { o[2]!['keyframes'] = [{ position: [0, 0, 0], speed: 0 }, { position: [4, 0, 0], speed: 0 }]; }],
  ];
  it.each(variants)('%s: the same verdict and scene in chunks of 1, 2 and all', (name, change) => {
    const objects = good();
    change(objects);
    const json = scene(objects);
    const whole = validateSceneJson(json);
    expect(whole.ok).toBe(name === 'valid');
    for (const size of [1, 2, objects.length]) {
      const parts = inParts(json, size);
      expect(parts.ok).toBe(whole.ok);
      if (whole.ok) expect(parts).toEqual({ ok: true, scene: whole.scene });
      // A chunk's errors are the whole check's, where it found any of its own.
      else if ('errors' in parts) for (const e of parts.errors!) expect(errors(json)).toContain(e);
    }
  });
});
