import { describe, expect, it } from 'vitest';
import type { ObjectId } from '../core/model/types.ts';
import type { SessionChanges } from '../viewport/view-session.ts';
import { Session } from './session.ts';

const id = (s: string) => s as ObjectId;

function session() {
  const s = new Session(() => 10);
  const heard: SessionChanges[] = [];
  s.subscribe((c) => heard.push(c));
  return { s, heard };
}

describe('Session', () => {
  it('tells every subscriber once per change, and nothing when nothing changed', () => {
    const { s, heard } = session();
    s.select(id('a'), 0, 2);
    s.select(id('a'), 0, 2);
    s.setToolMode('rotate');
    s.setToolMode('rotate');
    s.setShowKeyframes('all');
    expect(heard).toEqual([{ selection: true }, { toolMode: true }, { showKeyframes: true }]);
  });

  it("keeps the video export's size, 1280 × 720 until one is chosen, with one notice per change", () => {
    const { s, heard } = session();
    expect(s.exportSize).toEqual({ width: 1280, height: 720 });
    s.setExportSize(640, 640);
    s.setExportSize(640, 640);
    expect(s.exportSize).toEqual({ width: 640, height: 640 });
    expect(heard).toEqual([{ exportSize: true }]);
  });

  it('holds the selection as object ids and {object, key} pairs', () => {
    const { s } = session();
    s.select(id('cube-1'), 3, 1);
    expect(s.selection).toEqual({ objects: ['cube-1'], keys: [{ object: 'cube-1', key: 1 }] });
    expect([s.selectedId, s.selectedIndex, s.currentKey]).toEqual(['cube-1', 3, 1]);
    s.setKey(2);
    expect(s.selection.keys).toEqual([{ object: 'cube-1', key: 2 }]);
    s.select(undefined, 5, 4);
    expect(s.selection).toEqual({ objects: [], keys: [] });
    expect([s.selectedIndex, s.currentKey]).toEqual([-1, 0]);
  });

  it('holds several objects and keys; the current key comes first, duplicates go, one notice', () => {
    const { s, heard } = session();
    s.selectMany([id('a'), id('b'), id('a')], [{ object: id('b'), key: 2 }, { object: id('b'), key: 2 }], 4, 1);
    expect(s.selection).toEqual({ objects: ['a', 'b'], keys: [{ object: 'a', key: 1 }, { object: 'b', key: 2 }] });
    expect([s.selectedId, s.selectedIndex, s.currentKey, s.many]).toEqual(['a', 4, 1, true]);
    s.selectMany([id('a'), id('b')], [{ object: id('b'), key: 2 }], 4, 1);
    expect(heard).toEqual([{ selection: true }]);
    // Another current key keeps the rest; select() makes it one object again.
    s.setKey(3);
    expect(s.selection.keys).toEqual([{ object: 'a', key: 3 }, { object: 'b', key: 2 }]);
    s.select(id('a'), 4, 3);
    expect(s.selection).toEqual({ objects: ['a'], keys: [{ object: 'a', key: 3 }] });
    expect(s.many).toBe(false);
  });

  it('a batch is one notice with all its changes', () => {
    const { s, heard } = session();
    const r = s.batch(() => {
      s.select(id('a'), 0, 0);
      s.batch(() => s.setKey(1));
      s.setWireframe(true);
      s.player.seek(3);
      s.playerChanged();
      return 7;
    });
    expect(r).toBe(7);
    expect(heard).toEqual([{ selection: true, wireframe: true, time: true, player: true }]);
  });

  it('a batch that changes nothing tells nobody', () => {
    const { s, heard } = session();
    s.batch(() => s.setToolMode('translate'));
    expect(heard).toEqual([]);
  });

  it('whenSettled runs at once outside a batch, and once at the end of one however often asked', () => {
    const { s } = session();
    let runs = 0;
    const fn = () => runs++;
    s.whenSettled(fn);
    expect(runs).toBe(1);
    s.batch(() => {
      s.whenSettled(fn);
      s.whenSettled(fn);
      expect(runs).toBe(1);
    });
    expect(runs).toBe(2);
  });

  it('what subscribers ask for when told of a batch waits until they all heard it', () => {
    const s = new Session(() => 10);
    const order: string[] = [];
    const draw = () => order.push('draw');
    s.subscribe(() => { order.push('first heard'); s.whenSettled(draw); });
    s.subscribe(() => order.push('second heard'));
    s.batch(() => { s.whenSettled(draw); s.setFrameTicks(true); });
    expect(order).toEqual(['first heard', 'second heard', 'draw']);
  });

  it('still tells the subscribers when the batch throws', () => {
    const { s, heard } = session();
    expect(() => s.batch(() => { s.setWireframe(true); throw new Error('x'); })).toThrow('x');
    expect(heard).toEqual([{ wireframe: true }]);
    s.setWireframe(false);
    expect(heard).toHaveLength(2);
  });

  it('unsubscribes', () => {
    const { s } = session();
    let n = 0;
    const off = s.subscribe(() => n++);
    s.setCameraBelowGround(true);
    off();
    s.setCameraBelowGround(false);
    expect(n).toBe(1);
  });
});
