// The panels' one row height: outliner rows, keyframe-list options, the
// timeline's ruler and track, inspector rows and number fields all use it.
// The virtualised lists position rows with it (kit/virtual-rows.ts), so it is
// a TS constant; the stylesheets read it as var(--row-height), which this
// module sets on the document root when it loads in a browser.

/** Height of one panel row, CSS px. */
export const ROW_HEIGHT_PX = 22;

if (typeof document !== 'undefined') {
  document.documentElement.style.setProperty('--row-height', `${ROW_HEIGHT_PX}px`);
}
