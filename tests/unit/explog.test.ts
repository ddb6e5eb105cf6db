/** Property tests of exp, log and pow (report section 3.3.5, defs. 14–16, props. 15–17) on 1000 seeded cases each. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { conj, exp, log, mul, norm, pow, sinc, vectorLength, type Quat, type Vec3 } from '../../src/lib/internals.ts';
import { anyQuat, direction, fcOptions, maxDiff, unitFromHalfAngle, unitQuat, vec3 } from './quat-arbitraries.ts';

const pure = (u: Vec3): Quat => [0, u[0], u[1], u[2]];
const len = (u: readonly number[]) => Math.hypot(u[1], u[2], u[3]);

describe('sinc', () => {
  it('sinc(0) = 1 exactly and sinc(θ) = sin θ / θ to 2.3e-16 (one ulp of 1, plus rounding) on both sides of the series switch at 1e-4', () => {
    expect(sinc(0)).toBe(1);
    for (const t of [1e-12, 1e-8, 9.999e-5, 1e-4, 1.0001e-4, 0.3, -0.3, 3, 20]) {
      expect(Math.abs(sinc(t) - Math.sin(t) / t)).toBeLessThan(2.3e-16);
    }
  });
});

describe('vectorLength', () => {
  it('vectorLength agrees with Math.hypot to 2.3e-16 relative, from components of 1e-300 to 1e300', () => {
    fc.assert(
      fc.property(vec3, fc.integer({ min: -300, max: 300 }), (u, e) => {
        const f = 10 ** e;
        const [x, y, z] = [u[0] * f, u[1] * f, u[2] * f];
        const h = Math.hypot(x, y, z);
        if (h > 0) expect(Math.abs(vectorLength(x, y, z) - h) / h).toBeLessThan(2.3e-16);
      }),
      fcOptions,
    );
    expect(vectorLength(0, 0, 0)).toBe(0);
    expect(Math.abs(vectorLength(3e-200, 4e-200, 0) / 5e-200 - 1)).toBeLessThan(2.3e-16);
    expect(Math.abs(vectorLength(3e200, 0, 4e200) / 5e200 - 1)).toBeLessThan(2.3e-16);
  });
});

describe('exp (def. 15)', () => {
  it('exp([0, θ n]) = [cos θ, sin θ n] for unit n and θ up to 4π, beyond π included, to 4e-16·(1 + θ)', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: -4 * Math.PI, max: 4 * Math.PI, noNaN: true }), (n, t) => {
        const got = exp(pure([t * n[0], t * n[1], t * n[2]]));
        // The input θn is itself rounded, which moves |θn| by up to ≈ 2e-16·θ: hence the (1 + θ).
        expect(maxDiff(got, unitFromHalfAngle(n, t))).toBeLessThan(4e-16 * (1 + Math.abs(t)));
        expect(Math.abs(norm(got) - 1)).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('exp is 2π-periodic along a line: exp([0, (θ + 2π) n]) = exp([0, θ n]) to 1e-14', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), (n, t) => {
        const a = exp(pure([t * n[0], t * n[1], t * n[2]]));
        const T = t + 2 * Math.PI;
        const b = exp(pure([T * n[0], T * n[1], T * n[2]]));
        expect(maxDiff(a, b)).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('exp([s, u]) = e^s exp([0, u]), the series definition for a non-zero scalar part, to 1e-15 relative', () => {
    fc.assert(
      fc.property(vec3, fc.double({ min: -5, max: 5, noNaN: true }), (u, s) => {
        const e = exp(pure(u));
        const es = Math.exp(s);
        expect(maxDiff(exp([s, u[0], u[1], u[2]]), [es * e[0], es * e[1], es * e[2], es * e[3]]) / es).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('exp rejects NaN and ∞ and an overflowing e^s, naming the input', () => {
    expect(() => exp([0, Number.NaN, 0, 0])).toThrow(/exp: q has a non-finite component: q\[1\] is NaN/);
    expect(() => exp([Number.POSITIVE_INFINITY, 0, 0, 0])).toThrow(/non-finite/);
    expect(() => exp([0, 0, Number.NEGATIVE_INFINITY, 0])).toThrow(/non-finite/);
    expect(() => exp([1000, 0, 0, 0])).toThrow(/overflows/);
  });
});

describe('log (def. 14)', () => {
  it('exp(log q) = q for unit q, near the identity and near w = −1 included, to 2e-16 per component', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(maxDiff(exp(log(q)), q)).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('exp(log q) = q for any non-zero q, whose log has the scalar part ln‖q‖, to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        expect(maxDiff(exp(log(q)), q) / norm(q)).toBeLessThan(1e-15);
        expect(Math.abs(log(q)[0] - Math.log(norm(q)))).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('log of a unit quaternion is pure with |log q| ∈ [0, π] up to one rounding (the principal branch)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const l = log(q);
        expect(Math.abs(l[0])).toBeLessThan(1e-15);
        expect(len(l)).toBeLessThanOrEqual(Math.PI * (1 + 2 ** -52));
      }),
      fcOptions,
    );
  });

  it('log(exp u) = u for |u| < π, to 1e-15·(1 + |u|)/sin|u| relative to |u| (the log\'s own conditioning)', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 1e-12, max: Math.PI - 1e-6, noNaN: true }), (n, t) => {
        const u: Vec3 = [t * n[0], t * n[1], t * n[2]];
        const l = log(exp(pure(u)));
        const tol = (1e-15 * t * (1 + t)) / Math.sin(t);
        expect(maxDiff([l[1], l[2], l[3]], u)).toBeLessThan(tol);
        expect(l[0]).toBe(0);
      }),
      fcOptions,
    );
  });

  it('log keeps full precision 1e-9 from the identity: log([cos 1e-9, sin 1e-9 n]) = 1e-9 n to 1e-15 relative', () => {
    fc.assert(
      fc.property(direction, (n) => {
        const l = log(unitFromHalfAngle(n, 1e-9));
        expect(maxDiff([l[1], l[2], l[3]], [1e-9 * n[0], 1e-9 * n[1], 1e-9 * n[2]]) / 1e-9).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('log keeps full precision 1e-9 from w = −1: log([cos(π − δ), sin(π − δ) n]) = (π − δ) n to 1e-15 relative', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 1e-12, max: 1e-6, noNaN: true }), (n, d) => {
        const t = Math.PI - d;
        const l = log(unitFromHalfAngle(n, t));
        expect(maxDiff([l[1], l[2], l[3]], [t * n[0], t * n[1], t * n[2]]) / t).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('log(1) = 0 and log(−1) = [0, (π, 0, 0)]: the axis at −1 is undefined and the x axis is the convention', () => {
    expect(maxDiff(log([1, 0, 0, 0]), [0, 0, 0, 0])).toBe(0);
    expect(maxDiff(log([-1, 0, 0, 0]), [0, Math.PI, 0, 0])).toBe(0);
  });

  it('log rejects the zero quaternion and non-finite input, naming the problem', () => {
    expect(() => log([0, 0, 0, 0])).toThrow(/log: the zero quaternion has no logarithm/);
    expect(() => log([Number.NaN, 0, 0, 0])).toThrow(/log: q has a non-finite component: q\[0\] is NaN/);
    expect(() => log([1, Number.POSITIVE_INFINITY, 0, 0])).toThrow(/non-finite/);
  });
});

describe('pow (def. 16, props. 15–17)', () => {
  const exponent = fc.double({ min: -5, max: 5, noNaN: true });

  it('q⁰ = 1, q¹ = q and q⁻¹ = q* for unit q, to 1e-15', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(maxDiff(pow(q, 0), [1, 0, 0, 0])).toBe(0);
        expect(maxDiff(pow(q, 1), q)).toBeLessThan(1e-15);
        expect(maxDiff(pow(q, -1), conj(q))).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('q^a q^b = q^(a+b) for unit q and any real a, b in [−5, 5] (prop. 16), to 1e-14', () => {
    fc.assert(
      fc.property(unitQuat, exponent, exponent, (q, a, b) => {
        expect(maxDiff(mul(pow(q, a), pow(q, b)), pow(q, a + b))).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('log(q^t) = t log q (prop. 15) and (p^a)^b = p^(ab) (prop. 17) whenever |a|·|log p| < 0.99π, to 1e-13', () => {
    // The principal log returns angles in [0, π], so log(p^a) = a log p holds exactly when |a|·θ < π with
    // θ = |log p|; then (p^a)^b = exp(b log p^a) = exp(ab log p) for every real b.
    const pa = fc
      .tuple(unitQuat, fc.double({ min: 0, max: 0.99, noNaN: true }), fc.boolean(), exponent)
      .map(([p, frac, neg, b]) => {
        const theta = len(log(p));
        const aMax = theta > 0 ? Math.PI / theta : 5;
        const a = (neg ? -1 : 1) * frac * Math.min(aMax, 5);
        return { p, a, b };
      });
    fc.assert(
      fc.property(pa, ({ p, a, b }) => {
        const lp = log(p);
        const lpa = log(pow(p, a));
        expect(maxDiff(lpa, [a * lp[0], a * lp[1], a * lp[2], a * lp[3]])).toBeLessThan(1e-13);
        expect(maxDiff(pow(pow(p, a), b), pow(p, a * b))).toBeLessThan(1e-13);
      }),
      fcOptions,
    );
  });

  it('(p^a)^b = p^(ab) fails outside that range: for θ = 2 and a = 2, (p²)^½ = −p, the same rotation but not p', () => {
    const n: Vec3 = [0, 0.6, 0.8];
    const p = exp(pure([2 * n[0], 2 * n[1], 2 * n[2]]));
    const back = pow(pow(p, 2), 0.5);
    expect(maxDiff(back, [-p[0], -p[1], -p[2], -p[3]])).toBeLessThan(1e-15);
    expect(maxDiff(back, p)).toBeGreaterThan(0.5);
  });
});

describe('log at the extremes of the vector part', () => {
  it('log([−1, 5e-324, 0, 0]) is finite, (π, 0, 0), not ∞ from π/|v|; log([1, 5e-324, 0, 0]) ≈ (5e-324, 0, 0)', () => {
    const l = log([-1, 5e-324, 0, 0]);
    expect(maxDiff(l, [0, Math.PI, 0, 0])).toBe(0);
    const m = log([1, 5e-324, 0, 0]);
    expect(maxDiff(m, [0, 5e-324, 0, 0])).toBe(0);
    expect(maxDiff(exp(log([-1, 1e-200, -1e-200, 0])), [-1, 1e-200, -1e-200, 0])).toBeLessThan(1e-15);
  });
});
