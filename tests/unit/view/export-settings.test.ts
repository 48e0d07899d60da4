// The export's settings checks and codec-level choice: pure functions of
// src/view/export, run in Node (no WebGL, no WebCodecs).

import { describe, expect, it } from 'vitest';
import { codecCandidates, videoFormat } from '../../../src/view/export/formats.ts';
import { checkFps, checkRange, checkSize } from '../../../src/view/export/settings.ts';

describe('checkRange', () => {
  it('accepts whole frames from 0 to the last frame, start ≤ end', () => {
    expect(checkRange({ startFrame: 0, endFrame: 29 }, 240)).toEqual({});
    expect(checkRange({ startFrame: 240, endFrame: 240 }, 240)).toEqual({});
  });

  it('refuses end before start on the end field', () => {
    expect(checkRange({ startFrame: 20, endFrame: 10 }, 240)).toEqual({
      endFrame: 'End frame must not be before the start frame (20).',
    });
  });

  it('refuses a range past the scene’s end frame, on the field that is past it', () => {
    expect(checkRange({ startFrame: 0, endFrame: 241 }, 240)).toEqual({
      endFrame: 'The scene ends at frame 240.',
    });
    expect(checkRange({ startFrame: 300, endFrame: 310 }, 240)).toEqual({
      startFrame: 'The scene ends at frame 240.',
      endFrame: 'The scene ends at frame 240.',
    });
  });

  it('refuses negative and fractional frames', () => {
    expect(Object.keys(checkRange({ startFrame: -1, endFrame: 2.5 }, 240)).sort()).toEqual([
      'endFrame',
      'startFrame',
    ]);
  });
});

describe('checkSize', () => {
  it('video: even sides from 2 up to the limit', () => {
    expect(checkSize({ width: 320, height: 180 }, 'video', 8192)).toEqual({});
    expect(checkSize({ width: 0, height: 180 }, 'video', 8192).width).toMatch(/at least 2/);
    expect(checkSize({ width: 321, height: 181 }, 'video', 8192)).toEqual({
      width: 'Width must be even (video encoders work on 2×2 pixel blocks).',
      height: 'Height must be even (video encoders work on 2×2 pixel blocks).',
    });
    expect(checkSize({ width: 8194, height: 180 }, 'video', 8192).width).toBe(
      "Width is over this browser's limit of 8192 pixels.",
    );
  });

  it('PNG: any whole size of at least 1', () => {
    expect(checkSize({ width: 321, height: 1 }, 'png-sequence', 8192)).toEqual({});
    expect(checkSize({ width: 0, height: Number.NaN }, 'still', 8192)).toEqual({
      width: 'Width must be a whole number of pixels, at least 1.',
      height: 'Height must be a whole number of pixels, at least 1.',
    });
  });
});

describe('checkFps', () => {
  it('takes what the file format reads back: 1–240', () => {
    expect(checkFps(30)).toEqual({});
    expect(checkFps(0).fps).toMatch(/from 1 to 240/);
    expect(checkFps(241).fps).toMatch(/from 1 to 240/);
  });
});

describe('codecCandidates (level from size and rate)', () => {
  it('H.264: the lowest level that holds the frame size and macroblock rate, best profile first', () => {
    const avc = videoFormat('mp4-h264');
    expect(codecCandidates(avc, 320, 180, 30)).toEqual([
      'avc1.64001e',
      'avc1.4d001e',
      'avc1.42e01e',
    ]);
    expect(codecCandidates(avc, 1280, 720, 30)[0]).toBe('avc1.64001f'); // 3.1
    expect(codecCandidates(avc, 1920, 1080, 30)[0]).toBe('avc1.640028'); // 4.0
    expect(codecCandidates(avc, 1920, 1080, 60)[0]).toBe('avc1.64002a'); // 4.2
    // Past level 6.2's 139 264 macroblocks: nothing to offer.
    expect(codecCandidates(avc, 8000, 8000, 30)).toEqual([]);
  });

  it('VP9 and AV1 levels by picture size and sample rate', () => {
    expect(codecCandidates(videoFormat('webm-vp9'), 320, 180, 30)).toEqual(['vp09.00.11.08']); // 57 600 samples > level 1's 36 864
    expect(codecCandidates(videoFormat('webm-vp9'), 1920, 1080, 30)).toEqual(['vp09.00.40.08']);
    expect(codecCandidates(videoFormat('webm-av1'), 320, 180, 30)).toEqual(['av01.0.00M.08']);
    expect(codecCandidates(videoFormat('webm-av1'), 1920, 1080, 30)).toEqual(['av01.0.08M.08']);
    expect(codecCandidates(videoFormat('webm-av1'), 10000, 10000, 30)).toEqual([]);
  });
});
