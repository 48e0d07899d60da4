// Public face of src/ui/animation: the bottom panel (transport, timeline, keyframe list).

export { DopeSheet, type DopeSheetOptions } from './dope-sheet/dope-sheet.ts';
export type { NodeLine, NodeLines } from './dope-sheet/rows.ts';
export { KeyframeList } from './keyframe-list.ts';
export { AnimationPanel } from './panel.ts';
export { changeFrameRateDialog, scaleTimeDialog } from './retime-dialogs.ts';
export { Timeline } from './timeline.ts';
export { adjacentKeyframe } from './timeline-view.ts';
