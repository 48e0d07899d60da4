export function findChromium(): { path: string | undefined; source: string } | null;
export const CHROMIUM_ARGS: string[];
