// Public face of src/ui/inspector: the properties panel of the primary selection.
export { Inspector } from './inspector.ts';
