// The scene model: records, the file format, reading, writing and migrations.
export * from './types.ts';
export { SceneError, formatSceneError } from './errors.ts';
export { parseScene, validateSceneJson, type SceneResult, type ReadOptions } from './validate.ts';
export { serializeScene, toSceneJson } from './write.ts';
export { migrate, MIGRATIONS, type Migration, type MigrateResult } from './migrations.ts';
export { sceneJsonSchema, sceneJsonSchemaText } from './json-schema.ts';
export { createObject, createScene, defaultKeyframe, nextObjectId, asObjectId } from './factory.ts';
export { DEFAULTS, LIMITS, SCENE_FORMAT, sceneSchema } from './schema.ts';
export { MAX_ERRORS } from './check-fields.ts';
export { neverEndingSegment, standstillProblem } from './standstill.ts';
export { decodeSceneBytes, type DecodeResult } from './decode.ts';
