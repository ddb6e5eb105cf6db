/** Conversions of report appendix B checked against formulas written independently here. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  EULER_ORDERS,
  GIMBAL_LOCK_EPS,
  InputError,
  checkRotation,
  determinant,
  elementaryRotation,
  eulerToMatrix,
  eulerToQuat,
  isEulerOrder,
  matMul,
  matVec,
  matrixToEuler,
  matrixToQuat,
  matrixToQuatFlat,
  nearestRotation,
  quatToEuler,
  quatToMatrix,
  rotate,
  rotationDistance,
  rotationError,
  transpose,
  type EulerOrder,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../src/lib/internals.ts';
import { direction, fcOptions, unitQuat } from './quat-arbitraries.ts';

const TOL = 1e-12;

// ---- independent reference formulas (written out here, not taken from src) ----

type M = number[][];

function rx(a: number): M {
  return [[1, 0, 0], [0, Math.cos(a), -Math.sin(a)], [0, Math.sin(a), Math.cos(a)]];
}
function ry(a: number): M {
  return [[Math.cos(a), 0, Math.sin(a)], [0, 1, 0], [-Math.sin(a), 0, Math.cos(a)]];
}
function rz(a: number): M {
  return [[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [0, 0, 1]];
}
const R_OF: Record<string, (a: number) => M> = { x: rx, y: ry, z: rz };

function mm(a: M, b: M): M {
  return a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));
}

/** Extrinsic `abc`: R = R_c(a3) R_b(a2) R_a(a1) (report B.1 for xyz); intrinsic `ABC`: R_A(a1) R_B(a2) R_C(a3). */
function refEulerMatrix(angles: Vec3, order: string): M {
  const axes = [...order.toLowerCase()];
  const f = axes.map((ax, i) => R_OF[ax](angles[i]));
  return order === order.toLowerCase() ? mm(mm(f[2], f[1]), f[0]) : mm(mm(f[0], f[1]), f[2]);
}

/** The matrix of q from its action on the basis (report prop. 21 through `rotate`, not B.3). */
function refQuatMatrix(q: Quat): M {
  const cols = [rotate(q, [1, 0, 0]), rotate(q, [0, 1, 0]), rotate(q, [0, 0, 1])];
  return [0, 1, 2].map((i) => [cols[0][i], cols[1][i], cols[2][i]]);
}

/** Rodrigues: rotation by angle about unit n. */
function rodrigues(n: Vec3, angle: number): M {
  const c = Math.cos(angle), s = Math.sin(angle), k = 1 - c;
  const [x, y, z] = n;
  return [
    [c + k * x * x, k * x * y - s * z, k * x * z + s * y],
    [k * x * y + s * z, c + k * y * y, k * y * z - s * x],
    [k * x * z - s * y, k * y * z + s * x, c + k * z * z],
  ];
}

function matDiff(a: readonly (readonly number[])[], b: readonly (readonly number[])[]): number {
  let w = 0;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) w = Math.max(w, Math.abs(a[i][j] - b[i][j]));
  return w;
}

function frobenius(a: readonly (readonly number[])[], b: readonly (readonly number[])[]): number {
  let s = 0;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) s += (a[i][j] - b[i][j]) ** 2;
  return Math.sqrt(s);
}

/** Polar factor by Newton's iteration X ← (X + X⁻ᵀ)/2 (valid for det > 0): an independent nearest rotation. */
function polarNewton(m: M): M {
  let x = m.map((r) => [...r]);
  for (let k = 0; k < 100; k++) {
    const d = determinant(x as unknown as Mat3);
    const [[a, b, c], [e, f, g], [h, i, j]] = x;
    // X⁻ᵀ = cofactor(X) / det X
    const cof = [
      [f * j - g * i, -(e * j - g * h), e * i - f * h],
      [-(b * j - c * i), a * j - c * h, -(a * i - b * h)],
      [b * g - c * f, -(a * g - c * e), a * f - b * e],
    ];
    const next = x.map((row, r) => row.map((v, s) => (v + cof[r][s] / d) / 2));
    const done = matDiff(next, x) < 1e-16;
    x = next;
    if (done) break;
  }
  return x;
}

