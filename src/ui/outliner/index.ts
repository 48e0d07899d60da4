// Public face of src/ui/outliner: the scene tree panel.
export { Outliner } from './outliner.ts';
