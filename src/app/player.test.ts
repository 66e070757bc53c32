import { describe, expect, it } from 'vitest';
import { Player } from './player.ts';

describe('Player', () => {
  const make = (d = 10) => new Player(() => d);

  it('plays in real time from the playhead and pauses where it is', () => {
    const p = make();
    p.play();
    p.tick(1.5);
    p.pause();
    expect(p.state).toBe('paused');
    p.tick(5);
    expect(p.timeSec).toBe(1.5);
    p.play();
    p.tick(0.5);
    expect(p.timeSec).toBe(2);
  });

  it('stops at the end, or loops', () => {
    const p = make();
    p.play();
    p.tick(12);
    expect(p.timeSec).toBe(10);
    expect(p.state).toBe('paused');
    p.play();
    expect(p.timeSec).toBe(0);
    p.loop = true;
    p.tick(12);
    expect(p.timeSec).toBeCloseTo(2);
    expect(p.state).toBe('playing');
  });

  it('plays backward toward 0', () => {
    const p = make();
    p.seek(3);
    p.playBackward();
    p.tick(1);
    expect(p.timeSec).toBe(2);
    p.tick(5);
    expect(p.timeSec).toBe(0);
    expect(p.state).toBe('paused');
    p.playBackward();
    expect(p.timeSec).toBe(10);
  });

  it('stop returns to 0; rewind and forward jump to the ends', () => {
    const p = make();
    p.seek(4);
    p.stop();
    expect([p.state, p.timeSec]).toEqual(['stopped', 0]);
    p.forward();
    expect(p.timeSec).toBe(10);
    p.rewind();
    expect(p.timeSec).toBe(0);
  });

  it('seeking or jumping to the end while stopped does not pause (the Pause button stays dark)', () => {
    const p = make();
    p.seek(4);
    expect([p.state, p.timeSec]).toEqual(['stopped', 4]);
    p.forward();
    expect([p.state, p.timeSec]).toEqual(['stopped', 10]);
    p.seek(2);
    p.play();
    p.tick(1);
    expect([p.state, p.timeSec]).toEqual(['playing', 3]);
    p.pause();
    p.seek(5);
    expect(p.state).toBe('paused');
  });

  it('seek clamps to the scene', () => {
    const p = make();
    p.seek(-3);
    expect(p.timeSec).toBe(0);
    p.seek(99);
    expect(p.timeSec).toBe(10);
  });
});
