// The camera frustum's shape (it stays inside the picking sphere), the letterbox and a camera
// object's view for exports (look-at aims its −z at the target; fov from its keys).
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../core/model/factory.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { CAMERA_ASPECT, CameraFrustums, frustumPickGeometry, frustumPoints } from './camera-frustum.ts';
import { letterbox } from './look-through.ts';
import { OBJECT_RADIUS } from './picker.ts';
import { sceneCameraAt } from './scene-camera.ts';

describe('camera frustum', () => {
  it('fits the sphere picking assumes for every object, at every fov, and opens down −z', () => {
    const p = new Float64Array(24);
    for (const fov of [5, 50, 90, 120]) {
      frustumPoints(fov, CAMERA_ASPECT, p);
      for (let i = 0; i < 8; i++) expect(Math.hypot(p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!)).toBeLessThan(OBJECT_RADIUS);
      expect(p[5]).toBeLessThan(0);
      // The rectangle's height over its distance is the fov's.
      expect(Math.atan(p[4]! / -p[5]!) * 2 * 180 / Math.PI).toBeCloseTo(fov, 6);
    }
  });

  it('pick pyramid faces point outward (a ray from outside hits a front face)', () => {
    const g = frustumPickGeometry();
    const pos = g.getAttribute('position');
    const centre = new Vector3(0, 0, -0.6);
    for (let f = 0; f < pos.count / 3; f++) {
      const [a, b, c] = [0, 1, 2].map((j) => new Vector3().fromBufferAttribute(pos, f * 3 + j)) as [Vector3, Vector3, Vector3];
      const n = b.clone().sub(a).cross(c.clone().sub(a));
      expect(n.dot(a.clone().add(b).add(c).divideScalar(3).sub(centre))).toBeGreaterThan(0);
    }
  });

  it("is drawn at the export's aspect: a square export gives a square picture rectangle, the default 16:9", () => {
    const frustums = new CameraFrustums();
    frustums.layout([createObject('camera', 'cam', 'Cam', [defaultKeyframe([0, 0, 0])])]);
    // At the origin, unturned: the segments' vertices are the camera-frame points (segment 0 and 1
    // start at the apex and end at the rectangle's top left and top right, segment 2 at bottom right).
    const pose = Float32Array.of(0, 0, 0, 0, 0, 0, 1);
    const rectangle = (): number => {
      const p = frustums.lines.geometry.getAttribute('position');
      const [topLeft, topRight, bottomRight] = [1, 3, 5].map((v) => new Vector3().fromBufferAttribute(p, v)) as [Vector3, Vector3, Vector3];
      return (topRight.x - topLeft.x) / (topRight.y - bottomRight.y);
    };
    frustums.write(pose, () => 50, 1);
    expect(rectangle()).toBeCloseTo(1, 6);
    frustums.write(pose, () => 50, 4 / 3);
    expect(rectangle()).toBeCloseTo(4 / 3, 6);
    frustums.write(pose, () => 50);
    expect(rectangle()).toBeCloseTo(16 / 9, 6);
  });

  it('letterboxes to the aspect: bars above and below on a tall view, at the sides on a wide one', () => {
    expect(letterbox(800, 800, 16 / 9)).toEqual({ x: 0, y: 175, width: 800, height: 450 });
    expect(letterbox(2000, 900, 16 / 9)).toEqual({ x: 200, y: 0, width: 1600, height: 900 });
  });
});

describe('sceneCameraAt', () => {
  it('looks down −z at its look-at target, with the fov of its keys at each time', () => {
    const cam = {
      ...createObject('camera', 'cam', 'Cam', [{ ...defaultKeyframe([10, 5, 10]), fov: 40 }, { ...defaultKeyframe([-10, 5, 10]), fov: 60 }]),
      orientation: { mode: 'look-at' as const, target: 'cube', bank: 0 },
    };
    const cube = createObject('cube', 'cube', 'Cube', [defaultKeyframe([0, 1, 0])]);
    const motion = new SceneMotion([cube, cam]);
    const at = sceneCameraAt(motion, 1);
    const end = motion.durationSec;
    for (const t of [0, end / 3, end]) {
      const v = at(t);
      const forward = new Vector3(0, 0, -1).applyQuaternion(new Quaternion(...v.quaternion));
      const toTarget = new Vector3(0, 1, 0).sub(new Vector3(...v.position)).normalize();
      expect(forward.angleTo(toTarget)).toBeLessThan(1e-5);
    }
    expect(at(0).fov).toBeCloseTo(40, 9);
    expect(at(end / 2).fov).toBeCloseTo(50, 6);
    expect(() => sceneCameraAt(motion, 0)).toThrow(/not a camera/);
  });
});

describe('CameraFrustums follow splices', () => {
  it('an add or delete gives the cameras layout() would, reading only the objects of the run', async () => {
    const { CameraFrustums } = await import('./camera-frustum.ts');
    let reads = 0;
    const counted = (type: 'cube' | 'camera', id: string) => {
      const o = createObject(type, id, id, [defaultKeyframe([0, 0, 0])]);
      return Object.defineProperty({ ...o }, 'type', { enumerable: true, get: () => { reads++; return type; } });
    };
    const objects = Array.from({ length: 3000 }, (_, i) => counted(i % 700 === 3 ? 'camera' : 'cube', `o${i}`));
    const f = new CameraFrustums(), g = new CameraFrustums();
    f.layout(objects);
    const cameras = (x: InstanceType<typeof CameraFrustums>) => Array.from((x as unknown as { cameras: Uint32Array }).cameras);
    const steps: [typeof objects, { head: number; tail: number; removed: number; inserted: number }][] = [];
    const withCamera = [...objects.slice(0, 1000), counted('camera', 'new'), ...objects.slice(1000)];
    steps.push([withCamera, { head: 1000, tail: 2000, removed: 0, inserted: 1 }]);
    const deleted = [...withCamera.slice(0, 3), ...withCamera.slice(4)];
    steps.push([deleted, { head: 3, tail: withCamera.length - 4, removed: 1, inserted: 0 }]);
    for (const [list, splice] of steps) {
      reads = 0;
      f.splice(list, splice);
      expect(reads).toBeLessThan(5);
      g.layout(list);
      expect(cameras(f)).toEqual(cameras(g));
      expect(f.count).toBe(g.count);
    }
  });
});
