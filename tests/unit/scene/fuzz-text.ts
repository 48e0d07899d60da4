// Text mutations of the scene-loader fuzzers (fuzz.test.ts), applied to the
// written document: truncation, insertions of characters that break parsers,
// deleted and duplicated ranges, a tab in the indentation.

import fc from 'fast-check';

export type TextOpKind =
  | 'truncate'
  | 'insert'
  | 'delete'
  | 'duplicate'
  | 'replace'
  | 'prefix'
  | 'tabify';

export interface TextOp {
  kind: TextOpKind;
  /** Position as a fraction of the text length, in millionths. */
  at: number;
  /** Length of the range for delete / duplicate / replace. */
  length: number;
  text: string;
}

const PPM = 1_000_000;

export function applyTextOp(source: string, op: TextOp): string {
  const at = Math.floor((op.at / PPM) * source.length);
  const end = Math.min(source.length, at + op.length);
  switch (op.kind) {
    case 'truncate':
      return source.slice(0, at);
    case 'insert':
      return source.slice(0, at) + op.text + source.slice(at);
    case 'delete':
      return source.slice(0, at) + source.slice(end);
    case 'duplicate':
      return source.slice(0, end) + source.slice(at, end) + source.slice(end);
    case 'replace':
      return source.slice(0, at) + op.text + source.slice(end);
    case 'prefix':
      return op.text + source;
    case 'tabify': {
      // The indentation of the line at `at` starts with a tab instead of a space.
      const lineStart = source.lastIndexOf('\n', at - 1) + 1;
      const indent = /^[ ]+/.exec(source.slice(lineStart, lineStart + 200));
      if (indent === null) return source;
      return `${source.slice(0, lineStart)}\t${source.slice(lineStart + 1)}`;
    }
  }
}

/** Characters that break parsers: controls, quotes, brackets, BOM, lone surrogates, separators. */
export const NASTY_CHARS = [
  '\u0000',
  '\u0001',
  '\u0007',
  '\b',
  '\t',
  '\n',
  '\r',
  '\u000b',
  '\u001b',
  '\u007f',
  '\u0085',
  '\u00a0',
  '\u2028',
  '\u2029',
  '\ufeff',
  '\ufffd',
  '\ufffe',
  '\ud800',
  '\udfff',
  '\ud83d\ude00',
  ' ',
  '"',
  "'",
  '`',
  '\\',
  '/',
  '{',
  '}',
  '[',
  ']',
  ',',
  ':',
  '-',
  '#',
  '&',
  '*',
  '!',
  '|',
  '>',
  '%',
  '@',
  '?',
  '=',
  '0',
  '9',
  'e',
  '.',
];

export function textOpArb(snippets: fc.Arbitrary<string>): fc.Arbitrary<TextOp> {
  const inserted = fc.oneof(
    fc.constantFrom(...NASTY_CHARS),
    fc.string({ unit: 'binary', maxLength: 4 }),
    fc.integer({ min: 0, max: 0xffff }).map((code) => String.fromCharCode(code)),
    snippets,
  );
  return fc.record({
    kind: fc.constantFrom<TextOpKind>(
      'truncate',
      'insert',
      'insert',
      'delete',
      'duplicate',
      'replace',
      'prefix',
      'tabify',
    ),
    at: fc.nat(PPM),
    length: fc.oneof(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 1, max: 400 })),
    text: inserted,
  });
}