const isProper = (o: string): boolean => o[0].toLowerCase() === o[2].toLowerCase();

/** Angles with generic values and the special ones: 0, ±1e-9, ±π/2, ±π. */
const SPECIAL = [0, 1e-9, -1e-9, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, Math.PI - 1e-9];
const anyAngle = fc.oneof(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.constantFrom(...SPECIAL));
const angles = fc.tuple(anyAngle, anyAngle, anyAngle).map((t) => t as Vec3);

/** ]−π, π] wrap. */
function wrap(a: number): number {
  const r = a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
  return r <= -Math.PI ? r + 2 * Math.PI : r;
}
function angleDiff(a: number, b: number): number {
  return Math.abs(wrap(a - b));
}

describe('Euler order names', () => {
  it('EULER_ORDERS has the 12 extrinsic and 12 intrinsic orders, each once', () => {
    expect(EULER_ORDERS).toHaveLength(24);
    expect(new Set(EULER_ORDERS).size).toBe(24);
    expect(EULER_ORDERS.filter((o) => o === o.toUpperCase())).toHaveLength(12);
    for (const o of EULER_ORDERS) expect(o[0] === o[1] || o[1] === o[2]).toBe(false);
  });
  it('isEulerOrder accepts exactly the 24 names', () => {
    expect(isEulerOrder('xyz') && isEulerOrder('ZXZ')).toBe(true);
    for (const s of ['xyy', 'xYz', 'xy', 'xyzx', '', 'abc']) expect(isEulerOrder(s)).toBe(false);
  });
  it('non-finite angles or matrix entries are RangeErrors, never NaN results', () => {
    expect(() => eulerToMatrix([0, Number.NaN, 0], 'xyz')).toThrow(RangeError);
    expect(() => eulerToQuat([Infinity, 0, 0], 'ZXZ')).toThrow(RangeError);
    expect(() => matrixToEuler([[1, 0, 0], [0, Number.NaN, 0], [0, 0, 1]], 'xyz')).toThrow(RangeError);
    expect(() => elementaryRotation('y', Number.NaN)).toThrow(RangeError);
  });
  it('an unknown order is an InputError listing the valid ones', () => {
    expect(() => eulerToMatrix([0, 0, 0], 'xyq' as EulerOrder)).toThrow(/"xyq" is not 1 to 3 axes.*zyz/);
    expect(() => eulerToMatrix([0, 0, 0], 'xxy' as EulerOrder)).toThrow(/"xxy" turns twice in a row about x/);
  });
});

