/**
 * The Spring energy F (report eqs. 6.23–6.28, 6.40–6.43) and its gradient (eqs. 6.29–6.39, 6.45): checked
 * against central finite differences for every option combination, against the analysis layer's E, and
 * the tangent-space gradient and Hessian of the fast solver against finite differences of F itself.
 */
import { describe, expect, it } from 'vitest';
import { energy } from '../../src/lib/analysis/index.ts';
import { sampleCurve } from '../../src/lib/interp/index.ts';
import { getPreset } from '../../src/lib/presets/index.ts';
import {
  bandCholesky,
  bandCholeskySolve,
  bandMultiply,
  createBandMatrix,
  createSpringProblem,
  retract,
  springEnergy,
  springGradient,
  TANGENT_BANDWIDTH,
  tangentNewtonSystem,
  type SpringEnergyOptions,
} from '../../src/lib/spring/index.ts';
import { mulberry32 } from '../../src/lib/spring/solver.ts';

/** A wiggly curve of n frames through random keys, each frame scaled off the unit sphere by up to ±`offNorm`. */
function randomCurve(seed: number, n: number, keyIndices: number[], offNorm: number): Float64Array {
  const rand = mulberry32(seed);
  const keys = keyIndices.map(() => [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5] as const);
  const c = sampleCurve('slerp', keys, n, { distribute: 'uniform' });
  const f = c.frames;
  for (let i = 0; i < n; i++) {
    const isKey = keyIndices.includes(i);
    const s = isKey ? 1 : 1 + offNorm * (2 * rand() - 1);
    for (let k = 0; k < 4; k++) f[4 * i + k] = (f[4 * i + k] + (isKey ? 0 : 0.08 * (rand() - 0.5))) * s;
    if (!isKey && offNorm === 0) {
      const r = Math.hypot(f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]);
      for (let k = 0; k < 4; k++) f[4 * i + k] /= r;
    }
  }
  return f;
}

const N = 11;
const KEYS = [0, 4, 10];
const combos: SpringEnergyOptions[] = [];
for (const l of ['one', 'average'] as const)
  for (const ck of [1, 1.7])
    for (const cg of [0, 2])
      for (const cw of [0, 0.8]) combos.push({ l, ck, cg, cw });

describe('springGradient', () => {
  for (const opts of combos) {
    it(`equals central finite differences of springEnergy to 1e-6 (relative) with ${JSON.stringify(opts)}`, () => {
      const problem = createSpringProblem(N, KEYS, opts);
      for (const seed of [1, 2, 3]) {
        const f = randomCurve(seed, N, KEYS, 0.1);
        const g = new Float64Array(4 * N);
        const E = springGradient(problem, f, g);
        expect(E).toBeCloseTo(springEnergy(problem, f), 14);
        const h = 1e-6;
        let scale = 0;
        for (const v of g) scale = Math.max(scale, Math.abs(v));
        expect(scale).toBeGreaterThan(1e-3);
        for (let i = 0; i < 4 * N; i++) {
          const frame = i >> 2;
          const x = f[i];
          f[i] = x + h;
          const ep = springEnergy(problem, f);
          f[i] = x - h;
          const em = springEnergy(problem, f);
          f[i] = x;
          const fd = KEYS.includes(frame) ? 0 : (ep - em) / (2 * h);
          expect(Math.abs(g[i] - fd), `component ${i}`).toBeLessThanOrEqual(1e-6 * scale);
        }
      }
    });
  }

  it('is zero at key frames, as the report\u2019s algorithm sets it', () => {
    const problem = createSpringProblem(N, KEYS, { l: 'average', ck: 2, cg: 1, cw: 1 });
    const g = new Float64Array(4 * N);
    springGradient(problem, randomCurve(5, N, KEYS, 0.1), g);
    for (const k of KEYS) expect(Array.from(g.subarray(4 * k, 4 * k + 4))).toEqual([0, 0, 0, 0]);
  });
});

