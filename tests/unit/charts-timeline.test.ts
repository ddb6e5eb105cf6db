/** Which key numbers the timeline writes (src/charts/timeline.ts): never two over each other, the selected key's always. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { labelledKeys } from '../../src/charts/timeline.ts';

/** 6.5 px a digit and 3 to spare, as the chart assumes for its 11 px numbers. */
const width = (s: string) => 6.5 * s.length + 3;

describe('labelledKeys', () => {
  it('writes every number when the marks are wider apart than their numbers', () => {
    const xs = Array.from({ length: 12 }, (_, i) => 80 * i);
    const labels = xs.map((_, i) => String(i + 1));
    expect(labelledKeys(xs, labels, 4)).toEqual(xs.map(() => true));
  });

  it('200 keys on 1,000 px: about one number in four, none over another, the selected one written', () => {
    const xs = Array.from({ length: 200 }, (_, i) => Math.round(((1000 * i) / 199) * 10) / 10);
    const labels = xs.map((_, i) => String(i + 1));
    const shown = labelledKeys(xs, labels, 117);
    expect(shown[117]).toBe(true);
    expect(shown[0]).toBe(true);
    const n = shown.filter(Boolean).length;
    expect(n).toBeGreaterThan(40);
    expect(n).toBeLessThan(70);
  });

  it('no two written numbers overlap, for any spacing and selection', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0, max: 40, noNaN: true }), { minLength: 1, maxLength: 120 }),
        fc.integer({ min: -1, max: 130 }),
        (gaps, selected) => {
          const xs: number[] = [];
          gaps.reduce((x, g) => (xs.push(x + g), x + g), 0);
          const labels = xs.map((_, i) => String(i + 1));
          const shown = labelledKeys(xs, labels, selected);
          const on = xs.map((x, i) => ({ x, w: width(labels[i]!), i })).filter((_, i) => shown[i]);
          for (let a = 0; a < on.length; a++)
            for (let b = a + 1; b < on.length; b++) expect(Math.abs(on[a]!.x - on[b]!.x)).toBeGreaterThanOrEqual((on[a]!.w + on[b]!.w) / 2 - 1e-9);
          // The selected key's number is written; without a selection, the first key's.
          expect(shown[selected >= 0 && selected < xs.length ? selected : 0]).toBe(true);
        },
      ),
      { seed: 12, numRuns: 500 },
    );
  });
});
