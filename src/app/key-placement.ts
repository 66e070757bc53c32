// Where a new key appears (docs/manual.md, "Adding keyframes"). Between two keys it goes on the
// path, at the segment's middle (Hermite at u = 1/2), so the drawn path keeps its shape and the
// object does not jump. After the last key it continues the path along its direction by about one
// segment's length, so the new segment is visible at once.
import { round3 } from '../core/math/round.ts';
import type { Keyframe, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { keyTangent } from '../core/motion/query.ts';
import { lookBetween } from '../core/edit/key-look.ts';
import { newKeyframe } from './records.ts';

const mi = new Float64Array(3);
const mj = new Float64Array(3);

export function placeNewKey(object: SceneObject, motion: PreparedMotion, after: number): Keyframe {
  const keys = object.keyframes;
  const a = keys[after] as Keyframe;
  const b = keys[after + 1];
  if (b) {
    keyTangent(motion, after, mi);
    keyTangent(motion, after + 1, mj);
    // Q(1/2) = (P_i + P_{i+1}) / 2 + (m_i − m_{i+1}) / 8   (thesis eq. 3.6 at u = 1/2)
    const p = [0, 1, 2].map((c) => round3((a.position[c]! + b.position[c]!) / 2 + (mi[c]! - mj[c]!) / 8)) as unknown as Vec3Tuple;
    const rotation = [0, 1, 2].map((c) => round3((a.rotation[c]! + b.rotation[c]!) / 2)) as unknown as Vec3Tuple;
    return { ...newKeyframe(p, a), rotation, speed: round3((a.speed + b.speed) / 2), tangent: 1, ...lookBetween(a, b, 0.5, object.type) };
  }
  const prev = keys[after - 1];
  keyTangent(motion, after, mi);
  let dx = mi[0]!, dy = mi[1]!, dz = mi[2]!;
  if (dx === 0 && dy === 0 && dz === 0 && prev) {
    dx = a.position[0] - prev.position[0];
    dy = a.position[1] - prev.position[1];
    dz = a.position[2] - prev.position[2];
  }
  let len = Math.hypot(dx, dy, dz);
  if (len === 0) {
    dx = 1; dy = 0; dz = 0; len = 1;
  }
  const last = prev ? Math.hypot(a.position[0] - prev.position[0], a.position[1] - prev.position[1], a.position[2] - prev.position[2]) : 6;
  const step = Math.min(12, Math.max(3, last)) / len;
  const p: Vec3Tuple = [round3(a.position[0] + dx * step), round3(a.position[1] + dy * step), round3(a.position[2] + dz * step)];
  return newKeyframe(p, a);
}
