// The duplicate-key scan against a reference: random JSON written by hand, with keys that may
// repeat (some written with escapes), strings full of quotes, braces and backslashes, and
// whitespace and line breaks between tokens. The scan must find exactly the repeats, each with
// the path of its object and its line.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { findDuplicateKeys } from './duplicate-keys.ts';
import { joinPath } from './errors.ts';

type Node = { kind: 'object'; pairs: [string, boolean, Node][] } | { kind: 'array'; items: Node[] } | { kind: 'leaf'; value: unknown };

const { node } = fc.letrec<{ node: Node }>((tie) => ({
  node: fc.oneof({ depthSize: 'small', withCrossShrink: true },
    fc.oneof(fc.string(), fc.constantFrom('"', '\\', '{"a":1}', '\\"', '\n'), fc.integer(), fc.double({ noNaN: true, noDefaultInfinity: true }), fc.boolean(), fc.constant(null))
      .map((value): Node => ({ kind: 'leaf', value })),
    fc.array(fc.tuple(fc.constantFrom('a', 'b', 'c', 'name', 'x y', '"', '\\'), fc.boolean(), tie('node')), { maxLength: 6 })
      .map((pairs): Node => ({ kind: 'object', pairs })),
    fc.array(tie('node'), { maxLength: 4 }).map((items): Node => ({ kind: 'array', items })),
  ),
}));

const escaped = (key: string) => `"${[...key].map((c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`).join('')}"`;

/** The text, and the duplicates a correct scan reports: path and line of each. */
function write(root: Node, gap: string): { text: string; expected: { path: string; line: number }[] } {
  const expected: { path: string; line: number }[] = [];
  let text = '';
  const lines = () => text.split('\n').length;
  const walk = (n: Node, path: string) => {
    if (n.kind === 'leaf') { text += JSON.stringify(n.value); return; }
    if (n.kind === 'array') {
      text += '[';
      n.items.forEach((item, i) => { if (i > 0) text += `,${gap}`; walk(item, joinPath(path, i)); });
      text += ']';
      return;
    }
    text += `{${gap}`;
    const seen = new Set<string>();
    n.pairs.forEach(([key, escape, value], i) => {
      if (i > 0) text += `,${gap}`;
      if (seen.has(key)) expected.push({ path, line: lines() });
      seen.add(key);
      text += `${escape ? escaped(key) : JSON.stringify(key)}${gap}:${gap}`;
      walk(value, joinPath(path, key));
    });
    text += `${gap}}`;
  };
  walk(root, '');
  return { text, expected };
}

describe('findDuplicateKeys', () => {
  it('finds exactly the repeated keys, with the path of their object and their line', () => {
    fc.assert(fc.property(node, fc.constantFrom('', ' ', '\n', ' \n\t'), (root, gap) => {
      const { text, expected } = write(root, gap);
      JSON.parse(text); // the scan is only ever given valid JSON
      const found: { path: string; line: number }[] = [];
      const count = findDuplicateKeys(text, (d) => found.push({ path: d.path, line: d.line }));
      expect(found).toEqual(expected);
      expect(count).toBe(expected.length);
    }), { numRuns: 1000 });
  });
});
