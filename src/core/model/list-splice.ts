// Where two object lists differ, as one splice: the records are immutable, so an edit keeps every
// other object's record (the same pointer) and adding, deleting or undoing one object changes a
// run of one. Everything that follows the document (the prepared motion, the poses, the path
// buffers, the autosave) then works on that run instead of on the whole scene.

export interface ListSplice {
  /** Leading places where both lists hold the same record. */
  readonly head: number;
  /** Trailing places where both lists hold the same record (not overlapping head). */
  readonly tail: number;
  /** Records of `before` replaced: before[head, head + removed). */
  readonly removed: number;
  /** Records of `after` put in their place: after[head, head + inserted). */
  readonly inserted: number;
}

/** The smallest single run that turns `before` into `after` (pointer comparisons only). */
export function listSplice<T>(before: readonly T[], after: readonly T[]): ListSplice {
  const m = before.length, n = after.length, min = Math.min(m, n);
  let head = 0;
  while (head < min && before[head] === after[head]) head++;
  let tail = 0;
  while (tail < min - head && before[m - 1 - tail] === after[n - 1 - tail]) tail++;
  return { head, tail, removed: m - head - tail, inserted: n - head - tail };
}
