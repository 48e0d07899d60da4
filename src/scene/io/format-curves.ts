// The rules of a key's `curves` (format v2) that the schema cannot express,
// for parseScene (format-rules.ts). Each breach is repaired, reported once per
// node (scenes/README.md, "What the loader repairs"):
// - a curve on a channel the key does not carry is dropped (it describes a
//   segment that does not exist);
// - an interpolation the channel does not allow (model/curves.ts) is
//   dropped, so that segment interpolates as 'auto';
// - fields an object input holds as `undefined`, and entries left empty, are
//   removed, so the document round-trips through the writer.

import { interpolationProblem } from '../model/curves.ts';
import {
  type ChannelCurve,
  type Key,
  LIGHT_CHANNELS,
  type RotationMode,
  type WarningHandler,
} from '../model/types.ts';

const CURVE_FIELDS = ['interpolation', 'easing', 'handleType', 'handles'] as const;

/** Repairs of one kind on one node: counted, with the first few places as examples. */
class Repairs {
  count = 0;
  readonly examples: string[] = [];

  add(where: string): void {
    this.count += 1;
    if (this.examples.length < 3) this.examples.push(where);
  }

  report(warn: WarningHandler, path: string, what: string): void {
    if (this.count === 0) return;
    const more = this.count > this.examples.length ? ', …' : '';
    warn(`${path}.keys: ${what} (${this.examples.join(', ')}${more})`);
  }
}

/** Checks and repairs the `curves` of a node's keys; call with the keys in file order. */
export class CurveRules {
  private readonly uncarried = new Repairs();
  private readonly modes = new Repairs();
  private firstModeReason = '';

  constructor(private readonly rotationMode: RotationMode) {}

  /** Repairs `key.curves` in place; `index` is the key's index in the file. */
  visit(key: Key, index: number): void {
    if (!('curves' in key)) return;
    const curves = key.curves;
    if (curves === undefined) {
      delete key.curves;
      return;
    }
    for (const channel of LIGHT_CHANNELS) {
      if (!(channel in curves)) continue;
      const curve = curves[channel];
      const where = `keys[${index}].curves.${channel}`;
      if (curve === undefined) {
        delete curves[channel];
        continue;
      }
      if (key[channel] === undefined) {
        delete curves[channel];
        this.uncarried.add(where);
        continue;
      }
      const interpolation = curve.interpolation;
      const reason =
        interpolation === undefined
          ? null
          : interpolationProblem(channel, interpolation, this.rotationMode);
      if (reason !== null) {
        delete curve.interpolation;
        if (this.modes.count === 0) this.firstModeReason = reason;
        this.modes.add(`${where}.interpolation`);
      }
      for (const field of CURVE_FIELDS) {
        if (field in curve && curve[field] === undefined) delete (curve as ChannelCurve)[field];
      }
      if (Object.keys(curve).length === 0) delete curves[channel];
    }
    if (Object.keys(curves).length === 0) delete key.curves;
  }

  report(warn: WarningHandler, path: string): void {
    this.uncarried.report(
      warn,
      path,
      `dropped the curves of ${this.uncarried.count} channel(s) their keys do not carry`,
    );
    this.modes.report(
      warn,
      path,
      `dropped ${this.modes.count} interpolation(s) the channel does not allow (${this.firstModeReason}); those segments interpolate as 'auto'`,
    );
  }
}