describe('springEnergy', () => {
  it('equals the analysis layer\u2019s energy (eq. 6.23) on unit frames for l = 1 and l = average, with and without c_k', () => {
    for (const l of ['one', 'average'] as const) {
      for (const ck of [1, 1.3]) {
        const f = randomCurve(7, N, KEYS, 0);
        const problem = createSpringProblem(N, KEYS, { l, ck });
        const e = energy(f, { l, ck, keyIndices: KEYS });
        expect(Math.abs(springEnergy(problem, f) - e)).toBeLessThanOrEqual(1e-13 * e);
      }
    }
  });

  it('adds c_g g(q)² (eq. 6.27) for frames off the sphere and c_w w(q)² (eq. 6.40) for uneven steps', () => {
    const f = randomCurve(8, N, KEYS, 0.1);
    const base = springEnergy(createSpringProblem(N, KEYS, {}), f);
    let pen = 0;
    for (let i = 0; i < N; i++) pen += (f[4 * i] ** 2 + f[4 * i + 1] ** 2 + f[4 * i + 2] ** 2 + f[4 * i + 3] ** 2 - 1) ** 2;
    expect(springEnergy(createSpringProblem(N, KEYS, { cg: 3 }), f)).toBeCloseTo(base + 3 * pen, 14);
    const dist = (a: number, b: number) => Math.hypot(...[0, 1, 2, 3].map((k) => f[4 * a + k] - f[4 * b + k]));
    let speed = 0;
    for (let i = 1; i < N - 1; i++) speed += (dist(i - 1, i) - dist(i, i + 1)) ** 2;
    expect(springEnergy(createSpringProblem(N, KEYS, { cw: 0.5 }), f)).toBeCloseTo(base + 0.5 * speed, 14);
  });

  it('weights exactly the curvature terms of interior key frames by c_k (not the end frames)', () => {
    const f = randomCurve(9, N, KEYS, 0);
    const e1 = springEnergy(createSpringProblem(N, KEYS, { ck: 1 }), f);
    const e2 = springEnergy(createSpringProblem(N, KEYS, { ck: 2 }), f);
    // The only interior key is frame 4: its term alone is doubled.
    const only4 = energy(f.slice(12, 24), { l: 'one' });
    expect(e2 - e1).toBeCloseTo(only4, 14);
  });

  it('rejects bad key indices and options with an InputError naming them', () => {
    expect(() => createSpringProblem(10, [0, 5, 8], {})).toThrow(/end at 9/);
    expect(() => createSpringProblem(10, [0, 5, 5, 9], {})).toThrow(/key 2/);
    expect(() => createSpringProblem(10, [0, 9], { ck: Number.NaN })).toThrow(/ck/);
    expect(() => createSpringProblem(10, [0, 9], { l: 'two' as 'one' })).toThrow(/l must be/);
  });
});

describe('tangentNewtonSystem', () => {
  /** φ(δ) = F(retract(q, δ)) for the fast solver's tangent coordinates. */
  function phi(problem: ReturnType<typeof createSpringProblem>, f: Float64Array, delta: Float64Array): number {
    const out = new Float64Array(f.length);
    retract(problem, f, delta, 1, out);
    return springEnergy(problem, out);
  }

  for (const opts of [{ l: 'one', ck: 1 }, { l: 'one', ck: 1.6 }, { l: 'average', ck: 1.3 }, { l: 'one', cw: 0.7 }, { l: 'average', ck: 1.2, cw: 0.3 }] as SpringEnergyOptions[]) {
    it(`gives the gradient and Hessian of δ ↦ F(normalize(q + Bδ)) at δ = 0 (finite differences, ${JSON.stringify(opts)})`, () => {
      const n = 9, keys = [0, 4, 8];
      const f = randomCurve(11, n, keys, 0);
      const problem = createSpringProblem(n, keys, opts);
      const m = 3 * n;
      const grad = new Float64Array(m);
      const hess = createBandMatrix(m, TANGENT_BANDWIDTH);
      const E = tangentNewtonSystem(problem, f, grad, hess, new Float64Array(4 * n));
      expect(Math.abs(E - springEnergy(problem, f))).toBeLessThan(1e-14 * E);
      const d = new Float64Array(m);
      const h = 1e-5;
      let gScale = 0;
      for (const v of grad) gScale = Math.max(gScale, Math.abs(v));
      for (let a = 0; a < m; a++) {
        d[a] = h; const p = phi(problem, f, d);
        d[a] = -h; const q = phi(problem, f, d);
        d[a] = 0;
        expect(Math.abs(grad[a] - (p - q) / (2 * h)), `gradient ${a}`).toBeLessThan(1e-7 * gScale);
      }
      const H = (r: number, c: number): number => (r >= c ? (r - c <= TANGENT_BANDWIDTH ? hess.data[r * (TANGENT_BANDWIDTH + 1) + r - c] : 0) : H(c, r));
      let hScale = 0;
      for (let r = 0; r < m; r++) hScale = Math.max(hScale, Math.abs(H(r, r)));
      const k = 1e-4;
      for (let a = 0; a < m; a++) {
        for (let b = 0; b <= a; b++) {
          const keyRow = keys.includes(Math.floor(a / 3)) || keys.includes(Math.floor(b / 3));
          let fd: number;
          if (keyRow) fd = a === b ? 1 : 0;
          else {
            const at = (sa: number, sb: number) => {
              d[a] += sa * k; d[b] += sb * k;
              const v = phi(problem, f, d);
              d[a] = 0; d[b] = 0;
              return v;
            };
            fd = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * k * k);
          }
          expect(Math.abs(H(a, b) - fd), `Hessian (${a}, ${b})`).toBeLessThan(2e-5 * hScale);
        }
      }
    });
  }
});

