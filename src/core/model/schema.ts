// The scene file, version 2 (SPEC §1 and §7), described once. validate.ts, write.ts and json-schema.ts
// are generated from this; factory.ts takes its defaults from here.
import { bytes, color, flag, idOrPoint, integer, list, literal, number, oneOf, record, text, vec3 } from './schema-dsl.ts';
import { SHA256_PATTERN } from './sha256.ts';
import { CURRENT_VERSION } from './types.ts';

export const SCENE_FORMAT = 'inbetween.scene';

export const DEFAULTS = {
  fps: 25,
  path: 'catmull-rom',
  rotationInterpolation: 'euler',
  rotation: [0, 0, 0],
  speed: 1,
  tangent: 1,
  hold: 0,
  /** The view's and the exports' background (version 2). */
  background: '#1d2128',
  /** Grid, axes and axis letters in exported pictures (version 2): off, a render shows the scene only. */
  exportHelpers: false,
  /** A camera key's vertical field of view in degrees when not set (version 2). */
  fovDeg: 50,
} as const;

export const LIMITS = {
  maxObjects: 100_000,
  maxKeyframesPerObject: 100_000,
  maxNameLength: 200,
  /** Coordinates and angles beyond this overflow the path's arithmetic (squares near 1e308). */
  maxCoordinate: 1e9,
  /** Two keys that lie apart need v_i + v_{i+1} ≥ this, so that T = 2 L / (v_i + v_{i+1}) stays finite. */
  minSpeedSum: 1e-6,
  /** Text longer than this is refused before it is parsed. */
  maxFileBytes: 64 * 1024 * 1024,
  /** An id is a key, shown and compared everywhere: a 10-million-character id froze the editor for 37 s. */
  maxIdLength: 200,
  /**
   * The longest scene (seconds, holds included) that is opened, baked or exported: 24 h. Speeds of
   * 1e-6 make scenes of about 1e9 s, which no timeline, frame loop or float32 glTF time can hold.
   */
  maxDurationSec: 86_400,
  /**
   * Frames one bake, glTF or video export produces by default (1,000,000 is 11 h at 25 fps).
   * `bake --max-frames N` goes past it on purpose; a glTF export never does (float32 times).
   */
  maxFrames: 1_000_000,
  /** A key's uniform scale lies in (0, maxScale]. */
  maxScale: 1000,
  /** A key's speed lies in [0, maxSpeed] world units per second. */
  maxSpeed: 1000,
  /** A key's tangent length factor lies in [0, maxTangent]. */
  maxTangent: 10,
  /** A key's hold lies in [0, maxHoldSec] seconds. */
  maxHoldSec: 3600,
  /** A camera key's vertical field of view lies in [minFovDeg, maxFovDeg] degrees. */
  minFovDeg: 5,
  maxFovDeg: 120,
  /** One model's bytes (GLB) at most: 64 MB (issue 15). */
  maxModelBytes: 64 * 1024 * 1024,
  /** One model's triangles at most, over all its meshes as its scene draws them. */
  maxModelTriangles: 5_000_000,
  /** A model's textures are at most this many pixels wide and high. */
  maxTextureSize: 8192,
  /** Distinct models in one scene. */
  maxAssets: 1000,
  /**
   * A file with assets may be larger than maxFileBytes by their base64 text, up to this in all
   * (V8 strings end near 512 M characters); the rest of the file still obeys maxFileBytes.
   */
  maxFileBytesWithAssets: 400 * 1024 * 1024,
  /** A model's pivot, in its own units, within ±maxPivot (as coordinates). */
  maxPivot: 1e9,
} as const;