describe.each(EULER_ORDERS)('Euler order %s', (order) => {
  const proper = isProper(order);

  it('eulerToMatrix equals the product of elementary rotations written in the test, within 1e-12', () => {
    fc.assert(fc.property(angles, (a) => matDiff(eulerToMatrix(a, order), refEulerMatrix(a, order)) <= TOL), fcOptions);
  });

  it('eulerToQuat rotates like the product of elementary rotations, within 1e-12', () => {
    fc.assert(
      fc.property(angles, (a) => matDiff(refQuatMatrix(eulerToQuat(a, order)), refEulerMatrix(a, order)) <= TOL),
      fcOptions,
    );
  });

  it('matrixToEuler gives angles whose rotation is the input rotation within 1e-12, in the documented ranges', () => {
    fc.assert(
      fc.property(angles, (a) => {
        const m = refEulerMatrix(a, order) as unknown as Mat3;
        const b = matrixToEuler(m, order);
        const inRange =
          b[0] > -Math.PI && b[0] <= Math.PI && b[2] > -Math.PI && b[2] <= Math.PI &&
          (proper ? b[1] >= 0 && b[1] <= Math.PI : b[1] >= -Math.PI / 2 && b[1] <= Math.PI / 2);
        return inRange && matDiff(refEulerMatrix(b, order), m) <= TOL;
      }),
      fcOptions,
    );
  });

  it('quatToEuler of a unit quaternion gives angles whose rotation is the quaternion’s, within 1e-12', () => {
    fc.assert(
      fc.property(unitQuat, (q) => matDiff(refEulerMatrix(quatToEuler(q, order), order), refQuatMatrix(q)) <= TOL),
      fcOptions,
    );
  });

  it('matrixToEuler returns the input angles within 1e-12 when they are in range and away from gimbal lock', () => {
    const lo = proper ? 1e-3 : -Math.PI / 2 + 1e-3;
    const hi = proper ? Math.PI - 1e-3 : Math.PI / 2 - 1e-3;
    const outer = fc.double({ min: -Math.PI + 1e-12, max: Math.PI, noNaN: true });
    const tuple = fc.tuple(outer, fc.double({ min: lo, max: hi, noNaN: true }), outer).map((t) => t as Vec3);
    fc.assert(
      fc.property(tuple, (a) => {
        const b = matrixToEuler(refEulerMatrix(a, order) as unknown as Mat3, order);
        return angleDiff(b[0], a[0]) <= TOL && Math.abs(b[1] - a[1]) <= TOL && angleDiff(b[2], a[2]) <= TOL;
      }),
      fcOptions,
    );
  });

  it('at gimbal lock matrixToEuler sets a3 = 0, keeps a2 and puts the whole turn into a1', () => {
    const locks = proper ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
    const outer = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(outer, outer, fc.constantFrom(...locks), (a1, a3, a2) => {
        const m = refEulerMatrix([a1, a2, a3], order) as unknown as Mat3;
        const b = matrixToEuler(m, order);
        // The angles per the convention, and a rotation check so a wrong a1 cannot pass.
        return Object.is(b[2], 0) && Math.abs(b[1] - a2) <= TOL &&
          matDiff(refEulerMatrix(b, order), m) <= TOL;
      }),
      fcOptions,
    );
  });

  it('quatToEuler keeps the middle angle to 1e-12 next to gimbal lock (1e-3 … 1e-9 from it), and agrees with matrixToEuler to 1e-14 on both sides of cos a2 = 1/8', () => {
    // quatToEuler's Tait–Bryan kernel takes a2 = asin(sin a2) only where cos a2 ≥ 1/8; asin next to the lock
    // would lose about 1e-16 / (distance to the lock) (1e-7 at 1e-9), so this fails if that guard goes.
    const lock = proper ? 0 : Math.PI / 2;
    const outer = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(outer, outer, fc.constantFrom(1e-3, 1e-5, 1e-7, 1e-9), fc.constantFrom(1, -1), (a1, a3, eps, side) => {
        const a2 = proper ? (side > 0 ? eps : Math.PI - eps) : side * (lock - eps);
        const b = quatToEuler(eulerToQuat([a1, a2, a3], order), order);
        return Math.abs(b[1] - a2) <= TOL;
      }),
      fcOptions,
    );
    const switchAt = proper ? Math.asin(1 / 8) : Math.acos(1 / 8);
    fc.assert(
      fc.property(outer, outer, fc.constantFrom(-1e-6, -1e-12, 0, 1e-12, 1e-6), (a1, a3, d) => {
        const q = eulerToQuat([a1, switchAt + d, a3], order);
        const viaQuat = quatToEuler(q, order);
        const viaMatrix = matrixToEuler(quatToMatrix(q), order);
        return Math.max(...viaQuat.map((v, i) => Math.abs(v - viaMatrix[i]!))) <= 1e-14;
      }),
      fcOptions,
    );
  });

  it('the identity gives zero angles, and 180° turns about each axis give rotations equal to the input', () => {
    expect(matrixToEuler([[1, 0, 0], [0, 1, 0], [0, 0, 1]], order)).toEqual([0, 0, 0]);
    for (const ax of ['x', 'y', 'z'] as const) {
      const m = elementaryRotation(ax, Math.PI);
      expect(matDiff(refEulerMatrix(matrixToEuler(m, order), order), m)).toBeLessThanOrEqual(TOL);
    }
  });
});

