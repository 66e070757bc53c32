export { SceneMotion, POSE_STRIDE } from './scene-motion.ts';
export { prepareMotion } from './prepare.ts';
export { evaluatePose, type PoseArray } from './evaluate.ts';
export { keyArrivalSec, keyTangent, objectDurationSec, samplePath, segmentCount } from './query.ts';
export type { PreparedMotion } from './prepared-motion.ts';
