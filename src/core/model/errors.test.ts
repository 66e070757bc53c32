import { describe, expect, it } from 'vitest';
import { describeValue, displayPath, formatSceneError, joinPath, SceneError } from './errors.ts';

describe('errors', () => {
  it('formats as path, colon, message', () => {
    const e = new SceneError('objects[0].keyframes[2].speed', 'must be a number from 0 to 1000 (got -2)');
    expect(String(e)).toBe('objects[0].keyframes[2].speed: must be a number from 0 to 1000 (got -2)');
    expect(formatSceneError({ path: 'fps', message: 'x' })).toBe('fps: x');
    expect(e).toEqual({ path: 'objects[0].keyframes[2].speed', message: 'must be a number from 0 to 1000 (got -2)' });
  });

  it('builds paths', () => {
    expect(joinPath(joinPath(joinPath('', 'objects'), 0), 'id')).toBe('objects[0].id');
    expect(joinPath('objects[1]', 'my key')).toBe('objects[1]["my key"]');
    expect(joinPath('', '')).toBe('[""]');
    expect(displayPath('')).toBe('(root)');
  });

  it('describes what it got', () => {
    expect(describeValue('abc')).toBe('"abc"');
    expect(describeValue('a"b')).toBe('"a\\"b"');
    expect(describeValue('x'.repeat(41))).toBe(`"${'x'.repeat(40)}"… (41 characters)`);
    expect(describeValue(-2)).toBe('-2');
    expect(describeValue(-0)).toBe('-0');
    expect(describeValue(NaN)).toBe('NaN');
    expect(describeValue(Infinity)).toBe('Infinity, a number too large to store');
    expect(describeValue(null)).toBe('null');
    expect(describeValue(undefined)).toBe('nothing');
    expect(describeValue(true)).toBe('true');
    expect(describeValue([1])).toBe('array');
    expect(describeValue({})).toBe('object');
    expect(describeValue(Object.create(null))).toBe('object');
    expect(describeValue(new Map())).toBe('Map');
  });
});
