// Progress as people read it: "12 / 30 frames · 0:03 elapsed · about 0:05 left".

import type { ExportProgressInfo } from './service.ts';

/** m:ss (h:mm:ss past an hour) for a duration in milliseconds. */
export function formatDuration(ms: number): string {
  const total = Math.max(0, Math.round(ms / 1000));
  const s = total % 60;
  const m = Math.floor(total / 60) % 60;
  const h = Math.floor(total / 3600);
  const ss = String(s).padStart(2, '0');
  return h > 0 ? `${h}:${String(m).padStart(2, '0')}:${ss}` : `${m}:${ss}`;
}

export function progressText(p: ExportProgressInfo): string {
  const left =
    p.remainingMs === null ? 'estimating time left' : `about ${formatDuration(p.remainingMs)} left`;
  return `${p.done} / ${p.total} frames · ${formatDuration(p.elapsedMs)} elapsed · ${left}`;
}
