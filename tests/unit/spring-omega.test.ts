/**
 * Angular velocity at any key (issue 15): Spring honours the discrete constraints exactly and reaches the
 * constrained optimum of an independent optimizer (scipy BFGS, tests/fixtures/make-beyond-fixtures.py),
 * both solvers keep the constraints, Hermite takes ω at any key, and impossible constraints are InputErrors.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  computeCurve,
  conj,
  createCurve,
  createSpringProblem,
  fromAxisAngle,
  InputError,
  log,
  mul,
  prepareKeys,
  spring,
  springEnergy,
  type Quat,
  type Vec3,
} from '../../src/lib/internals.ts';

interface OmegaCase { keys: Quat[]; keyIndices: number[]; frames: number; omega: (Vec3 | null)[]; ck: number; energy: number }
const fixture = JSON.parse(readFileSync(new URL('../fixtures/beyond.json', import.meta.url), 'utf8')) as { springOmega: OmegaCase[] };

const frame = (f: Float64Array, j: number): Quat => [f[4 * j]!, f[4 * j + 1]!, f[4 * j + 2]!, f[4 * j + 3]!];
const vecLog = (q: Quat): Vec3 => {
  const l = log(q);
  return [l[1], l[2], l[3]];
};

/** Largest error of the discrete constraints of issue 15 on the frames, in radians per unit time. */
function constraintError(f: Float64Array, keyIndices: ArrayLike<number>, omega: readonly (Vec3 | null)[], dt: number): number {
  const n = f.length >> 2;
  const K = keyIndices.length;
  let worst = 0;
  omega.forEach((w, k) => {
    if (!w) return;
    const i = keyIndices[k]!;
    let got: Vec3;
    if (k === 0) got = vecLog(mul(frame(f, 1), conj(frame(f, 0)))).map((v) => (2 * v) / dt) as unknown as Vec3;
    else if (k === K - 1) got = vecLog(mul(frame(f, n - 1), conj(frame(f, n - 2)))).map((v) => (2 * v) / dt) as unknown as Vec3;
    else got = vecLog(mul(frame(f, i + 1), conj(frame(f, i - 1)))).map((v) => v / dt) as unknown as Vec3;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[c]! - w[c]!));
  });
  return worst;
}

describe('Spring with angular velocity at keys reaches the constrained optimum', () => {
  fixture.springOmega.forEach((c, n) => {
    const where = c.omega.map((w, k) => (w ? k : -1)).filter((k) => k >= 0).join(', ');
    it(`case ${n}: ω at key(s) ${where}, ${c.frames} frames: fast within 1e-9 of scipy's optimum, constraints to 1e-13, keys bit for bit`, () => {
      const r = spring(c.keys, c.frames, { keyIndices: c.keyIndices, omega: c.omega, ck: c.ck });
      expect(r.status).toBe('converged');
      expect(r.iterations).toBeLessThanOrEqual(6);
      const E = springEnergy(createSpringProblem(c.frames, c.keyIndices, { ck: c.ck }), r.curve.frames);
      expect(Math.abs(E - c.energy) / c.energy).toBeLessThan(1e-9);
      expect(constraintError(r.curve.frames, c.keyIndices, c.omega, 1)).toBeLessThan(1e-13);
      prepareKeys(c.keys).forEach((q, k) => expect(frame(r.curve.frames, c.keyIndices[k]!)).toEqual(q));
      // Without the constraints the minimum is lower: the constraints are not a no-op.
      const free = spring(c.keys, c.frames, { keyIndices: c.keyIndices, ck: c.ck });
      expect(springEnergy(createSpringProblem(c.frames, c.keyIndices, { ck: c.ck }), free.curve.frames)).toBeLessThan(E * (1 - 1e-6));
    });
    it(`case ${n}: a warm re-solve after ω changes by 10 % (the kept factor of the constrained band) reaches the cold constrained minimum (1e-9), constraints to 1e-13`, () => {
      const base = spring(c.keys, c.frames, { keyIndices: c.keyIndices, omega: c.omega, ck: c.ck });
      const omega = c.omega.map((w) => (w ? ([1.1 * w[0] + 1e-3, 1.1 * w[1], 1.1 * w[2]] as Vec3) : null));
      const warm = spring(c.keys, c.frames, { omega, ck: c.ck, warm: base.curve });
      const cold = spring(c.keys, c.frames, { keyIndices: c.keyIndices, omega, ck: c.ck });
      const F = (f: Float64Array) => springEnergy(createSpringProblem(c.frames, c.keyIndices, { ck: c.ck }), f);
      expect(warm.status).toBe('converged');
      expect(Math.abs(F(warm.curve.frames) / F(cold.curve.frames) - 1)).toBeLessThan(1e-9);
      expect(constraintError(warm.curve.frames, c.keyIndices, omega, 1)).toBeLessThan(1e-13);
      prepareKeys(c.keys).forEach((q, k) => expect(frame(warm.curve.frames, c.keyIndices[k]!)).toEqual(q));
    });
    it(`case ${n}: the paper solver keeps the constraints exactly and descends toward the same optimum`, () => {
      const r = spring(c.keys, c.frames, { keyIndices: c.keyIndices, omega: c.omega, ck: c.ck, solver: 'paper', schedule: [{ frames: c.frames, iterations: 3000 }] });
      expect(constraintError(r.curve.frames, c.keyIndices, c.omega, 1)).toBeLessThan(1e-13);
      const E = springEnergy(createSpringProblem(c.frames, c.keyIndices, { ck: c.ck }), r.curve.frames);
      expect(E).toBeGreaterThan(c.energy * (1 - 1e-9));
      expect(E).toBeLessThan(c.energy * 1.01);
    });
  });

  it('with key times, Δt is one frame of the equally spaced times, and the report schedule keeps the constraints', () => {
    const keys = [fromAxisAngle([0, 0, 1], 0), fromAxisAngle([0, 1, 0], 0.8), fromAxisAngle([1, 0, 0], 1.2), fromAxisAngle([0, 0, 1], 1.6)];
    const times = [0, 0.6, 2, 2.5];
    const omega: (Vec3 | null)[] = [[0, 0, 0.4], [0.3, -0.2, 0.5], null, [0.2, 0.1, -0.3]];
    const n = 251;
    const dt = 2.5 / (n - 1);
    for (const solver of ['fast', 'paper'] as const) {
      const r = computeCurve('spring', keys, n, { times, omega, solver });
      expect(Array.from(r.curve.keyIndices)).toEqual([0, 60, 200, 250]);
      expect(r.times![60]).toBeCloseTo(0.6, 12);
      expect(constraintError(r.curve.frames, r.curve.keyIndices, omega, dt)).toBeLessThan(1e-12);
    }
    // Evaluating between frames: createCurve Slerps the solved frames.
    const c = createCurve('spring', keys, { times, omega, frames: n });
    const s = computeCurve('spring', keys, n, { times, omega });
    expect(c.evaluate(s.times![17]!)).toEqual(frame(s.curve.frames, 17));
  });
});

