// Reading and writing the numbers users type into fields.
//
// Input is lenient in the way Blender's fields are: "1.5", "-2", ".5", "1e-3"
// and simple arithmetic ("1+2", "90/4", "-(2*3)") are accepted. A comma is
// not a decimal separator here: "1,5" is rejected rather than guessed at.

/** The value of `text` as a number, or NaN when it is not a number or a simple arithmetic expression. */
export function parseNumberExpression(text: string): number {
  const parser = new ExpressionParser(text);
  const value = parser.parse();
  return Number.isFinite(value) ? value : Number.NaN;
}

/** What a field makes of typed text: a finite number, or why it is not one (a sentence for the user). */
export type ParsedInput = { ok: true; value: number } | { ok: false; problem: string };

/**
 * Reads typed text for a number field. The reasons are the same for every
 * field: empty, a comma used as the decimal separator, too large to represent
 * (1e400, 1/0), or not a number / arithmetic at all.
 */
export function parseNumberInput(text: string): ParsedInput {
  const trimmed = text.trim();
  if (trimmed === '') return { ok: false, problem: 'Enter a number' };
  const value = new ExpressionParser(text).parse();
  if (Number.isFinite(value)) return { ok: true, value };
  const quoted = trimmed.length > 24 ? `${trimmed.slice(0, 24)}…` : trimmed;
  if (/^[-+]?\d*,\d+$/.test(trimmed)) {
    return {
      ok: false,
      problem: `“${quoted}” is not a number: use a point for decimals (${trimmed.replace(',', '.')})`,
    };
  }
  if (value === Number.POSITIVE_INFINITY || value === Number.NEGATIVE_INFINITY) {
    return { ok: false, problem: `“${quoted}” is too large` };
  }
  return { ok: false, problem: `“${quoted}” is not a number` };
}

/** `value` with exactly `decimals` decimals; never "-0.000". */
export function formatFixed(value: number, decimals: number): string {
  const text = value.toFixed(decimals);
  // toFixed keeps the sign of tiny negatives ("-0.000"): a field should read 0.
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** `value` with up to `decimals` decimals, trailing zeros trimmed ("30", "29.97"). */
export function formatTrimmed(value: number, decimals: number): string {
  const text = formatFixed(value, decimals);
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}

// Recursive descent over: expr = term (('+' | '-') term)*;
// term = unary (('*' | '/') unary)*; unary = ('+' | '-') unary | atom;
// atom = number | '(' expr ')'. Any leftover character makes the whole input NaN.
const NUMBER = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/;

class ExpressionParser {
  #pos = 0;

  readonly #text: string;

  constructor(text: string) {
    this.#text = text;
  }

  parse(): number {
    if (this.#text.trim() === '') return Number.NaN;
    const value = this.#expr();
    this.#skipSpace();
    return this.#pos === this.#text.length ? value : Number.NaN;
  }

  #expr(): number {
    let value = this.#term();
    for (;;) {
      const op = this.#peek();
      if (op !== '+' && op !== '-') return value;
      this.#pos++;
      const rhs = this.#term();
      value = op === '+' ? value + rhs : value - rhs;
    }
  }

  #term(): number {
    let value = this.#unary();
    for (;;) {
      const op = this.#peek();
      if (op !== '*' && op !== '/') return value;
      this.#pos++;
      const rhs = this.#unary();
      value = op === '*' ? value * rhs : value / rhs;
    }
  }

  #unary(): number {
    const op = this.#peek();
    if (op === '-' || op === '+') {
      this.#pos++;
      const value = this.#unary();
      return op === '-' ? -value : value;
    }
    return this.#atom();
  }

  #atom(): number {
    if (this.#peek() === '(') {
      this.#pos++;
      const value = this.#expr();
      if (this.#peek() !== ')') return Number.NaN;
      this.#pos++;
      return value;
    }
    const match = NUMBER.exec(this.#text.slice(this.#pos));
    if (match === null) {
      // Make parse() fail: nothing sensible can follow.
      this.#pos = this.#text.length + 1;
      return Number.NaN;
    }
    this.#pos += match[0].length;
    return Number(match[0]);
  }

  /** The next non-space character (consumes the spaces). */
  #peek(): string | undefined {
    this.#skipSpace();
    return this.#text[this.#pos];
  }

  #skipSpace(): void {
    while (this.#text[this.#pos] === ' ' || this.#text[this.#pos] === '\t') this.#pos++;
  }
}
