/**
 * Decimation of a dense series to the chart's pixel columns, for drawing only: a 5000-frame curve on a
 * 700-pixel-wide chart needs no 5000-point path. Within one pixel column only the smallest and the largest
 * value can change what is drawn (the line fills the column between them), so those two are kept, in
 * their order; a column with one or two points keeps them all, so a sparse series comes back whole.
 */

/**
 * The indices of `values` to draw: per pixel column (`Math.floor(toPx(j))`, increasing with j) the first
 * index of its minimum and of its maximum, in index order; a run of non-finite values becomes one −1
 * (a gap in the line).
 */
export function decimateToPixels(values: ArrayLike<number>, toPx: (j: number) => number): number[] {
  const out: number[] = [];
  let col = NaN;
  let iMin = -1;
  let iMax = -1;
  const flush = (): void => {
    if (iMin < 0) return;
    if (iMin === iMax) out.push(iMin);
    else if (iMin < iMax) out.push(iMin, iMax);
    else out.push(iMax, iMin);
    iMin = iMax = -1;
  };
  for (let j = 0; j < values.length; j++) {
    const v = values[j]!;
    if (!Number.isFinite(v)) {
      flush();
      if (out.length > 0 && out[out.length - 1] !== -1) out.push(-1);
      col = NaN;
      continue;
    }
    const c = Math.floor(toPx(j));
    if (c !== col || iMin < 0) {
      flush();
      col = c;
      iMin = iMax = j;
    } else {
      if (v < values[iMin]!) iMin = j;
      if (v > values[iMax]!) iMax = j;
    }
  }
  flush();
  return out;
}

/**
 * The map of a d3 `scaleLinear` with a two-number domain and range (no clamping), computed as d3
 * computes it, bit for bit: t = (v − d0)/(d1 − d0), then r0(1 − t) + r1·t (d3-scale's `bimap` and
 * d3-interpolate's `interpolateNumber`; a reversed domain swaps both ends, an empty one maps to the
 * middle). A plain function of one number, so that the pixel loops below do not go through the scale's
 * closures for each of 5,000 frames.
 */
export function linearMap(scale: { domain(): number[]; range(): number[] }): (v: number) => number {
  let [d0, d1] = scale.domain() as [number, number];
  let [r0, r1] = scale.range() as [number, number];
  if (d1 < d0) [d0, d1, r0, r1] = [d1, d0, r1, r0];
  const span = d1 - d0;
  if (!span) {
    const t = Number.isNaN(span) ? NaN : 0.5;
    return () => r0 * (1 - t) + r1 * t;
  }
  return (v) => {
    const t = (v - d0) / span;
    return r0 * (1 - t) + r1 * t;
  };
}

/**
 * `v` to a tenth, as d3-path writes a coordinate with `digits(1)`: String(Math.round(10v) / 10), i.e.
 * "12", "-0.5", "3.1". An integer's digits are quick to write, a fraction's are not: the tenths are
 * written as two integers (about 3× quicker for a chart's 26,000 coordinates).
 */
export function formatTenth(v: number): string {
  const r = Math.round(v * 10);
  if (r % 10 === 0 || !(r > -1e9 && r < 1e9)) return String(r / 10);
  const a = r < 0 ? -r : r;
  const i = (a / 10) | 0;
  return `${r < 0 ? '-' : ''}${i}.${a - 10 * i}`;
}

/**
 * Path data through the points (px(j), py(values[j])) for the indices of {@link decimateToPixels}, the
 * same string as d3's `line().digits(1)` with −1 undefined: "M" starts each run, "L" goes on, a run of
 * one point is closed ("Z"), coordinates to a tenth of a pixel ({@link formatTenth}).
 */
export function pixelLinePath(values: ArrayLike<number>, indices: readonly number[], px: (j: number) => number, py: (v: number) => number): string {
  let d = '';
  let run = 0;
  for (let k = 0; k <= indices.length; k++) {
    const j = k < indices.length ? indices[k]! : -1;
    if (j < 0) {
      if (run === 1) d += 'Z';
      run = 0;
      continue;
    }
    d += `${run === 0 ? 'M' : 'L'}${formatTenth(px(j))},${formatTenth(py(values[j]!))}`;
    run++;
  }
  return d;
}
