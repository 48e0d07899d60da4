// Where a text stops being JSON, for the "malformed JSON at line L, column C"
// message of parseScene (format.ts). JSON.parse does not always say: V8's
// "Unexpected token 'N', …" errors and Safari's carry no position. Only run
// after JSON.parse has failed.

/** A JSON number (RFC 8259 §6), matched at lastIndex. */
const NUMBER = /-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?/y;
const ESCAPE = /["\\/bfnrt]/;
const HEX4 = /^[0-9A-Fa-f]{4}$/;
const LITERALS = ['true', 'false', 'null'];

/**
 * Offset of the first character at which `text` stops being a single JSON
 * value, or `text.length` when it ends too early. Linear and iterative (a
 * 100 000-deep text is no problem).
 */
export function jsonErrorOffset(text: string): number {
  const n = text.length;
  /** The open containers, innermost last: '{' or '['. */
  const open: string[] = [];
  let i = 0;
  const skipSpace = () => {
    while (i < n && (text[i] === ' ' || text[i] === '\t' || text[i] === '\n' || text[i] === '\r')) {
      i += 1;
    }
  };
  /** Reads a string at i; false (i at the bad character, or n) if it is not one. */
  const readString = (): boolean => {
    if (text[i] !== '"') return false;
    i += 1;
    while (i < n) {
      const c = text[i];
      if (c === '"') {
        i += 1;
        return true;
      }
      if (c < ' ') return false;
      if (c === '\\') {
        const e = text[i + 1];
        if (e === 'u' && HEX4.test(text.slice(i + 2, i + 6))) i += 6;
        else if (e !== undefined && e !== 'u' && ESCAPE.test(e)) i += 2;
        else {
          i += 1; // at the bad escape (or the end)
          return false;
        }
      } else i += 1;
    }
    return false;
  };
  /** Reads `"key":` at i (after `{` or a `,` in an object). */
  const readKey = (): boolean => {
    skipSpace();
    if (!readString()) return false;
    skipSpace();
    if (text[i] !== ':') return false;
    i += 1;
    return true;
  };

  for (;;) {
    // A value.
    skipSpace();
    if (i >= n) return n;
    const c = text[i];
    if (c === '{' || c === '[') {
      i += 1;
      skipSpace();
      if (text[i] === (c === '{' ? '}' : ']')) i += 1;
      else {
        open.push(c);
        if (c === '{' && !readKey()) return i;
        continue;
      }
    } else if (c === '"') {
      if (!readString()) return i;
    } else if (c === '-' || (c >= '0' && c <= '9')) {
      NUMBER.lastIndex = i;
      if (!NUMBER.test(text)) return c === '-' ? i + 1 : i;
      i = NUMBER.lastIndex;
    } else {
      const word = LITERALS.find((w) => text.startsWith(w, i));
      // `tru` at the very end is a text that ends too early, not a bad character.
      if (word === undefined) return LITERALS.some((w) => w.startsWith(text.slice(i))) ? n : i;
      i += word.length;
    }
    // What may follow a value: a comma, the end of its container, or the end of the text.
    for (;;) {
      skipSpace();
      const top = open.at(-1);
      if (top === undefined || i >= n) return Math.min(i, n);
      if (text[i] === (top === '{' ? '}' : ']')) {
        open.pop();
        i += 1;
        continue;
      }
      if (text[i] !== ',') return i;
      i += 1;
      if (top === '{' && !readKey()) return i;
      break;
    }
  }
}
