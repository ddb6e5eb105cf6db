/**
 * Symmetric banded matrices stored by lower diagonals, and their Cholesky factorization and solve in
 * O(n·b²): the linear algebra of the `fast` solver's Newton steps.
 *
 * Storage: entry (r, c) with 0 ≤ r − c ≤ b lives at `data[r·(b + 1) + (r − c)]`; the upper half is implied.
 */

/** A symmetric n×n matrix with half-bandwidth b, lower diagonals only. */
export interface BandMatrix {
  readonly n: number;
  readonly b: number;
  readonly data: Float64Array;
  /**
   * Set by {@link bandCholesky} when b > 8: the column of each row's first entry that may be non-zero (its
   * envelope, which L shares with A), so the solves skip the zeros left of it.
   */
  envelope?: Int32Array;
}

/** A zero band matrix. */
export function createBandMatrix(n: number, b: number): BandMatrix {
  return { n, b, data: new Float64Array(n * (b + 1)) };
}

/** Reciprocal pivots 1/L_jj of the factorization in progress, grown as needed (scratch; never shared between calls). */
let pivotInv = new Float64Array(0);

/**
 * In-place Cholesky factorization A = L Lᵀ of the band matrix `a` (L overwrites the lower band), after
 * adding `shift` to every diagonal entry (the Levenberg–Marquardt damping). Returns false, leaving `a`
 * half-overwritten, when a pivot is not positive (A + shift·I is not positive definite) or not finite.
 *
 * Row by row: L_ij = (A_ij − Σ_{k<j} L_ik L_jk)/L_jj, then L_ii = √(A_ii + shift − Σ_{k<i} L_ik²), each sum
 * from the first non-zero entry of row i on (L is zero left of A's envelope). Rows past the eighth whose
 * envelope lies within 8 of the diagonal — every row at the `fast` solver's half-bandwidth 8, and all but
 * the rows near a constraint at the wider bands of angular-velocity constraints — run unrolled
 * ({@link cholesky8}), with the same operations in the same order: the same factor bit for bit.
 */
export function bandCholesky(a: BandMatrix, shift = 0): boolean {
  const { n, b, data } = a;
  const w = b + 1;
  if (pivotInv.length < n) pivotInv = new Float64Array(Math.max(n, 2 * pivotInv.length));
  const inv = pivotInv;
  let env: Int32Array | undefined;
  if (b > 8) {
    env = a.envelope && a.envelope.length === n ? a.envelope : new Int32Array(n);
    a.envelope = env;
  }
  /** True when row i has no entry farther than 8 left of the diagonal (only zeros at distances 9…b). */
  const narrow = (i: number): boolean => {
    const rowI = i * w;
    for (let d = 9; d <= b; d++) if (data[rowI + d] !== 0) return false;
    return true;
  };
  for (let i = 0; i < n; ) {
    if (b >= 8 && i >= 8 && narrow(i)) {
      let e = i + 1;
      while (e < n && narrow(e)) e++;
      if (env) for (let r = i; r < e; r++) env[r] = r - 8;
      if (!cholesky8(data, inv, w, i, e, shift)) return false;
      i = e;
      continue;
    }
    const rowI = i * w;
    let j0 = i - b > 0 ? i - b : 0;
    while (j0 < i && data[rowI + (i - j0)] === 0) j0++;
    if (env) env[i] = j0;
    // Below the diagonal: L_ij = (A_ij − Σ_k L_ik L_jk) / L_jj, columns left to right.
    for (let j = j0; j < i; j++) {
      const rowJ = j * w;
      let t = data[rowI + (i - j)];
      for (let k = j0; k < j; k++) t -= data[rowI + (i - k)] * data[rowJ + (j - k)];
      data[rowI + (i - j)] = t * inv[j];
    }
    // Diagonal: L_ii² = A_ii + shift − Σ_k L_ik².
    let s = data[rowI] + shift;
    for (let k = j0; k < i; k++) {
      const l = data[rowI + (i - k)];
      s -= l * l;
    }
    if (!(s > 0) || !Number.isFinite(s)) return false;
    const lii = Math.sqrt(s);
    data[rowI] = lii;
    inv[i] = 1 / lii;
    i++;
  }
  return true;
}

/**
 * Rows i0 ≤ i < i1 (i0 ≥ 8) of `bandCholesky` for rows whose envelope lies within 8 of the diagonal, unrolled: the
 * same operations in the same order as the generic loop (which only adds zero terms), so the same factor bit
 * for bit. Row stride w = b + 1 ≥ 9. Returns false at a pivot that is not positive or not finite.
 */
