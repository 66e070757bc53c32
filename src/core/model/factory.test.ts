import { describe, expect, it } from 'vitest';
import { createObject, createScene, defaultKeyframe, nextObjectId } from './factory.ts';
import { parseScene, validateSceneJson } from './validate.ts';
import { serializeScene } from './write.ts';

describe('factory', () => {
  it('makes keys and objects with the defaults of the file format', () => {
    const fromFile = parseScene('{"format":"inbetween.scene","version":1,"objects":[{"id":"cube-1","type":"cube","keyframes":[{"position":[1,2,3]}]}]}');
    expect(fromFile.ok && fromFile.scene).toStrictEqual(createScene([createObject('cube', 'cube-1', undefined, [defaultKeyframe([1, 2, 3])])]));
    expect(defaultKeyframe()).toEqual({ position: [0, 0, 0], rotation: [0, 0, 0], speed: 1, tangent: 1, hold: 0 });
    expect(createObject('sphere', 'sphere-2', 'Ball')).toMatchObject({ id: 'sphere-2', name: 'Ball', type: 'sphere', keyframes: [defaultKeyframe()] });
    expect(createScene([], 60).fps).toBe(60);
  });

  it('copies the position it is given', () => {
    const p: [number, number, number] = [1, 2, 3];
    const k = defaultKeyframe(p);
    p[0] = 9;
    expect(k.position).toEqual([1, 2, 3]);
  });

  it('hands out ids that are unique in the scene', () => {
    expect(nextObjectId('cube', [])).toEqual({ id: 'cube-1', name: 'Cube 1' });
    expect(nextObjectId('cone', ['cone-1', 'cone-7', 'cube-9', 'cone-x'])).toEqual({ id: 'cone-8', name: 'Cone 8' });
    const objects = [];
    const ids: string[] = [];
    for (const type of ['cube', 'sphere', 'cube', 'cone', 'cube'] as const) {
      const { id, name } = nextObjectId(type, ids);
      ids.push(id);
      objects.push(createObject(type, id, name));
    }
    expect(new Set(ids).size).toBe(ids.length);
    const doc = createScene(objects);
    expect(validateSceneJson(JSON.parse(serializeScene(doc))).ok).toBe(true);
  });

  it('stays unique and short next to ids with huge numbers (a file may hold cube- and 190 digits)', () => {
    const ids = [`cube-${'9'.repeat(190)}`, `cube-${'1'.repeat(400)}`, 'cube-3'];
    for (let i = 0; i < 3; i++) ids.push(nextObjectId('cube', ids).id);
    expect(ids.slice(3)).toEqual(['cube-4', 'cube-5', 'cube-6']);
    // Before, Number() read these as 1e190 and Infinity, and every new cube was "cube-Infinity".
    expect(nextObjectId('cube', ['cube-999999999999999']).id).toBe('cube-1000000000000000');
    expect(nextObjectId('cube', ['cube-999999999999999', 'cube-1000000000000000']).id).toBe('cube-1000000000000001');
  });
});