describe('report B.2 for the xyz order', () => {
  it('away from lock: β = asin(−R31), α = atan2(R32, R33), γ = atan2(R21, R11), within 1e-12', () => {
    const g = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -1.5, max: 1.5, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }));
    fc.assert(
      fc.property(g, ([a, b, c]) => {
        const m = refEulerMatrix([a, b, c], 'xyz');
        const [alpha, beta, gamma] = matrixToEuler(m as unknown as Mat3, 'xyz');
        return Math.abs(beta - Math.asin(-m[2][0])) <= TOL &&
          angleDiff(alpha, Math.atan2(m[2][1], m[2][2])) <= TOL && angleDiff(gamma, Math.atan2(m[1][0], m[0][0])) <= TOL;
      }),
      fcOptions,
    );
  });

  it('at gimbal lock: γ = 0 and cos α = R22, sin α = −R23 as the report defines, within 1e-12', () => {
    const outer = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(outer, outer, fc.constantFrom(Math.PI / 2, -Math.PI / 2), (a, c, b) => {
        const m = refEulerMatrix([a, b, c], 'xyz');
        const [alpha, beta, gamma] = matrixToEuler(m as unknown as Mat3, 'xyz');
        return gamma === 0 && Math.abs(beta - b) <= TOL && angleDiff(alpha, Math.atan2(-m[1][2], m[1][1])) <= TOL;
      }),
      fcOptions,
    );
  });

  it('xyz is R = Rz(a3) Ry(a2) Rx(a1) and XYZ is Rx(a1) Ry(a2) Rz(a3)', () => {
    const a: Vec3 = [0.3, -0.7, 1.1];
    expect(matDiff(eulerToMatrix(a, 'xyz'), mm(mm(rz(1.1), ry(-0.7)), rx(0.3)))).toBeLessThanOrEqual(TOL);
    expect(matDiff(eulerToMatrix(a, 'XYZ'), mm(mm(rx(0.3), ry(-0.7)), rz(1.1)))).toBeLessThanOrEqual(TOL);
  });

  it('the gimbal threshold sits between rounding noise and the 1e-12 round-trip budget', () => {
    expect(GIMBAL_LOCK_EPS).toBeGreaterThan(1e-15);
    expect(GIMBAL_LOCK_EPS).toBeLessThan(1e-12);
    // Just above the threshold the general branch is taken and the rotation is still exact.
    const m = refEulerMatrix([0.4, Math.PI / 2 - 3 * GIMBAL_LOCK_EPS, -0.9], 'xyz') as unknown as Mat3;
    expect(matDiff(refEulerMatrix(matrixToEuler(m, 'xyz'), 'xyz'), m)).toBeLessThanOrEqual(TOL);
  });
});

describe('elementaryRotation and the small matrix helpers', () => {
  it('elementaryRotation is the right-handed rotation of report B.1 (Rz brings x into y)', () => {
    for (const [ax, from, to] of [['z', [1, 0, 0], [0, 1, 0]], ['x', [0, 1, 0], [0, 0, 1]], ['y', [0, 0, 1], [1, 0, 0]]] as const) {
      const v = matVec(elementaryRotation(ax, Math.PI / 2), from);
      expect(Math.max(...v.map((x, i) => Math.abs(x - to[i])))).toBeLessThanOrEqual(TOL);
    }
  });
  it('matMul, transpose and determinant agree with direct computation', () => {
    const a: Mat3 = [[1, 2, 3], [4, 5, 6], [7, 8, 10]];
    const b: Mat3 = [[0, 1, 0], [-1, 0, 2], [3, 0, 1]];
    expect(matMul(a, b)).toEqual([[7, 1, 7], [13, 4, 16], [22, 7, 26]]);
    expect(transpose(a)).toEqual([[1, 4, 7], [2, 5, 8], [3, 6, 10]]);
    expect(determinant(a)).toBeCloseTo(-3, 12);
  });
});

