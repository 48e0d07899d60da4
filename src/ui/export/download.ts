// Hands a finished file to the browser as a download.

import { h } from '../kit/index.ts';

/** Starts the download of `blob` as `fileName` (one click on a temporary link). */
export function downloadBlob(blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const a = h('a', '', { href: url, download: fileName });
  document.body.append(a);
  a.click();
  a.remove();
  // Revoking at once can cancel the download in some browsers; a minute is plenty.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
