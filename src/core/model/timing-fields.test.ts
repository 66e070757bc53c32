import { describe, expect, it } from 'vitest';
import { parseScene, validateSceneJson } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

const scene = (keys: Record<string, unknown>[], interpolation?: Record<string, unknown>) => ({
  format: 'inbetween.scene', version: 2,
  objects: [{ id: 'a', type: 'cube', ...(interpolation ? { interpolation } : {}), keyframes: keys }],
});
const errors = (json: unknown) => {
  const r = validateSceneJson(json);
  return r.ok ? [] : r.errors.map(String);
};

describe('version 2 timing fields: ease, time, interpolation.ease', () => {
  it('reads and writes them, and leaves unset ones out of the file', () => {
    const json = scene([{ position: [0, 0, 0], ease: 'smooth' }, { position: [4, 0, 0], time: 2.5 }], { ease: 'smooth' });
    const r = validateSceneJson(json);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const o = r.scene.objects[0]!;
    expect([o.interpolation.ease, o.keyframes[0]!.ease, o.keyframes[1]!.time, o.keyframes[1]!.ease, o.keyframes[0]!.time])
      .toEqual(['smooth', 'smooth', 2.5, undefined, undefined]);
    const again = parseScene(serializeScene(r.scene));
    expect(again.ok && again.scene).toEqual(r.scene);
    const plain = validateSceneJson(scene([{ position: [0, 0, 0] }]));
    const out = plain.ok ? toSceneJson(plain.scene) : {};
    const obj = (out['objects'] as { interpolation: object; keyframes: object[] }[])[0]!;
    expect(Object.keys(obj.interpolation)).toEqual(['path', 'rotation']);
    expect(Object.keys(obj.keyframes[0]!)).toEqual(['position', 'rotation', 'speed', 'tangent', 'hold']);
  });

  it('refuses a wrong ease or time, saying where', () => {
    expect(errors(scene([{ position: [0, 0, 0], ease: 'cubic' }]))).toEqual([
      'objects[0].keyframes[0].ease: must be one of "linear", "smooth" (got "cubic")',
    ]);
    expect(errors(scene([{ position: [0, 0, 0] }], { ease: 3 }))).toEqual([
      'objects[0].interpolation.ease: must be one of "linear", "smooth" (got 3)',
    ]);
    expect(errors(scene([{ position: [0, 0, 0] }, { position: [1, 0, 0], time: -1 }]))).toEqual([
      'objects[0].keyframes[1].time: must be a number from 0 to 86400 (got -1)',
    ]);
    expect(errors(scene([{ position: [0, 0, 0] }, { position: [1, 0, 0], time: '2' }]))).toEqual([
      'objects[0].keyframes[1].time: must be a number from 0 to 86400 (got "2")',
    ]);
  });
});
