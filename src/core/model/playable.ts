// The editor's invariant for edits (DocumentStore): every object it holds can be played, baked and
// exported, as every file it opens can. A message refuses the edit and is shown beside the field.
import { objectTooLongSec, overLimitText } from './duration-limit.ts';
import { isClosed } from '../path/closed-keys.ts';
import { listSplice, type ListSplice } from './list-splice.ts';
import { pinnedTiming } from './pin-check.ts';
import { neverEndingSegment, standstillProblem } from './standstill.ts';
import type { SceneObject } from './types.ts';

/**
 * A message for the first changed object that could never arrive, has a pinned key it cannot reach
 * in time, or lasts too long; undefined when all is well.
 */
export function playabilityProblem(all: readonly SceneObject[], allPrevious: readonly SceneObject[], known?: ListSplice): string | undefined {
  // Only the run where the lists differ can hold a changed record (a deleted object shifts the
  // rest, which a place-by-place comparison would take for 100,000 changes). Every check below
  // (standstill, pins, duration) looks at one object's own keys only, so the records outside the
  // run, the very ones checked when they were made, need no second look. The store knows the run
  // from its changes (`known`), which spares a pass over 100,000 objects per edit.
  const { head, removed, inserted } = known ?? listSplice(allPrevious, all);
  const objects = all.slice(head, head + inserted);
  const previous = removed === inserted ? allPrevious.slice(head, head + removed) : [];
  const standstill = standstillProblem(objects, previous);
  if (standstill !== undefined) return standstill;
  for (let i = 0; i < objects.length; i++) {
    const o = objects[i]!;
    if (o === previous[i] || neverEndingSegment(o.keyframes, isClosed(o)) >= 0) continue;
    const problem = pinnedTiming(o)?.problem;
    // Keys counted from 1, as the keyframe window numbers them (the located file paths count from 0).
    if (problem !== undefined) return `Key ${problem.key + 1} of ${o.name} ${problem.message}.`;
    const sec = objectTooLongSec(o);
    if (sec !== undefined) return `${o.name} would last ${overLimitText(sec)}.`;
  }
  return undefined;
}
