// Public face of src/ui/kit: the small widgets and DOM helpers every panel
// shares. Panels import the kit only through this file.
export { hexToLinear, linearToHex } from './color-hex.ts';
export {
  buildDialog,
  type ConfirmOptions,
  confirmDialog,
  type DialogParts,
  type PromptOptions,
  promptDialog,
  showDialog,
} from './dialog.ts';
export { h, hasCommandModifier, inOwnForm, isTextEntry } from './dom.ts';
export { type IconName, icon, nodeIcon, svgIcon } from './icons.ts';
export { ROW_HEIGHT_PX } from './metrics.ts';
export { NumberField, type NumberFieldOptions, type ScrubHandlers } from './number-field.ts';
export { formatFixed, formatTrimmed, parseNumberExpression } from './parse-number.ts';
export {
  beginPointerDrag,
  DRAG_THRESHOLD_PX,
  type PointerDrag,
  type PointerDragHandlers,
  type PointerDragOptions,
} from './pointer-drag.ts';
export { measureSince } from './user-timing.ts';
export {
  VirtualRows,
  type VirtualRowsOptions,
  type VirtualRowsSource,
} from './virtual-rows.ts';
