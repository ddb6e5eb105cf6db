/** Property tests of the quaternion algebra of report sections 3.3.2–3.3.4 on 1000 seeded cases each. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY,
  add,
  approxEqual,
  conj,
  dot,
  identity,
  inverse,
  mul,
  negate,
  norm,
  normSq,
  normalize,
  quat,
  rotationDistance,
  sameRotation,
  scale,
  sub,
  type Quat,
} from '../../src/lib/index.ts';
import { anyQuat, fcOptions, maxDiff, unitQuat } from './quat-arbitraries.ts';

/** Tolerance for one Hamilton product relative to the product of the norms (a few rounding errors). */
const PRODUCT_TOL = 1e-15;

const v = (q: Quat) => [q[1], q[2], q[3]] as const;
const cross = (a: readonly number[], b: readonly number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

describe('Hamilton product (report prop. 4, def. 2)', () => {
  it('the basis units multiply as i² = j² = k² = ijk = −1, ij = k, ji = −k (def. 2) exactly', () => {
    const one = quat(1, 0, 0, 0);
    const i = quat(0, 1, 0, 0);
    const j = quat(0, 0, 1, 0);
    const k = quat(0, 0, 0, 1);
    // maxDiff, not toEqual: −0 and +0 are the same number here.
    const same = (a: Quat, b: Quat) => expect(maxDiff(a, b)).toBe(0);
    same(mul(i, i), negate(one));
    same(mul(j, j), negate(one));
    same(mul(k, k), negate(one));
    same(mul(mul(i, j), k), negate(one));
    same(mul(i, j), k);
    same(mul(j, i), negate(k));
    same(mul(j, k), i);
    same(mul(k, j), negate(i));
    same(mul(k, i), j);
    same(mul(i, k), negate(j));
  });

  it('mul equals [ss′ − v·v′, v × v′ + s v′ + s′ v] written out from prop. 4, to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const c = cross(v(p), v(q));
        const expected = [
          p[0] * q[0] - (p[1] * q[1] + p[2] * q[2] + p[3] * q[3]),
          c[0] + p[0] * q[1] + q[0] * p[1],
          c[1] + p[0] * q[2] + q[0] * p[2],
          c[2] + p[0] * q[3] + q[0] * p[3],
        ];
        expect(maxDiff(mul(p, q), expected)).toBeLessThanOrEqual(4 * PRODUCT_TOL * norm(p) * norm(q));
      }),
      fcOptions,
    );
  });

  it('the norm is multiplicative, ‖pq‖ = ‖p‖‖q‖ (eq. 3.3), to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const expected = norm(p) * norm(q);
        expect(Math.abs(norm(mul(p, q)) - expected) / expected).toBeLessThan(4 * PRODUCT_TOL);
      }),
      fcOptions,
    );
  });

  it('multiplication is associative, (pq)r = p(qr) (prop. 5), to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (p, q, r) => {
        const scaleRef = norm(p) * norm(q) * norm(r);
        expect(maxDiff(mul(mul(p, q), r), mul(p, mul(q, r)))).toBeLessThan(8 * PRODUCT_TOL * scaleRef);
      }),
      fcOptions,
    );
  });

  it('multiplication distributes over addition on both sides (prop. 5), to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (p, q, r) => {
        const scaleRef = norm(p) * (norm(q) + norm(r));
        expect(maxDiff(mul(p, add(q, r)), add(mul(p, q), mul(p, r)))).toBeLessThan(8 * PRODUCT_TOL * scaleRef);
        expect(maxDiff(mul(add(q, r), p), add(mul(q, p), mul(r, p)))).toBeLessThan(8 * PRODUCT_TOL * scaleRef);
      }),
      fcOptions,
    );
  });

  it('pq − qp = [0, 2 v × v′] (prop. 4), so pq ≠ qp whenever the vector parts are not parallel (cor. 1)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const commutator = sub(mul(p, q), mul(q, p));
        const c = cross(v(p), v(q));
        const expected = [0, 2 * c[0], 2 * c[1], 2 * c[2]];
        expect(maxDiff(commutator, expected)).toBeLessThan(8 * PRODUCT_TOL * norm(p) * norm(q));
        if (Math.hypot(c[0], c[1], c[2]) > 1e-3) expect(maxDiff(mul(p, q), mul(q, p))).toBeGreaterThan(1e-3);
      }),
      fcOptions,
    );
  });

  it('scalars commute: [r, 0] q = q [r, 0] = scale(q, r) (prop. 6, def. 5) exactly', () => {
    fc.assert(
      fc.property(anyQuat, fc.double({ min: -5, max: 5, noNaN: true }), (q, r) => {
        const rq = quat(r, 0, 0, 0);
        expect(maxDiff(mul(rq, q), scale(q, r))).toBe(0);
        expect(maxDiff(mul(q, rq), scale(q, r))).toBe(0);
      }),
      fcOptions,
    );
  });

  it('the identity is neutral, Iq = qI = q (lemma 1), exactly', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        expect(maxDiff(mul(IDENTITY, q), q)).toBe(0);
        expect(maxDiff(mul(q, identity()), q)).toBe(0);
      }),
      fcOptions,
    );
  });
});

