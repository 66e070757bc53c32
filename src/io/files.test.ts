// What Save writes opens again, however big the scene.
import { describe, expect, it } from 'vitest';
import { createObject, createScene } from '../../test-support/records.ts';
import { LIMITS } from '../core/model/schema.ts';
import { exceedsUtf8Bytes, parseScene } from '../core/model/validate.ts';
import { serializeScene } from '../core/model/write.ts';
import { sceneFileText } from './file-text.ts';

describe('sceneFileText', () => {
  it('writes the readable form while it fits', () => {
    const doc = createScene([createObject('cube', 'a')]);
    expect(sceneFileText(doc)).toEqual({ text: serializeScene(doc), oversized: false });
  });

  it('writes compact JSON where the readable form would pass 64 MB, and that opens as the same scene', () => {
    // 50,000 objects of 8 keys: ~80 MB readable, ~40 MB compact.
    const objects = Array.from({ length: 50_000 }, (_, i) => createObject('sphere', `o${i}`, `Object ${i}`,
      Array.from({ length: 8 }, (_, k) => ({ position: [i + k / 7, k * 1.25, 0 - i / 3] as const, rotation: [k * 11.5, 0, 0] as const, speed: 1 + k, tangent: 1, hold: 0 }))));
    const doc = createScene(objects);
    expect(exceedsUtf8Bytes(serializeScene(doc), LIMITS.maxFileBytes)).toBe(true);
    const { text, oversized } = sceneFileText(doc);
    expect(oversized).toBe(false);
    expect(exceedsUtf8Bytes(text, LIMITS.maxFileBytes)).toBe(false);
    const back = parseScene(text);
    if (!back.ok) throw new Error(String(back.errors[0]));
    expect(JSON.stringify(back.scene)).toBe(JSON.stringify(doc)); // (toEqual on 400,000 keys takes long)
  });
});
