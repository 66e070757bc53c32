// The thesis' colours: cubes red, cones green, spheres blue (one source: core/model/colors.ts,
// since a key without a colour of its own shows its type's).
import { hexToNumber, TYPE_COLOR_HEX } from '../core/model/colors.ts';
import { DEFAULTS } from '../core/model/schema.ts';
import type { ObjectType } from '../core/model/types.ts';

export const TYPE_COLOR: Readonly<Record<ObjectType, number>> = {
  cube: hexToNumber(TYPE_COLOR_HEX.cube),
  cone: hexToNumber(TYPE_COLOR_HEX.cone),
  sphere: hexToNumber(TYPE_COLOR_HEX.sphere),
  camera: hexToNumber(TYPE_COLOR_HEX.camera),
  model: hexToNumber(TYPE_COLOR_HEX.model),
};

export const PATH_COLOR = 0x8a93a6;
export const SELECTED_PATH_COLOR = 0xffd54a;
export const MARKER_COLOR = 0xe8ecf4;
export const CURRENT_KEY_COLOR = 0xffc21a;
export const TANGENT_COLOR = 0xff8a3d;
export const SELECTION_COLOR = 0xffd54a;
export const BACKGROUND_COLOR = hexToNumber(DEFAULTS.background);
export const HOVER_COLOR = 0x7fd4ff;
/** Frame ticks on the selected path: apart from the yellow path, the white markers and the blue hover. */
export const FRAME_TICK_COLOR = 0xff6fd8;
/** Version 2: the up tick beside each forward tick (frame-axes.ts), green as three's y axis. */
export const FRAME_TICK_UP_COLOR = 0x7ee787;
