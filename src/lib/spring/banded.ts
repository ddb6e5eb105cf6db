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
}

/** A zero band matrix. */
export function createBandMatrix(n: number, b: number): BandMatrix {
  return { n, b, data: new Float64Array(n * (b + 1)) };
}

/**
 * In-place Cholesky factorization A = L Lᵀ of the band matrix `a` (L overwrites the lower band), after
 * adding `shift` to every diagonal entry (the Levenberg–Marquardt damping). Returns false, leaving `a`
 * half-overwritten, when a pivot is not positive (A + shift·I is not positive definite) or not finite.
 */
export function bandCholesky(a: BandMatrix, shift = 0): boolean {
  const { n, b, data } = a;
  const w = b + 1;
  for (let j = 0; j < n; j++) {
    const rowJ = j * w;
    // Diagonal: L_jj² = A_jj − Σ_k L_jk².
    let s = data[rowJ] + shift;
    const k0 = j - b > 0 ? j - b : 0;
    for (let k = k0; k < j; k++) {
      const l = data[rowJ + (j - k)];
      s -= l * l;
    }
    if (!(s > 0) || !Number.isFinite(s)) return false;
    const ljj = Math.sqrt(s);
    data[rowJ] = ljj;
    const inv = 1 / ljj;
    // Column j below the diagonal: L_ij = (A_ij − Σ_k L_ik L_jk) / L_jj.
    const iMax = j + b < n - 1 ? j + b : n - 1;
    for (let i = j + 1; i <= iMax; i++) {
      const rowI = i * w;
      let t = data[rowI + (i - j)];
      const kk0 = i - b > 0 ? i - b : 0;
      for (let k = kk0; k < j; k++) t -= data[rowI + (i - k)] * data[rowJ + (j - k)];
      data[rowI + (i - j)] = t * inv;
    }
  }
  return true;
}

/** Solves L Lᵀ x = rhs with the factor from `bandCholesky`; `x` may be `rhs`. */
export function bandCholeskySolve(l: BandMatrix, rhs: Float64Array, x: Float64Array): Float64Array {
  const { n, b, data } = l;
  const w = b + 1;
  // Forward: L y = rhs.
  for (let i = 0; i < n; i++) {
    let t = rhs[i];
    const k0 = i - b > 0 ? i - b : 0;
    for (let k = k0; k < i; k++) t -= data[i * w + (i - k)] * x[k];
    x[i] = t / data[i * w];
  }
  // Backward: Lᵀ x = y.
  for (let i = n - 1; i >= 0; i--) {
    let t = x[i];
    const kMax = i + b < n - 1 ? i + b : n - 1;
    for (let k = i + 1; k <= kMax; k++) t -= data[k * w + (k - i)] * x[k];
    x[i] = t / data[i * w];
  }
  return x;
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
