import { describe, expect, it } from 'vitest';
import { locateJsonError } from './json-error.ts';

const at = (text: string) => {
  const e = locateJsonError(text);
  return e === null ? null : `${e.line}:${e.column} ${e.message}`;
};

describe('locateJsonError', () => {
  it('accepts valid JSON', () => {
    for (const t of ['{}', '[]', ' 1 ', '-0.5e+3', '"a\\u00e9\\n"', '{"a":[true,false,null,{}]}', '\n\t[1 , 2]\r\n']) {
      expect(at(t)).toBeNull();
    }
  });

  it('names the place and the problem', () => {
    expect(at('')).toBe('1:1 the text is empty');
    expect(at('{\n  "a": 1\n  "b": 2\n}')).toBe('3:3 expected "," or "}" but found a string (a missing comma?)');
    expect(at('[1, 2,]')).toBe('1:7 unexpected "]": a value is missing (a trailing comma?)');
    expect(at('{"a": 1,}')).toBe('1:9 expected a property name in double quotes but found "}" (a trailing comma?)');
    expect(at('{"a":}')).toBe('1:6 unexpected "}": a value is missing');
    expect(at("{'a': 1}")).toBe('1:2 expected a property name in double quotes but found "\'" (JSON needs double quotes)');
    expect(at('{"a" 1}')).toBe('1:6 expected ":" after the property name but found "1"');
    expect(at('[NaN]')).toBe('1:2 unexpected "NaN"');
    expect(at('[01]')).toBe('1:2 bad number "01"');
    expect(at('[1.]')).toBe('1:2 bad number "1."');
    expect(at('["a\nb"]')).toBe('1:4 control character in a string (write it as an escape such as \\n)');
    expect(at('["\\x"]')).toBe('1:3 bad escape "\\x"');
    expect(at('["\\\n"]')).toBe('1:3 bad escape a backslash before a control character');
    expect(at('["\\u12"]')).toBe('1:3 bad \\u escape: needs 4 hex digits');
    expect(at('\n\n  "abc')).toBe('3:3 this string is never closed');
    expect(at('{"a": [1, 2')).toBe('1:12 unexpected end of text; "]" is missing');
    expect(at('{"a": 1')).toBe('1:8 unexpected end of text; "}" is missing');
    expect(at('{"a":')).toBe('1:6 unexpected end of text; a value is missing');
    expect(at('{')).toBe('1:2 unexpected end of text; a property name is missing');
    expect(at('[1] [2]')).toBe('1:5 unexpected "[" after the end of the value');
    expect(at('\uFEFF{}')).toBe('1:1 unexpected "\uFEFF"');
  });

  it('does not overflow on deep nesting', () => {
    expect(at('['.repeat(200_000))).toBe(`1:200001 unexpected end of text; a value is missing`);
    expect(at(`${'['.repeat(200_000)}${']'.repeat(200_000)}`)).toBeNull();
  });
});