describe('bandCholesky', () => {
  it('solves a random symmetric positive definite band system like dense elimination would (residual 1e-12)', () => {
    const rand = mulberry32(3);
    const n = 40, b = 5;
    const A = createBandMatrix(n, b);
    for (let r = 0; r < n; r++) for (let c = Math.max(0, r - b); c <= r; c++) A.data[r * (b + 1) + r - c] = r === c ? 12 + rand() : rand() - 0.5;
    const x = Float64Array.from({ length: n }, () => rand() - 0.5);
    const y = bandMultiply(A, x, new Float64Array(n));
    const L = { ...A, data: Float64Array.from(A.data) };
    expect(bandCholesky(L)).toBe(true);
    const sol = bandCholeskySolve(L, y, new Float64Array(n));
    for (let i = 0; i < n; i++) expect(Math.abs(sol[i] - x[i])).toBeLessThan(1e-12);
  });

  /** Dense Cholesky row by row, every sum over k = 0 … j − 1 ascending (zeros included), 1/L_jj as a reciprocal. */
  function denseCholesky(A: number[][], shift: number): number[][] {
    const n = A.length;
    const L = A.map((r) => r.map(() => 0));
    const inv: number[] = [];
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < i; j++) {
        let t = A[i][j];
        for (let k = 0; k < j; k++) t -= L[i][k] * L[j][k];
        L[i][j] = t * inv[j];
      }
      let s = A[i][i] + shift;
      for (let k = 0; k < i; k++) s -= L[i][k] * L[i][k];
      L[i][i] = Math.sqrt(s);
      inv[i] = 1 / L[i][i];
    }
    return L;
  }
  /** A random symmetric positive definite band matrix, with entries at distance > 8 only in rows `wide`. */
  function randomBand(n: number, b: number, wide: (r: number) => boolean, seed: number): { band: ReturnType<typeof createBandMatrix>; dense: number[][] } {
    const rand = mulberry32(seed);
    const band = createBandMatrix(n, b);
    const dense = Array.from({ length: n }, () => new Array<number>(n).fill(0));
    for (let r = 0; r < n; r++) {
      for (let c = Math.max(0, r - b); c <= r; c++) {
        if (r - c > 8 && !wide(r)) continue;
        const v = r === c ? 3 * b + rand() : rand() - 0.5;
        band.data[r * (b + 1) + r - c] = v;
        dense[r][c] = v;
        dense[c][r] = v;
      }
    }
    return { band, dense };
  }

  for (const [b, label] of [[8, 'half-bandwidth 8 (unrolled rows)'], [14, 'half-bandwidth 14 with a few wide rows (envelope rows and unrolled ones)']] as const) {
    it(`at ${label}: the dense row-by-row factor bit for bit, and solutions to 1e-12`, () => {
      const n = 61;
      const { band, dense } = randomBand(n, b, (r) => r === 20 || r === 21 || r === 45, 5 + b);
      const L = denseCholesky(dense, 0.25);
      const F = { ...band, data: Float64Array.from(band.data) };
      expect(bandCholesky(F, 0.25)).toBe(true);
      for (let r = 0; r < n; r++) for (let c = Math.max(0, r - b); c <= r; c++) expect(Object.is(F.data[r * (b + 1) + r - c], L[r][c]), `L(${r}, ${c})`).toBe(true);
      // Unshifted: the solution of A x = y.
      const x = Float64Array.from({ length: n }, (_, i) => Math.sin(3 * i + 1));
      const y = bandMultiply(band, x, new Float64Array(n));
      expect(bandCholesky(band)).toBe(true);
      const sol = bandCholeskySolve(band, y, new Float64Array(n));
      for (let i = 0; i < n; i++) expect(Math.abs(sol[i] - x[i])).toBeLessThan(1e-12);
    });
  }

  it('at half-bandwidth 8 reports a pivot that fails past the first eight rows', () => {
    const n = 30, b = 8;
    const A = createBandMatrix(n, b);
    for (let r = 0; r < n; r++) A.data[r * (b + 1)] = r === 20 ? -1 : 2;
    expect(bandCholesky({ ...A, data: Float64Array.from(A.data) })).toBe(false);
    expect(bandCholesky({ ...A, data: Float64Array.from(A.data) }, 2)).toBe(true);
  });

  it('reports an indefinite matrix, and succeeds once the shift makes it definite', () => {
    const A = createBandMatrix(3, 1);
    A.data.set([1, 0, -1, 2, 1, 2]); // A00 = 1; A11 = −1, A10 = 2; A22 = 1, A21 = 2
    const copy = () => ({ ...A, data: Float64Array.from(A.data) });
    expect(bandCholesky(copy())).toBe(false);
    expect(bandCholesky(copy(), 10)).toBe(true);
  });
});

describe('spring energy on the presets', () => {
  it('is the analysis energy of the Slerp curve on table51 at 550 frames', () => {
    const p = getPreset('table51');
    const c = sampleCurve('slerp', p.keys, 550);
    const problem = createSpringProblem(550, c.keyIndices, {});
    expect(springEnergy(problem, c.frames)).toBeCloseTo(energy(c.frames, { l: 'one' }), 15);
  });
});
