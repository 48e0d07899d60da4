// Where a time scale puts a key, for previews: the dope sheet draws the keys
// of an Alt+drag / S scale here before the one scaleKeys step commits them.
// The same rule as scaleKeys (commands/key-commands.ts): around a pivot
// frame, rounded to a whole frame. Added by the dope sheet (issue 10); the
// command should call this too, so the rule lives in one place.

/** The whole frame `frame` lands on when scaled by `factor` around `pivotFrame` (+0 so that -0 reads 0). */
export function scaledKeyFrame(frame: number, factor: number, pivotFrame: number): number {
  return Math.round(pivotFrame + (frame - pivotFrame) * factor) + 0;
}
