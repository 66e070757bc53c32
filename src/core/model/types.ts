// The scene document as records for editing (SPEC §1). The playback shape lives in core/motion.

/** Branded id so an object id cannot be mixed up with any other string by accident. */
export type ObjectId = string & { readonly __brand: 'ObjectId' };

export type PrimitiveType = 'cube' | 'sphere' | 'cone';
/** Version 2: a camera is an object too (it moves on a path, drawn as a frustum, never as a mesh); a model is one of the scene's assets. */
export type ObjectType = PrimitiveType | 'camera' | 'model';
export type PathInterpolation = 'linear' | 'catmull-rom' | 'natural' | 'centripetal';
export type RotationInterpolation = 'euler' | 'quaternion';
/** Version 2: the speed profile of a segment (docs/motion.md). */
export type Ease = 'linear' | 'smooth';

export type Vec3Tuple = readonly [number, number, number];

export interface Keyframe {
  readonly position: Vec3Tuple;
  /** Euler XYZ in degrees (three.js order 'XYZ': R = Rx · Ry · Rz). */
  readonly rotation: Vec3Tuple;
  /** World units per second with which the object passes this key. */
  readonly speed: number;
  /** Scales this key's tangent (the thesis' "tangent length"). */
  readonly tangent: number;
  /** Seconds the object waits at this key after arriving. */
  readonly hold: number;
  /** Version 2: uniform scale at this key, in (0, 1000]; undefined means 1. */
  readonly scale?: number;
  /** Version 2: sRGB `#rrggbb` at this key; undefined means the type's colour (model/colors.ts). */
  readonly color?: string;
  /** Version 2: speed profile of the segment leaving this key; undefined means the object's interpolation.ease. */
  readonly ease?: Ease;
  /** Version 2: pinned arrival in seconds from the start; undefined means not pinned. */
  readonly time?: number;
  /** Version 2: degrees about the forward axis (path and look-at modes); undefined means 0. */
  readonly roll?: number;
  /** Version 2, cameras: vertical field of view in degrees, [5, 120]; undefined means 50. */
  readonly fov?: number;
  /** Fields this version does not know are kept, so a round trip never drops them. */
  readonly extra?: Readonly<Record<string, unknown>>;
}

export interface Interpolation {
  readonly path: PathInterpolation;
  readonly rotation: RotationInterpolation;
  /** Version 2: default ease of keys without their own; undefined means linear. */
  readonly ease?: Ease;
  /** Version 2: the path runs on from the last key back to the first; undefined means false. */
  readonly closed?: boolean;
  readonly extra?: Readonly<Record<string, unknown>>;
}

/** Version 2. One of the six signed local axes. */
export type Axis = '+x' | '-x' | '+y' | '-y' | '+z' | '-z';
export type OrientationMode = 'keys' | 'path' | 'look-at';

/** Version 2: how an object is oriented (core/motion/orient.ts). */
export interface Orientation {
  readonly mode: OrientationMode;
  /** look-at: an object id, or a fixed point. */
  readonly target?: string | Vec3Tuple;
  /** Undefined means +x; cameras always use -z. */
  readonly forward?: Axis;
  /** Undefined means +y; cameras always use +y. */
  readonly up?: Axis;
  /** [0, 1]: how much `path` mode rolls into turns. */
  readonly bank: number;
  readonly extra?: Readonly<Record<string, unknown>>;
}

export interface SceneObject {
  readonly id: ObjectId;
  readonly name: string;
  readonly type: ObjectType;
  readonly interpolation: Interpolation;
  /** Version 2: undefined means mode `keys`. */
  readonly orientation?: Orientation;
  readonly keyframes: readonly Keyframe[];
  /** Version 2, models only (required there): the id of its asset in SceneDocument.assets. */
  readonly asset?: string;
  /** Version 2, models only: uniform scale in (0, 1000]; undefined means 1. Multiplies with the keys' scale. */
  readonly scale?: number;
  /** Version 2, models only: the model's point (own units, before scale) that the path drives; undefined means the origin. */
  readonly pivot?: Vec3Tuple;
  readonly extra?: Readonly<Record<string, unknown>>;
}

/** Version 2: a model kept in the scene, once however many objects show it. */
export interface Asset {
  readonly id: string;
  readonly name: string;
  /** SHA-256 of `bytes`, 64 lower-case hex digits (checked when read). */
  readonly hash: string;
  /** A binary glTF (GLB). Never changed in place: an edit never rewrites asset bytes. */
  readonly bytes: Uint8Array;
  readonly extra?: Readonly<Record<string, unknown>>;
}

export interface SceneDocument {
  readonly format: 'inbetween.scene';
  readonly version: number;
  readonly fps: number;
  readonly objects: readonly SceneObject[];
  /** Version 2: sRGB `#rrggbb` background of the view and the exports; undefined means DEFAULTS.background. */
  readonly background?: string;
  /** Version 2: grid, axes and axis letters in exports; undefined means false. */
  readonly exportHelpers?: boolean;
  /** Version 2: the models the objects of type 'model' name; undefined means none. */
  readonly assets?: readonly Asset[];
  readonly extra?: Readonly<Record<string, unknown>>;
}

export const CURRENT_VERSION = 2;
