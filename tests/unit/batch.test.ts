/** The batch API on Float64Array computes what the tuple API computes, item for item, without allocating. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  eulerToQuat,
  eulerToQuatBatch,
  exp,
  quatToEuler,
  quatToEulerBatch,
  expBatch,
  log,
  logBatch,
  matrixToQuat,
  matrixToQuatBatch,
  mul,
  mulBatch,
  quatToMatrix,
  rotate,
  rotateBatch,
  type Quat,
  type Vec3,
} from '../../src/lib/index.ts';
import { anyQuat, fcOptions, maxDiff, point, unitFromHalfAngle, unitQuat, vec3 } from './quat-arbitraries.ts';

/** Items per generated batch; 1000 batches per property make ≥ 1000 cases and many more items. */
const items = <T>(arb: fc.Arbitrary<T>) => fc.array(arb, { minLength: 1, maxLength: 8 });

const flat = (xs: readonly (readonly number[])[]) => Float64Array.from(xs.flat());
const item = (a: Float64Array, i: number, stride: number) => Array.from(a.subarray(stride * i, stride * i + stride));

/** A pure or general quaternion argument for exp: [s, u] with u of any length from 1e-9 to 4π. */
const expArg: fc.Arbitrary<Quat> = fc
  .tuple(fc.oneof(fc.constant(0), fc.double({ min: -3, max: 3, noNaN: true })), vec3)
  .map(([s, u]) => [s, u[0], u[1], u[2]] as Quat);