export const keyframeSchema = record('Keyframe', {
  position: vec3({ limit: LIMITS.maxCoordinate },
    'Position in world units, each coordinate within ±1e9 (beyond that a path cannot be computed in double precision).'),
  rotation: vec3({ default: DEFAULTS.rotation, limit: LIMITS.maxCoordinate },
    'Euler XYZ in degrees: R = Rx · Ry · Rz (three.js order "XYZ"), each within ±1e9.'),
  speed: number({ min: 0, max: LIMITS.maxSpeed, default: DEFAULTS.speed },
    `World units per second with which the object passes this key. Two consecutive keys that lie apart need speeds that add up to at least ${LIMITS.minSpeedSum}, or the object would never arrive.`),
  tangent: number({ min: 0, max: LIMITS.maxTangent, default: DEFAULTS.tangent },
    'Scales this key\'s tangent (the thesis\' "tangent length").'),
  hold: number({ min: 0, max: LIMITS.maxHoldSec, default: DEFAULTS.hold },
    'Seconds the object waits at this key after arriving.'),
  scale: number({ min: 0, max: LIMITS.maxScale, exclusiveMin: true, optional: true },
    'Version 2. Uniform scale of the object at this key, greater than 0 and at most 1000; not set means 1. Interpolated linearly in the segment\'s time fraction, as Euler rotation.'),
  color: color({ optional: true },
    'Version 2. The object\'s sRGB colour at this key; not set means the colour of its type (cube #d9453b, sphere #3b6fd9, cone #3fae4a). Interpolated in linear RGB in the segment\'s time fraction.'),
  ease: oneOf(['linear', 'smooth'], { optional: true },
    'Version 2. Speed profile of the segment that leaves this key: linear (constant acceleration) or smooth (acceleration zero at both keys); not set means the object\'s interpolation.ease.'),
  time: number({ min: 0, max: LIMITS.maxDurationSec, optional: true },
    'Version 2. Pins the key: its arrival in seconds from the start. The speeds since the previous pin are solved so that it holds (docs/motion.md); not set means not pinned.'),
  roll: number({ min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate, optional: true },
    'Version 2. Degrees about the forward axis in the path and look-at orientation modes, within ±1e9; not set means 0. Interpolated linearly in the segment\'s time fraction.'),
  fov: number({ min: LIMITS.minFovDeg, max: LIMITS.maxFovDeg, optional: true },
    `Version 2. A camera's vertical field of view in degrees at this key, from ${LIMITS.minFovDeg} to ${LIMITS.maxFovDeg}; not set means ${DEFAULTS.fovDeg}. Interpolated linearly in the segment's time fraction. Other types ignore it.`),
}, {}, 'One key of an object\'s path. Unknown fields are kept.');

export const interpolationSchema = record('Interpolation', {
  path: oneOf(['linear', 'catmull-rom', 'natural', 'centripetal'], { default: DEFAULTS.path },
    'How the path runs through the keys (version 2 adds centripetal: Catmull-Rom with knot spacing |P_{i+1} − P_i|^0.5).'),
  rotation: oneOf(['euler', 'quaternion'], { default: DEFAULTS.rotationInterpolation },
    'How orientation is interpolated between keys.'),
  ease: oneOf(['linear', 'smooth'], { optional: true },
    'Version 2. The speed profile of keys that do not set their own ease; not set means linear.'),
  closed: flag({ optional: true },
    'Version 2. Whether the path runs on from the last key back to the first (tangents wrap around); not set means false.'),
}, { optional: true }, 'How an object moves between its keys.');

export const AXES = ['+x', '-x', '+y', '-y', '+z', '-z'] as const;

export const orientationSchema = record('Orientation', {
  mode: oneOf(['keys', 'path', 'look-at'], { default: 'keys' },
    'keys: the typed rotations (version 1); path: the forward axis follows the path, the up axis a rotation-minimizing frame; look-at: the forward axis aims at the target.'),
  target: idOrPoint({ limit: LIMITS.maxCoordinate, optional: true },
    'For look-at: the id of an object (its position at the same time) or a fixed point [x, y, z].'),
  forward: oneOf(AXES, { optional: true, plainValues: true },
    'The local axis that points forward; not set means +x. Cameras always look along -z.'),
  up: oneOf(AXES, { optional: true, plainValues: true },
    'The local axis that points up; not set means +y (cameras always +y). Must not lie along forward.'),
  bank: number({ min: 0, max: 1, default: 0 },
    'In path mode: how much the object rolls into turns, φ = bank · atan(v² κ / 9.81), capped at ±80°.'),
}, { optional: true, absentWhenMissing: true }, 'Version 2. How the object is oriented; not set means mode keys.');

