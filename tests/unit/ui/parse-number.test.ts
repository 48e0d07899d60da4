import { describe, expect, it } from 'vitest';
import {
  formatFixed,
  formatTrimmed,
  parseNumberExpression,
  parseNumberInput,
} from '../../../src/ui/kit/parse-number.ts';

describe('parseNumberExpression', () => {
  it('reads plain numbers', () => {
    expect(parseNumberExpression('1.5')).toBe(1.5);
    expect(parseNumberExpression('-2')).toBe(-2);
    expect(parseNumberExpression(' .5 ')).toBe(0.5);
    expect(parseNumberExpression('1e-3')).toBe(0.001);
    expect(parseNumberExpression('3.')).toBe(3);
  });

  it('evaluates simple arithmetic with precedence and parentheses', () => {
    expect(parseNumberExpression('1+2')).toBe(3);
    expect(parseNumberExpression('1 + 2 * 3')).toBe(7);
    expect(parseNumberExpression('(1+2)*3')).toBe(9);
    expect(parseNumberExpression('90/4')).toBe(22.5);
    expect(parseNumberExpression('-(2*3)')).toBe(-6);
    expect(parseNumberExpression('2--1')).toBe(3);
  });

  it('rejects anything else', () => {
    for (const text of [
      '',
      ' ',
      'abc',
      '1,5',
      '1..2',
      '(1+2',
      '1+',
      '2*',
      '1/0',
      'NaN',
      '0x10',
      '1 2',
    ]) {
      expect(parseNumberExpression(text), text).toBeNaN();
    }
  });
});

describe('formatting', () => {
  it('shows exactly the decimals asked for, never -0', () => {
    expect(formatFixed(1.25, 3)).toBe('1.250');
    expect(formatFixed(-0.0001, 3)).toBe('0.000');
    expect(formatFixed(-0, 0)).toBe('0');
    expect(formatFixed(-1.5, 1)).toBe('-1.5');
  });

  it('trims trailing zeros', () => {
    expect(formatTrimmed(30, 3)).toBe('30');
    expect(formatTrimmed(29.97, 3)).toBe('29.97');
    expect(formatTrimmed(100, 2)).toBe('100');
    expect(formatTrimmed(1.5, 2)).toBe('1.5');
  });
});

describe('parseNumberInput', () => {
  it('gives the value, or the one reason every field shows', () => {
    expect(parseNumberInput('2+3')).toEqual({ ok: true, value: 5 });
    expect(parseNumberInput(' -1.5e2 ')).toEqual({ ok: true, value: -150 });
    expect(parseNumberInput('')).toEqual({ ok: false, problem: 'Enter a number' });
    expect(parseNumberInput('   ')).toEqual({ ok: false, problem: 'Enter a number' });
    expect(parseNumberInput('abc')).toEqual({ ok: false, problem: '“abc” is not a number' });
    expect(parseNumberInput('1,5')).toEqual({
      ok: false,
      problem: '“1,5” is not a number: use a point for decimals (1.5)',
    });
    expect(parseNumberInput('1e400')).toEqual({ ok: false, problem: '“1e400” is too large' });
    expect(parseNumberInput('-1/0')).toEqual({ ok: false, problem: '“-1/0” is too large' });
  });
});
