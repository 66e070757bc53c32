// The bank angle over time for the speed graph (issue 12 §3): how far `path` mode's banking rolls
// the object about its forward axis at each time, in degrees. Measured on the engine's own poses:
// the object as it is, against the same object with bank 0 (roll and the frame are the same in
// both, so what is left is the bank alone), so the curve is exactly what the player shows.
import type { SceneObject } from '../model/types.ts';
import { localAxes } from './orient.ts';
import { POSE_STRIDE, SceneMotion } from './scene-motion.ts';

const DEG = 180 / Math.PI;
const COMPONENT = { x: 0, y: 1, z: 2 } as const;

/** Degrees at each of `times`; undefined unless the object is in `path` mode with a bank above 0. */
export function bankAngles(object: SceneObject, times: ArrayLike<number>): Float64Array | undefined {
  const o = object.orientation;
  if (o?.mode !== 'path' || !(o.bank > 0)) return undefined;
  const banked = new SceneMotion(), flat = new SceneMotion();
  banked.sync([object]);
  flat.sync([{ ...object, orientation: { ...o, bank: 0 } }]);
  const forward = localAxes(object).forward;
  const axis = COMPONENT[forward[1] as 'x' | 'y' | 'z'], sign = forward[0] === '-' ? -1 : 1;
  const a = new Float64Array(POSE_STRIDE), b = new Float64Array(POSE_STRIDE);
  const out = new Float64Array(times.length);
  for (let i = 0; i < times.length; i++) {
    banked.evaluateObject(0, times[i]!, a);
    flat.evaluateObject(0, times[i]!, b);
    // d = flat⁻¹ · banked, a turn about the local forward axis.
    const [ax, ay, az, aw] = [a[3]!, a[4]!, a[5]!, a[6]!];
    const [bx, by, bz, bw] = [-b[3]!, -b[4]!, -b[5]!, b[6]!];
    const dw = bw * aw - bx * ax - by * ay - bz * az;
    const d = [bw * ax + bx * aw + by * az - bz * ay, bw * ay - bx * az + by * aw + bz * ax, bw * az + bx * ay - by * ax + bz * aw];
    let angle = 2 * Math.atan2(d[axis]!, dw);
    if (angle > Math.PI) angle -= 2 * Math.PI;
    if (angle < -Math.PI) angle += 2 * Math.PI;
    out[i] = sign * angle * DEG;
  }
  return out;
}
