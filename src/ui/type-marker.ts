// The mark of an object's type in the dope sheet's name column: the object list's (styles.css
// `.type-marker`) drawn on a canvas, in the type's theme colour. Cube a square, sphere a disc,
// cone a triangle, camera its frustum seen from the side (a triangle with its apex to the left),
// model a hexagon.
import type { ObjectType } from '../core/model/types.ts';
import type { Palette } from './time-palette.ts';

export type MarkerShape = 'square' | 'disc' | 'triangle' | 'frustum' | 'hexagon';

export interface TypeMarker {
  readonly shape: MarkerShape;
  /** The palette's colour for it (a theme custom property of styles.css). */
  readonly color: keyof Palette;
}

const MARKERS: Readonly<Record<ObjectType, TypeMarker>> = {
  cube: { shape: 'square', color: 'cube' },
  sphere: { shape: 'disc', color: 'sphere' },
  cone: { shape: 'triangle', color: 'cone' },
  camera: { shape: 'frustum', color: 'camera' },
  model: { shape: 'hexagon', color: 'model' },
};

export function typeMarker(type: ObjectType): TypeMarker {
  return MARKERS[type];
}

/** The outline's corners around (x, y), for the shapes drawn as polygons (12 px across, as in the list). */
const POLYGONS: Readonly<Record<'triangle' | 'frustum' | 'hexagon', readonly (readonly [number, number])[]>> = {
  triangle: [[0, -6], [6, 5], [-6, 5]],
  frustum: [[-6, 0], [6, -6], [6, 6]],
  hexagon: [[0, -6], [6, -3], [6, 3], [0, 6], [-6, 3], [-6, -3]],
};

/** Fills the type's mark centred at (x, y). */
export function drawTypeMarker(c: CanvasRenderingContext2D, type: ObjectType, x: number, y: number, colors: Palette): void {
  const m = MARKERS[type];
  c.fillStyle = colors[m.color];
  c.beginPath();
  if (m.shape === 'square') c.rect(x - 5, y - 5, 10, 10);
  else if (m.shape === 'disc') c.arc(x, y, 5.5, 0, 2 * Math.PI);
  else {
    const points = POLYGONS[m.shape];
    points.forEach(([dx, dy], i) => (i === 0 ? c.moveTo(x + dx, y + dy) : c.lineTo(x + dx, y + dy)));
    c.closePath();
  }
  c.fill();
}
