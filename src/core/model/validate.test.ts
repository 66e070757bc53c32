import { describe, expect, it } from 'vitest';
import { MAX_ERRORS } from './check-fields.ts';
import { LIMITS } from './schema.ts';
import { exceedsUtf8Bytes, parseScene, validateSceneJson, type SceneResult } from './validate.ts';

type Json = Record<string, unknown>;

const key = (position: unknown, more: Json = {}): Json => ({ position, ...more });
const obj = (id: string, keys: unknown[] = [key([0, 0, 0])], more: Json = {}): Json =>
  ({ id, type: 'cube', keyframes: keys, ...more });
const scene = (objects: unknown[] = [obj('a')], more: Json = {}): Json =>
  ({ format: 'inbetween.scene', version: 1, objects, ...more });

/** The errors as the §1 lines. */
function errorsOf(r: SceneResult): string[] {
  if (r.ok) throw new Error('expected errors, got a valid scene');
  return r.errors.map(String);
}
const errors = (value: unknown): string[] => errorsOf(validateSceneJson(value));
const ok = (value: unknown) => {
  const r = validateSceneJson(value);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.scene;
};

describe('defaults', () => {
  it('fills every optional field', () => {
    const s = ok(scene([obj('cube-1')]));
    expect(s).toEqual({
      format: 'inbetween.scene', version: 2, fps: 25,
      objects: [{
        id: 'cube-1', name: 'cube-1', type: 'cube',
        interpolation: { path: 'catmull-rom', rotation: 'euler' },
        keyframes: [{ position: [0, 0, 0], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 }],
      }],
    });
    expect(Object.hasOwn(s, 'extra')).toBe(false);
  });

  it('fills a partial interpolation and keeps given values', () => {
    const s = ok(scene([obj('a', [key([1, 2, 3], { speed: 0, tangent: 10, hold: 3600, rotation: [1, 2, 3] })],
      { name: '', interpolation: { rotation: 'quaternion' } })], { fps: 240 }));
    expect(s.fps).toBe(240);
    expect(s.objects[0]?.name).toBe('');
    expect(s.objects[0]?.interpolation).toEqual({ path: 'catmull-rom', rotation: 'quaternion' });
    expect(s.objects[0]?.keyframes[0]).toEqual({ position: [1, 2, 3], rotation: [1, 2, 3], speed: 0, tangent: 10, hold: 3600 });
  });

  it('accepts a scene without objects and reads -0 as 0', () => {
    expect(ok(scene([])).objects).toEqual([]);
    const p = ok(scene([obj('a', [key([-0, 0, -0])])])).objects[0]?.keyframes[0]?.position;
    expect(p?.every((c) => Object.is(c, 0))).toBe(true);
  });
});

describe('extra fields', () => {
  it('keeps unknown fields at document, object, interpolation and keyframe level', () => {
    const s = ok(scene([obj('a', [key([0, 0, 0], { label: 'start', easing: { preset: 'in' } })],
      { color: '#f80', interpolation: { path: 'linear', bias: 2 } })], { author: 'me', tags: [1, null, true] }));
    expect(s.extra).toEqual({ author: 'me', tags: [1, null, true] });
    expect(s.objects[0]?.extra).toEqual({ color: '#f80' });
    expect(s.objects[0]?.interpolation).toEqual({ path: 'linear', rotation: 'euler', extra: { bias: 2 } });
    expect(s.objects[0]?.keyframes[0]?.extra).toEqual({ label: 'start', easing: { preset: 'in' } });
  });

  it('keeps a "__proto__" key as data', () => {
    const r = parseScene('{"format":"inbetween.scene","version":1,"objects":[],"__proto__":{"polluted":1}}');
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(Object.getPrototypeOf(r.scene)).toBe(Object.prototype);
    expect(Object.keys(r.scene.extra ?? {})).toEqual(['__proto__']);
    expect(({} as Json)['polluted']).toBeUndefined();
  });

  it('refuses non-finite numbers, non-JSON values and deep nesting inside unknown fields', () => {
    expect(errors(scene([], { meta: { a: [1, Infinity] } }))).toEqual(['meta.a[1]: must be a finite number (got Infinity, a number too large to store)']);
    expect(errors(scene([], { 'my key': NaN }))).toEqual(['["my key"]: must be a finite number (got NaN)']);
    expect(errors(scene([], { f: () => 1 }))).toEqual(['f: must be a JSON value (got function)']);
    expect(errors(scene([], { d: new Date(0) }))).toEqual(['d: must be a JSON value (got Date)']);
    let deep: unknown = 1;
    for (let i = 0; i < 150; i++) deep = [deep];
    expect(errors(scene([], { deep }))[0]).toMatch(/^deep(\[0\]){100}: is nested more than 100 levels deep$/);
    const cyclic: Json = {};
    cyclic['self'] = cyclic;
    expect(errors(scene([], { cyclic }))).toEqual(['cyclic.self: contains itself']);
  });
});

