export { SceneMotion, POSE_STRIDE } from './scene-motion.ts';
export { prepareMotion } from './prepare.ts';
export { evaluatePose, type PoseArray } from './evaluate.ts';
export {
  distanceAtSec, keyArrivalSec, keyTangent, objectDurationSec, parameterAtDistance, samplePath, segmentCount,
} from './query.ts';
export {
  accelerationAtSec, keyDepartureSec, keySpeed, keySpeedFrom, speedAtSec, timeAtDistanceOnSegment,
} from './query.ts';
export type { PreparedMotion } from './prepared-motion.ts';
export { FrameSampler, forEachFrame, frameCount, frameTimeSec, planFrames, type FramePlan } from './frames.ts';
export { LOOK_COLOR, LOOK_SCALE, LOOK_STRIDE } from './look.ts';
