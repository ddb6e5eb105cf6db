/** Velocity lines at pixel resolution (issue 13): min and max per pixel column, in order; sparse series whole. */
import { describe, expect, it } from 'vitest';
import { decimateToPixels } from '../../src/charts/decimate.ts';

describe('decimateToPixels', () => {
  it('keeps every point of a series with at most two points per pixel column', () => {
    const v = Float64Array.from({ length: 50 }, (_, j) => Math.sin(j));
    expect(decimateToPixels(v, (j) => 3 * j)).toEqual(Array.from({ length: 50 }, (_, j) => j));
    expect(decimateToPixels(v, (j) => j / 2)).toEqual(Array.from({ length: 50 }, (_, j) => j));
  });

  it('keeps the first minimum and maximum of each column, in index order, and so the drawn extent', () => {
    // Columns of 10 points (x = j / 10): 5000 values become at most 1000.
    const v = Float64Array.from({ length: 5000 }, (_, j) => Math.sin(j / 37) + 0.3 * Math.sin(j * 1.7));
    const idx = decimateToPixels(v, (j) => j / 10);
    expect(idx.length).toBeLessThanOrEqual(1000);
    for (let c = 0; c < 500; c++) {
      const col = Array.from(v.subarray(10 * c, 10 * c + 10));
      const kept = idx.filter((j) => Math.floor(j / 10) === c);
      const lo = 10 * c + col.indexOf(Math.min(...col));
      const hi = 10 * c + col.indexOf(Math.max(...col));
      expect(kept).toEqual(lo < hi ? [lo, hi] : [hi, lo]);
    }
    // Strictly increasing indices: the path runs left to right.
    for (let k = 1; k < idx.length; k++) expect(idx[k]).toBeGreaterThan(idx[k - 1]);
  });

  it('turns a run of non-finite values into one gap (−1), never a point', () => {
    const v = [1, 2, NaN, NaN, Infinity, 3, 4, NaN];
    expect(decimateToPixels(v, (j) => j)).toEqual([0, 1, -1, 5, 6, -1]);
    expect(decimateToPixels([NaN, 1], (j) => j)).toEqual([1]);
    expect(decimateToPixels([], (j) => j)).toEqual([]);
  });
});