describe('one message per kind of error', () => {
  const cases: [string, unknown, string[]][] = [
    ['root not an object', [1], ['(root): must be an object (got array)']],
    ['root null', null, ['(root): must be an object (got null)']],
    ['wrong format', scene([], { format: 'blender' }), ['format: must be "inbetween.scene" (got "blender")']],
    ['missing format', { version: 1, objects: [] }, ['format: is missing (must be "inbetween.scene")']],
    ['fps too low', scene([], { fps: 0 }), ['fps: must be a number from 1 to 240 (got 0)']],
    ['fps as text', scene([], { fps: 'abc' }), ['fps: must be a number from 1 to 240 (got "abc")']],
    ['objects not an array', scene({} as unknown as unknown[]), ['objects: must be an array (got object)']],
    ['objects missing', { format: 'inbetween.scene', version: 1 }, ['objects: is missing (must be an array)']],
    ['object not an object', scene(['x']), ['objects[0]: must be an object (got "x")']],
    ['id missing', scene([{ type: 'cube', keyframes: [key([0, 0, 0])] }]), ['objects[0].id: is missing (must be a non-empty string)']],
    ['id empty', scene([obj('')]), ['objects[0].id: must be a non-empty string (got "")']],
    ['id a number', scene([obj(7 as unknown as string)]), ['objects[0].id: must be a non-empty string (got 7)']],
    ['name too long', scene([obj('a', undefined, { name: 'n'.repeat(201) })]),
      ['objects[0].name: must be a string of at most 200 characters (got 201 characters)']],
    ['name not text', scene([obj('a', undefined, { name: false })]), ['objects[0].name: must be a string of at most 200 characters (got false)']],
    ['type unknown', scene([obj('a', undefined, { type: 'cylinder' })]), ['objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "cylinder")']],
    ['type missing', scene([{ id: 'a', keyframes: [key([0, 0, 0])] }]), ['objects[0].type: is missing (must be one of "cube", "sphere", "cone", "camera", "model")']],
    ['interpolation not an object', scene([obj('a', undefined, { interpolation: 'linear' })]),
      ['objects[0].interpolation: must be an object (got "linear")']],
    ['path unknown', scene([obj('a', undefined, { interpolation: { path: 'bezier' } })]),
      ['objects[0].interpolation.path: must be one of "linear", "catmull-rom", "natural", "centripetal" (got "bezier")']],
    ['rotation interpolation unknown', scene([obj('a', undefined, { interpolation: { rotation: 'slerp' } })]),
      ['objects[0].interpolation.rotation: must be one of "euler", "quaternion" (got "slerp")']],
    ['keyframes empty', scene([obj('a', [])]), ['objects[0].keyframes: must have at least 1 keyframe (got 0)']],
    ['keyframes missing', scene([{ id: 'a', type: 'cube' }]), ['objects[0].keyframes: is missing (must be an array)']],
    ['keyframe not an object', scene([obj('a', [5])]), ['objects[0].keyframes[0]: must be an object (got 5)']],
    ['position missing', scene([obj('a', [{}])]), ['objects[0].keyframes[0].position: is missing (must be an array of 3 finite numbers)']],
    ['position too short', scene([obj('a', [key([1, 2])])]), ['objects[0].keyframes[0].position: must be an array of 3 finite numbers (got 2 items)']],
    ['position not an array', scene([obj('a', [key('0,0,0')])]), ['objects[0].keyframes[0].position: must be an array of 3 finite numbers (got "0,0,0")']],
    ['position component', scene([obj('a', [key([0, 'abc', null])])]), [
      'objects[0].keyframes[0].position[1]: must be a finite number (got "abc")',
      'objects[0].keyframes[0].position[2]: must be a finite number (got null)',
    ]],
    ['rotation infinite', scene([obj('a', [key([0, 0, 0], { rotation: [0, -Infinity, 0] })])]),
      ['objects[0].keyframes[0].rotation[1]: must be a finite number (got -Infinity, a number too large to store)']],
    ['speed negative', scene([obj('a', [key([0, 0, 0]), key([1, 0, 0]), key([2, 0, 0], { speed: -2 })])]),
      ['objects[0].keyframes[2].speed: must be a number from 0 to 1000 (got -2)']],
    ['speed too high', scene([obj('a', [key([0, 0, 0], { speed: 1000.5 })])]), ['objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got 1000.5)']],
    ['tangent', scene([obj('a', [key([0, 0, 0], { tangent: 11 })])]), ['objects[0].keyframes[0].tangent: must be a number from 0 to 10 (got 11)']],
    ['hold', scene([obj('a', [key([0, 0, 0], { hold: [] })])]), ['objects[0].keyframes[0].hold: must be a number from 0 to 3600 (got array)']],
    ['explicit null for a defaulted field', scene([obj('a', [key([0, 0, 0], { hold: null })])]),
      ['objects[0].keyframes[0].hold: must be a number from 0 to 3600 (got null)']],
    ['duplicate id names both', scene([obj('cube-1'), obj('cube-2'), obj('cube-1')]),
      ['objects[2].id: "cube-1" is already the id of objects[0]']],
    ['both speeds 0 and apart', scene([obj('a'), obj('b', [key([0, 0, 0]), key([1, 0, 0]), key([2, 0, 0], { speed: 0 }), key([3, 0, 0], { speed: 0 })])]),
      ['objects[1].keyframes[3].speed: keys 2 and 3 both have speed 0 but lie apart, so the object would never arrive']],
    ['speeds too small to ever arrive', scene([obj('a', [key([0, 0, 0], { speed: 5e-324 }), key([1e-15, 0, 0], { speed: 0 })])]),
      ['objects[0].keyframes[1].speed: keys 0 and 1 lie apart but their speeds (5e-324 and 0) add up to less than 0.000001, so the object would never arrive']],
    ['coordinate beyond ±1e9', scene([obj('a', [key([1e12, 0, 0])])]),
      ['objects[0].keyframes[0].position[0]: must be a number from -1000000000 to 1000000000 (got 1000000000000)']],
  ];
  it.each(cases)('%s', (_name, value, expected) => {
    expect(errors(value)).toEqual(expected);
  });

  it('accepts two speed-0 keys at exactly the same place, and speed 0 next to a moving key', () => {
    ok(scene([obj('a', [key([1, 1, 1], { speed: 0 }), key([1, 1, 1], { speed: 0 }), key([2, 1, 1]), key([3, 1, 1], { speed: 0 })])]));
  });

  it('truncates long strings to about 40 characters', () => {
    const [e] = errors(scene([obj('a', undefined, { type: 'x'.repeat(300) })]));
    expect(e).toBe(`objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "${'x'.repeat(40)}"… (300 characters))`);
  });
});

