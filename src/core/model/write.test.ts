import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from './factory.ts';
import type { SceneDocument } from './types.ts';
import { parseScene } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

const doc: SceneDocument = {
  ...createScene([
    {
      ...createObject('cone', 'cone-1', 'Cone <b>1</b>', [
        { ...defaultKeyframe([1, -2.5, 3e-7]), extra: { label: 'start' } },
        { ...defaultKeyframe([4, 5, 6]), speed: 0, hold: 2 },
      ]),
      interpolation: { path: 'natural', rotation: 'quaternion', extra: { bias: 1 } },
      extra: { color: '#ff8800' },
    },
  ], 30),
  extra: { author: 'me' },
};

describe('serializeScene', () => {
  it('writes 2-space JSON in a stable key order with every field and extras at their level', () => {
    expect(serializeScene(doc)).toBe(`{
  "format": "inbetween.scene",
  "version": 2,
  "fps": 30,
  "objects": [
    {
      "id": "cone-1",
      "name": "Cone <b>1</b>",
      "type": "cone",
      "interpolation": {
        "path": "natural",
        "rotation": "quaternion",
        "bias": 1
      },
      "keyframes": [
        {
          "position": [1, -2.5, 3e-7],
          "rotation": [0, 0, 0],
          "speed": 1,
          "tangent": 1,
          "hold": 0,
          "label": "start"
        },
        {
          "position": [4, 5, 6],
          "rotation": [0, 0, 0],
          "speed": 0,
          "tangent": 1,
          "hold": 2
        }
      ],
      "color": "#ff8800"
    }
  ],
  "author": "me"
}
`);
  });

  it('round-trips', () => {
    const r = parseScene(serializeScene(doc));
    expect(r.ok && r.scene).toStrictEqual(doc);
  });

  it('writes defaults for missing fields and lets known fields win over extras of the same name', () => {
    const partial = { format: 'inbetween.scene', version: 1, objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [0, 0, 0], extra: { speed: 9 } }] }] };
    expect(toSceneJson(partial as unknown as SceneDocument)).toEqual({
      format: 'inbetween.scene', version: 1, fps: 25,
      objects: [{ id: 'a', name: 'a', type: 'cube', interpolation: { path: 'catmull-rom', rotation: 'euler' },
        keyframes: [{ position: [0, 0, 0], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 }] }],
    });
  });

  it('only joins arrays of numbers onto one line, never text inside strings', () => {
    const tricky: SceneDocument = { ...createScene([]), extra: { s: '[\n  1,\n  2\n]', nested: [[1, 2], ['a']] } };
    const text = serializeScene(tricky);
    expect(text).toContain('"s": "[\\n  1,\\n  2\\n]"');
    expect(text).toContain('[1, 2]');
    expect(text).toContain('[\n      "a"\n    ]');
    expect(JSON.parse(text)).toEqual(toSceneJson(tricky));
  });

  it('returns a copy: changing the result does not change the document', () => {
    const json = toSceneJson(doc) as { objects: { keyframes: { position: number[]; label?: string }[] }[] };
    const k = json.objects[0]?.keyframes[0];
    if (k) { k.position[0] = 99; k.label = 'changed'; }
    expect(doc.objects[0]?.keyframes[0]?.position[0]).toBe(1);
    expect(doc.objects[0]?.keyframes[0]?.extra).toEqual({ label: 'start' });
  });

  it('writes a "__proto__" extra as data', () => {
    const r = parseScene('{"format":"inbetween.scene","version":1,"objects":[],"__proto__":{"x":1}}');
    expect(r.ok).toBe(true);
    if (r.ok) expect(serializeScene(r.scene)).toContain('"__proto__": {\n    "x": 1\n  }');
  });
});
