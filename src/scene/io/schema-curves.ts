// The zod definition of a key's `curves` (format v2): per channel, how the
// segment that LEAVES the key interpolates — mode, easing, Bezier handle type
// and handles. Part of the file's schema (schema.ts); what a JSON Schema
// cannot say (a curve only on a channel the key carries, the modes a rotation
// allows in its node's rotationMode) is repaired in format-curves.ts.

import { z } from 'zod';
import { EASING_PRESETS, type EasingPreset } from '../../anim/index.ts';
import { CHANNEL_COMPONENTS } from '../model/curves.ts';
import { formatLimit, VALUE_LIMITS } from '../model/limits.ts';
import { type Channel, HANDLE_TYPES, KEY_INTERPOLATIONS } from '../model/types.ts';
import { doc, ranged, rangeWords } from './schema-doc.ts';

/** The CSS presets src/anim knows, by name. */
const PRESET_NAMES = Object.keys(EASING_PRESETS) as [EasingPreset, ...EasingPreset[]];

const unitX = ranged({ min: 0, max: 1 }, 'x1 and x2 must be numbers in [0, 1]');
const easingY = ranged(
  VALUE_LIMITS.easingY,
  `y1 and y2 must be numbers ${rangeWords(VALUE_LIMITS.easingY)}`,
);

export const KeyEasingSchema = doc(
  z.union([z.enum(PRESET_NAMES), z.tuple([unitX, easingY, unitX, easingY])], {
    error: `expected ${PRESET_NAMES.map((name) => `"${name}"`).join(', ')} or [x1, y1, x2, y2] with x1 and x2 in [0, 1] and y1, y2 ${rangeWords(VALUE_LIMITS.easingY)}`,
  }),
  'Remaps the leaving segment’s progress before it is interpolated: a CSS preset or the control points of CSS cubic-bezier(x1, y1, x2, y2).',
);

const frameWords = rangeWords(VALUE_LIMITS.handleFrames);
const valueWords = rangeWords(VALUE_LIMITS.handleValue);
const handleValue = ranged(
  VALUE_LIMITS.handleValue,
  `the value offset must be a number ${valueWords}`,
);

/** A handle offset [dFrame, dValue]; `side` 'in' points back in time (dFrame ≤ 0), 'out' forward. */
function handleSchema(side: 'in' | 'out') {
  const { min, max } = VALUE_LIMITS.handleFrames;
  const frames =
    side === 'in'
      ? ranged(
          { min, max: 0 },
          `the in-handle's frame offset must be from ${formatLimit(min)} to 0`,
        )
      : ranged(
          { min: 0, max },
          `the out-handle's frame offset must be from 0 to ${formatLimit(max)}`,
        );
  return z.tuple([frames, handleValue], {
    error: `expected [frame offset, value offset] (2 numbers)`,
  });
}

export const ComponentHandlesSchema = doc(
  z.object({ in: handleSchema('in'), out: handleSchema('out') }),
  `One component's Bezier handles as offsets [frames, value] from the key: in has a frame offset ≤ 0, out ≥ 0 (frame offsets ${frameWords}, value offsets ${valueWords}).`,
  'ComponentHandles',
);

/** A channel's curve settings; `components` fixes how many handle pairs it has. */
function channelCurveSchema(channel: Channel) {
  const components = CHANNEL_COMPONENTS[channel];
  const what = components === 1 ? 'one handle pair' : `${components} handle pairs (X, Y, Z)`;
  return z.object({
    interpolation: doc(
      z.enum(KEY_INTERPOLATIONS).optional(),
      "How the segment to the next key of this channel interpolates; 'auto' (= absent) follows the scene's interpolation as format version 1 did. 'smooth' is for rotations in quaternion mode only; 'catmull-rom' and 'bezier' on a rotation need rotationMode 'euler'.",
    ),
    easing: KeyEasingSchema.optional(),
    handleType: doc(
      z.enum(HANDLE_TYPES).optional(),
      "Blender's Bezier handle types; absent = 'auto-clamped'. Without `handles`, they are computed from the neighbouring keys.",
    ),
    handles: doc(
      z
        .array(ComponentHandlesSchema)
        .length(components, {
          error: (issue) =>
            `must hold ${what}, one per component of ${channel}; got ${Array.isArray(issue.input) ? issue.input.length : 'something else'}`,
        })
        .optional(),
      `Stored Bezier handles: ${what}, one per component of the channel.`,
    ),
  });
}

export const KeyCurvesSchema = doc(
  z.object({
    translation: channelCurveSchema('translation').optional(),
    rotation: channelCurveSchema('rotation').optional(),
    scale: channelCurveSchema('scale').optional(),
    color: channelCurveSchema('color').optional(),
    intensity: channelCurveSchema('intensity').optional(),
  }),
  'Format version 2: per channel the key carries, how the segment that LEAVES the key interpolates. A key without curves (or a channel without an entry) interpolates exactly as in version 1.',
  'KeyCurves',
);