describe('collecting every error', () => {
  it('lists all problems of a file in document order, and loads nothing', () => {
    const r = validateSceneJson(scene([
      obj('', [key([0, 'abc']), key([0, 0, 0], { speed: 1001, tangent: -1, hold: 'long' })], { type: 'cylinder' }),
      obj('b', {} as unknown[], { name: 7 }),
    ], { fps: 0 }));
    expect(r.ok).toBe(false);
    expect(r).not.toHaveProperty('scene');
    expect(errorsOf(r)).toEqual([
      'fps: must be a number from 1 to 240 (got 0)',
      'objects[0].id: must be a non-empty string (got "")',
      'objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "cylinder")',
      'objects[0].keyframes[0].position: must be an array of 3 finite numbers (got 2 items)',
      'objects[0].keyframes[1].speed: must be a number from 0 to 1000 (got 1001)',
      'objects[0].keyframes[1].tangent: must be a number from 0 to 10 (got -1)',
      'objects[0].keyframes[1].hold: must be a number from 0 to 3600 (got "long")',
      'objects[1].name: must be a string of at most 200 characters (got 7)',
      'objects[1].keyframes: must be an array (got object)',
    ]);
  });

  it('keeps the first MAX_ERRORS errors and counts the rest', () => {
    const objects = Array.from({ length: 1500 }, () => obj(''));
    const list = errors(scene(objects));
    expect(list).toHaveLength(MAX_ERRORS + 1);
    expect(list.at(-1)).toBe('(root): 500 more errors not shown');
  });
});

