// The video formats an export can write, and what the browser can encode.
//
// Each format is a container (mediabunny's muxer) plus a WebCodecs codec. The
// codec string carries a profile and a *level*, and the level caps the frame
// size and rate, so it is chosen per export from the size and frame rate
// (H.264 Annex A table A-1, VP9 "Levels" annex, AV1 Annex A.3). Whether the
// browser can encode it is asked with VideoEncoder.isConfigSupported, never
// assumed: only what works is offered.

/** The formats in the order the dialog lists them. */
export const VIDEO_FORMATS = [
  { id: 'mp4-h264', label: 'MP4 / H.264', container: 'mp4', codec: 'avc', extension: 'mp4' },
  { id: 'webm-vp9', label: 'WebM / VP9', container: 'webm', codec: 'vp9', extension: 'webm' },
  { id: 'webm-av1', label: 'WebM / AV1', container: 'webm', codec: 'av1', extension: 'webm' },
] as const;

export type VideoFormat = (typeof VIDEO_FORMATS)[number];
export type VideoFormatId = VideoFormat['id'];

/** Bits per pixel per frame of the quality presets: bitrate = bpp · width · height · fps. */
export const QUALITY_PRESETS = [
  { id: 'low', label: 'Low (small file)', bitsPerPixel: 0.05 },
  { id: 'medium', label: 'Medium', bitsPerPixel: 0.1 },
  { id: 'high', label: 'High', bitsPerPixel: 0.2 },
] as const;

export type QualityId = (typeof QUALITY_PRESETS)[number]['id'];

/** Bitrate in bits per second for a quality preset; at least 100 kbit/s, so tiny videos stay clean. */
export function bitrateFor(quality: QualityId, width: number, height: number, fps: number): number {
  const preset = QUALITY_PRESETS.find((q) => q.id === quality) ?? QUALITY_PRESETS[1];
  return Math.max(100_000, Math.round(preset.bitsPerPixel * width * height * fps));
}

export function videoFormat(id: VideoFormatId): VideoFormat {
  return VIDEO_FORMATS.find((f) => f.id === id) ?? VIDEO_FORMATS[0];
}

/** Whether this browser has WebCodecs video encoding at all. */
export function hasVideoEncoder(): boolean {
  return (
    typeof globalThis.VideoEncoder === 'function' && typeof globalThis.VideoFrame === 'function'
  );
}

// H.264 levels: [level_idc, max frame size in macroblocks, max macroblocks per second].
const AVC_LEVELS: readonly (readonly [number, number, number])[] = [
  [30, 1620, 40500],
  [31, 3600, 108000],
  [32, 5120, 216000],
  [40, 8192, 245760],
  [42, 8704, 522240],
  [50, 22080, 589824],
  [51, 36864, 983040],
  [52, 36864, 2073600],
  [60, 139264, 4177920],
  [61, 139264, 8355840],
  [62, 139264, 16711680],
];
/** H.264 profiles tried best first: High, Main, Constrained Baseline (software encoders often have only the last). */
const AVC_PROFILES = ['6400', '4d00', '42e0'];

// VP9 levels: [level × 10, max picture size in samples, max samples per second].
const VP9_LEVELS: readonly (readonly [number, number, number])[] = [
  [10, 36864, 829440],
  [11, 73728, 2764800],
  [20, 122880, 4608000],
  [21, 245760, 9216000],
  [30, 552960, 20736000],
  [31, 983040, 36864000],
  [40, 2228224, 83558400],
  [41, 2228224, 160432128],
  [50, 8912896, 311951360],
  [51, 8912896, 588251136],
  [52, 8912896, 1176502272],
  [60, 35651584, 1176502272],
  [61, 35651584, 2353004544],
  [62, 35651584, 4706009088],
];

