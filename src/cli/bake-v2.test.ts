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

describe('inbetween bake, orientation and cameras (issue 12)', () => {
  const run = (...args: string[]) => execFileSync(process.execPath, [join(root, 'bin', 'inbetween.mjs'), 'bake', fixture('camera-orient.inbetween.json'), ...args], { encoding: 'utf8' });
  // The image of a local axis under the quaternion [x, y, z, w].
  const apply = (q: number[], v: [number, number, number]) => {
    const [x, y, z, w] = q as [number, number, number, number];
    const cx = y * v[2] - z * v[1], cy = z * v[0] - x * v[2], cz = x * v[1] - y * v[0];
    return [v[0] + 2 * (w * cx + y * cz - z * cy), v[1] + 2 * (w * cy + z * cx - x * cz), v[2] + 2 * (w * cz + x * cy - y * cx)];
  };

  it('writes the final orientation (path, roll, look-at) in the quaternion columns, and JSON adds fov for cameras', () => {
    const json = JSON.parse(run('--format', 'json')) as { frames: { time: number; poses: { object: string; quaternion: number[]; fov?: number }[] }[] };
    const mid = json.frames.find((f) => f.time === 1)!.poses;
    // The plane flies along +z with its +x forward, rolled 45° halfway.
    const forward = apply(mid[0]!.quaternion, [1, 0, 0]);
    expect(forward.map((v) => Math.round(v * 1e9) / 1e9 + 0)).toEqual([0, 0, 1]);
    const up = apply(mid[0]!.quaternion, [0, 1, 0]);
    expect(up[1]).toBeCloseTo(Math.SQRT1_2, 9);
    // The camera (its −z) looks at the plane along −x; fov halfway between 30 and 60.
    expect(apply(mid[1]!.quaternion, [0, 0, -1]).map((v) => Math.round(v * 1e9) / 1e9 + 0)).toEqual([-1, 0, 0]);
    expect(mid[1]!.fov).toBeCloseTo(45, 9);
    expect(Object.keys(mid[0]!)).toEqual(['object', 'position', 'quaternion']);
    const csv = run().split('\n');
    expect(csv[0]).toBe('frame,time,object,x,y,z,qx,qy,qz,qw');
    const row = csv.find((l) => l.startsWith('4,1,plane,'))!.split(',').slice(6).map(Number);
    expect(row.map((v, k) => Math.abs(v - mid[0]!.quaternion[k]!) < 1e-12)).toEqual([true, true, true, true]);
  });
});
