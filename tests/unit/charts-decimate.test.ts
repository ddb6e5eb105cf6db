/** Velocity lines at pixel resolution (issue 13): min and max per pixel column, in order; sparse series whole. */
import { line, scaleLinear } from 'd3';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decimateToPixels, formatTenth, linearMap, pixelLinePath } from '../../src/charts/decimate.ts';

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

/** The velocity chart's path as d3 draws it: `line().digits(1)` through the scales, −1 a gap. */
function d3Path(v: ArrayLike<number>, idx: number[], x: (j: number) => number, y: (v: number) => number): string {
  return line<number>().digits(1).defined((j) => j >= 0).x((j) => x(j)).y((j) => y(v[j]!))(idx) ?? '';
}

describe('the velocity line without d3 in the loop (the same path data)', () => {
  it('linearMap computes d3 scaleLinear bit for bit, reversed and empty domains included', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }), fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.array(fc.double({ min: -2e6, max: 2e6, noNaN: true }), { minLength: 1, maxLength: 20 }),
        (d0, d1, r0, r1, vs) => {
          const s = scaleLinear().domain([d0, d1]).range([r0, r1]);
          const f = linearMap(s);
          for (const v of vs) expect(Object.is(f(v), s(v)) || (Number.isNaN(f(v)) && Number.isNaN(s(v)))).toBe(true);
        },
      ),
      { seed: 16, numRuns: 400 },
    );
    const same = scaleLinear().domain([3, 3]).range([0, 10]);
    expect(linearMap(same)(7)).toBe(same(7));
  });

  it('formatTenth writes what d3-path writes for one digit', () => {
    const cases = [0, -0, 0.04, -0.04, 0.05, -0.05, 0.15, 1.25, -1.25, 12, 12.34, -12.36, 99.95, 1e9, -1e9 - 0.3, 123456.78, 1e21, Number.MIN_VALUE];
    for (const v of cases) expect(formatTenth(v), String(v)).toBe(String(Math.round(v * 10) / 10));
    fc.assert(
      fc.property(fc.double({ min: -1e12, max: 1e12, noNaN: true }), (v) => formatTenth(v) === String(Math.round(v * 10) / 10)),
      { seed: 16, numRuns: 5000 },
    );
  });

  it('pixelLinePath is d3 line().digits(1): runs, gaps and one-point runs (closed)', () => {
    // A dense series with non-finite runs on a chart of 700 px, and one whose runs are single points.
    const n = 5000;
    const v = Float64Array.from({ length: n }, (_, j) => (j % 997 < 3 || (j > 2000 && j < 2003) ? NaN : Math.sin(j / 41) + 0.2 * Math.sin(j * 1.3)));
    const x = scaleLinear().domain([0, n - 1]).range([0, 700]);
    const y = scaleLinear().domain([-1.3, 1.3]).range([180, 0]).nice();
    const px = linearMap(x), py = linearMap(y);
    const idx = decimateToPixels(v, (j) => px(j + 1));
    expect(idx).toEqual(decimateToPixels(v, (j) => x(j + 1)));
    const d = pixelLinePath(v, idx, (j) => px(j + 1), py);
    expect(d).toBe(d3Path(v, idx, (j) => x(j + 1), y));
    expect(d.split('M').length - 1).toBe(idx.filter((j) => j < 0).length + (idx[idx.length - 1] === -1 ? 0 : 1));
    const lone = [1, NaN, 2, 3, NaN, -4, NaN];
    const x2 = scaleLinear().domain([0, 6]).range([0, 60]);
    const i2 = decimateToPixels(lone, (j) => x2(j));
    const d2 = pixelLinePath(lone, i2, linearMap(x2), (u) => -u * 10.05);
    expect(d2).toBe(d3Path(lone, i2, (j) => x2(j), (u) => -u * 10.05));
    // −10.05 and −30.15 round toward +∞ at the half (Math.round), as in d3.
    expect(d2).toBe('M0,-10ZM20,-20.1L30,-30.1M50,40.2Z');
    expect(pixelLinePath([], [], px, py)).toBe('');
  });
});