describe('impossible constraints are InputErrors naming the key and field', () => {
  const keys = [fromAxisAngle([0, 0, 1], 0), fromAxisAngle([0, 0, 1], 0.5), fromAxisAngle([0, 0, 1], 1)];
  it('|ω|·Δt of π or more per frame', () => {
    expect(() => spring(keys, 30, { keyIndices: [0, 15, 29], omega: [null, [0, 0, 3.2], null] })).toThrow(/key 1\.omega: \|ω\|·Δt = 3\.200 .*too large for a frame/);
  });
  it('an interior key whose neighbours are both key frames', () => {
    expect(() => spring([...keys, fromAxisAngle([0, 1, 0], 1)], 30, { keyIndices: [0, 1, 2, 29], omega: [null, [0, 0, 0.3], null, null] })).toThrow(/key 1\.omega: its constraint contradicts/);
  });
  it('not three finite numbers', () => {
    expect(() => spring(keys, 30, { omega: [null, [0, NaN, 0] as unknown as Vec3, null] })).toThrow(InputError);
    expect(() => spring(keys, 30, { omega: [null, [0, 1] as unknown as Vec3, null] })).toThrow(/key 1\.omega must be three finite numbers/);
  });
});

describe('Hermite takes ω at any key', () => {
  const keys = [fromAxisAngle([0, 0, 1], 0), fromAxisAngle([0, 1, 0], 0.7), fromAxisAngle([1, 0, 1], 1.1), fromAxisAngle([0, 0, 1], 1.5)];
  const times = [0, 1, 1.8, 3];
  const w: Vec3 = [0.4, -0.3, 0.9];
  /** Spatial angular velocity 2 q̇ q⁻¹ by central differences of a curve of time. */
  function rate(f: (t: number) => Quat, t: number, h: number): Vec3 {
    const a = f(t - h), b = f(t + h), q = f(t);
    const d: Quat = [(b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h), (b[2] - a[2]) / (2 * h), (b[3] - a[3]) / (2 * h)];
    const m = mul(d, conj(q));
    return [2 * m[1], 2 * m[2], 2 * m[3]];
  }
  it('the curve has the prescribed ω (radians per unit time) at an interior key from both sides, with key times', () => {
    const c = createCurve('hermite', keys, { times, omega: [null, null, w, null] });
    const e = (t: number) => c.evaluate(t);
    for (const side of [-1, 1]) {
      const got = rate(e, 1.8 + side * 2e-7, 1e-7);
      for (let k = 0; k < 3; k++) expect(got[k]).toBeCloseTo(w[k]!, 4);
    }
  });
  it('keys without ω keep the default tangents: the curve is unchanged on intervals away from the key', () => {
    const a = createCurve('hermite', keys, { times }).evaluate(0.5);
    const b = createCurve('hermite', keys, { times, omega: [null, null, null, w] }).evaluate(0.5);
    expect(b).toEqual(a);
    const c = createCurve('hermite', keys, { times, omega: [null, null, w, null] }).evaluate(1.4);
    expect(Math.abs(c[1] - createCurve('hermite', keys, { times }).evaluate(1.4)[1])).toBeGreaterThan(1e-3);
  });
  it('without times one frame is one unit of time: ω at the key of the sampled curve', () => {
    const n = 301;
    const perFrame: Vec3 = [w[0] / 100, w[1] / 100, w[2] / 100];
    const r = computeCurve('hermite', keys, n, { omega: [null, perFrame, null, null], distribute: 'uniform' });
    const i = r.curve.keyIndices[1]!;
    const got = vecLog(mul(frame(r.curve.frames, i + 1), conj(frame(r.curve.frames, i - 1))));
    // The one-sided second derivatives differ at the key, so the central difference over frames is right
    // to first order only (here 1 %); a tangent per unit h instead of per frame would be 100 times off.
    const err = Math.hypot(got[0] - perFrame[0], got[1] - perFrame[1], got[2] - perFrame[2]) / Math.hypot(...perFrame);
    expect(err).toBeLessThan(0.02);
  });
});
