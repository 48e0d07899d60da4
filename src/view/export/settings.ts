// What an export asks for, and the checks that refuse bad settings before
// anything renders: each problem is reported against the field that holds it,
// so the dialog can show the message next to that field.

/** The frame rates the file format reads back (src/scene: 1–240 fps). */
export const MIN_FPS = 1;
export const MAX_FPS = 240;

export type ExportKind = 'video' | 'png-sequence' | 'still';

export interface FrameRange {
  readonly startFrame: number;
  readonly endFrame: number;
}

export interface ExportSize {
  readonly width: number;
  readonly height: number;
}

export type SettingsField = 'startFrame' | 'endFrame' | 'width' | 'height' | 'fps' | 'format';
/** A message per field that is wrong; empty when everything is fine. */
export type FieldErrors = Partial<Record<SettingsField, string>>;

export interface SettingsLimits {
  /** The document's last frame (scene.endFrame). */
  readonly lastFrame: number;
  /** The largest width or height the renderer can draw (maxRenderSize). */
  readonly maxSize: number;
}

function isWhole(value: number): boolean {
  return Number.isInteger(value);
}

function checkSide(
  name: 'Width' | 'Height',
  value: number,
  even: boolean,
  maxSize: number,
): string | null {
  if (!isWhole(value) || value < 1)
    return `${name} must be a whole number of pixels, at least ${even ? 2 : 1}.`;
  if (even && value % 2 !== 0)
    return `${name} must be even (video encoders work on 2×2 pixel blocks).`;
  if (value > maxSize) return `${name} is over this browser's limit of ${maxSize} pixels.`;
  return null;
}

/** The range's problems: whole frames, start ≤ end, both within 0…lastFrame. */
export function checkRange(range: FrameRange, lastFrame: number): FieldErrors {
  const errors: FieldErrors = {};
  const { startFrame, endFrame } = range;
  if (!isWhole(startFrame) || startFrame < 0)
    errors.startFrame = 'Start frame must be a whole frame, 0 or more.';
  else if (startFrame > lastFrame) errors.startFrame = `The scene ends at frame ${lastFrame}.`;
  if (!isWhole(endFrame) || endFrame < 0)
    errors.endFrame = 'End frame must be a whole frame, 0 or more.';
  else if (endFrame > lastFrame) errors.endFrame = `The scene ends at frame ${lastFrame}.`;
  else if (isWhole(startFrame) && endFrame < startFrame) {
    errors.endFrame = `End frame must not be before the start frame (${startFrame}).`;
  }
  return errors;
}

/** The size's problems; video needs even sides. */
export function checkSize(size: ExportSize, kind: ExportKind, maxSize: number): FieldErrors {
  const errors: FieldErrors = {};
  const even = kind === 'video';
  const width = checkSide('Width', size.width, even, maxSize);
  const height = checkSide('Height', size.height, even, maxSize);
  if (width !== null) errors.width = width;
  if (height !== null) errors.height = height;
  return errors;
}

export function checkFps(fps: number): FieldErrors {
  if (Number.isFinite(fps) && fps >= MIN_FPS && fps <= MAX_FPS) return {};
  return { fps: `Frame rate must be from ${MIN_FPS} to ${MAX_FPS} fps.` };
}
