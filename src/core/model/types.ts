// The scene document as records for editing (SPEC §1). The playback shape lives in core/motion.

/** Branded id so an object id cannot be mixed up with any other string by accident. */
export type ObjectId = string & { readonly __brand: 'ObjectId' };

export type PrimitiveType = 'cube' | 'sphere' | 'cone';
export type PathInterpolation = 'linear' | 'catmull-rom' | 'natural';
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
  /** Fields this version does not know are kept, so a round trip never drops them. */
  readonly extra?: Readonly<Record<string, unknown>>;
}

export interface Interpolation {
  readonly path: PathInterpolation;
  readonly rotation: RotationInterpolation;
  /** Version 2: default ease of keys without their own; undefined means linear. */
  readonly ease?: Ease;
  readonly extra?: Readonly<Record<string, unknown>>;
}

export interface SceneObject {
  readonly id: ObjectId;
  readonly name: string;
  readonly type: PrimitiveType;
  readonly interpolation: Interpolation;
  readonly keyframes: readonly Keyframe[];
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
  readonly extra?: Readonly<Record<string, unknown>>;
}

export const CURRENT_VERSION = 2;
