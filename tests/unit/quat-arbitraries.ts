/** Seeded fast-check generators and sign-aware comparisons shared by the quaternion unit tests. */
import fc from 'fast-check';
import type { Quat, Vec3 } from '../../src/lib/index.ts';

/** Every property in these tests runs on this seed and at least this many cases. */
export const SEED = 20261213;
export const RUNS = 1000;
export const fcOptions = { seed: SEED, numRuns: RUNS } as const;

const unitInterval = fc.double({ min: -1, max: 1, noNaN: true });

/** Unit vector of R³, uniform enough on the sphere for property tests. */
export const direction: fc.Arbitrary<Vec3> = fc
  .tuple(unitInterval, unitInterval, unitInterval)
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-2)
  .map(([x, y, z]) => {
    const n = Math.hypot(x, y, z);
    return [x / n, y / n, z / n] as Vec3;
  });

/** A length drawn from tiny (1e-9…1e-5), moderate (1e-5…1) and large (1…4π) ranges alike. */
export const magnitude: fc.Arbitrary<number> = fc.oneof(
  fc.double({ min: 1e-9, max: 1e-5, noNaN: true }),
  fc.double({ min: 1e-5, max: 1, noNaN: true }),
  fc.double({ min: 1, max: 4 * Math.PI, noNaN: true }),
);

/** A vector of R³ with length from {@link magnitude}. */
export const vec3: fc.Arbitrary<Vec3> = fc.tuple(direction, magnitude).map(([d, m]) => [d[0] * m, d[1] * m, d[2] * m] as Vec3);

/** A vector with components in [−10, 10] (for rotated points). */
export const point: fc.Arbitrary<Vec3> = fc
  .tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }))
  .map((t) => t as Vec3);

/** A quaternion with components in [−2, 2], not necessarily unit, never near zero. */
export const anyQuat: fc.Arbitrary<Quat> = fc
  .tuple(
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.double({ min: -2, max: 2, noNaN: true }),
  )
  .filter((q) => Math.hypot(...q) > 1e-2)
  .map((q) => q as Quat);

/** [cos θ, sin θ n] for unit n. */
export function unitFromHalfAngle(n: Vec3, theta: number): Quat {
  const s = Math.sin(theta);
  return [Math.cos(theta), s * n[0], s * n[1], s * n[2]];
}

/**
 * Unit quaternions: generic ones, and ones at the awkward places — within 1e-9 of the identity, within 1e-9
 * (in angle) of −1, and near w = 0 (rotations by almost π).
 */
export const unitQuat: fc.Arbitrary<Quat> = fc.oneof(
  anyQuat.map((q) => {
    const n = Math.hypot(...q);
    return [q[0] / n, q[1] / n, q[2] / n, q[3] / n] as Quat;
  }),
  fc.tuple(direction, fc.double({ min: -1e-9, max: 1e-9, noNaN: true })).map(([n, t]) => unitFromHalfAngle(n, t)),
  fc.tuple(direction, fc.double({ min: -1e-9, max: 1e-9, noNaN: true })).map(([n, t]) => unitFromHalfAngle(n, Math.PI + t)),
  fc.tuple(direction, fc.double({ min: -1e-6, max: 1e-6, noNaN: true })).map(([n, t]) => unitFromHalfAngle(n, Math.PI / 2 + t)),
);

/** Largest absolute component difference of two equal-length lists. */
export function maxDiff(a: readonly number[], b: readonly number[]): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

