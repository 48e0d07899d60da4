// The inspector's key diamond state of one channel (src/ui/inspector/channels.ts), headless.

import { describe, expect, it } from 'vitest';
import { createMesh, createScene, type Key } from '../../../src/scene/index.ts';
import { channelKeyState } from '../../../src/ui/inspector/channels.ts';

function meshWith(keys: Key[]) {
  return { ...createMesh(createScene(), 'box', 'M'), keys };
}

const T = [1, 2, 3] as [number, number, number];

describe('channelKeyState', () => {
  it('is keyed only where a key carries the channel', () => {
    const mesh = meshWith([
      { frame: 0, translation: T, rotation: T },
      { frame: 10, rotation: T },
      { frame: 20, translation: T },
    ]);
    expect(channelKeyState(mesh, 'translation', 0)).toBe('keyed');
    expect(channelKeyState(mesh, 'translation', 20)).toBe('keyed');
    // A key at the frame without the channel: the channel is only animated there.
    expect(channelKeyState(mesh, 'translation', 10)).toBe('animated');
    expect(channelKeyState(mesh, 'rotation', 10)).toBe('keyed');
    expect(channelKeyState(mesh, 'rotation', 5)).toBe('animated');
    expect(channelKeyState(mesh, 'rotation', 30)).toBe('animated');
  });

  it('is static with one key of the channel, wherever the others are', () => {
    const mesh = meshWith([
      { frame: 0, rotation: T },
      { frame: 10, scale: T },
      { frame: 20, rotation: T },
    ]);
    expect(channelKeyState(mesh, 'scale', 0)).toBe('static');
    expect(channelKeyState(mesh, 'scale', 30)).toBe('static');
    expect(channelKeyState(mesh, 'scale', 10)).toBe('keyed');
    expect(channelKeyState(mesh, 'translation', 10)).toBe('static');
    expect(channelKeyState(meshWith([]), 'translation', 0)).toBe('static');
  });
});
