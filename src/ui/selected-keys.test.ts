import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import type { ObjectId } from '../core/model/types.ts';
import { isMixed, selectedKeyframes } from './selected-keys.ts';

const doc = createScene([
  createObject('cube', 'a', 'A', [defaultKeyframe([0, 0, 0]), { ...defaultKeyframe([1, 0, 0]), speed: 3 }]),
  createObject('cone', 'b', 'B', [{ ...defaultKeyframe([0, 2, 0]), speed: 3 }]),
]);
const ref = (object: string, key: number) => ({ object: object as ObjectId, key });

describe('selected keys', () => {
  it('finds the selected keys across objects; none when only one is selected', () => {
    const keys = selectedKeyframes(doc, { objects: ['a', 'b'] as ObjectId[], keys: [ref('a', 1), ref('b', 0), ref('b', 5)] }, 0);
    expect(keys.map((k) => k.position)).toEqual([[1, 0, 0], [0, 2, 0]]);
    expect(selectedKeyframes(doc, { objects: ['a'] as ObjectId[], keys: [ref('a', 1)] }, 0)).toEqual([]);
  });

  it('a field is mixed where the keys differ', () => {
    const keys = selectedKeyframes(doc, { objects: ['a', 'b'] as ObjectId[], keys: [ref('a', 1), ref('b', 0)] }, 0);
    expect(isMixed(keys, 'speed')).toBe(false);
    expect(isMixed(keys, 'positionX')).toBe(true);
    expect(isMixed(keys, 'positionZ')).toBe(false);
    expect(isMixed(keys, 'scale')).toBe(false); // both unset: 1
  });
});