function cholesky8(data: Float64Array, inv: Float64Array, w: number, i0: number, i1: number, shift: number): boolean {
  for (let i = i0; i < i1; i++) {
    const R = i * w;
    const o8 = R - 8 * w;
    const o7 = R - 7 * w;
    const o6 = R - 6 * w;
    const o5 = R - 5 * w;
    const o4 = R - 4 * w;
    const o3 = R - 3 * w;
    const o2 = R - 2 * w;
    const o1 = R - w;
    const l8 = data[R + 8] * inv[i - 8];
    data[R + 8] = l8;
    const l7 = (data[R + 7] - l8 * data[o7 + 1]) * inv[i - 7];
    data[R + 7] = l7;
    const l6 = (data[R + 6] - l8 * data[o6 + 2] - l7 * data[o6 + 1]) * inv[i - 6];
    data[R + 6] = l6;
    const l5 = (data[R + 5] - l8 * data[o5 + 3] - l7 * data[o5 + 2] - l6 * data[o5 + 1]) * inv[i - 5];
    data[R + 5] = l5;
    const l4 = (data[R + 4] - l8 * data[o4 + 4] - l7 * data[o4 + 3] - l6 * data[o4 + 2] - l5 * data[o4 + 1]) * inv[i - 4];
    data[R + 4] = l4;
    const l3 = (data[R + 3] - l8 * data[o3 + 5] - l7 * data[o3 + 4] - l6 * data[o3 + 3] - l5 * data[o3 + 2] - l4 * data[o3 + 1]) * inv[i - 3];
    data[R + 3] = l3;
    const l2 = (data[R + 2] - l8 * data[o2 + 6] - l7 * data[o2 + 5] - l6 * data[o2 + 4] - l5 * data[o2 + 3] - l4 * data[o2 + 2] - l3 * data[o2 + 1]) * inv[i - 2];
    data[R + 2] = l2;
    const l1 = (data[R + 1] - l8 * data[o1 + 7] - l7 * data[o1 + 6] - l6 * data[o1 + 5] - l5 * data[o1 + 4] - l4 * data[o1 + 3] - l3 * data[o1 + 2] - l2 * data[o1 + 1]) * inv[i - 1];
    data[R + 1] = l1;
    const s = data[R] + shift - l8 * l8 - l7 * l7 - l6 * l6 - l5 * l5 - l4 * l4 - l3 * l3 - l2 * l2 - l1 * l1;
    if (!(s > 0) || !Number.isFinite(s)) return false;
    const lii = Math.sqrt(s);
    data[R] = lii;
    inv[i] = 1 / lii;
  }
  return true;
}

/** Solves L Lᵀ x = rhs with the factor from `bandCholesky`; `x` may be `rhs`. */
export function bandCholeskySolve(l: BandMatrix, rhs: Float64Array, x: Float64Array): Float64Array {
  const { n, b, data } = l;
  if (b === 8) {
    solve8(data, rhs, x, n);
    return x;
  }
  const w = b + 1;
  const env = l.envelope && l.envelope.length === n ? l.envelope : null;
  // Forward: L y = rhs, each row from its envelope on.
  for (let i = 0; i < n; i++) {
    let t = rhs[i];
    const k0 = env ? (env[i] > 0 ? env[i] : 0) : i - b > 0 ? i - b : 0;
    for (let k = k0; k < i; k++) t -= data[i * w + (i - k)] * x[k];
    x[i] = t / data[i * w];
  }
  // Backward: Lᵀ x = y, column by column: x_i = y_i / L_ii, then y_k −= L_ik x_i along row i's envelope.
  for (let i = n - 1; i >= 0; i--) {
    const xi = x[i] / data[i * w];
    x[i] = xi;
    const k0 = env ? (env[i] > 0 ? env[i] : 0) : i - b > 0 ? i - b : 0;
    for (let k = k0; k < i; k++) x[k] -= data[i * w + (i - k)] * xi;
  }
  return x;
}

/** Forward and backward substitution for b = 8, rows away from the ends unrolled with the last eight unknowns in locals; same order as `bandCholeskySolve`. */
function solve8(data: Float64Array, rhs: Float64Array, x: Float64Array, n: number): void {
  const head = n < 8 ? n : 8;
  for (let i = 0; i < head; i++) {
    let t = rhs[i];
    for (let k = 0; k < i; k++) t -= data[i * 9 + (i - k)] * x[k];
    x[i] = t / data[i * 9];
  }
  if (n > 8) {
    let x8 = x[0]; let x7 = x[1]; let x6 = x[2]; let x5 = x[3]; let x4 = x[4]; let x3 = x[5]; let x2 = x[6]; let x1 = x[7];
    for (let i = 8; i < n; i++) {
      const R = i * 9;
      const xi = (rhs[i] - data[R + 8] * x8 - data[R + 7] * x7 - data[R + 6] * x6 - data[R + 5] * x5 - data[R + 4] * x4 - data[R + 3] * x3 - data[R + 2] * x2 - data[R + 1] * x1) / data[R];
      x[i] = xi;
      x8 = x7; x7 = x6; x6 = x5; x5 = x4; x4 = x3; x3 = x2; x2 = x1; x1 = xi;
    }
  }
  const tail = n - 8 > 0 ? n - 8 : 0;
  for (let i = n - 1; i >= tail; i--) {
    let t = x[i];
    for (let k = i + 1; k < n; k++) t -= data[k * 9 + (k - i)] * x[k];
    x[i] = t / data[i * 9];
  }
  if (n > 8) {
    let y1 = x[n - 8]; let y2 = x[n - 7]; let y3 = x[n - 6]; let y4 = x[n - 5]; let y5 = x[n - 4]; let y6 = x[n - 3]; let y7 = x[n - 2]; let y8 = x[n - 1];
    for (let i = n - 9; i >= 0; i--) {
      const R = i * 9;
      const xi = (x[i] - data[R + 10] * y1 - data[R + 20] * y2 - data[R + 30] * y3 - data[R + 40] * y4 - data[R + 50] * y5 - data[R + 60] * y6 - data[R + 70] * y7 - data[R + 80] * y8) / data[R];
      x[i] = xi;
      y8 = y7; y7 = y6; y6 = y5; y5 = y4; y4 = y3; y3 = y2; y2 = y1; y1 = xi;
    }
  }
}

/** y = A x for the symmetric band matrix `a` (not factored). */
export function bandMultiply(a: BandMatrix, x: Float64Array, y: Float64Array): Float64Array {
  const { n, b, data } = a;
  const w = b + 1;
  y.fill(0, 0, n);
  for (let r = 0; r < n; r++) {
    y[r] += data[r * w] * x[r];
    const c0 = r - b > 0 ? r - b : 0;
    for (let c = c0; c < r; c++) {
      const v = data[r * w + (r - c)];
      y[r] += v * x[c];
      y[c] += v * x[r];
    }
  }
  return y;
}
