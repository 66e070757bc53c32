// The colours the timeline's canvases draw with, each written once. The page's theme (background,
// panels, text, accent, the object types, the selection) is the custom properties in styles.css,
// read here, so the page and the canvases match; what only the canvases draw is below.

/** The speed curve and its scale. */
export const SPEED_COLOR = '#ff8c3a';
/** The distance curve and its scale. */
export const DISTANCE_COLOR = '#5aa0ff';

/** Colours only the canvases use (a list of rows, marks, shades and backings). */
const CANVAS_COLORS = {
  speed: SPEED_COLOR,
  distance: DISTANCE_COLOR,
  /** Every other row of the dope sheet. */
  rowAlt: '#191d23',
  /** Before 0 and after the scene's end, where nothing moves. */
  shade: '#0008',
  /** The seconds grid of the dope sheet, and the fainter one of the speed graph. */
  grid: '#ffffff12',
  gridFaint: '#ffffff10',
  /** An object's travel line, and the selected object's. */
  travel: '#5a6373',
  travelSelected: '#8d9ab0',
  /** Hold bars, and the selected object's. */
  hold: '#4c6fae',
  holdSelected: '#6f9dff',
  /** Key diamonds, and the selected object's (the current key is the accent). */
  key: '#c3cad6',
  keySelected: '#ffffff',
  /** A hold in the speed graph, and the dashed line at a key. */
  holdShade: '#4c8dff22',
  keyLine: '#9aa3b266',
  /** Behind the distance scale, and behind the values at the playhead. */
  labelBacking: '#15181dc0',
  readoutBacking: '#15181dd0',
  /** The pin over a key pinned to a time (version 2's `time`). */
  pin: '#ff5a7a',
} as const;

/** The theme colours the canvases read from styles.css, by custom property. */
const THEME = {
  bg: '--bg', panel: '--panel', line: '--line', text: '--text', muted: '--muted', accent: '--accent',
  selection: '--selection', cube: '--cube', sphere: '--sphere', cone: '--cone', camera: '--camera', model: '--model',
} as const;

export type Palette = { readonly [K in keyof typeof THEME]: string } & typeof CANVAS_COLORS;

/**
 * The whole palette, the theme part read from `style` (the root element's computed style). A
 * missing custom property is an error that names it, not an invisible drawing.
 */
export function paletteFrom(style: Pick<CSSStyleDeclaration, 'getPropertyValue'>): Palette {
  const theme: Partial<Record<keyof typeof THEME, string>> = {};
  const missing: string[] = [];
  for (const [name, prop] of Object.entries(THEME) as [keyof typeof THEME, string][]) {
    const v = style.getPropertyValue(prop).trim();
    if (v) theme[name] = v;
    else missing.push(prop);
  }
  if (missing.length > 0) throw new Error(`styles.css :root: ${missing.join(', ')} not set (the timeline's colours)`);
  return { ...(theme as Record<keyof typeof THEME, string>), ...CANVAS_COLORS };
}

export function readPalette(): Palette {
  return paletteFrom(getComputedStyle(document.documentElement));
}
