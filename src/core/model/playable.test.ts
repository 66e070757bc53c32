import { describe, expect, it } from 'vitest';
import { key, makeObject } from '../../../test-support/arbitraries.ts';
import { playabilityProblem } from './playable.ts';
import type { Keyframe, SceneObject } from './types.ts';

const line = (name: string, xs: number[], extra: Partial<Keyframe>[] = []): SceneObject =>
  ({ ...makeObject(xs.map((x, i) => key([x, 0, 0], extra[i] ?? {})), 'linear', 'euler', name), name });
// Key 5 (keyframes[4]) is pinned at 3 s, but 3,420 units at the default speed take 3.42 s at least.
const refused = (name: string) => line(name, [0, 1000, 2000, 3000, 3420], [{}, {}, {}, {}, { time: 3 }]);
const message = (name: string) => `Key 5 of ${name} cannot be reached by 3.00 s, the earliest possible is 3.42 s.`;

describe('playabilityProblem looks at the run of objects that changed', () => {
  const scene = Array.from({ length: 50 }, (_, i) => line(`o${i}`, [0, 10, 20], [{}, { time: 3 }]));

  it('lets through edits that keep every object playable, a delete among them', () => {
    expect(playabilityProblem(scene, scene)).toBeUndefined();
    expect(playabilityProblem(scene.filter((_, i) => i !== 7), scene)).toBeUndefined();
    expect(playabilityProblem([...scene.slice(0, 20), line('n', [0, 5]), ...scene.slice(20)], scene)).toBeUndefined();
  });

  it('refuses a pin that cannot be met, whether the object is added, edited in place, or edited in the same change as a delete', () => {
    expect(playabilityProblem([...scene.slice(0, 25), refused('added'), ...scene.slice(25)], scene)).toBe(message('added'));
    expect(playabilityProblem(scene.map((o, i) => (i === 30 ? refused('o30') : o)), scene)).toBe(message('o30'));
    // One change deletes object 3 and breaks object 40: the run from 3 to 40 holds both.
    const both = scene.filter((_, i) => i !== 3).map((o) => (o.id === 'o40' ? refused('o40') : o));
    expect(playabilityProblem(both, scene)).toBe(message('o40'));
    // Moved objects (a reorder) and a broken one among them.
    const moved = [scene[10]!, ...scene.slice(0, 10), refused('o11'), ...scene.slice(12)];
    expect(playabilityProblem(moved, scene)).toBe(message('o11'));
  });
});
