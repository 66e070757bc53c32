import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { TYPE_COLOR_HEX } from '../core/model/colors.ts';
import type { ObjectType } from '../core/model/types.ts';
import { paletteFrom } from './time-palette.ts';
import { drawTypeMarker, typeMarker } from './type-marker.ts';

const css = readFileSync(new URL('./styles.css', import.meta.url), 'utf8');
const root = new Map([.../:root\s*\{([^}]*)\}/.exec(css)![1]!.matchAll(/(--[\w-]+)\s*:\s*([^;]+);/g)].map((m) => [m[1]!, m[2]!.trim()]));
const palette = paletteFrom({ getPropertyValue: (p: string) => root.get(p) ?? '' });
const TYPES: readonly ObjectType[] = ['cube', 'sphere', 'cone', 'camera', 'model'];

/** What drawTypeMarker does to a canvas: the fill colour and the path, as calls. */
function drawn(type: ObjectType): { fill: string; path: string[] } {
  const path: string[] = [];
  let fill = '';
  const c = {
    set fillStyle(v: string) { fill = v; },
    beginPath: () => path.push('begin'),
    rect: (x: number, y: number, w: number, h: number) => path.push(`rect ${x} ${y} ${w} ${h}`),
    arc: (x: number, y: number, r: number) => path.push(`arc ${x} ${y} ${r}`),
    moveTo: (x: number, y: number) => path.push(`M ${x} ${y}`),
    lineTo: (x: number, y: number) => path.push(`L ${x} ${y}`),
    closePath: () => path.push('close'),
    fill: () => path.push('fill'),
  };
  drawTypeMarker(c as unknown as CanvasRenderingContext2D, type, 15, 30, palette);
  return { fill, path };
}

describe("the dope sheet's type markers", () => {
  it('give cameras and models their own mark and colour, as the object list does (not the cone\'s)', () => {
    expect(TYPES.map((t) => typeMarker(t).shape)).toEqual(['square', 'disc', 'triangle', 'frustum', 'hexagon']);
    expect(new Set(TYPES.map((t) => drawn(t).path.join()))).toHaveProperty('size', 5);
    expect(new Set(TYPES.map((t) => drawn(t).fill))).toHaveProperty('size', 5);
    // The list's camera: a triangle with its apex to the left, in the frustum's colour.
    expect(drawn('camera')).toEqual({ fill: '#e0c060', path: ['begin', 'M 9 30', 'L 21 24', 'L 21 36', 'close', 'fill'] });
    expect(drawn('model').fill).toBe('#ffffff');
    expect(drawn('model').path.filter((s) => s.startsWith('L'))).toHaveLength(5);
    expect(drawn('cone')).toEqual({ fill: root.get('--cone'), path: ['begin', 'M 15 24', 'L 21 35', 'L 9 35', 'close', 'fill'] });
  });

  it('take the colours the object list and the view use', () => {
    expect(css).toMatch(/\.type-marker\.camera \{[^}]*var\(--camera\)/);
    expect(css).toMatch(/\.type-marker\.model \{[^}]*var\(--model\)/);
    for (const t of TYPES) expect(root.get(`--${t}`), t).toBe(TYPE_COLOR_HEX[t]);
  });
});
