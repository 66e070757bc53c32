import { describe, expect, it } from 'vitest';
import { createObject, defaultKeyframe } from '../core/model/factory.ts';
import type { SceneObject } from '../core/model/types.ts';
import { MAX_TARGET_OPTIONS, targetMatches } from './target-choice.ts';

const objects: SceneObject[] = Array.from({ length: 100_000 }, (_, i) => createObject('sphere', `ball-${i + 1}`, `Ball ${i + 1}`, [defaultKeyframe([0, 0, 0])]));

describe('targetMatches (the look-at Target list)', () => {
  it('lists at most 200 of 100,000 objects, and says how many matched in all', () => {
    const all = targetMatches(objects, '', undefined, undefined);
    expect(all.indices.length).toBe(MAX_TARGET_OPTIONS);
    expect(MAX_TARGET_OPTIONS).toBe(200);
    expect(all.total).toBe(100_000);
    expect(all.indices.slice(0, 3)).toEqual([0, 1, 2]);
  });

  it('finds part of a name or an id, whatever the case', () => {
    expect(targetMatches(objects, 'BALL 4321', undefined, undefined)).toEqual({ indices: [4320, 43209, 43210, 43211, 43212, 43213, 43214, 43215, 43216, 43217, 43218], total: 11 });
    expect(targetMatches(objects, 'ball-99999', undefined, undefined)).toEqual({ indices: [99998], total: 1 });
    expect(targetMatches(objects, '  ball 100000 ', undefined, undefined)).toEqual({ indices: [99999], total: 1 });
    expect(targetMatches(objects, 'cube', undefined, undefined)).toEqual({ indices: [], total: 0 });
  });

  it('leaves out the object itself unless it is already its own target', () => {
    expect(targetMatches(objects, 'ball 1', 'ball-1', undefined, 3).indices).toEqual([9, 10, 11]);
    expect(targetMatches(objects, 'ball 1', 'ball-1', 'ball-1', 3).indices).toEqual([0, 9, 10]);
  });
});