export const objectSchema = record('SceneObject', {
  id: text({ minLength: 1, maxLength: LIMITS.maxIdLength },
    `Stable identity; unique within the scene; at most ${LIMITS.maxIdLength} characters.`),
  name: text({ maxLength: LIMITS.maxNameLength, defaultFrom: 'id' },
    'Shown in the object list, always as text. Defaults to the id.'),
  type: oneOf(['cube', 'sphere', 'cone', 'camera', 'model'], {}, 'The primitive, or (version 2) a camera, or "model": one of the scene\'s assets.'),
  interpolation: interpolationSchema,
  orientation: orientationSchema,
  keyframes: list(keyframeSchema,
    { itemNoun: 'keyframe', minItems: 1, maxItems: LIMITS.maxKeyframesPerObject },
    'The keys in path order.'),
  asset: text({ minLength: 1, maxLength: LIMITS.maxIdLength, optional: true },
    'Version 2, models only (required there): the id of the asset in `assets` that this object shows.'),
  scale: number({ min: 0, max: LIMITS.maxScale, exclusiveMin: true, optional: true },
    'Version 2, models only: uniform scale of the model, greater than 0 and at most 1000; not set means 1. Multiplies with the keys\' scale.'),
  pivot: vec3({ limit: LIMITS.maxPivot, optional: true },
    'Version 2, models only: the point of the model (in its own units, before `scale`) that the path drives; not set means [0, 0, 0], the model\'s origin.'),
}, {}, 'One animated primitive or model. Unknown fields are kept.');

export const assetSchema = record('Asset', {
  id: text({ minLength: 1, maxLength: LIMITS.maxIdLength },
    `Version 2. Stable identity of the asset, which objects name in \`asset\`; unique among the assets; at most ${LIMITS.maxIdLength} characters.`),
  name: text({ maxLength: LIMITS.maxNameLength, defaultFrom: 'id' },
    'The file or glTF scene name it was imported from. Defaults to the id.'),
  hash: text({ pattern: SHA256_PATTERN, patternName: 'a SHA-256 of 64 lower-case hex digits' },
    'SHA-256 of `bytes`, 64 lower-case hex digits: the autosave stores each asset once under it.'),
  bytes: bytes({ maxBytes: LIMITS.maxModelBytes, hashIn: 'hash' },
    'The model as a binary glTF (GLB), standard base64 with padding; at most 64 MB decoded.'),
}, {}, 'Version 2: a model kept inside the scene. Unknown fields are kept.');

export const sceneSchema = record('Scene', {
  format: literal(SCENE_FORMAT, 'Marks the file as an Inbetween scene.'),
  version: integer({ min: 1, max: CURRENT_VERSION },
    'Format version. Newer versions are refused; older ones are migrated when read.'),
  fps: number({ min: 1, max: 240, default: DEFAULTS.fps }, 'Frame rate used for export and bake.'),
  objects: list(objectSchema,
    { itemNoun: 'object', minItems: 0, maxItems: LIMITS.maxObjects, uniqueBy: 'id' },
    'The animated objects, in order. Their ids are unique.'),
  background: color({ optional: true },
    `Version 2. Background colour (sRGB) of the view and of exported pictures; not set means ${DEFAULTS.background}.`),
  exportHelpers: flag({ optional: true },
    'Version 2. Whether the grid, the axes and the axis letters appear in exported videos and pictures; not set means false.'),
  assets: list(assetSchema,
    { itemNoun: 'asset', minItems: 0, maxItems: LIMITS.maxAssets, uniqueBy: 'id', optional: true },
    'Version 2. The models that objects of type "model" show, each stored once however many objects use it; not set means none.'),
}, {}, 'An Inbetween scene file (*.inbetween.json). Unknown fields are kept.');
