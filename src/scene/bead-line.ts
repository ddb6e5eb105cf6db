/**
 * The line under a curve's dots, through every `stride`-th frame: where the frames are denser than the
 * dots (thousands of frames), the chord between two dots at most a dot's radius apart lies under them,
 * so the line looks the same with a `stride`-th of the vertices, which software WebGL processes one by
 * one. No three.js here, so Node tests it.
 */

/**
 * Writes the segments of the line through frames 0, stride, 2·stride, …, the last, and both ends of
 * every jump, to `out` (6 numbers per segment: x, y, z of its start and end, taken from `points`, 3 per
 * frame); `breaks[i]` non-zero means frames i and i + 1 are not joined (a jump of the chart), and no
 * segment crosses one. Returns the number of segments. `out` must hold 6·(n − 1) numbers; `stride` ≥ 1.
 */
export function beadLineSegments(points: Float32Array, n: number, stride: number, breaks: Uint8Array, out: Float32Array): number {
  if (!(stride >= 1) || !Number.isInteger(stride)) throw new RangeError(`beadLineSegments: stride must be a whole number ≥ 1, not ${stride}`);
  let segs = 0;
  let prev = 0;
  for (let i = 1; i < n; i++) {
    if (!(i % stride === 0 || i === n - 1 || breaks[i] || breaks[i - 1])) continue;
    // Kept frames either side of a jump are consecutive frames: that pair alone is left unjoined.
    if (!(prev === i - 1 && breaks[prev])) {
      for (let c = 0; c < 3; c++) {
        out[6 * segs + c] = points[3 * prev + c];
        out[6 * segs + 3 + c] = points[3 * i + c];
      }
      segs++;
    }
    prev = i;
  }
  return segs;
}
