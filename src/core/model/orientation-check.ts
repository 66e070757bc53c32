// Version 2's orientation rules that the schema cannot say (issue 12 §4): a look-at target that
// names an object must name one of this file, look-at needs a target, and the up axis must not
// lie along the forward axis. Checked on the raw JSON after the migrations, next to the schema's
// own errors, so every problem is listed at once.
import { isPlainObject, Report } from './check-fields.ts';
import { describeValue } from './errors.ts';

const AXIS_LETTER = /^[+-]([xyz])$/;

/**
 * `objects` are the file's from index `base` on; `ids`: the object ids of the file that look-at
 * targets name (validate.ts objectContext); undefined: those are checked later, once every chunk
 * of the file is known (ObjectContext.targetsLater).
 */
export function checkOrientations(objects: readonly unknown[], base: number, ids: ReadonlySet<string> | undefined, r: Report): void {
  objects.forEach((o: unknown, oi) => {
    const i = base + oi;
    if (!isPlainObject(o) || !isPlainObject(o['orientation'])) return;
    const or = o['orientation'];
    const at = `objects[${i}].orientation`;
    const target = or['target'];
    if (typeof target === 'string' && target !== '' && ids !== undefined && !ids.has(target)) {
      r.add(`${at}.target`, `no object with id ${describeValue(target)}`);
    }
    if (or['mode'] === 'look-at' && target === undefined) {
      r.add(`${at}.target`, 'is missing (look-at needs an object id or a point [x, y, z])');
    }
    // Cameras always look along -z with +y up: their axes in the file are not used.
    if (o['type'] === 'camera') return;
    const forward = typeof or['forward'] === 'string' ? or['forward'] : '+x';
    const up = typeof or['up'] === 'string' ? or['up'] : '+y';
    const f = AXIS_LETTER.exec(forward), u = AXIS_LETTER.exec(up);
    if (f !== null && u !== null && f[1] === u[1]) {
      r.add(`${at}.up`, `must not lie along the forward axis (got ${describeValue(up)} with forward ${describeValue(forward)})`);
    }
  });
}
