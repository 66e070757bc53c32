// Colours the file refers to: each primitive type's own colour (the thesis' cubes red, cones
// green, spheres blue), which a key without `color` shows, and the sRGB ↔ linear conversion that
// colour interpolation runs in (IEC 61966-2-1).
import type { ObjectType } from './types.ts';

export const TYPE_COLOR_HEX: Readonly<Record<ObjectType, string>> = {
  cube: '#d9453b',
  cone: '#3fae4a',
  sphere: '#3b6fd9',
  /** Version 2: the colour a camera's frustum is drawn in. */
  camera: '#e0c060',
  // A key's colour tints a model's own materials (multiplies them): white leaves them as authored.
  model: '#ffffff',
};

/** `#rrggbb` → 0xrrggbb. The text must match the schema's pattern (validated records do). */
export function hexToNumber(hex: string): number {
  return Number.parseInt(hex.slice(1), 16);
}

export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

export function linearToSrgb(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055;
}

/** Linear RGB in [0, 1] → `#rrggbb` (rounded to the nearest 8-bit sRGB value). */
export function linearToHex(r: number, g: number, b: number): string {
  const byte = (c: number) => Math.round(linearToSrgb(Math.min(1, Math.max(0, c))) * 255).toString(16).padStart(2, '0');
  return `#${byte(r)}${byte(g)}${byte(b)}`;
}
