// Public face of src/ui/outliner: the scene tree panel.
export { Outliner, ROW_HEIGHT } from './outliner.ts';
