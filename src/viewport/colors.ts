// The thesis' colours: cubes red, cones green, spheres blue.
import type { PrimitiveType } from '../core/model/types.ts';

export const TYPE_COLOR: Readonly<Record<PrimitiveType, number>> = {
  cube: 0xd9453b,
  cone: 0x3fae4a,
  sphere: 0x3b6fd9,
};

export const PATH_COLOR = 0x8a93a6;
export const SELECTED_PATH_COLOR = 0xffd54a;
export const MARKER_COLOR = 0xe8ecf4;
export const CURRENT_KEY_COLOR = 0xffc21a;
export const TANGENT_COLOR = 0xff8a3d;
export const SELECTION_COLOR = 0xffd54a;
export const BACKGROUND_COLOR = 0x1d2128;
export const HOVER_COLOR = 0x7fd4ff;
/** Frame ticks on the selected path: apart from the yellow path, the white markers and the blue hover. */
export const FRAME_TICK_COLOR = 0xff6fd8;
