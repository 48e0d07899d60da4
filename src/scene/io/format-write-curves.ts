// Writing a key's `curves` (format v2) compactly: absent fields omitted, each
// channel on one line when it fits, laid out exactly as the repository's
// formatter (Biome, following Prettier) prints it, so that a saved file is
// already formatted — the samples in scenes/ are canonical writer output and
// lint-clean at once. The formatter's rules used here: 100 columns; an object
// fits as `{ "a": 1, "b": 2 }` or breaks one member per line (and stays broken,
// so the `curves` object itself is always written broken); an array of objects
// likewise; a number array that does not fit is "filled": as many numbers per
// line as fit. A group fits when it does on its line up to the next possible
// break, i.e. with the comma after it.

import type { DeepReadonly, ReadonlyKey } from '../model/readonly.ts';
import type { ChannelCurve } from '../model/types.ts';
import { CHANNEL_FIELDS, num, text, vector } from './format-write-json.ts';

/** The formatter's line width (biome.json `lineWidth`). */
const LINE_WIDTH = 100;

/** A JSON value to lay out: a string, a number array, an object, or an array of objects. */
type Doc =
  | { kind: 'text'; flat: string }
  | { kind: 'numbers'; values: readonly number[] }
  | { kind: 'object'; fields: readonly [string, Doc][] }
  | { kind: 'objects'; items: readonly Doc[] };

function flat(doc: Doc): string {
  switch (doc.kind) {
    case 'text':
      return doc.flat;
    case 'numbers':
      return vector(doc.values);
    case 'object':
      return `{ ${doc.fields.map(([name, v]) => `"${name}": ${flat(v)}`).join(', ')} }`;
    case 'objects':
      return `[${doc.items.map(flat).join(', ')}]`;
  }
}

/** Numbers filled into lines at `pad` + 2 (Prettier's `fill`: a number joins a line if it fits there). */
function filled(values: readonly number[], pad: string): string {
  const inner = `${pad}  `;
  let out = `[\n${inner}${num(values[0])}`;
  let width = inner.length + num(values[0]).length;
  for (let i = 1; i < values.length; i++) {
    const item = num(values[i]);
    // The comma ends the previous line either way; then " item" if it fits.
    if (width + 2 + item.length <= LINE_WIDTH) {
      out += `, ${item}`;
      width += 2 + item.length;
    } else {
      out += `,\n${inner}${item}`;
      width = inner.length + item.length;
    }
  }
  return `${out}\n${pad}]`;
}

/** `doc` written after `prefix` on a line indented `pad`, followed by `suffix` on that line. */
function layout(doc: Doc, pad: string, prefix: string, suffix: string): string {
  const one = flat(doc);
  if (
    doc.kind === 'text' ||
    pad.length + prefix.length + one.length + suffix.length <= LINE_WIDTH
  ) {
    return one;
  }
  const inner = `${pad}  `;
  switch (doc.kind) {
    case 'numbers':
      return filled(doc.values, pad);
    case 'object': {
      const lines = doc.fields.map(([name, v], i) => {
        const field = `"${name}": `;
        return inner + field + layout(v, inner, field, i < doc.fields.length - 1 ? ',' : '');
      });
      return `{\n${lines.join(',\n')}\n${pad}}`;
    }
    case 'objects': {
      const lines = doc.items.map(
        (item, i) => inner + layout(item, inner, '', i < doc.items.length - 1 ? ',' : ''),
      );
      return `[\n${lines.join(',\n')}\n${pad}]`;
    }
  }
}

/** A channel's settings as a Doc, absent fields omitted; null when it has none. */
function curveDoc(c: DeepReadonly<ChannelCurve>): Doc | null {
  const fields: [string, Doc][] = [];
  if (c.interpolation !== undefined) {
    fields.push(['interpolation', { kind: 'text', flat: text(c.interpolation) }]);
  }
  if (c.easing !== undefined) {
    const e = c.easing;
    fields.push([
      'easing',
      typeof e === 'string' ? { kind: 'text', flat: text(e) } : { kind: 'numbers', values: e },
    ]);
  }
  if (c.handleType !== undefined) {
    fields.push(['handleType', { kind: 'text', flat: text(c.handleType) }]);
  }
  if (c.handles !== undefined) {
    const items: Doc[] = c.handles.map((h) => ({
      kind: 'object',
      fields: [
        ['in', { kind: 'numbers', values: h.in }],
        ['out', { kind: 'numbers', values: h.out }],
      ],
    }));
    fields.push(['handles', { kind: 'objects', items }]);
  }
  return fields.length === 0 ? null : { kind: 'object', fields };
}

/** The key's `curves` member with its leading comma, at `indent`; '' when no carried channel has a setting. */
export function keyCurves(k: ReadonlyKey, indent: string): string {
  const all = k.curves;
  if (all === undefined) return '';
  const entries: [string, Doc][] = [];
  for (const channel of CHANNEL_FIELDS) {
    const c = all[channel];
    // A curve of a channel the key does not carry describes no segment (the
    // loader would drop it with a warning): e.g. left by unkeying that channel.
    const doc = c === undefined || k[channel] === undefined ? null : curveDoc(c);
    if (doc !== null) entries.push([channel, doc]);
  }
  if (entries.length === 0) return '';
  const inner = `${indent}  `;
  const lines = entries.map(([channel, doc], i) => {
    const prefix = `"${channel}": `;
    return inner + prefix + layout(doc, inner, prefix, i < entries.length - 1 ? ',' : '');
  });
  return `,\n${indent}"curves": {\n${lines.join(',\n')}\n${indent}}`;
}
