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

/** One primitive list change, as the document store records them (core/edit/history.ts). */
export interface IndexedChange {
  readonly kind: 'insert' | 'remove' | 'update' | 'meta';
  readonly index?: number;
}

/**
 * The run that changes `changes` make to a list of `length` records, applied in order, without
 * looking at the list: a place before every change's index is never touched or moved, and a
 * place after every change's index keeps its distance from the end. So an edit of one object at
 * 100,000 costs the same as at 100. Not always the smallest run (a record put back where it was
 * still counts), but every place outside it holds the same record in both lists.
 */
export function spliceOfChanges(changes: readonly IndexedChange[], length: number): ListSplice {
  let head = length, tail = length, n = length;
  for (const c of changes) {
    if (c.kind === 'meta' || c.index === undefined) continue;
    const i = c.index;
    head = Math.min(head, i);
    if (c.kind === 'insert') {
      tail = Math.min(tail, n - i);
      n++;
    } else {
      tail = Math.min(tail, n - 1 - i);
      if (c.kind === 'remove') n--;
    }
  }
  head = Math.min(head, n, length);
  tail = Math.min(tail, n - head, length - head);
  return { head, tail, removed: length - head - tail, inserted: n - head - tail };
}

/**
 * Splices `a` (base → x) and `b` (base → y) of one base list: the run that turns x into y (a
 * gesture's previous move into its next). A place outside both runs holds the base's record in
 * x and in y. A run of nothing (x or y is the base) leaves the other's run as it is.
 */
export function spliceBetween(a: ListSplice, b: ListSplice): ListSplice {
  const x = a.head + a.inserted + a.tail, y = b.head + b.inserted + b.tail;
  if (a.removed === 0 && a.inserted === 0) return b;
  if (b.removed === 0 && b.inserted === 0) return { head: a.head, tail: a.tail, removed: a.inserted, inserted: a.removed };
  const head = Math.min(a.head, b.head), tail = Math.min(a.tail, b.tail);
  return { head, tail, removed: x - head - tail, inserted: y - head - tail };
}

/**
 * Splices one after the other: `a` (x → y), then `b` (y → z); the run that turns x into z. A
 * place outside both runs holds the same record in x, y and z.
 */
export function spliceThen(a: ListSplice, b: ListSplice): ListSplice {
  if (a.removed === 0 && a.inserted === 0) return b;
  if (b.removed === 0 && b.inserted === 0) return a;
  const x = a.head + a.removed + a.tail, z = b.head + b.inserted + b.tail;
  const head = Math.min(a.head, b.head), tail = Math.min(a.tail, b.tail);
  return { head, tail, removed: x - head - tail, inserted: z - head - tail };
}
