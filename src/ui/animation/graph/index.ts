// Public face of src/ui/animation/graph: the graph editor and the "Dope sheet | Graph" switch.
export { AreaSwitch, type TimelineMode } from './area-switch.ts';
export { GraphEditor } from './graph-editor.ts';
