/** Bézier quaternion curves (second seed, 3.2) and Hermite quaternion curves, exact and Hanotaux–Peroche's naive ones (3.5). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angularVelocity,
  bezierControlPoints,
  conj,
  deCasteljau,
  hermiteAngularVelocities,
  hermiteLog,
  hermitePoints,
  hermiteTangents,
  log,
  mul,
  prepareKeys,
  sampleCurve,
  slerp,
  type Quat,
  type Vec3,
} from '../../src/lib/internals.ts';
import { centralDiff, curveRuns, diff, keySequence, pointRuns, unit } from './interp-helpers.ts';

const L = (x: Quat, y: Quat) => log(mul(x, conj(y)));
const scaleQ = (q: Quat, s: number): Quat => [q[0] * s, q[1] * s, q[2] * s, q[3] * s];

/** n control points each within ≈0.6 rad of the previous one. */
const controls = (n: number) =>
  fc.tuple(unit, fc.array(unit, { minLength: n - 1, maxLength: n - 1 })).map(([q0, us]) => {
    const out = [q0];
    for (const u of us) out.push(slerp(out[out.length - 1]!, u, 0.3));
    return out;
  });

describe('de Casteljau on S³ (seed 3.2)', () => {
  it('meets its end points bit for bit', () => {
    fc.assert(
      fc.property(controls(4), (pts) => {
        expect(deCasteljau(pts, 0)).toEqual([...pts[0]!]);
        expect(deCasteljau(pts, 1)).toEqual([...pts[3]!]);
      }),
      pointRuns,
    );
  });

  for (const n of [2, 3, 4, 5]) {
    it(`with n = ${n} control points its end derivatives are (n − 1)·γ′: (n − 1) log(q_2 q_1⁻¹) q_1 and (n − 1) log(q_n q_{n−1}⁻¹) q_n, to 1e-8`, () => {
      fc.assert(
        fc.property(controls(n), (pts) => {
          const d0 = centralDiff((t) => deCasteljau(pts, t), 0);
          const d1 = centralDiff((t) => deCasteljau(pts, t), 1);
          expect(diff(d0, scaleQ(mul(L(pts[1]!, pts[0]!), pts[0]!), n - 1))).toBeLessThan(1e-8);
          expect(diff(d1, scaleQ(mul(L(pts[n - 1]!, pts[n - 2]!), pts[n - 1]!), n - 1))).toBeLessThan(1e-8);
        }),
        pointRuns,
      );
    });
  }

  it('the Catmull-Rom-style control points make the sampled curve C¹ at every key: left and right derivatives agree to 1e-7', () => {
    fc.assert(
      fc.property(keySequence(3, 6), (keys) => {
        const b = bezierControlPoints(keys);
        for (let i = 1; i + 1 < keys.length; i++) {
          const left = centralDiff((t) => deCasteljau(b.slice(4 * (i - 1), 4 * i), t), 1);
          const right = centralDiff((t) => deCasteljau(b.slice(4 * i, 4 * i + 4), t), 0);
          expect(diff(left, right)).toBeLessThan(1e-7);
        }
      }),
      curveRuns,
    );
  });
});

describe('Hermite quaternion curves (seed 3.5)', () => {
  const omega = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })).map((v) => v as Vec3);

  /** ω at t of the segment between keys a, b with end angular velocities w0, w1, by central differences. */
  function measured(a: Quat, b: Quat, w0: Vec3, w1: Vec3, variant: 'exact' | 'naive', t: 0 | 1): Vec3 {
    const keys = [a, b];
    const p = hermitePoints(keys);
    const v = hermiteTangents(keys, hermiteAngularVelocities(keys, w0, w1), variant);
    const f = (s: number) => hermiteLog(p[0]!, v[0]!, p[1]!, v[1]!, s);
    return angularVelocity(f(t), centralDiff(f, t));
  }

  it('the exact curve reproduces the given end angular velocities to 1e-8', () => {
    fc.assert(
      fc.property(keySequence(2, 2, 1.0, true), omega, omega, ([a, b], w0, w1) => {
        expect(diff(measured(a!, b!, w0, w1, 'exact', 0), w0)).toBeLessThan(1e-8);
        expect(diff(measured(a!, b!, w0, w1, 'exact', 1), w1)).toBeLessThan(1e-8);
      }),
      pointRuns,
    );
  });

  it("the naive (Hanotaux–Peroche) curve misses them: by more than 1e-3 for ω = (1, 2, 3) at keys off the ω axis", () => {
    const a: Quat = [Math.cos(0.6), Math.sin(0.6), 0, 0];
    const b: Quat = [Math.cos(0.9), 0, Math.sin(0.9), 0];
    const w: Vec3 = [1, 2, 3];
    expect(diff(measured(a, b, w, w, 'naive', 0), w)).toBeGreaterThan(1e-3);
    expect(diff(measured(a, b, w, w, 'naive', 1), w)).toBeGreaterThan(1e-3);
    expect(diff(measured(a, b, w, w, 'exact', 0), w)).toBeLessThan(1e-8);
  });

  it('the naive curve is right at the identity, where dexp is the identity map (seed Theorem 3)', () => {
    const w: Vec3 = [0.3, -0.2, 0.5];
    const b: Quat = [Math.cos(0.5), 0, 0, Math.sin(0.5)];
    expect(diff(measured([1, 0, 0, 0], b, w, w, 'naive', 0), w)).toBeLessThan(1e-8);
  });

  it('the sampled Hermite curve meets every key and its end velocities through the sampler options', () => {
    fc.assert(
      fc.property(keySequence(3, 4, 0.3, true), omega, omega, (keys, w0, w1) => {
        const n = 200;
        const c = sampleCurve('hermite', keys, n, { omega0: w0, omega1: w1 });
        const prepared = prepareKeys(keys);
        prepared.forEach((k, i) => expect(Array.from(c.frames.subarray(4 * c.keyIndices[i]!, 4 * c.keyIndices[i]! + 4))).toEqual([...k]));
        // The keys were normalized by the sampler, which moves them by at most a rounding.
        prepared.forEach((k, i) => expect(diff(k, keys[i]!)).toBeLessThan(3e-16));
        // The end angular velocities reach the sampled curve: its first step turns by ≈ |ω0|·Δh.
        const dh = 1 / c.keyIndices[1]!;
        const first = angularVelocity(prepared[0]!, [(c.frames[4]! - c.frames[0]!) / dh, (c.frames[5]! - c.frames[1]!) / dh, (c.frames[6]! - c.frames[2]!) / dh, (c.frames[7]! - c.frames[3]!) / dh]);
        expect(diff(first, w0)).toBeLessThan(0.2 * (1 + Math.hypot(...w0)));
        // exp(log q) = q only to rounding, so the formula's own end point is within 1e-15 of the key.
        const p = hermitePoints(keys);
        for (let i = 0; i < keys.length; i++) expect(diff(hermiteLog(p[i]!, [0, 0, 0], p[i]!, [0, 0, 0], 0), keys[i]!)).toBeLessThan(1e-15);
      }),
      curveRuns,
    );
  });
});
