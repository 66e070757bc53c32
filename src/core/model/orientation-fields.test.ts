import { describe, expect, it } from 'vitest';
import { parseScene, validateSceneJson } from './validate.ts';
import { serializeScene, toSceneJson } from './write.ts';

type Json = Record<string, unknown>;
const obj = (id: string, more: Json = {}, key: Json = {}): Json => ({
  id, type: 'cube', keyframes: [{ position: [0, 0, 0], ...key }, { position: [4, 0, 0], ...key }], ...more,
});
const scene = (...objects: Json[]) => ({ format: 'inbetween.scene', version: 2, objects });
const errors = (json: unknown) => {
  const r = validateSceneJson(json);
  return r.ok ? [] : r.errors.map(String);
};

describe('version 2 orientation, camera and path fields (issue 12)', () => {
  it('reads and writes closed, centripetal, orientation, roll, fov and cameras, and leaves unset ones out', () => {
    const json = scene(
      obj('plane', { interpolation: { path: 'centripetal', rotation: 'euler', closed: true }, orientation: { mode: 'path', forward: '-z', up: '+x', bank: 0.5 } }, { roll: 15 }),
      obj('cam', { type: 'camera', orientation: { mode: 'look-at', target: 'plane' } }, { fov: 35 }),
      obj('eye', { orientation: { mode: 'look-at', target: [1, 2, 3] } }),
    );
    const r = validateSceneJson(json);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const [plane, cam, eye] = r.scene.objects;
    expect(plane!.interpolation).toEqual({ path: 'centripetal', rotation: 'euler', closed: true });
    expect(plane!.orientation).toEqual({ mode: 'path', forward: '-z', up: '+x', bank: 0.5 });
    expect(plane!.keyframes[0]!.roll).toBe(15);
    expect(cam!.type).toBe('camera');
    expect(cam!.orientation).toEqual({ mode: 'look-at', target: 'plane', bank: 0 });
    expect(cam!.keyframes[1]!.fov).toBe(35);
    expect(eye!.orientation!.target).toEqual([1, 2, 3]);
    const again = parseScene(serializeScene(r.scene));
    expect(again.ok && again.scene).toEqual(r.scene);

    const plain = validateSceneJson(scene(obj('a')));
    const written = plain.ok ? toSceneJson(plain.scene) : {};
    const o = (written['objects'] as Json[])[0]!;
    expect(Object.keys(o)).toEqual(['id', 'name', 'type', 'interpolation', 'keyframes']);
    expect(o['interpolation']).toEqual({ path: 'catmull-rom', rotation: 'euler' });
  });

  it('refuses bad values with located errors', () => {
    expect(errors(scene(obj('a'), obj('b'), obj('c', { orientation: { mode: 'look-at', target: 'cam-9' } })))).toEqual([
      'objects[2].orientation.target: no object with id "cam-9"',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'path', forward: 'x' } })))).toEqual([
      'objects[0].orientation.forward: must be one of +x, -x, +y, -y, +z, -z (got "x")',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'spin' } })))).toEqual([
      'objects[0].orientation.mode: must be one of "keys", "path", "look-at" (got "spin")',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'look-at' } })))).toEqual([
      'objects[0].orientation.target: is missing (look-at needs an object id or a point [x, y, z])',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'look-at', target: [1, 'a', 2] } })))).toEqual([
      'objects[0].orientation.target[1]: must be a finite number (got "a")',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'look-at', target: 7 } })))).toEqual([
      'objects[0].orientation.target: must be an object id or a point [x, y, z] (got 7)',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'path', forward: '+y', up: '-y' } })))).toEqual([
      'objects[0].orientation.up: must not lie along the forward axis (got "-y" with forward "+y")',
    ]);
    expect(errors(scene(obj('a', { orientation: { mode: 'path', bank: 1.5 } })))).toEqual([
      'objects[0].orientation.bank: must be a number from 0 to 1 (got 1.5)',
    ]);
    expect(errors(scene(obj('a', { interpolation: { closed: 'yes' } })))).toEqual([
      'objects[0].interpolation.closed: must be true or false (got "yes")',
    ]);
    expect(errors(scene(obj('a', { type: 'camera' }, { fov: 121 })))).toEqual([
      'objects[0].keyframes[0].fov: must be a number from 5 to 120 (got 121)',
      'objects[0].keyframes[1].fov: must be a number from 5 to 120 (got 121)',
    ]);
    expect(errors(scene(obj('a', {}, { roll: 'x' })))[0]).toBe('objects[0].keyframes[0].roll: must be a number from -1000000000 to 1000000000 (got "x")');
  });

  it('lets an object look at itself (look-at reads positions only)', () => {
    expect(errors(scene(obj('a', { orientation: { mode: 'look-at', target: 'a' } })))).toEqual([]);
  });
});