describe('batch == tuple', () => {
  it('mulBatch equals mul item for item, bit for bit', () => {
    fc.assert(
      fc.property(items(fc.tuple(anyQuat, anyQuat)), (pairs) => {
        const out = new Float64Array(4 * pairs.length);
        mulBatch(out, flat(pairs.map((p) => p[0])), flat(pairs.map((p) => p[1])), pairs.length);
        pairs.forEach(([p, q], i) => expect(maxDiff(item(out, i, 4), mul(p, q))).toBe(0));
      }),
      fcOptions,
    );
  });

  it('rotateBatch equals rotate item for item, bit for bit, for unit and non-unit q', () => {
    fc.assert(
      fc.property(items(fc.tuple(fc.oneof(unitQuat, anyQuat), point)), (pairs) => {
        const out = new Float64Array(3 * pairs.length);
        rotateBatch(out, flat(pairs.map((p) => p[0])), flat(pairs.map((p) => p[1])), pairs.length);
        pairs.forEach(([q, r], i) => expect(maxDiff(item(out, i, 3), rotate(q, r))).toBe(0));
      }),
      fcOptions,
    );
  });

  it('rotate and rotateBatch rotate by q/‖q‖ for q of any finite size, bit for bit alike, never NaN or ∞', () => {
    // ‖q‖ from 1e-300 to 1e300 and vectors up to 1e10 long: 2/‖q‖² overflowed below ‖q‖ ≈ 1e-154 (NaN), the
    // formula's products overflowed for ‖q‖ = 1e150 with a long vector (∞), and the batch form refused
    // ‖q‖² = ∞, which the tuple form normalized.
    const scale = fc.constantFrom(1e-300, 1e-200, 1e-160, 1e-154, 1e-120, 1e120, 1e150, 1e160, 1e200, 1e300);
    const vecScale = fc.constantFrom(1, 1e-10, 1e10);
    fc.assert(
      fc.property(items(fc.tuple(unitQuat, scale, point, vecScale)), (cases) => {
        const qs = cases.map(([u, k]): Quat => [u[0] * k, u[1] * k, u[2] * k, u[3] * k]);
        const vs = cases.map(([, , r, m]): Vec3 => [r[0] * m, r[1] * m, r[2] * m]);
        const out = new Float64Array(3 * cases.length);
        rotateBatch(out, flat(qs), flat(vs), cases.length);
        cases.forEach(([u, , , m], i) => {
          const t = rotate(qs[i]!, vs[i]!);
          expect(maxDiff(item(out, i, 3), t)).toBe(0);
          // The rotation of the unit quaternion itself, to rounding of the vector's length.
          const ref = rotate(u, vs[i]!);
          for (let k = 0; k < 3; k++) {
            expect(Number.isFinite(t[k])).toBe(true);
            expect(Math.abs(t[k]! - ref[k]!)).toBeLessThanOrEqual(1e-14 * m * (1 + Math.abs(ref[k]!) / m));
          }
        });
      }),
      fcOptions,
    );
  });

  it('logBatch equals log bit for bit, near the identity and w = −1 included', () => {
    fc.assert(
      fc.property(items(fc.oneof(unitQuat, anyQuat)), (qs) => {
        const out = new Float64Array(4 * qs.length);
        logBatch(out, flat(qs), qs.length);
        qs.forEach((q, i) => {
          expect(maxDiff(item(out, i, 4), log(q))).toBe(0);
        });
      }),
      fcOptions,
    );
  });

  it('expBatch equals exp bit for bit, for |u| from 1e-9 to 4π and scalar parts in [−3, 3]', () => {
    fc.assert(
      fc.property(items(expArg), (us) => {
        const out = new Float64Array(4 * us.length);
        expBatch(out, flat(us), us.length);
        us.forEach((u, i) => expect(maxDiff(item(out, i, 4), exp(u))).toBe(0));
      }),
      fcOptions,
    );
  });

  it('matrixToQuatBatch equals matrixToQuat bit for bit, 180° turns and the identity included', () => {
    const halfTurn = (n: Vec3) => unitFromHalfAngle(n, Math.PI / 2);
    const special: Quat[] = [[1, 0, 0, 0], halfTurn([1, 0, 0]), halfTurn([0, 1, 0]), halfTurn([0, 0, 1]), halfTurn([0.6, 0, 0.8])];
    fc.assert(
      fc.property(items(fc.oneof(unitQuat, fc.constantFrom(...special))), (qs) => {
        const ms = qs.map((q) => quatToMatrix(q));
        const out = new Float64Array(4 * qs.length);
        matrixToQuatBatch(out, flat(ms.map((m) => m.flat())), qs.length);
        ms.forEach((m, i) => expect(maxDiff(item(out, i, 4), matrixToQuat(m))).toBe(0));
      }),
      fcOptions,
    );
  });

  it('logBatch and expBatch agree with the tuple API on tiny and huge vector parts (1e-200, 1e-320, 1e200)', () => {
    const qs: Quat[] = [
      [1, 1e-200, -2e-200, 0],
      [-1, 1e-200, 0, 3e-200],
      [1, 5e-324, 0, 0],
      [-1, -1e-320, 0, 0],
      [1e200, 1e200, 0, 0],
    ];
    const out = new Float64Array(4 * qs.length);
    logBatch(out, flat(qs), qs.length);
    qs.forEach((q, i) => expect(maxDiff(item(out, i, 4), log(q))).toBe(0));
    const us: Quat[] = [[0, 1e-200, 0, 0], [0, 5e-324, -5e-324, 0], [0, 1e200, 0, 0]];
    const eo = new Float64Array(4 * us.length);
    expBatch(eo, flat(us), us.length);
    us.forEach((u, i) => expect(maxDiff(item(eo, i, 4), exp(u))).toBe(0));
  });
});

