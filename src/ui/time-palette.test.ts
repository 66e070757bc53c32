import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DISTANCE_COLOR, SPEED_COLOR, paletteFrom } from './time-palette.ts';

/** The custom properties styles.css sets on :root, as the browser would compute them. */
function rootProperties(): Map<string, string> {
  const css = readFileSync(new URL('./styles.css', import.meta.url), 'utf8');
  const root = /:root\s*\{([^}]*)\}/.exec(css)?.[1] ?? '';
  return new Map([...root.matchAll(/(--[\w-]+)\s*:\s*([^;]+);/g)].map((m) => [m[1]!, m[2]!.trim()]));
}
const style = (props: Map<string, string>) => ({ getPropertyValue: (p: string) => props.get(p) ?? '' });

describe('the timeline palette', () => {
  it('reads every theme colour it needs from styles.css', () => {
    const props = rootProperties();
    const p = paletteFrom(style(props));
    expect(p.bg).toBe(props.get('--bg'));
    expect(p.accent).toBe(props.get('--accent'));
    // The dope sheet's selected row and the object list's are one colour.
    expect(p.selection).toBe(props.get('--selection'));
    expect(readFileSync(new URL('./styles.css', import.meta.url), 'utf8')).toMatch(/\.object-row\.selected \{ background: var\(--selection\); \}/);
  });

  it('holds the canvas-only colours, the curves included', () => {
    const p = paletteFrom(style(rootProperties()));
    expect(p.speed).toBe(SPEED_COLOR);
    expect(p.distance).toBe(DISTANCE_COLOR);
    for (const v of Object.values(p)) expect(v).toMatch(/^#[0-9a-f]{3,8}$/i);
  });

  it('names a missing custom property instead of drawing nothing', () => {
    const props = rootProperties();
    props.delete('--selection');
    props.delete('--muted');
    expect(() => paletteFrom(style(props))).toThrow('styles.css :root: --muted, --selection not set');
  });
});