describe('addition, subtraction, conjugate, norm and dot (defs. 3, 6–9, props. 3, 7–9)', () => {
  it('add and sub work componentwise and undo each other: (p + q) − q = p to 1e-15 relative (props. 3, 7)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        expect(maxDiff(add(p, q), [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]])).toBe(0);
        expect(maxDiff(sub(add(p, q), q), p)).toBeLessThan(4e-16 * (norm(p) + norm(q)));
        expect(maxDiff(sub(p, q), add(p, scale(q, -1)))).toBe(0); // def. 6
      }),
      fcOptions,
    );
  });

  it('conjugation: (q*)* = q, (pq)* = q*p*, (p + q)* = p* + q*, qq* = q*q (prop. 8), to 1e-15 relative', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        expect(maxDiff(conj(conj(q)), q)).toBe(0);
        expect(maxDiff(conj(mul(p, q)), mul(conj(q), conj(p)))).toBeLessThan(4 * PRODUCT_TOL * norm(p) * norm(q));
        expect(maxDiff(conj(add(p, q)), add(conj(p), conj(q)))).toBe(0);
        expect(maxDiff(mul(q, conj(q)), mul(conj(q), q))).toBeLessThan(4 * PRODUCT_TOL * normSq(q));
      }),
      fcOptions,
    );
  });

  it('qq* = [‖q‖², 0] and ‖q‖² = q·q = s² + v·v (def. 8, eq. 3.1, cor. 2), ‖q*‖ = ‖q‖ (eq. 3.2)', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(maxDiff(mul(q, conj(q)), [n2, 0, 0, 0])).toBeLessThan(4 * PRODUCT_TOL * n2);
        expect(Math.abs(dot(q, q) - n2)).toBeLessThan(2 * PRODUCT_TOL * n2);
        expect(Math.abs(normSq(q) - n2)).toBeLessThan(2 * PRODUCT_TOL * n2);
        expect(Math.abs(norm(q) - Math.sqrt(n2))).toBeLessThan(2 * PRODUCT_TOL * Math.sqrt(n2));
        expect(norm(conj(q))).toBe(norm(q));
      }),
      fcOptions,
    );
  });

  it('norm neither overflows nor underflows: ‖[3e200, 4e200, 0, 0]‖ = 5e200 and ‖[3e-200, 4e-200, 0, 0]‖ = 5e-200', () => {
    expect(norm([3e200, 4e200, 0, 0]) / 5e200 - 1).toBeLessThan(1e-15);
    expect(norm([3e-200, 4e-200, 0, 0]) / 5e-200 - 1).toBeLessThan(1e-15);
  });

  it('the dot product of unit quaternions is the cosine of the angle between them (prop. 10), to 1e-15', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        const angle = Math.acos(Math.max(-1, Math.min(1, dot(p, q))));
        // An independent angle: 2·atan2(‖p − q‖, ‖p + q‖) is the angle between the 4-vectors.
        const alt = 2 * Math.atan2(norm(sub(p, q)), norm(add(p, q)));
        expect(Math.abs(Math.cos(angle) - Math.cos(alt))).toBeLessThan(1e-15 * 4);
      }),
      fcOptions,
    );
  });
});

describe('inverse and unit quaternions (lemma 2, props. 12–14)', () => {
  it('q q⁻¹ = q⁻¹ q = I (lemma 2) to 1e-15 for any non-zero q', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const qi = inverse(q);
        expect(maxDiff(mul(q, qi), [1, 0, 0, 0])).toBeLessThan(4 * PRODUCT_TOL);
        expect(maxDiff(mul(qi, q), [1, 0, 0, 0])).toBeLessThan(4 * PRODUCT_TOL);
      }),
      fcOptions,
    );
  });

  it('for unit q the inverse is the conjugate and products stay unit (prop. 13), to 1e-15', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        expect(maxDiff(inverse(q), conj(q))).toBeLessThan(1e-15);
        expect(Math.abs(norm(mul(p, q)) - 1)).toBeLessThan(4 * PRODUCT_TOL);
      }),
      fcOptions,
    );
  });

  it('normalize returns a unit quaternion in the same direction (def. 12), to 1e-15', () => {
    fc.assert(
      fc.property(anyQuat, fc.double({ min: -300, max: 300, noNaN: true }), (q, e) => {
        const big = scale(q, 10 ** Math.trunc(e));
        const u = normalize(big);
        expect(Math.abs(norm(u) - 1)).toBeLessThan(1e-15);
        expect(maxDiff(u, scale(q, 1 / norm(q)))).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('inverse and normalize of the zero quaternion throw, naming it', () => {
    expect(() => inverse([0, 0, 0, 0])).toThrow(/inverse: quaternion \[0, 0, 0, 0\] has no inverse/);
    expect(() => normalize([0, 0, 0, 0])).toThrow(/normalize: quaternion \[0, 0, 0, 0\] cannot be normalized/);
    expect(() => normalize([Number.NaN, 0, 0, 1])).toThrow(/q\[0\] is NaN/);
  });
});

describe('equality of quaternions and of rotations', () => {
  it('sameRotation treats q and −q as one rotation (prop. 18) while approxEqual does not', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(rotationDistance(q, negate(q))).toBe(0);
        expect(sameRotation(q, negate(q))).toBe(true);
        expect(approxEqual(q, negate(q))).toBe(false);
        expect(approxEqual(q, q)).toBe(true);
      }),
      fcOptions,
    );
  });

  it('rotationDistance is the smaller of max|p − q| and max|p + q|, and approxEqual honours its tolerance', () => {
    const p: Quat = [1, 0, 0, 0];
    const q: Quat = [0.6, 0.8, 0, 0];
    expect(rotationDistance(p, q)).toBeCloseTo(0.8, 15);
    expect(rotationDistance(p, negate(q))).toBeCloseTo(0.8, 15);
    expect(approxEqual(p, [1 + 1e-9, 0, 0, 0], 1e-8)).toBe(true);
    expect(approxEqual(p, [1 + 1e-9, 0, 0, 0])).toBe(false);
  });
});
