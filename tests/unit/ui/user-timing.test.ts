// The UI's bounded User Timing measures (src/ui/kit/user-timing.ts), in Node's performance API.

import { describe, expect, it } from 'vitest';
import { MAX_MEASURES, measureSince } from '../../../src/ui/kit/user-timing.ts';

describe('measureSince', () => {
  it('leaves one measure per call, from the start given to now', () => {
    const start = performance.now();
    measureSince('test-one', start);
    const [entry] = performance.getEntriesByName('test-one', 'measure');
    expect(entry.startTime).toBe(start);
    expect(entry.duration).toBeGreaterThanOrEqual(0);
  });

  it('keeps at most MAX_MEASURES of a name: the next one starts the timeline anew', () => {
    const count = () => performance.getEntriesByName('test-many', 'measure').length;
    for (let i = 0; i < MAX_MEASURES; i++) measureSince('test-many', performance.now());
    expect(count()).toBe(MAX_MEASURES);
    measureSince('test-many', performance.now());
    expect(count()).toBe(1);
    // Other names keep theirs.
    expect(performance.getEntriesByName('test-one', 'measure')).toHaveLength(1);
  });
});
