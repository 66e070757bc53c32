import { describe, expect, it } from 'vitest';
import { createProgress, formatSeconds, progressText } from './progress.ts';

describe('render progress', () => {
  it('says frames done, frames per second and the time left', () => {
    expect(progressText(25, 100, 12.5)).toBe('25/100 frames, 12.5 frames/s, 6 s left');
    expect(progressText(100, 100, 12.5)).toBe('100/100 frames, 12.5 frames/s, done');
    expect(formatSeconds(125)).toBe('2 min 05 s');
  });

  it('writes plain lines when stderr is no terminal: a few, and always the last', () => {
    let t = 0;
    const lines: string[] = [];
    const p = createProgress({ line: (l) => lines.push(l), raw: () => { throw new Error('no raw output off a terminal'); } }, false, () => t);
    for (let done = 1; done <= 100; done++) {
      t += 100; // 10 frames/s
      p.update(done, 100);
    }
    p.end();
    expect(lines.length).toBeLessThan(10);
    expect(lines[lines.length - 1]).toBe('render: 100/100 frames, 10.0 frames/s, done');
  });

  it('redraws one bar in place on a terminal and ends its line', () => {
    let t = 0;
    let out = '';
    const p = createProgress({ line: () => { throw new Error('no lines on a terminal'); }, raw: (s) => { out += s; } }, true, () => t);
    for (let done = 1; done <= 10; done++) {
      t += 200;
      p.update(done, 10);
    }
    p.end();
    expect(out).toContain('\r[##############################] 10/10 frames, 5.0 frames/s, done');
    expect(out.endsWith('\n')).toBe(true);
    expect(out.split('\n')).toHaveLength(2);
  });
});
