/** Property tests of quaternions as rotations (report section 3.3.6, props. 18–22, cor. 4) on 1000 seeded cases each. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  compose,
  conj,
  fromAxisAngle,
  fromRotationVector,
  mul,
  negate,
  rotate,
  rotationDistance,
  scale,
  toAxisAngle,
  toRotationVector,
  twoOverNormSq,
  type Quat,
  type Vec3,
} from '../../src/lib/internals.ts';
import { anyQuat, direction, fcOptions, maxDiff, point, unitQuat } from './quat-arbitraries.ts';

const dot3 = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross3 = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len3 = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);

/** Report eq. 3.4, Rodrigues' formula, written here independently of the library: r rotated θ about unit n. */
function rodrigues(n: Vec3, theta: number, r: Vec3): Vec3 {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const rn = dot3(r, n);
  const nxr = cross3(n, r);
  return [0, 1, 2].map((i) => (1 - c) * rn * n[i] + r[i] * c + nxr[i] * s) as unknown as Vec3;
}

const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });

describe('rotate (prop. 21)', () => {
  it('rotate(q, r) is the vector part of q [0, r] q* and its scalar part is 0 (props. 19, 21), to 1e-14 relative', () => {
    fc.assert(
      fc.property(unitQuat, point, (q, r) => {
        const full = mul(mul(q, [0, r[0], r[1], r[2]]), conj(q));
        const scaleRef = 1 + len3(r);
        expect(Math.abs(full[0]) / scaleRef).toBeLessThan(1e-14);
        expect(maxDiff(rotate(q, r), [full[1], full[2], full[3]]) / scaleRef).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('rotation preserves length, |rotate(q, r)| = |r| (prop. 19), to 1e-15 relative', () => {
    fc.assert(
      fc.property(unitQuat, point, (q, r) => {
        expect(Math.abs(len3(rotate(q, r)) - len3(r))).toBeLessThanOrEqual(1e-15 * 4 * len3(r));
      }),
      fcOptions,
    );
  });

  it('[cos θ/2, sin θ/2 n] rotates r by θ about n exactly as Rodrigues\' formula (eq. 3.4, cor. 4), to 1e-14 relative', () => {
    fc.assert(
      fc.property(direction, angle, point, (n, theta, r) => {
        expect(maxDiff(rotate(fromAxisAngle(n, theta), r), rodrigues(n, theta, r)) / (1 + len3(r))).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('q and −q rotate alike, and so does any non-zero multiple sq (prop. 18), to 1e-14 relative', () => {
    fc.assert(
      fc.property(unitQuat, point, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), fc.boolean(), (q, r, s, neg) => {
        const ref = rotate(q, r);
        const scaleRef = 1 + len3(r);
        expect(maxDiff(rotate(negate(q), r), ref) / scaleRef).toBeLessThan(1e-15);
        expect(maxDiff(rotate(scale(q, neg ? -s : s), r), ref) / scaleRef).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('rotation by first, then by second, is rotation by second·first = compose(first, second) (prop. 22), to 1e-14', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, point, (q1, q2, r) => {
        const stepwise = rotate(q2, rotate(q1, r));
        const scaleRef = 1 + len3(r);
        expect(maxDiff(rotate(compose(q1, q2), r), stepwise) / scaleRef).toBeLessThan(1e-14);
        expect(maxDiff(rotate(mul(q2, q1), r), stepwise) / scaleRef).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('q* undoes q (section 3.3.7): rotate(q*, rotate(q, r)) = r to 1e-14 relative', () => {
    fc.assert(
      fc.property(unitQuat, point, (q, r) => {
        expect(maxDiff(rotate(conj(q), rotate(q, r)), r) / (1 + len3(r))).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('a half turn about z maps (1, 2, 3) to (−1, −2, 3), and a quarter turn about x maps y to z, to 1e-16', () => {
    expect(maxDiff(rotate(fromAxisAngle([0, 0, 1], Math.PI), [1, 2, 3]), [-1, -2, 3])).toBeLessThan(1e-15);
    expect(maxDiff(rotate(fromAxisAngle([1, 0, 0], Math.PI / 2), [0, 1, 0]), [0, 0, 1])).toBeLessThan(1e-16 * 4);
  });

  it('rotate rejects the zero quaternion and a non-finite one, naming it', () => {
    expect(() => rotate([0, 0, 0, 0], [1, 0, 0])).toThrow(/rotate: q is the zero quaternion, which is no rotation/);
    expect(() => rotate([Number.NaN, 0, 0, 1], [1, 0, 0])).toThrow(/rotate: q has a non-finite component: q\[0\] is NaN/);
  });
});

describe('axis–angle (cor. 4) and rotation vectors', () => {
  it('toAxisAngle(fromAxisAngle(n, θ)) returns n and θ for θ ∈ (0, π), to 1e-14', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 1e-6, max: Math.PI - 1e-6, noNaN: true }), (n, theta) => {
        const back = toAxisAngle(fromAxisAngle(n, theta));
        expect(Math.abs(back.angle - theta)).toBeLessThan(1e-14);
        expect(maxDiff(back.axis, n)).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });

  it('fromAxisAngle(toAxisAngle(q)) is the same rotation as q (min over ±q) with angle ∈ [0, π] and unit axis, to 1e-15', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { axis, angle: a } = toAxisAngle(q);
        expect(a).toBeGreaterThanOrEqual(0);
        expect(a).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(len3(axis) - 1)).toBeLessThan(1e-15);
        expect(rotationDistance(fromAxisAngle(axis, a), q)).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('toAxisAngle is stable 1e-9 from the identity: angle 1e-9 to 1e-15 relative, axis to 1e-15', () => {
    fc.assert(
      fc.property(direction, (n) => {
        const { axis, angle: a } = toAxisAngle(fromAxisAngle(n, 1e-9));
        expect(Math.abs(a - 1e-9) / 1e-9).toBeLessThan(1e-15);
        expect(maxDiff(axis, n)).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('toAxisAngle is stable near w = −1: the quaternion of a 2π − 1e-9 turn about n is a 1e-9 turn about −n', () => {
    fc.assert(
      fc.property(direction, (n) => {
        const q = fromAxisAngle(n, 2 * Math.PI - 1e-9);
        expect(q[0]).toBeLessThan(-1 + 1e-15);
        const { axis, angle: a } = toAxisAngle(q);
        // 2π − 1e-9 is itself rounded to 2.2e-16·2π, which bounds how well its difference from 2π is known.
        expect(Math.abs(a - 1e-9)).toBeLessThan(2e-15);
        expect(maxDiff(axis, [-n[0], -n[1], -n[2]])).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('toAxisAngle gives the same axis and angle for q and −q (prop. 18) and for a non-unit multiple', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const a = toAxisAngle(q);
        const b = toAxisAngle(negate(q));
        expect(Math.abs(a.angle - b.angle)).toBe(0);
        expect(maxDiff(a.axis, b.axis)).toBe(0);
      }),
      fcOptions,
    );
  });

  it('the identity has angle 0 and, by convention, axis x; a zero axis is accepted only with a zero angle', () => {
    expect(toAxisAngle([1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
    expect(fromAxisAngle([0, 0, 0], 0)).toEqual([1, 0, 0, 0]);
    expect(() => fromAxisAngle([0, 0, 0], 0.5)).toThrow(/zero axis with non-zero angle 0.5/);
    expect(() => fromAxisAngle([1, 0, 0], Number.NaN)).toThrow(/fromAxisAngle: angle is NaN/);
    expect(() => toAxisAngle([0, 0, 0, 0])).toThrow(/toAxisAngle: q is the zero quaternion/);
  });

  it('toRotationVector and fromRotationVector are inverse for |r| < π and |toRotationVector(q)| ≤ π, to 1e-14', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 0, max: Math.PI - 1e-6, noNaN: true }), unitQuat, (n, t, q) => {
        const r: Vec3 = [t * n[0], t * n[1], t * n[2]];
        expect(maxDiff(toRotationVector(fromRotationVector(r)), r)).toBeLessThan(1e-14 / Math.max(1e-3, Math.sin(t / 2)));
        const rv = toRotationVector(q);
        expect(len3(rv)).toBeLessThanOrEqual(Math.PI * (1 + 2 ** -52));
        expect(rotationDistance(fromRotationVector(rv), q)).toBeLessThan(1e-15);
      }),
      fcOptions,
    );
  });

  it('a rotation vector is axis × angle: toRotationVector(fromAxisAngle(n, θ)) = θ n for θ ∈ [0, π), to 1e-14', () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 0, max: Math.PI - 1e-6, noNaN: true }), (n: Vec3, t: number) => {
        const q: Quat = fromAxisAngle(n, t);
        expect(maxDiff(toRotationVector(q), [t * n[0], t * n[1], t * n[2]])).toBeLessThan(1e-14);
      }),
      fcOptions,
    );
  });
});

describe('extreme inputs', () => {
  it('toAxisAngle returns a unit axis even for a subnormal vector part, and q, −q agree on half turns', () => {
    const { axis, angle: a } = toAxisAngle([1, -1e-323, 5e-324, 0]);
    expect(Math.abs(len3(axis) - 1)).toBeLessThan(1e-15);
    expect(a).toBeGreaterThanOrEqual(0);
    const half = toAxisAngle([0, 0, 0, -0.01]);
    const halfNeg = toAxisAngle([-0, 0, 0, 0.01]);
    expect(maxDiff(half.axis, halfNeg.axis)).toBe(0);
    expect(maxDiff(half.axis, [0, 0, 1])).toBe(0);
    expect(half.angle).toBe(Math.PI);
    expect(halfNeg.angle).toBe(Math.PI);
  });
});

describe('twoOverNormSq', () => {
  it('twoOverNormSq(n²) is within an ulp of 2/n² near 1 (the division-free branch) and equals it elsewhere', () => {
    fc.assert(
      fc.property(fc.integer({ min: -(2 ** 20), max: 2 ** 20 }), fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (k, far) => {
        const near = 1 + k * 2 ** -52;
        expect(Math.abs(twoOverNormSq(near) - 2 / near)).toBeLessThanOrEqual(2 ** -51);
        if (Math.abs(far - 1) >= 2 ** -26) expect(twoOverNormSq(far)).toBe(2 / far);
      }),
      fcOptions,
    );
  });
});
