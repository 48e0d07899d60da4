import { describe, expect, it } from 'vitest';
import { makeEditor } from './helpers.ts';

describe('playback on a manual clock', () => {
  it('advances in real time with fractional frames and stops at the integer shown', () => {
    const { editor, clock, events } = makeEditor(); // 30 fps, end 60
    editor.goToFrame(10);
    events.clear();
    editor.play();
    expect(editor.playing).toBe(true);
    expect(events.of('playback')).toEqual([{ playing: true }]);
    clock.tick(50); // 1.5 frames
    expect(editor.frame).toBeCloseTo(11.5, 10);
    expect(editor.displayFrame).toBe(12);
    clock.tick(20); // 70 ms: 2.1 frames
    expect(editor.frame).toBeCloseTo(12.1, 10);
    expect(events.of('frame').map((e) => e.frame)).toHaveLength(2);
    expect(events.of('pose').at(-1)).toEqual({ ids: 'all' });
    editor.stop();
    expect(editor.playing).toBe(false);
    expect(editor.frame).toBe(12);
    expect(events.of('playback').at(-1)).toEqual({ playing: false });
    expect(clock.pendingFrames).toBe(0);
  });

  it('follows the clock, not the number of frame callbacks', () => {
    const { editor, clock } = makeEditor();
    editor.play();
    clock.advance(1000);
    clock.runFrames(); // one callback after a whole second: 30 frames
    expect(editor.frame).toBeCloseTo(30, 10);
  });

  it('without loop holds the end frame for its frame time, then stops and returns to 0 (as the 2013 modeler)', () => {
    const { editor, clock, events } = makeEditor();
    editor.goToFrame(55);
    editor.play();
    clock.tick(100); // 58
    clock.tick((2 * 1000) / 30 + 1000 / 60); // 60.5: endFrame shown for its frame time
    expect(editor.frame).toBe(60);
    expect(editor.playing).toBe(true);
    clock.tick(1000 / 30); // 61.5: past the end
    expect(editor.frame).toBe(0);
    expect(editor.playing).toBe(false);
    expect(events.of('playback').at(-1)).toEqual({ playing: false });
    expect(clock.pendingFrames).toBe(0);
    // Play again starts from the beginning.
    editor.play();
    clock.tick(100);
    expect(editor.frame).toBeCloseTo(3, 10);
  });

  it('wraps to 0 and continues with loop on (timeline of endFrame + 1 frames)', () => {
    const { editor, clock } = makeEditor({ prefs: { loop: true } });
    editor.goToFrame(58);
    editor.play();
    clock.tick(1000 / 30); // 59
    expect(editor.frame).toBeCloseTo(59, 10);
    clock.tick(1000 / 30 + 1000 / 60); // 60.5: endFrame shown for its frame time
    expect(editor.frame).toBe(60);
    clock.tick(1000 / 60 + 1000 / 30); // 62 → 62 mod 61 = 1
    expect(editor.frame).toBeCloseTo(1, 10);
    expect(editor.playing).toBe(true);
  });

  it('restarts from 0 when played at the end frame', () => {
    const { editor, clock } = makeEditor();
    editor.goToFrame(60);
    editor.play();
    expect(editor.frame).toBe(0);
    clock.tick(100);
    expect(editor.frame).toBeCloseTo(3, 10);
  });

  it('is stopped by scrubbing and editing; togglePlay alternates', () => {
    const { editor, clock } = makeEditor();
    editor.togglePlay();
    clock.tick(100);
    editor.goToFrame(20);
    expect(editor.playing).toBe(false);
    expect(editor.frame).toBe(20);
    editor.togglePlay();
    clock.tick(100);
    editor.editState('box', { translation: [1, 0, 0] });
    expect(editor.playing).toBe(false);
    expect(editor.frame).toBe(23);
    expect(editor.pendingIds).toEqual(['box']);
    editor.togglePlay();
    editor.togglePlay();
    expect(editor.playing).toBe(false);
  });

  it('follows a change of frame rate while playing without a jump', () => {
    const { editor, clock } = makeEditor();
    editor.play();
    clock.tick(1000); // 30
    editor.setFps(10);
    clock.tick(1000); // +10
    expect(editor.frame).toBeCloseTo(40, 10);
  });

  it('shows the animation: sampleDisplay follows the playing frame', () => {
    const { editor, clock } = makeEditor();
    editor.play();
    clock.tick(500); // frame 15: Arm halfway from x=0 to x=3
    const o = editor.compiled.nodeIds.indexOf('arm') * 10;
    expect(editor.sampleDisplay()[o]).toBeCloseTo(1.5, 10);
  });
});
