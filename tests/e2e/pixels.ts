import type { Locator, Page } from '@playwright/test';

/**
 * Counts the distinct colours in a screenshot of `target` (sampled every
 * `step` pixels). The PNG is decoded by the page itself, so no image library
 * is needed and WebGL's drawing-buffer rules don't matter.
 */
export async function distinctColours(page: Page, target: Locator, step = 7): Promise<number> {
  const png = await target.screenshot();
  return page.evaluate(
    async ({ b64, step }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      const { data } = ctx.getImageData(0, 0, c.width, c.height);
      const seen = new Set<number>();
      for (let i = 0; i < data.length; i += 4 * step) {
        seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      }
      return seen.size;
    },
    { b64: png.toString('base64'), step },
  );
}