describe('eulerToQuatBatch', () => {
  it('equals eulerToQuat to 4e-16 in all 24 orders, same sign, angles over several turns and at gimbal lock', () => {
    const angle = fc.oneof(fc.double({ min: -7, max: 7, noNaN: true }), fc.constantFrom(0, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI));
    for (const order of EULER_ORDERS) {
      fc.assert(
        fc.property(items(fc.tuple(angle, angle, angle)), (as) => {
          const out = new Float64Array(4 * as.length);
          eulerToQuatBatch(out, flat(as), as.length, order);
          as.forEach((a, i) => expect(maxDiff(item(out, i, 4), eulerToQuat(a, order)), `${order} ${a}`).toBeLessThan(4e-16));
        }),
        { ...fcOptions, numRuns: 100 },
      );
    }
  });

  it("defaults to the report's xyz and writes nothing past count", () => {
    const out = new Float64Array(8).fill(7);
    eulerToQuatBatch(out, Float64Array.from([0.1, 0.2, 0.3, 9, 9, 9]), 1);
    expect(maxDiff(item(out, 0, 4), eulerToQuat([0.1, 0.2, 0.3], 'xyz'))).toBeLessThan(4e-16);
    expect(Array.from(out.subarray(4))).toEqual([7, 7, 7, 7]);
  });

  it('names the item with a non-finite angle, and rejects bad orders, arrays and counts', () => {
    const a = Float64Array.from([0.1, 0.2, 0.3, 0, Number.POSITIVE_INFINITY, 0]);
    expect(() => eulerToQuatBatch(new Float64Array(8), a, 2, 'ZYX')).toThrow(/eulerToQuatBatch: angles\[4\] \(item 1\) is Infinity, not a finite number/);
    a[4] = Number.NaN;
    expect(() => eulerToQuatBatch(new Float64Array(8), a, 2)).toThrow(/item 1/);
    expect(() => eulerToQuatBatch(new Float64Array(8), new Float64Array(6), 2, 'xy' as never)).toThrow(/needs three axes/);
    expect(() => eulerToQuatBatch(new Float64Array(4), new Float64Array(6), 2)).toThrow(/eulerToQuatBatch: out holds 4 numbers, fewer than 4 × 2 = 8/);
    expect(() => eulerToQuatBatch(new Float64Array(8), new Float64Array(6), 2.5)).toThrow(/count must be a non-negative integer/);
  });
});

describe('quatToEulerBatch', () => {
  it('equals quatToEuler bit for bit in all 24 orders, near and at gimbal lock and for non-unit q', () => {
    // Near lock: the middle angle within 1e-9 and 1e-14 of ±π/2 (Tait–Bryan) or 0, π (proper Euler).
    const lockish = fc.tuple(fc.constantFrom(...EULER_ORDERS), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }),
      fc.constantFrom(0, 1e-14, -1e-9, 0.1, 0.2)).map(([o, a, c, eps]) => {
      const proper = o[0]!.toLowerCase() === o[2]!.toLowerCase();
      return eulerToQuat([a, (proper ? 0 : Math.PI / 2) + eps, c], o);
    });
    for (const order of EULER_ORDERS) {
      fc.assert(
        fc.property(items(fc.oneof(unitQuat, anyQuat, lockish)), (qs) => {
          const out = new Float64Array(3 * qs.length);
          quatToEulerBatch(out, flat(qs), qs.length, order);
          qs.forEach((q, i) => expect(maxDiff(item(out, i, 3), quatToEuler(q, order)), `${order} ${q}`).toBe(0));
        }),
        { ...fcOptions, numRuns: 100 },
      );
    }
  });

  it('names a zero or non-finite quaternion, and rejects bad orders, arrays and counts', () => {
    const q = Float64Array.from([1, 0, 0, 0, 0, 0, 0, 0]);
    expect(() => quatToEulerBatch(new Float64Array(6), q, 2)).toThrow(/quatToEulerBatch: quaternion 1 is not a rotation/);
    q[5] = Number.NaN;
    expect(() => quatToEulerBatch(new Float64Array(6), q, 2, 'ZYX')).toThrow(/quaternion 1 is not a rotation/);
    expect(() => quatToEulerBatch(new Float64Array(6), new Float64Array(8), 2, 'abc' as never)).toThrow(/unknown Euler order/);
    expect(() => quatToEulerBatch(new Float64Array(5), new Float64Array(8), 2)).toThrow(/quatToEulerBatch: out holds 5 numbers, fewer than 3 × 2 = 6/);
  });

  it('round-trips through eulerToQuatBatch to 1e-12 in every order (the rotations, compared sign-free)', () => {
    const n = 500;
    const qs = new Float64Array(4 * n);
    let seed = 7;
    const r = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let i = 0; i < n; i++) {
      const v = [r(), r(), r(), r()];
      const k = 1 / Math.hypot(...v);
      qs.set(v.map((c) => c * k), 4 * i);
    }
    for (const order of EULER_ORDERS) {
      const angles = quatToEulerBatch(new Float64Array(3 * n), qs, n, order);
      const back = eulerToQuatBatch(new Float64Array(4 * n), angles, n, order);
      for (let i = 0; i < n; i++) {
        let d = 0;
        for (let k = 0; k < 4; k++) d += qs[4 * i + k]! * back[4 * i + k]!;
        let worst = 0;
        for (let k = 0; k < 4; k++) worst = Math.max(worst, Math.abs(qs[4 * i + k]! - Math.sign(d) * back[4 * i + k]!));
        expect(worst, order).toBeLessThan(1e-12);
      }
    }
  });
});

