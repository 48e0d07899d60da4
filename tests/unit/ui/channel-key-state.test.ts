// The inspector's key diamond state of one channel (src/ui/inspector/channels.ts), headless.

import { describe, expect, it } from 'vitest';
import { createMesh, createScene, type Key } from '../../../src/scene/index.ts';
import { channelKeyState } from '../../../src/ui/inspector/channels.ts';

type Channel = Parameters<typeof channelKeyState>[1];
type Case = [Channel, number, ReturnType<typeof channelKeyState>];

function expectStates(keys: Key[], cases: Case[]): void {
  const mesh = { ...createMesh(createScene(), 'box', 'M'), keys };
  for (const [channel, frame, state] of cases) {
    expect(channelKeyState(mesh, channel, frame), `${channel} at ${frame}`).toBe(state);
  }
}

const T = [1, 2, 3] as [number, number, number];

describe('channelKeyState', () => {
  it('is keyed only where a key carries the channel', () => {
    const keys = [
      { frame: 0, translation: T, rotation: T },
      { frame: 10, rotation: T },
      { frame: 20, translation: T },
    ];
    expectStates(keys, [
      ['translation', 0, 'keyed'],
      ['translation', 20, 'keyed'],
      // A key at the frame without the channel: the channel is only animated there.
      ['translation', 10, 'animated'],
      ['rotation', 10, 'keyed'],
      ['rotation', 5, 'animated'],
      ['rotation', 30, 'animated'],
    ]);
  });

  it('is static with one key of the channel, wherever the others are', () => {
    const keys = [
      { frame: 0, rotation: T },
      { frame: 10, scale: T },
      { frame: 20, rotation: T },
    ];
    expectStates(keys, [
      ['scale', 0, 'static'],
      ['scale', 30, 'static'],
      ['scale', 10, 'keyed'],
      ['translation', 10, 'static'],
    ]);
    expectStates([], [['translation', 0, 'static']]);
  });
});
