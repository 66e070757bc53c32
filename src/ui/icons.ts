// Toolbar icons as SVG built element by element (no markup strings are parsed).
const NS = 'http://www.w3.org/2000/svg';

/** Each icon: a list of [element, attributes] on a 16×16 grid, drawn in currentColor. */
const ICONS: Record<string, readonly (readonly [string, Record<string, string>])[]> = {
  cube: [['rect', { x: '2.5', y: '2.5', width: '11', height: '11', rx: '1.5' }]],
  sphere: [['circle', { cx: '8', cy: '8', r: '6' }]],
  cone: [['path', { d: 'M8 1.5 14.5 14h-13z' }]],
  // A box on a stand: an imported model.
  model: [['path', { d: 'M8 1 2 4v6l6 3 6-3V4zm0 1.7 4.2 2.1L8 6.9 3.8 4.8zM3.5 6l3.8 1.9v4.3L3.5 10.3zm9 0v4.3l-3.8 1.9V7.9z' }]],
  camera: [['path', { d: 'M1.5 4.5h8v7h-8zM10.5 7l4-2.5v7l-4-2.5z' }]],
  translate: [['path', { d: 'M8 1 5.5 3.5h1.8v3.8H3.5V5.5L1 8l2.5 2.5V8.7h3.8v3.8H5.5L8 15l2.5-2.5H8.7V8.7h3.8v1.8L15 8l-2.5-2.5v1.8H8.7V3.5h1.8z' }]],
  rotate: [['path', { d: 'M8 2.2a5.8 5.8 0 1 0 5.6 7.3h-1.8A4.1 4.1 0 1 1 8 3.9c1.1 0 2.1.4 2.9 1.2L9 7h5V2l-1.9 1.9A5.8 5.8 0 0 0 8 2.2z' }]],
  undo: [['path', { d: 'M6 3 1.5 7 6 11V8.3h3.5a3 3 0 0 1 0 6H8V16h1.5a4.7 4.7 0 0 0 0-9.4H6z' }]],
  redo: [['path', { d: 'M10 3l4.5 4-4.5 4V8.3H6.5a3 3 0 0 0 0 6H8V16H6.5a4.7 4.7 0 0 1 0-9.4H10z' }]],
  rewind: [['path', { d: 'M2 2.5h2v11H2zM14 2.5v11L5 8z' }]],
  back: [['path', { d: 'M13 2.5v11L3.5 8z' }]],
  play: [['path', { d: 'M3.5 2.5v11L13 8z' }]],
  pause: [['path', { d: 'M3.5 2.5h3.2v11H3.5zM9.3 2.5h3.2v11H9.3z' }]],
  stop: [['rect', { x: '3', y: '3', width: '10', height: '10', rx: '1' }]],
  forward: [['path', { d: 'M12 2.5h2v11h-2zM2 2.5v11L11 8z' }]],
  loop: [['path', { d: 'M4 5h7V3l3 3-3 3V7H4.7a1.8 1.8 0 0 0-1.8 1.8V10H1V8.8A3.8 3.8 0 0 1 4 5zM12 11H5v2l-3-3 3-3v2h6.3a1.8 1.8 0 0 0 1.8-1.8V6H15v1.2A3.8 3.8 0 0 1 12 11z' }]],
  prev: [['path', { d: 'M10.5 2.5 4.5 8l6 5.5V11L7.3 8l3.2-3z' }]],
  next: [['path', { d: 'M5.5 2.5l6 5.5-6 5.5V11l3.2-3-3.2-3z' }]],
  plus: [['path', { d: 'M7 2.5h2V7h4.5v2H9v4.5H7V9H2.5V7H7z' }]],
  minus: [['path', { d: 'M2.5 7h11v2h-11z' }]],
};

export function icon(name: string): SVGSVGElement {
  const svg = document.createElementNS(NS, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '16');
  svg.setAttribute('height', '16');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('fill', 'currentColor');
  for (const [tag, attrs] of ICONS[name] ?? []) {
    const el = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    svg.append(el);
  }
  return svg;
}
