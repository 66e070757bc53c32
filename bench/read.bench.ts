// `npm run bench:read`: reading the biggest scene a file may hold, as the editor and the command
// line do (parseScene: JSON, duplicate keys, schema, standstill, duration). 100,000 objects of
// 2–8 catmull-rom keys, written compact (~58 MB, under the 64 MB limit). Best of several rounds.

import { toSceneJson } from '../src/core/model/write.ts';
import { parseScene, validateSceneJson } from '../src/core/model/validate.ts';
import { createScene } from '../src/core/model/factory.ts';
import { Report } from '../src/core/model/check-fields.ts';
import { findDuplicateKeys } from '../src/core/model/duplicate-keys.ts';
import { checkDurations } from '../src/core/model/duration-limit.ts';
import { randomObject, rng } from './scenes.ts';

const OBJECTS = 100_000;
const ROUNDS = 3;

function bestOf(run: () => void): number {
  let best = Infinity;
  for (let r = 0; r < ROUNDS; r++) {
    const t0 = performance.now();
    run();
    best = Math.min(best, performance.now() - t0);
  }
  return best;
}

const random = rng(7);
const r3 = (v: number) => Math.round(v * 1000) / 1000;
const r1 = (v: number) => Math.round(v * 10) / 10;
const objects = Array.from({ length: OBJECTS }, (_, i) => {
  const o = randomObject(i, 2 + Math.floor(random() * 7), random);
  // Few decimals, as people type them: the file stays under 64 MB.
  const keyframes = o.keyframes.map((k) => ({
    ...k, position: k.position.map(r3) as unknown as typeof k.position, rotation: k.rotation.map(r1) as unknown as typeof k.rotation, speed: r3(k.speed),
  }));
  return { ...o, keyframes };
});
const text = `${JSON.stringify(toSceneJson(createScene(objects)))}\n`;
const json: unknown = JSON.parse(text);
const check = parseScene(text);
if (!check.ok) throw new Error(`the bench scene is invalid: ${check.errors.slice(0, 3).join('; ')}`);

const mb = (Buffer.byteLength(text) / 2 ** 20).toFixed(1);
const parseMs = bestOf(() => void JSON.parse(text));
const validateMs = bestOf(() => validateSceneJson(json));
const readMs = bestOf(() => parseScene(text));
const duplicatesMs = bestOf(() => findDuplicateKeys(text, () => {}));
const durationsMs = bestOf(() => checkDurations((json as { objects: unknown[] }).objects, 0, new Report()));
console.log(`${OBJECTS.toLocaleString('en')} objects, ${mb} MB`);
console.log(`JSON.parse alone          ${parseMs.toFixed(0)} ms`);
console.log(`validateSceneJson          ${validateMs.toFixed(0)} ms`);
console.log(`parseScene (all of it)     ${readMs.toFixed(0)} ms`);
console.log(`  of which duplicate keys  ${duplicatesMs.toFixed(0)} ms`);
console.log(`  of which durations       ${durationsMs.toFixed(0)} ms`);
