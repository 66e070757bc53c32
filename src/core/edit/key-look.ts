// Scale and colour of a key made between two others (Add keyframe, a double-click on the path):
// what the object shows there already (core/motion/look.ts: linear in the time fraction f, the
// colour in linear RGB), so adding the key changes nothing on screen. Neither is set on the new
// key when neither neighbour sets it.
import { round3 } from '../math/round.ts';
import { hexToNumber, linearToHex, srgbToLinear, TYPE_COLOR_HEX } from '../model/colors.ts';
import type { Keyframe, ObjectType } from '../model/types.ts';

const linear = (hex: string): number[] => {
  const n = hexToNumber(hex);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((c) => srgbToLinear(c / 255));
};

export function lookBetween(a: Keyframe, b: Keyframe, f: number, type: ObjectType): Pick<Keyframe, 'scale' | 'color'> {
  const out: { scale?: number; color?: string } = {};
  if (a.scale !== undefined || b.scale !== undefined) {
    const s0 = a.scale ?? 1, s1 = b.scale ?? 1;
    out.scale = Math.max(1e-3, round3(s0 + f * (s1 - s0)));
  }
  if (a.color !== undefined || b.color !== undefined) {
    const c0 = linear(a.color ?? TYPE_COLOR_HEX[type]), c1 = linear(b.color ?? TYPE_COLOR_HEX[type]);
    out.color = linearToHex(c0[0]! + f * (c1[0]! - c0[0]!), c0[1]! + f * (c1[1]! - c0[1]!), c0[2]! + f * (c1[2]! - c0[2]!));
  }
  return out;
}
