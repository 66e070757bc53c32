import { describe, expect, it } from 'vitest';
import { parseScene, validateSceneJson } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

const scene = (key: Record<string, unknown>, more: Record<string, unknown> = {}) => ({
  format: 'inbetween.scene', version: 2, ...more,
  objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [0, 0, 0], ...key }] }],
});
const errors = (json: unknown) => {
  const r = validateSceneJson(json);
  return r.ok ? [] : r.errors.map(String);
};

describe('version 2 fields', () => {
  it('reads and writes per-key scale and color and the scene settings, and leaves unset ones out', () => {
    const r = validateSceneJson(scene({ scale: 2.5, color: '#A0b0C0' }, { background: '#ffffff', exportHelpers: true }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const k = r.scene.objects[0]!.keyframes[0]!;
    expect([k.scale, k.color]).toEqual([2.5, '#A0b0C0']);
    expect([r.scene.background, r.scene.exportHelpers]).toEqual(['#ffffff', true]);
    const again = parseScene(serializeScene(r.scene));
    expect(again.ok && again.scene).toEqual(r.scene);
    const plain = validateSceneJson(scene({}));
    const json = plain.ok ? toSceneJson(plain.scene) : {};
    expect(Object.keys(json)).toEqual(['format', 'version', 'fps', 'objects']);
    expect(Object.keys((json['objects'] as { keyframes: object[] }[])[0]!.keyframes[0]!)).toEqual(['position', 'rotation', 'speed', 'tangent', 'hold']);
  });

  it('refuses a scale outside (0, 1000] and a colour that is not #rrggbb, saying where', () => {
    expect(errors(scene({ scale: 0 }))).toEqual(['objects[0].keyframes[0].scale: must be a number greater than 0 and at most 1000 (got 0)']);
    expect(errors(scene({ scale: 1001 }))).toEqual(['objects[0].keyframes[0].scale: must be a number greater than 0 and at most 1000 (got 1001)']);
    expect(errors(scene({ scale: '2' }))).toEqual(['objects[0].keyframes[0].scale: must be a number greater than 0 and at most 1000 (got "2")']);
    expect(errors(scene({ scale: 1000 }))).toEqual([]);
    expect(errors(scene({ color: 'red' }))).toEqual(['objects[0].keyframes[0].color: must be an sRGB colour "#rrggbb" (got "red")']);
    expect(errors(scene({ color: '#fff' }))).toEqual(['objects[0].keyframes[0].color: must be an sRGB colour "#rrggbb" (got "#fff")']);
    expect(errors(scene({}, { background: 7, exportHelpers: 'yes' }))).toEqual([
      'background: must be an sRGB colour "#rrggbb" (got 7)',
      'exportHelpers: must be true or false (got "yes")',
    ]);
  });
});
