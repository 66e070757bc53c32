// View ▸ Colour paths by: the colour ramp a value of the engine (speed, or the size of the
// tangential acceleration) gets on the path lines, and the legend that says what the colours
// mean. The values come from core/motion/path-values.ts at the points the path buffer holds.
import type { PathColoring } from './view-session.ts';

/** The ramp's stops, slow (or steady) to fast (or hard): blue, cyan, green, yellow, red. */
export const RAMP: readonly (readonly [number, number, number])[] = [
  [0.16, 0.35, 1.0], [0.1, 0.85, 0.95], [0.2, 0.85, 0.3], [1.0, 0.85, 0.15], [1.0, 0.2, 0.15],
];

/** The ramp's colour at t (0 … 1, clamped; NaN counts as 0) as linear-free sRGB 0 … 1 into out at o. */
export function rampColor(t: number, out: Float32Array, o: number): void {
  const x = t > 0 ? Math.min(1, t) * (RAMP.length - 1) : 0;
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  const f = x - i;
  const a = RAMP[i]!, b = RAMP[i + 1]!;
  out[o] = a[0] + (b[0] - a[0]) * f;
  out[o + 1] = a[1] + (b[1] - a[1]) * f;
  out[o + 2] = a[2] + (b[2] - a[2]) * f;
}

/** Where value v lies between min and max (0 when they are equal: one colour for a steady scene). */
export function rampPosition(v: number, min: number, max: number): number {
  return max > min ? (v - min) / (max - min) : 0;
}

const UNITS: Readonly<Record<Exclude<PathColoring, 'none'>, string>> = { speed: 'units/s', acceleration: 'units/s²' };

const cssStop = (c: readonly [number, number, number]): string =>
  `rgb(${Math.round(c[0] * 255)} ${Math.round(c[1] * 255)} ${Math.round(c[2] * 255)})`;

const short = (v: number): string => String(Number(v.toPrecision(3)));

/** The legend in the view's corner: the ramp from the smallest to the largest value, with units. */
export class PathLegend {
  readonly element: HTMLElement;
  private readonly min: HTMLElement;
  private readonly max: HTMLElement;
  private readonly title: HTMLElement;

  constructor(host: HTMLElement) {
    const bar = document.createElement('div');
    bar.className = 'path-legend-bar';
    bar.style.background = `linear-gradient(to right, ${RAMP.map(cssStop).join(', ')})`;
    this.title = document.createElement('div');
    this.title.className = 'path-legend-title';
    this.min = document.createElement('span');
    this.max = document.createElement('span');
    const ends = document.createElement('div');
    ends.className = 'path-legend-ends';
    ends.append(this.min, this.max);
    this.element = document.createElement('div');
    this.element.className = 'path-legend';
    this.element.setAttribute('role', 'img');
    this.element.hidden = true;
    this.element.append(this.title, bar, ends);
    host.append(this.element);
  }

  /** Shows what the colours mean (hidden for 'none'). */
  show(by: PathColoring, range: { min: number; max: number }): void {
    this.element.hidden = by === 'none';
    if (by === 'none') return;
    const unit = UNITS[by];
    this.title.textContent = by === 'speed' ? 'Speed' : 'Acceleration';
    this.min.textContent = `${short(range.min)} ${unit}`;
    this.max.textContent = `${short(range.max)} ${unit}`;
    this.element.setAttribute('aria-label', `Path colours: ${by} from ${short(range.min)} to ${short(range.max)} ${unit}, blue to red`);
  }
}
