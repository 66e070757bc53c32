// The limits a hostile file ran into (issue 11): ids of 10 million characters, scenes of 1e9 s,
// duplicate JSON keys. Each is refused with its place, like every other error.
import { describe, expect, it } from 'vitest';
import { checkRecord, Report } from './check-fields.ts';
import { formatLongSec } from './duration-limit.ts';
import { playabilityProblem } from './playable.ts';
import { record, text } from './schema-dsl.ts';
import { LIMITS } from './schema.ts';
import { createObject, defaultKeyframe } from './factory.ts';
import type { Vec3Tuple } from './types.ts';
import { prepareMotion } from '../motion/prepare.ts';
import { parseScene, validateSceneJson, type SceneResult } from './validate.ts';

type Json = Record<string, unknown>;
const key = (position: unknown, more: Json = {}): Json => ({ position, ...more });
const obj = (id: string, keys: unknown[] = [key([0, 0, 0])], more: Json = {}): Json => ({ id, type: 'cube', keyframes: keys, ...more });
const scene = (objects: unknown[]): Json => ({ format: 'inbetween.scene', version: 1, objects });

function errorsOf(r: SceneResult): string[] {
  if (r.ok) throw new Error('expected errors, got a valid scene');
  return r.errors.map(String);
}
const errors = (value: unknown): string[] => errorsOf(validateSceneJson(value));

describe('ids', () => {
  it('refuses an id of 10 million characters with its place and its length, and no other error', () => {
    const long = 'x'.repeat(10_000_000);
    const text = JSON.stringify(scene([obj('a'), obj('b'), obj('c'), obj(long)]));
    expect(errorsOf(parseScene(text))).toEqual(['objects[3].id: must be a string of at most 200 characters (got 10000000 characters)']);
  });

  it('takes ids of up to 200 characters, and the name defaults to such an id', () => {
    const id = 'i'.repeat(LIMITS.maxIdLength);
    const r = validateSceneJson(scene([obj(id)]));
    expect(r.ok && r.scene.objects[0]!.name).toBe(id);
    expect(errors(scene([obj(`${id}i`)]))).toEqual(['objects[0].id: must be a string of at most 200 characters (got 201 characters)']);
  });

  it('a name taken from a sibling obeys its own limit (a schema whose source allows more)', () => {
    const wide = record('Wide', {
      id: text({ minLength: 1, maxLength: 300 }, 'an id'),
      name: text({ maxLength: 200, defaultFrom: 'id' }, 'a name'),
    }, {}, 'test');
    const r = new Report();
    checkRecord(wide, { id: 'n'.repeat(250) }, 'objects[0]', r);
    expect(r.list().map(String)).toEqual([
      'objects[0].name: is missing, so it takes the id, which is longer than the 200 characters allowed here (got 250 characters)',
    ]);
    const fine = new Report();
    expect(checkRecord(wide, { id: 'n'.repeat(200) }, 'objects[0]', fine)).toEqual({ id: 'n'.repeat(200), name: 'n'.repeat(200) });
    expect(fine.total).toBe(0);
  });
});

describe('unknown fields', () => {
  it('a key of 10 million characters is cut in the place of its error, like a value', () => {
    const long = 'k'.repeat(10_000_000);
    const text = `{"format": "inbetween.scene", "version": 1, "objects": [], "${long}": 1e400}`;
    expect(errorsOf(parseScene(text))).toEqual([`["${'k'.repeat(40)}"… (10000000 characters)]: must be a finite number (got Infinity, a number too large to store)`]);
  });
});