// AV1 levels: [seq_level_idx, max picture size in samples, max display rate in samples per second].
const AV1_LEVELS: readonly (readonly [number, number, number])[] = [
  [0, 147456, 4423680],
  [1, 278784, 8363520],
  [4, 665856, 19975680],
  [5, 1065024, 31950720],
  [8, 2359296, 70778880],
  [9, 2359296, 141557760],
  [12, 8912896, 267386880],
  [13, 8912896, 534773760],
  [14, 8912896, 1069547520],
  [16, 35651584, 1069547520],
  [17, 35651584, 2139095040],
  [18, 35651584, 4278190080],
];

function firstLevel(
  levels: readonly (readonly [number, number, number])[],
  size: number,
  rate: number,
): number | null {
  for (const [level, maxSize, maxRate] of levels)
    if (size <= maxSize && rate <= maxRate) return level;
  return null;
}

/**
 * Codec strings to try for `format` at this size and rate, best first; empty
 * when the size or rate is beyond the codec's highest level.
 */
export function codecCandidates(
  format: VideoFormat,
  width: number,
  height: number,
  fps: number,
): string[] {
  const hex = (n: number) => n.toString(16).padStart(2, '0');
  switch (format.codec) {
    case 'avc': {
      const mbs = Math.ceil(width / 16) * Math.ceil(height / 16);
      // No side may exceed √(8 · MaxFS) macroblocks (A.3.1 h/i).
      const level = firstLevel(AVC_LEVELS, mbs, mbs * fps);
      if (level === null) return [];
      const maxFs = AVC_LEVELS.find((l) => l[0] === level)![1];
      const maxSide = Math.sqrt(8 * maxFs);
      if (Math.ceil(width / 16) > maxSide || Math.ceil(height / 16) > maxSide) return [];
      return AVC_PROFILES.map((profile) => `avc1.${profile}${hex(level)}`);
    }
    case 'vp9': {
      const level = firstLevel(VP9_LEVELS, width * height, width * height * fps);
      return level === null ? [] : [`vp09.00.${level}.08`];
    }
    case 'av1': {
      const level = firstLevel(AV1_LEVELS, width * height, width * height * fps);
      return level === null ? [] : [`av01.0.${String(level).padStart(2, '0')}M.08`];
    }
    default:
      return [];
  }
}

/** The WebCodecs encoder configuration for one export (codec chosen by the caller). */
export function encoderConfig(
  format: VideoFormat,
  codec: string,
  width: number,
  height: number,
  fps: number,
  bitrate: number,
): VideoEncoderConfig {
  return {
    codec,
    width,
    height,
    bitrate,
    framerate: fps,
    // Exports want every frame as good as the bitrate allows, not low latency.
    latencyMode: 'quality',
    // MP4 needs the parameter sets out of band (avcC), not in the stream.
    ...(format.codec === 'avc' ? { avc: { format: 'avc' as const } } : {}),
  };
}

/** A format the browser can encode at a given size and rate, with the config that works. */
export interface SupportedFormat {
  readonly format: VideoFormat;
  readonly config: VideoEncoderConfig;
}

/**
 * The first encoder configuration of `format` that this browser accepts at
 * this size, rate and bitrate, or null (no WebCodecs, over the codec's
 * limits, or simply not supported).
 */
export async function supportedConfig(
  format: VideoFormat,
  width: number,
  height: number,
  fps: number,
  bitrate: number,
): Promise<SupportedFormat | null> {
  if (!hasVideoEncoder()) return null;
  for (const codec of codecCandidates(format, width, height, fps)) {
    const config = encoderConfig(format, codec, width, height, fps, bitrate);
    try {
      const answer = await VideoEncoder.isConfigSupported(config);
      if (answer.supported === true) return { format, config };
    } catch {
      // A malformed config is "not supported" for our purposes.
    }
  }
  return null;
}

/** The formats this browser can encode at this size, rate and quality, in VIDEO_FORMATS order. */
export async function supportedFormats(
  width: number,
  height: number,
  fps: number,
  quality: QualityId,
): Promise<SupportedFormat[]> {
  const bitrate = bitrateFor(quality, width, height, fps);
  const answers = await Promise.all(
    VIDEO_FORMATS.map((format) => supportedConfig(format, width, height, fps, bitrate)),
  );
  return answers.filter((a): a is SupportedFormat => a !== null);
}