describe('limits', () => {
  it('refuses more than 100,000 objects without checking each', () => {
    const objects = new Array<unknown>(LIMITS.maxObjects + 1).fill(0);
    expect(errors(scene(objects))).toEqual(['objects: must have at most 100000 objects (got 100001)']);
  });

  it('accepts 100,000 objects and refuses 100,001 keys in one object', () => {
    const objects = Array.from({ length: LIMITS.maxObjects }, (_, i) => obj(`o${i}`));
    expect(ok(scene(objects)).objects).toHaveLength(LIMITS.maxObjects);
    const keys = new Array<unknown>(LIMITS.maxKeyframesPerObject + 1).fill(key([0, 0, 0]));
    expect(errors(scene([obj('a', keys)]))).toEqual(['objects[0].keyframes: must have at most 100000 keyframes (got 100001)']);
  });

  it('refuses text over 64 MB before parsing it', () => {
    const big = `{"format":"inbetween.scene","version":1,"objects":[],"pad":"${'x'.repeat(LIMITS.maxFileBytes)}"}`;
    expect(errorsOf(parseScene(big))).toEqual(['(root): the file is too large: more than 64 MB (the limit for a scene file)']);
  });

  it('counts UTF-8 bytes, not characters', () => {
    expect(exceedsUtf8Bytes('aaa', 3)).toBe(false);
    expect(exceedsUtf8Bytes('aaaa', 3)).toBe(true);
    expect(exceedsUtf8Bytes('é', 2)).toBe(false);
    expect(exceedsUtf8Bytes('éé', 3)).toBe(true);
    expect(exceedsUtf8Bytes('€', 3)).toBe(false);
    expect(exceedsUtf8Bytes('😀', 4)).toBe(false);
    expect(exceedsUtf8Bytes('😀a', 4)).toBe(true);
    expect(exceedsUtf8Bytes('\ud800a', 3)).toBe(true); // a lone surrogate is written as U+FFFD, 3 bytes
  });
});

describe('parseScene', () => {
  it('gives one error with line and column for invalid JSON', () => {
    expect(errorsOf(parseScene('{\n  "format": "inbetween.scene",\n  "version": 1\n  "objects": []\n}'))).toEqual([
      '(root): not valid JSON: expected "," or "}" but found a string (a missing comma?) at line 4, column 3',
    ]);
    expect(errorsOf(parseScene(''))).toEqual(['(root): not valid JSON: the text is empty']);
  });

  it('refuses 1e400', () => {
    const text = JSON.stringify(scene([obj('a', [key([0, 0, 0])])])).replace('[0,0,0]', '[0,1e400,0]');
    expect(errorsOf(parseScene(text))).toEqual([
      'objects[0].keyframes[0].position[1]: must be a finite number (got Infinity, a number too large to store)',
    ]);
  });

  it('skips a byte order mark and does not throw for a non-string', () => {
    expect(parseScene(`\uFEFF${JSON.stringify(scene())}`).ok).toBe(true);
    expect(errorsOf(parseScene(5 as unknown as string))).toEqual(['(root): must be text (got 5)']);
  });

  it('formats errors as path, colon, message', () => {
    const r = parseScene('[]');
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.errors[0]?.path).toBe('(root)');
      expect(r.errors[0]?.message).toBe('must be an object (got array)');
      expect(String(r.errors[0])).toBe('(root): must be an object (got array)');
    }
  });
});