describe('quaternion ↔ matrix (report B.3, B.4)', () => {
  it('quatToMatrix equals the matrix of the rotation q·v·q⁻¹ on the basis (prop. 21), within 1e-12', () => {
    fc.assert(fc.property(unitQuat, (q) => matDiff(quatToMatrix(q), refQuatMatrix(q)) <= TOL), fcOptions);
  });

  it('quatToMatrix of a non-unit quaternion is the rotation of its normalization, within 1e-12', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }), (q, s) =>
        matDiff(quatToMatrix([q[0] * s, q[1] * s, q[2] * s, q[3] * s]), refQuatMatrix(q)) <= TOL),
      fcOptions,
    );
    expect(() => quatToMatrix([0, 0, 0, 0])).toThrow(RangeError);
  });

  it('matrixToQuat(quatToMatrix(q)) is the rotation q (sign-insensitive) within 1e-12, with w ≥ 0 and unit norm', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const p = matrixToQuat(quatToMatrix(q));
        return rotationDistance(p, q) <= TOL && p[0] >= 0 && Math.abs(Math.hypot(...p) - 1) <= 1e-15;
      }),
      fcOptions,
    );
  });

  it('matrixToQuat is exact for 180° turns about the coordinate axes, where the trace formula divides by zero', () => {
    const axes: Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]];
    for (const n of axes) {
      // R = 2nnᵀ − I exactly: no rounding in sin π to hide a division by zero.
      const exact = [0, 1, 2].map((i) => [0, 1, 2].map((j) => 2 * n[i] * n[j] - (i === j ? 1 : 0)));
      const p = matrixToQuat(exact as unknown as Mat3);
      expect(rotationDistance(p, [0, n[0], n[1], n[2]])).toBeLessThanOrEqual(TOL);
    }
  });

  it('matrixToQuat is accurate within 1e-12 for 180° turns and turns within 1e-9 of 180° about random axes', () => {
    const near = fc.constantFrom(Math.PI, Math.PI - 1e-9, Math.PI - 1e-6, -Math.PI + 1e-9);
    fc.assert(
      fc.property(direction, near, (n, angle) => {
        const p = matrixToQuat(rodrigues(n, angle) as unknown as Mat3);
        const h = angle / 2;
        const q: Quat = [Math.cos(h), Math.sin(h) * n[0], Math.sin(h) * n[1], Math.sin(h) * n[2]];
        return rotationDistance(p, q) <= TOL;
      }),
      fcOptions,
    );
  });

  it('matrixToQuatFlat converts a row-major batch at offsets as matrixToQuat does, bit for bit', () => {
    const qs: Quat[] = [[1, 0, 0, 0], [0, 1, 0, 0], [0.5, 0.5, -0.5, 0.5], [0.1, -0.7, 0.7, 0.1]];
    const flat = new Float64Array(2 + 9 * qs.length);
    qs.forEach((q, i) => flat.set(quatToMatrix(q).flat(), 2 + 9 * i));
    const out = new Float64Array(1 + 4 * qs.length);
    qs.forEach((_, i) => matrixToQuatFlat(flat, 2 + 9 * i, out, 1 + 4 * i));
    qs.forEach((q, i) => expect([...out.subarray(1 + 4 * i, 5 + 4 * i)]).toEqual([...matrixToQuat(quatToMatrix(q))]));
  });
});

