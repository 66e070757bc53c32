import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../../test-support/records.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import { CameraFly, FLY_SEC, framing, pathPoints } from './frame-camera.ts';

function rig(aspect: number) {
  const camera = new PerspectiveCamera(45, aspect, 0.1, 2000);
  camera.position.set(100, 80, 120);
  const target = new Vector3(0, 0, 0);
  camera.lookAt(target);
  return { camera, target };
}

const motion = new SceneMotion([
  createObject('cube', 'a', 'A', [defaultKeyframe([10, 0, 0]), defaultKeyframe([30, 5, -10]), defaultKeyframe([20, 2, 15])]),
]);

describe('framing', () => {
  for (const aspect of [0.5, 1, 2.3]) {
    it(`puts every path point inside the view and keeps the direction (aspect ${aspect})`, () => {
      const { camera, target } = rig(aspect);
      const before = camera.position.clone().sub(target).normalize();
      const points = pathPoints([motion.motion(0)]);
      const to = framing(camera, target, points)!;
      expect(to.position.clone().sub(to.target).normalize().dot(before)).toBeCloseTo(1, 12);
      camera.position.copy(to.position);
      camera.lookAt(to.target);
      camera.updateMatrixWorld();
      let reach = 0;
      for (let i = 0; i < points.length; i += 3) {
        const v = new Vector3(points[i], points[i + 1], points[i + 2]).project(camera);
        reach = Math.max(reach, Math.abs(v.x), Math.abs(v.y));
      }
      expect(reach).toBeLessThan(1);
      expect(reach).toBeGreaterThan(0.7); // it fills the view, not a corner of it
    });
  }

  it('gives nothing to frame for no points', () => {
    const { camera, target } = rig(1);
    expect(framing(camera, target, new Float64Array(0))).toBeUndefined();
  });
});

describe('CameraFly', () => {
  it('moves in steps over FLY_SEC along the same direction and lands on the framing', () => {
    const { camera, target } = rig(1);
    const dir = camera.position.clone().sub(target).normalize();
    const to = framing(camera, target, pathPoints([motion.motion(0)]))!;
    const fly = new CameraFly(camera, target);
    fly.start(to, 1000);
    const seen: number[] = [];
    for (let t = 1000; t <= 1000 + FLY_SEC * 1000; t += 50) {
      fly.step(t);
      seen.push(target.distanceTo(to.target));
      expect(camera.position.clone().sub(target).normalize().dot(dir)).toBeCloseTo(1, 9);
    }
    expect(new Set(seen.map((d) => d.toFixed(3))).size).toBeGreaterThan(3);
    expect(fly.flying).toBe(false);
    expect(camera.position.distanceTo(to.position)).toBeLessThan(1e-9);
  });
});