describe('duration', () => {
  it('refuses an object that lasts about 1e9 s (speeds of 1e-6), at the object, with the numbers', () => {
    const slow = obj('slow', [key([0, 0, 0], { speed: 1e-6 }), key([500, 0, 0], { speed: 1e-6 })], { interpolation: { path: 'linear' } });
    expect(errors(scene([obj('a'), obj('b'), slow]))).toEqual([
      'objects[2]: lasts 5.0e8 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds',
    ]);
  });

  it('counts holds: 25 holds of an hour are too long, 24 are not', () => {
    const holds = (n: number) => obj('h', Array.from({ length: n }, () => key([1, 2, 3], { hold: 3600 })));
    expect(errors(scene([holds(25)]))).toEqual([
      'objects[0]: lasts 90,000 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds',
    ]);
    expect(validateSceneJson(scene([holds(24)])).ok).toBe(true);
  });

  it('measures the curve, not the key-to-key lines, and reports the duration playback uses', () => {
    // The lines through the keys take 72,111 s at speed 1; with tangent length 3 the path takes 90,390 s.
    const keys = [[0, 0, 0], [20_000, 30_000, 0], [40_000, 0, 0]].map((p) => key(p, { tangent: 3 }));
    const sec = prepareMotion(createObject('cube', 'd', 'd', keys.map((k) => ({ ...defaultKeyframe(k['position'] as Vec3Tuple), tangent: 3 })))).durationSec;
    expect(sec).toBeGreaterThan(LIMITS.maxDurationSec);
    expect(errors(scene([obj('d', keys)]))).toEqual([
      `objects[0]: lasts ${formatLongSec(sec)}; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds`,
    ]);
    expect(formatLongSec(sec)).toBe('90,389.6 s');
    // With tangent length 1 the same keys take 75,391 s: fine.
    expect(validateSceneJson(scene([obj('d', keys.map((k) => ({ ...k, tangent: 1 })))])).ok).toBe(true);
  });

  it('is reported alongside the other errors of the file', () => {
    const slow = obj('slow', [key([0, 0, 0], { speed: 0.001 }), key([1e6, 0, 0], { speed: 0.001 })]);
    expect(errors(scene([obj('', undefined), slow]))).toEqual([
      'objects[0].id: must be a non-empty string (got "")',
      'objects[1]: lasts 1.0e9 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds',
    ]);
  });

  it('formats the seconds so that a number just over the limit never reads as the limit', () => {
    expect(formatLongSec(86_400.01)).toBe('86,400.1 s');
    expect(formatLongSec(1.23e9)).toBe('1.2e9 s');
  });

  it('the editor refuses an edit that makes an object too long, naming the object and the numbers', () => {
    const moving = createObject('cube', 'c', 'Crawler', [defaultKeyframe([0, 0, 0]), defaultKeyframe([4, 0, 0])]);
    const crawl = { ...moving, keyframes: moving.keyframes.map((k) => ({ ...k, speed: 1e-6 })) };
    expect(playabilityProblem([crawl], [moving])).toBe(
      'Crawler would last 4.0e6 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds.');
    expect(playabilityProblem([moving], [crawl])).toBeUndefined();
    // An object that did not change is not checked again (a scene of 100,000 objects stays fast to edit).
    expect(playabilityProblem([crawl], [crawl])).toBeUndefined();
  });
});

describe('duplicate keys', () => {
  const good = { format: 'inbetween.scene', version: 1, objects: [{ id: 'a', name: 'A', type: 'cube', keyframes: [{ position: [0, 0, 0] }] }] };

  it('refuses a second "objects" array with its line and column (JSON.parse would keep only the last)', () => {
    const text = '{\n  "format": "inbetween.scene",\n  "version": 1,\n  "objects": [],\n  "objects": [{"id": "b", "type": "cube", "keyframes": [{"position": [0, 0, 0]}]}]\n}';
    expect(errorsOf(parseScene(text))).toEqual(['(root): duplicate key "objects" at line 5, column 3: a key may appear only once in an object']);
  });

  it('names the object that holds the key, and finds every duplicate, nested ones too', () => {
    const text = JSON.stringify(good, null, 2)
      .replace('"name": "A",', '"name": "A",\n      "name": "B",')
      .replace('"position": [', '"speed": 1, "speed": 2, "position": [');
    expect(errorsOf(parseScene(text))).toEqual([
      'objects[0]: duplicate key "name" at line 8, column 7: a key may appear only once in an object',
      'objects[0].keyframes[0]: duplicate key "speed" at line 12, column 23: a key may appear only once in an object',
    ]);
  });

  it('compares keys after their escapes, and is not fooled by keys inside strings', () => {
    const escaped = JSON.stringify(good).replace('"name":"A"', '"name":"A","na\\u006de":"B"');
    expect(errorsOf(parseScene(escaped))).toEqual([expect.stringMatching(/^objects\[0\]: duplicate key "name" at line 1, column \d+/)]);
    const inStrings = JSON.stringify({ ...good, note: '"objects": [], "\\"objects\\": {"', other: { objects: 1 } });
    expect(parseScene(inStrings).ok).toBe(true);
  });

  it('finds a duplicate among many keys, in an array item after many others', () => {
    const extra: Json = {};
    for (let i = 0; i < 100; i++) extra[`k${i}`] = i;
    const objects = Array.from({ length: 30 }, (_, i) => ({ ...good.objects[0], id: `o${i}`, ...extra }));
    const text = JSON.stringify({ ...good, objects }).replace(/"k99":99\}\],"fps"|"k99":99\}\]\}/, (m) => m.replace('"k99":99', '"k99":99,"k7":0'));
    expect(errorsOf(parseScene(text))).toEqual([expect.stringMatching(/^objects\[29\]: duplicate key "k7" at line 1, column \d+/)]);
  });

  it('stops listing at 1,000 and counts the rest', () => {
    const keys = Array.from({ length: 1500 }, () => '"x": 1').join(', ');
    const list = errorsOf(parseScene(`{"format": "inbetween.scene", "version": 1, "objects": [], "extra": {"x": 0, ${keys}}}`));
    expect(list).toHaveLength(1001);
    expect(list.at(-1)).toBe('(root): 500 more errors not shown');
  });
});
