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
