// View ▸ Show frame ticks, version 2 (issue 12 §3): beside the dots, a small forward tick and up
// tick along the selected path every TICK_SPACING units, in the engine's final orientation (the
// typed rotations, or follow path / look at with roll and bank), so banking shows before playing.
// The poses come from SceneMotion.evaluateObject, the same call as the still view's refresh.
import { BufferAttribute, BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments } from 'three';
import { localAxes } from '../core/motion/orient.ts';
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';
import { FRAME_TICK_COLOR, FRAME_TICK_UP_COLOR } from './colors.ts';

/** World units of path between two ticks. */
export const TICK_SPACING = 1;
/** Lengths of the forward and the up tick, in world units. */
export const FORWARD_TICK = 0.6;
export const UP_TICK = 0.4;
/** More ticks than this on one object are not drawn. */
export const MAX_AXIS_TICKS = 20_000;

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;

export class FrameAxes {
  readonly lines: LineSegments;
  private pose = new Float64Array(POSE_STRIDE);
  private count = 0;

  constructor() {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(12), 3));
    geometry.setAttribute('color', new BufferAttribute(new Float32Array(12), 3));
    geometry.setDrawRange(0, 0);
    this.lines = new LineSegments(geometry, new LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true }));
    this.lines.name = 'frame-axes';
    this.lines.renderOrder = 2.5;
    this.lines.frustumCulled = false;
    this.lines.visible = false;
  }

  /** Ticks for object `index` of `motion`, looked at each frame of `fps`; none when motion is undefined. */
  update(motion: SceneMotion | undefined, index: number, fps: number): void {
    const geometry = this.lines.geometry;
    this.count = 0;
    if (!motion || !(fps > 0) || index < 0 || index >= motion.count) {
      geometry.setDrawRange(0, 0);
      this.lines.visible = false;
      return;
    }
    const m = motion.motion(index);
    const { forward, up } = localAxes(m.source);
    const fa = AXIS_INDEX[forward[1] as 'x' | 'y' | 'z'], fs = forward[0] === '-' ? -1 : 1;
    const ua = AXIS_INDEX[up[1] as 'x' | 'y' | 'z'], us = up[0] === '-' ? -1 : 1;
    // evaluateObject writes at the object's own offset.
    const need = (index + 1) * POSE_STRIDE;
    if (this.pose.length < need) this.pose = new Float64Array(need);
    const pose = this.pose, o = index * POSE_STRIDE;
    const frames = Math.floor(m.durationSec * fps + 1e-9) + 1;
    const points: number[] = [], colors: number[] = [];
    let lx = NaN, ly = NaN, lz = NaN, travelled = Infinity;
    for (let f = 0; f < frames && this.count < MAX_AXIS_TICKS; f++) {
      motion.evaluateObject(index, f / fps, pose);
      const x = pose[o]!, y = pose[o + 1]!, z = pose[o + 2]!;
      if (f > 0) travelled += Math.hypot(x - lx, y - ly, z - lz);
      lx = x; ly = y; lz = z;
      if (travelled < TICK_SPACING) continue;
      travelled = 0;
      const qx = pose[o + 3]!, qy = pose[o + 4]!, qz = pose[o + 5]!, qw = pose[o + 6]!;
      // Columns of the rotation matrix: where the local x, y and z axes point in the world.
      const cols = [
        1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + qw * qz), 2 * (qx * qz - qw * qy),
        2 * (qx * qy - qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz + qw * qx),
        2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy),
      ];
      const fl = fs * FORWARD_TICK, ul = us * UP_TICK;
      points.push(x, y, z, x + fl * cols[3 * fa]!, y + fl * cols[3 * fa + 1]!, z + fl * cols[3 * fa + 2]!);
      points.push(x, y, z, x + ul * cols[3 * ua]!, y + ul * cols[3 * ua + 1]!, z + ul * cols[3 * ua + 2]!);
      pushColor(colors, FRAME_TICK_COLOR, 2);
      pushColor(colors, FRAME_TICK_UP_COLOR, 2);
      this.count++;
    }
    geometry.setAttribute('position', new Float32BufferAttribute(points, 3));
    geometry.setAttribute('color', new Float32BufferAttribute(colors, 3));
    geometry.setDrawRange(0, points.length / 3);
    this.lines.visible = this.count > 0;
  }

  /** How many forward/up pairs are drawn (for tests). */
  get ticks(): number {
    return this.lines.visible ? this.count : 0;
  }

  /** Tick i's up direction (unit), as drawn (for tests). */
  upOf(i: number): [number, number, number] {
    const p = this.lines.geometry.getAttribute('position').array;
    const a = 12 * i + 6;
    return [(p[a + 3]! - p[a]!) / UP_TICK, (p[a + 4]! - p[a + 1]!) / UP_TICK, (p[a + 5]! - p[a + 2]!) / UP_TICK];
  }
}

function pushColor(out: number[], hex: number, n: number): void {
  for (let i = 0; i < n; i++) out.push(((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255);
}
