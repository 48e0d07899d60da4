// Public face of src/ui/animation: the bottom panel (transport, timeline, keyframe list).

export { KeyframeList } from './keyframe-list.ts';
export { AnimationPanel } from './panel.ts';
export { Timeline } from './timeline.ts';
export { adjacentKeyframe } from './timeline-view.ts';
