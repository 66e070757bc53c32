import { SceneMotion } from '../src/core/motion/scene-motion.ts';
import { createObject, defaultKeyframe } from '../src/core/model/factory.ts';
import { writeMatrix } from '../src/viewport/instances.ts';
const objects = [];
let seed = 12345;
const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
for (let i = 0; i < 10000; i++) {
  const keys = [];
  const cx = rnd() * 90 - 45, cz = rnd() * 90 - 45;
  for (let k = 0; k < 8; k++) keys.push({ ...defaultKeyframe([cx + rnd() * 10 - 5, rnd() * 8, cz + rnd() * 10 - 5]), speed: 1 + rnd() * 9, rotation: [0, k * 45, 0] as const });
  objects.push(createObject('cube', `o-${i}`, `O ${i}`, keys));
}
let t = performance.now();
const m = new SceneMotion(objects);
console.log('prepare ms', performance.now() - t);
const poses = new Float32Array(10000 * 7);
const mats = new Float32Array(10000 * 16);
for (let f = 0; f < 200; f++) {
  t = performance.now();
  m.evaluate(f / 60, poses);
  const a = performance.now();
  for (let i = 0; i < 10000; i++) writeMatrix(mats, i * 16, poses, i * 7);
  const b2 = performance.now();
  if (f % 40 === 0 || f === 199) console.log(f, 'eval', (a - t).toFixed(2), 'mat', (b2 - a).toFixed(2));
}
