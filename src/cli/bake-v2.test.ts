// `bake --format json` and version 2: scale and color per pose where keys set them (SPEC §7).
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(import.meta.dirname, '..', '..');
const fixture = (name: string) => join(root, 'src', 'cli', 'fixtures', name);

describe('inbetween bake, version 2', () => {
  it('JSON gives scale and color per pose of the objects whose keys set them; CSV keeps its columns', () => {
    const json = JSON.parse(execFileSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', fixture('scale-color.inbetween.json'), '--format', 'json'], { encoding: 'utf8' })) as {
      frames: { time: number; poses: { object: string; scale?: number; color?: string }[] }[];
    };
    const at = (t: number) => json.frames.find((f) => f.time === t)!.poses;
    expect(at(0)[0]).toMatchObject({ object: 'grow', scale: 1, color: '#000000' });
    expect(at(1)[0]!.scale).toBeCloseTo(2, 9);
    expect(at(1)[0]!.color).toBe('#bcbcbc'); // halfway in linear light
    expect(at(2.5)[0]).toMatchObject({ scale: 3, color: '#ffffff' });
    expect(Object.keys(at(1)[1]!)).toEqual(['object', 'position', 'quaternion']);
    const csv = execFileSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', fixture('scale-color.inbetween.json')], { encoding: 'utf8' });
    expect(csv.split('\n')[0]).toBe('frame,time,object,x,y,z,qx,qy,qz,qw');
    expect(csv.split('\n')[1]!.split(',')).toHaveLength(10);
  });

  it('bakes a scene with models: each model object has its path\'s poses, like a primitive', () => {
    const json = JSON.parse(execFileSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', fixture('models.inbetween.json'), '--format', 'json'], { encoding: 'utf8' })) as {
      objects: string[]; frames: { time: number; poses: { object: string; position: number[] }[] }[];
    };
    expect(json.objects).toEqual(['tri-1', 'tri-2', 'cube']);
    expect(json.frames.at(-1)!.poses[0]!.position[0]).toBeCloseTo(4, 9);
    expect(json.frames[0]!.poses[1]!.position).toEqual([0, 2, 0]);
  });
});
