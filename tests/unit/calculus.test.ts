/** Tests of the seed's calculus: dexp (Theorems 2, 3), the left inverse and angular velocity ↔ tangent (section 3.5). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angularVelocity,
  angularVelocityToTangent,
  applyDexp,
  dexp,
  exp,
  leftInverse,
  log,
  mul,
  quatDerivative,
  rotate,
  tangentToAngularVelocity,
  type Quat,
  type Vec3,
} from '../../src/lib/internals.ts';
import { direction, fcOptions, magnitude, maxDiff, unitFromHalfAngle, unitQuat, vec3 } from './quat-arbitraries.ts';

/** exp of the pure quaternion [0, v] as a plain 4-vector. */
function expV(v: readonly number[]): number[] {
  return [...exp([0, v[0], v[1], v[2]])];
}

/** Central finite-difference Jacobian of exp at v, 4×3, step h. */
function fdJacobian(v: Vec3, h: number): number[][] {
  const J = [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (let j = 0; j < 3; j++) {
    const plus = [...v];
    const minus = [...v];
    plus[j] += h;
    minus[j] -= h;
    const ep = expV(plus);
    const em = expV(minus);
    for (let i = 0; i < 4; i++) J[i][j] = (ep[i] - em[i]) / (2 * h);
  }
  return J;
}

const flat = (m: number[][]): number[] => m.flat();

/** Unit quaternions whose principal log stays clear of |log q| = π, where dexp is singular. */
const regularUnitQuat = unitQuat.filter((q) => Math.hypot(...log(q)) < Math.PI - 1e-3);

const omegaArb: fc.Arbitrary<Vec3> = fc.tuple(direction, fc.double({ min: 0, max: 20, noNaN: true })).map(([d, m]) => [d[0] * m, d[1] * m, d[2] * m] as Vec3);

describe('dexp, the Jacobian of exp at a pure quaternion (seed Theorems 2 and 3)', () => {
  it('dexp(v) equals the central finite difference of exp to 1e-7 on 1000 seeded v, |v| from 1e-9 to 4π', () => {
    fc.assert(
      fc.property(vec3, (v) => {
        // h = 1e-5: truncation error ≈ h²/6 ≈ 2e-11, rounding ≈ 1e-16/h = 1e-11.
        expect(maxDiff(flat(dexp(v)), flat(fdJacobian(v, 1e-5)))).toBeLessThan(1e-7);
      }),
      fcOptions,
    );
  });

  it('dexp at 0 is exactly [0 0 0; 1 0 0; 0 1 0; 0 0 1] (seed Theorem 3)', () => {
    const limit = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
    const got = flat(dexp([0, 0, 0]));
    expect(got.every((x, i) => Math.abs(x - limit[i]) === 0)).toBe(true);
  });

  it('dexp approaches the Theorem-3 limit at first order: within 1.01·|v| of it at |v| = 1e-6, no NaN at |v| = 1e-300', () => {
    const limit = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
    expect(maxDiff(flat(dexp([6e-7, -8e-7, 0])), limit)).toBeLessThan(1.01e-6);
    const tiny = flat(dexp([1e-300, 0, -1e-300]));
    expect(tiny.every(Number.isFinite)).toBe(true);
    expect(maxDiff(tiny, limit)).toBeLessThan(2e-300);
  });

  it('dexp keeps full relative accuracy for tiny |v|: the v vᵀ coefficient is −1/3 + |v|²/30 to 1e-15 relative', () => {
    for (const t of [1e-8, 1e-5, 1e-3, 0.05]) {
      const v: Vec3 = [t * 0.6, t * 0.8, 0];
      const g = dexp(v)[1][1] / (v[0] * v[1]); // row 1 is the x component of exp, column 1 is ∂/∂y
      const expected = -1 / 3 + (t * t) / 30 - t ** 4 / 840 + t ** 6 / 45360;
      expect(Math.abs(g - expected) / (1 / 3)).toBeLessThan(1e-15);
    }
  });

  it('dexp matches Theorem 2\'s closed form to 1e-15 across the switch to the series at |v| = 0.1', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 0.05, max: 0.2, noNaN: true }), (d, m) => {
        const v: Vec3 = [d[0] * m, d[1] * m, d[2] * m];
        const c = Math.cos(m);
        const s = Math.sin(m);
        const k = c / m ** 2 - s / m ** 3;
        const closed = [
          [(-s / m) * v[0], (-s / m) * v[1], (-s / m) * v[2]],
          [k * v[0] * v[0] + s / m, k * v[0] * v[1], k * v[0] * v[2]],
          [k * v[0] * v[1], k * v[1] * v[1] + s / m, k * v[1] * v[2]],
          [k * v[0] * v[2], k * v[1] * v[2], k * v[2] * v[2] + s / m],
        ];
        expect(maxDiff(flat(dexp(v)), flat(closed))).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('dexp matches the seed\'s Theorem-2 entries written out for v = (0.3, −1.2, 2.5)', () => {
    const v: Vec3 = [0.3, -1.2, 2.5];
    const n = Math.hypot(...v);
    const c = Math.cos(n);
    const s = Math.sin(n);
    const k = c / n ** 2 - s / n ** 3;
    const expected = [
      [(-s / n) * v[0], (-s / n) * v[1], (-s / n) * v[2]],
      [k * v[0] * v[0] + s / n, k * v[0] * v[1], k * v[0] * v[2]],
      [k * v[0] * v[1], k * v[1] * v[1] + s / n, k * v[1] * v[2]],
      [k * v[0] * v[2], k * v[1] * v[2], k * v[2] * v[2] + s / n],
    ];
    expect(maxDiff(flat(dexp(v)), flat(expected))).toBeLessThan(1e-15);
  });

  it('applyDexp(v, dv) equals the matrix product dexp(v)·dv to 1e-15', () => {
    fc.assert(
      fc.property(vec3, vec3, (v, dv) => {
        const J = dexp(v);
        const prod = J.map((row) => row[0] * dv[0] + row[1] * dv[1] + row[2] * dv[2]);
        const scaleRef = 1 + Math.hypot(...dv);
        expect(maxDiff([...applyDexp(v, dv)], prod) / scaleRef).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('the columns of dexp(v) are tangent to S³ at exp(v): exp(v)·a_i = 0 to 1e-15', () => {
    fc.assert(
      fc.property(vec3, (v) => {
        const q = expV(v);
        const J = dexp(v);
        for (let j = 0; j < 3; j++) {
          expect(Math.abs(q[0] * J[0][j] + q[1] * J[1][j] + q[2] * J[2][j] + q[3] * J[3][j])).toBeLessThan(1e-15);
        }
      }),
      fcOptions,
    );
  });

  it('dexp rejects a non-finite v with an error naming it', () => {
    expect(() => dexp([0, Number.NaN, 0])).toThrow(/dexp: v has a non-finite component: v\[1\] is NaN/);
  });
});

describe('leftInverse, (AᵀA)⁻¹Aᵀ (seed section 3.5)', () => {
  it('leftInverse(dexp(v)) · dexp(v) is the 3×3 identity to 1e-10 for |v| ≤ 3', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 0, max: 3, noNaN: true }), (d, m) => {
        const A = dexp([d[0] * m, d[1] * m, d[2] * m]);
        const L = leftInverse(A);
        const LA = [0, 1, 2].map((r) => [0, 1, 2].map((c) => L[r].reduce((acc, x, k) => acc + x * A[k][c], 0)));
        expect(maxDiff(flat(LA), [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBeLessThan(1e-10);
      }),
      fcOptions,
    );
  });

  it('leftInverse gives the least-squares solution: the residual A x − w is orthogonal to A\'s columns', () => {
    const A = [
      [1, 2, 0],
      [0, 1, 0],
      [3, 0, 1],
      [0, 0, 2],
    ];
    const w = [1, -2, 0.5, 4];
    const L = leftInverse(A);
    const x = L.map((row) => row.reduce((acc, v, k) => acc + v * w[k], 0));
    const r = A.map((row, i) => row[0] * x[0] + row[1] * x[1] + row[2] * x[2] - w[i]);
    for (let c = 0; c < 3; c++) expect(Math.abs(A.reduce((acc, row, i) => acc + row[c] * r[i], 0))).toBeLessThan(1e-14);
  });

  it('leftInverse throws when AᵀA is singular: dexp at |v| = π, and a matrix with a repeated column', () => {
    expect(() => leftInverse(dexp([Math.PI, 0, 0]))).toThrow(/AᵀA is singular/);
    expect(() => leftInverse([
      [1, 1, 0],
      [2, 2, 0],
      [0, 0, 1],
      [1, 1, 1],
    ])).toThrow(/AᵀA is singular/);
  });

  it('leftInverse rejects a matrix that is not 4×3, or holds NaN, naming the problem', () => {
    expect(() => leftInverse([[1, 0, 0]])).toThrow(/expected a 4×3 matrix/);
    expect(() => leftInverse([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, Number.NaN],
      [0, 0, 0],
    ])).toThrow(/A\[2\]\[2\] = NaN/);
  });
});

describe('angular velocity and q̇', () => {
  it('quatDerivative is tangent to S³ (q·q̇ = 0 to 1e-14) and angularVelocity inverts it in both frames to 1e-12', () => {
    fc.assert(
      fc.property(unitQuat, omegaArb, fc.constantFrom('space' as const, 'body' as const), (q, w, frame) => {
        const qd = quatDerivative(q, w, frame);
        expect(Math.abs(q[0] * qd[0] + q[1] * qd[1] + q[2] * qd[2] + q[3] * qd[3])).toBeLessThan(1e-14 * (1 + Math.hypot(...w)));
        expect(maxDiff([...angularVelocity(q, qd, frame)], [...w])).toBeLessThan(1e-12 * (1 + Math.hypot(...w)));
      }),
      fcOptions,
    );
  });

  it('a space-frame ω turns every point as ṙ = ω × r: finite difference of rotate(exp(tω/2) q, r) to 1e-7', () => {
    fc.assert(
      fc.property(unitQuat, omegaArb, direction, (q, w, r0) => {
        const h = 1e-6;
        const at = (t: number) => rotate(mul(exp([0, (t * w[0]) / 2, (t * w[1]) / 2, (t * w[2]) / 2]), q), r0);
        const rp = at(h);
        const rm = at(-h);
        const fd = [0, 1, 2].map((i) => (rp[i] - rm[i]) / (2 * h));
        const r = rotate(q, r0);
        const cross = [w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]];
        expect(maxDiff(fd, cross)).toBeLessThan(1e-7 * (1 + Math.hypot(...w)) ** 3);
        // And q̇ of that curve is quatDerivative(q, ω, 'space').
        const qd = quatDerivative(q, w, 'space');
        const qp = mul(exp([0, (h * w[0]) / 2, (h * w[1]) / 2, (h * w[2]) / 2]), q);
        const qm = mul(exp([0, (-h * w[0]) / 2, (-h * w[1]) / 2, (-h * w[2]) / 2]), q);
        expect(maxDiff([0, 1, 2, 3].map((i) => (qp[i] - qm[i]) / (2 * h)), [...qd])).toBeLessThan(1e-7 * (1 + Math.hypot(...w)) ** 3);
      }),
      fcOptions,
    );
  });

  it('the body-frame ω is the space-frame ω expressed in the rotated frame: ω_space = rotate(q, ω_body) to 1e-12', () => {
    fc.assert(
      fc.property(unitQuat, omegaArb, (q, wb) => {
        const ws = angularVelocity(q, quatDerivative(q, wb, 'body'), 'space');
        expect(maxDiff([...ws], [...rotate(q, wb)])).toBeLessThan(1e-12 * (1 + Math.hypot(...wb)));
      }),
      fcOptions,
    );
  });

  it('quatDerivative rejects a non-unit q', () => {
    expect(() => quatDerivative([2, 0, 0, 0], [1, 0, 0])).toThrow(/must be a unit quaternion/);
  });
});

describe('angularVelocityToTangent, the seed\'s section-3.5 construction', () => {
  it('the curve exp(point + t·tangent) passes through q with derivative q̇ = ½ω q (finite difference, 1e-7)', () => {
    fc.assert(
      fc.property(regularUnitQuat, omegaArb, fc.constantFrom('space' as const, 'body' as const), (q, w, frame) => {
        const { point, tangent, qdot } = angularVelocityToTangent(q, w, frame);
        const q0 = expV(point);
        expect(Math.min(maxDiff(q0, [...q]), maxDiff(q0, q.map((x) => -x)))).toBeLessThan(1e-14);
        // The principal log reproduces q itself, not −q: the tangent belongs to this sheet.
        expect(maxDiff(q0, [...q])).toBeLessThan(1e-14);
        const h = 1e-6;
        const cp = expV(point.map((p, i) => p + h * tangent[i]));
        const cm = expV(point.map((p, i) => p - h * tangent[i]));
        const fd = [0, 1, 2, 3].map((i) => (cp[i] - cm[i]) / (2 * h));
        const size = 1 + Math.hypot(...tangent);
        expect(maxDiff(fd, [...qdot]) / size ** 3).toBeLessThan(1e-7);
        expect(maxDiff([...qdot], [...quatDerivative(q, w, frame)])).toBe(0);
      }),
      fcOptions,
    );
  });

  it('tangentToAngularVelocity recovers ω from (point, tangent) to 1e-9 relative', () => {
    fc.assert(
      fc.property(regularUnitQuat, omegaArb, fc.constantFrom('space' as const, 'body' as const), (q, w, frame) => {
        const { point, tangent } = angularVelocityToTangent(q, w, frame);
        expect(maxDiff([...tangentToAngularVelocity(point, tangent, frame)], [...w])).toBeLessThan(1e-9 * (1 + Math.hypot(...w)));
      }),
      fcOptions,
    );
  });

  it('at the identity the tangent is ω/2 exactly as Theorem 3\'s corollary says', () => {
    const { point, tangent } = angularVelocityToTangent([1, 0, 0, 0], [0.4, -2, 6]);
    expect([...point]).toEqual([0, 0, 0]);
    expect([...tangent]).toEqual([0.2, -1, 3]);
  });

  it('Hanotaux–Peroche\'s guess ½ω is right only for ω along q\'s axis: off by more than 1e-2 for ω ⟂ axis at 90°', () => {
    const n: Vec3 = [0, 0, 1];
    const q = unitFromHalfAngle(n, Math.PI / 4); // 90° about z
    const along = angularVelocityToTangent(q, [0, 0, 2]).tangent;
    expect(maxDiff([...along], [0, 0, 1])).toBeLessThan(1e-15);
    const across = angularVelocityToTangent(q, [2, 0, 0]).tangent;
    expect(maxDiff([...across], [1, 0, 0])).toBeGreaterThan(1e-2);
  });

  it('angularVelocityToTangent refuses q = −1 (|log q| = π, dexp singular) and says to use −q', () => {
    const nearMinusOne: Quat = unitFromHalfAngle([0, 1, 0], Math.PI - 1e-9);
    expect(() => angularVelocityToTangent([-1, 0, 0, 0], [1, 0, 0])).toThrow(/too close to −1.*use −q/);
    expect(() => angularVelocityToTangent(nearMinusOne, [1, 0, 0])).toThrow(/too close to −1/);
  });

  it('angularVelocityToTangent works for all magnitudes of |log q| below π − 1e-3, including 1e-9', () => {
    fc.assert(
      fc.property(direction, magnitude.filter((m) => m < Math.PI - 1e-3), omegaArb, (d, m, w) => {
        const q = unitFromHalfAngle(d, m);
        const { tangent } = angularVelocityToTangent(q, w);
        expect(tangent.every(Number.isFinite)).toBe(true);
      }),
      fcOptions,
    );
  });
});