describe('batch API contract', () => {
  it('out may alias an input: mulBatch(a, a, b) and logBatch(q, q) give the same as separate outputs', () => {
    const a = Float64Array.from([0.5, 0.5, 0.5, 0.5, 1, 2, 3, 4]);
    const b = Float64Array.from([0, 1, 0, 0, 0.1, -0.2, 0.3, 0.9]);
    const separate = mulBatch(new Float64Array(8), a, b, 2);
    expect(Array.from(mulBatch(a, a, b, 2))).toEqual(Array.from(separate));
    const q = Float64Array.from([0.6, 0.8, 0, 0]);
    const logSeparate = logBatch(new Float64Array(4), q, 1);
    expect(Array.from(logBatch(q, q, 1))).toEqual(Array.from(logSeparate));
  });

  it('count 0 is a no-op and items past count are left untouched', () => {
    const out = new Float64Array(8).fill(7);
    mulBatch(out, new Float64Array(8).fill(1), new Float64Array(8).fill(1), 1);
    expect(Array.from(out.subarray(4))).toEqual([7, 7, 7, 7]);
    expect(Array.from(expBatch(new Float64Array(4).fill(3), new Float64Array(4), 0))).toEqual([3, 3, 3, 3]);
  });

  it('too short arrays and bad counts are RangeErrors naming the array and the sizes', () => {
    expect(() => mulBatch(new Float64Array(4), new Float64Array(8), new Float64Array(8), 2)).toThrow(/mulBatch: out holds 4 numbers, fewer than 4 × 2 = 8/);
    expect(() => rotateBatch(new Float64Array(6), new Float64Array(8), new Float64Array(5), 2)).toThrow(/rotateBatch: v holds 5 numbers/);
    expect(() => logBatch(new Float64Array(4), new Float64Array(4), 1.5)).toThrow(/count must be a non-negative integer, got 1.5/);
    expect(() => expBatch(new Float64Array(4), new Float64Array(4), -1)).toThrow(/count must be a non-negative integer/);
    expect(() => matrixToQuatBatch(new Float64Array(4), new Float64Array(8), 1)).toThrow(/m holds 8 numbers, fewer than 9 × 1 = 9/);
  });

  it('bad items are RangeErrors naming the item: zero or NaN quaternions, overflowing exp, non-finite matrices', () => {
    const q = Float64Array.from([1, 0, 0, 0, 0, 0, 0, 0]);
    expect(() => rotateBatch(new Float64Array(6), q, new Float64Array(6), 2)).toThrow(/rotateBatch: quaternion 1 is not a rotation/);
    expect(() => logBatch(new Float64Array(8), q, 2)).toThrow(/logBatch: quaternion 1 is zero/);
    expect(() => logBatch(new Float64Array(4), Float64Array.from([Number.NaN, 0, 0, 0]), 1)).toThrow(/logBatch: quaternion 0 has a non-finite component/);
    expect(() => expBatch(new Float64Array(8), Float64Array.from([0, 0, 0, 0, 800, 0, 0, 0]), 2)).toThrow(/expBatch: item 1 overflows/);
    expect(() => expBatch(new Float64Array(4), Float64Array.from([0, Number.NaN, 0, 0]), 1)).toThrow(/expBatch: item 0 has a non-finite component/);
  });

  it('matrixToQuatBatch rejects a matrix with NaN or ±∞ in any of its 9 places', () => {
    for (const bad of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      for (let k = 0; k < 9; k++) {
        for (const base of [quatToMatrix([1, 0, 0, 0]), quatToMatrix(unitFromHalfAngle([0, 0, 1], Math.PI / 2)), quatToMatrix([0.5, 0.5, 0.5, 0.5])]) {
          const m = Float64Array.from([...quatToMatrix([1, 0, 0, 0]).flat(), ...base.flat()]);
          m[9 + k] = bad;
          expect(() => matrixToQuatBatch(new Float64Array(8), m, 2)).toThrow(/matrixToQuatBatch: matrix 1 has a non-finite entry/);
        }
      }
    }
  });
});