describe('non-rotations and orthonormalization', () => {
  const R = rodrigues([0.48, -0.6, 0.64], 1.2) as unknown as Mat3;
  const reflection = matMul(R, [[1, 0, 0], [0, 1, 0], [0, 0, -1]]);
  const scaled = R.map((r) => r.map((x) => 1.01 * x)) as unknown as Mat3;
  const perturbed = R.map((r, i) => r.map((x, j) => (i === 1 && j === 2 ? x + 1e-5 : x))) as unknown as Mat3;

  it('rotationError is 0 and 1 for a rotation, and measures the defects of the bad ones', () => {
    const e = rotationError(R);
    expect(e.orthonormality).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(e.determinant - 1)).toBeLessThanOrEqual(1e-15);
    expect(rotationError(reflection).determinant).toBeCloseTo(-1, 14);
    expect(rotationError(scaled).orthonormality).toBeCloseTo(1.01 ** 2 - 1, 12);
  });

  it('a reflection (det −1) is rejected with a message saying so', () => {
    expect(() => matrixToQuat(reflection)).toThrow(InputError);
    expect(() => matrixToQuat(reflection)).toThrow(/reflection.*determinant -1/);
  });

  it('a matrix scaled by 1.01 is rejected as scaled by 1.01', () => {
    expect(() => matrixToQuat(scaled)).toThrow(/scaled by 1\.01/);
  });

  it('a rotation with one entry off by 1e-5 is rejected as not orthonormal, one off by 1e-7 is accepted', () => {
    expect(() => checkRotation(perturbed)).toThrow(/not orthonormal/);
    const slight = R.map((r, i) => r.map((x, j) => (i === 1 && j === 2 ? x + 1e-7 : x))) as unknown as Mat3;
    expect(() => checkRotation(slight)).not.toThrow();
    expect(rotationDistance(matrixToQuat(slight), matrixToQuat(R))).toBeLessThan(1e-7);
  });

  it('a non-finite entry is rejected, naming the entry', () => {
    const bad = R.map((r, i) => r.map((x, j) => (i === 2 && j === 0 ? Number.NaN : x))) as unknown as Mat3;
    expect(() => matrixToQuat(bad)).toThrow(/m\[2\]\[0\] is NaN/);
    expect(() => matrixToQuat(bad, { orthonormalize: true })).toThrow(InputError);
  });

  it('with orthonormalize, the scaled matrix gives the original rotation within 1e-12', () => {
    expect(rotationDistance(matrixToQuat(scaled, { orthonormalize: true }), matrixToQuat(R))).toBeLessThanOrEqual(TOL);
  });

  it('with orthonormalize, the perturbed matrix gives the quaternion of its nearest rotation', () => {
    const q = matrixToQuat(perturbed, { orthonormalize: true });
    expect(matDiff(quatToMatrix(q), nearestRotation(perturbed))).toBeLessThanOrEqual(TOL);
    expect(rotationDistance(q, matrixToQuat(R))).toBeLessThan(1e-5);
    expect(q[0]).toBeGreaterThanOrEqual(0);
  });

  it('with orthonormalize, a reflection is still rejected: it has no unique nearest rotation', () => {
    expect(() => matrixToQuat(reflection, { orthonormalize: true })).toThrow(/cannot orthonormalize.*reflection/);
  });

  it('nearestRotation of a rotation is the rotation itself within 1e-12', () => {
    fc.assert(fc.property(unitQuat, (q) => matDiff(nearestRotation(quatToMatrix(q)), quatToMatrix(q)) <= TOL), fcOptions);
  });

  it('nearestRotation of a perturbed rotation is orthonormal, has det +1, is closer than the rotation it came from, and equals the polar factor', () => {
    const noise = fc.tuple(...Array.from({ length: 9 }, () => fc.double({ min: -0.05, max: 0.05, noNaN: true })));
    fc.assert(
      fc.property(unitQuat, noise, (q, e) => {
        const r = quatToMatrix(q);
        const m = r.map((row, i) => row.map((x, j) => x + e[3 * i + j])) as unknown as Mat3;
        const n = nearestRotation(m);
        const err = rotationError(n);
        return err.orthonormality <= TOL && Math.abs(err.determinant - 1) <= TOL &&
          frobenius(n, m) <= frobenius(r, m) + 1e-15 && matDiff(n, polarNewton(m as unknown as M)) <= 1e-11;
      }),
      fcOptions,
    );
  });
});
