/** Seeded key sequences, finite differences and sign-aware comparisons shared by the interpolation and analysis tests. */
import fc from 'fast-check';
import { exp, mul, normalize, type Quat } from '../../src/lib/index.ts';
import { SEED, unitFromHalfAngle } from './quat-arbitraries.ts';

/** fast-check settings for these tests: the project seed, fewer runs where a case samples a whole curve. */
export const curveRuns = { seed: SEED, numRuns: 60 } as const;
export const pointRuns = { seed: SEED, numRuns: 500 } as const;

const comp = fc.double({ min: -1, max: 1, noNaN: true });

/** A unit quaternion from four components in [−1, 1] (never near zero). */
export const unit: fc.Arbitrary<Quat> = fc
  .tuple(comp, comp, comp, comp)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => normalize(q as Quat));

/** A pure quaternion step of angle up to `max` (as exp of it: a rotation of up to 2·max). */
const step = (max: number): fc.Arbitrary<Quat> =>
  fc.tuple(comp, comp, comp, fc.double({ min: 0.05, max, noNaN: true })).filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1).map(([x, y, z, a]) => {
    const n = Math.hypot(x, y, z);
    return exp([0, (a * x) / n, (a * y) / n, (a * z) / n]);
  });

/**
 * Key sequences of `min`…`max` unit keys, each a step of 0.05…`maxStep` rad on S³ from the previous one
 * (so consecutive keys are aligned and well apart), starting anywhere, or with `nearIdentity` within
 * π/4 of the identity (for the log chart of Hermite curves, which is singular at −1).
 */
export function keySequence(min = 3, max = 7, maxStep = 1.2, nearIdentity = false): fc.Arbitrary<Quat[]> {
  const start = nearIdentity ? step(Math.PI / 4) : unit;
  return fc.tuple(start, fc.array(step(maxStep), { minLength: min - 1, maxLength: max - 1 })).map(([q0, steps]) => {
    const out = [q0];
    for (const s of steps) out.push(normalize(mul(out[out.length - 1]!, s)));
    return out;
  });
}

/** Central difference (f(t + δ) − f(t − δ)) / 2δ of a quaternion-valued function. */
export function centralDiff(f: (t: number) => Quat, t: number, delta = 1e-5): Quat {
  const a = f(t + delta);
  const b = f(t - delta);
  return [(a[0] - b[0]) / (2 * delta), (a[1] - b[1]) / (2 * delta), (a[2] - b[2]) / (2 * delta), (a[3] - b[3]) / (2 * delta)];
}

/** max |a_k − b_k| over the components. */
export function diff(a: readonly number[], b: readonly number[]): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

/** The rotation distance min(max|a − b|, max|a + b|): for tests that mean "the same rotation". */
export function rotDiff(a: Quat, b: Quat): number {
  return Math.min(diff(a, b), diff(a, [-b[0], -b[1], -b[2], -b[3]]));
}

/** The unit quaternion at angle θ on the great circle through unit p toward the unit u ⊥ p. */
export function onCircle(p: Quat, u: Quat, theta: number): Quat {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return [c * p[0] + s * u[0], c * p[1] + s * u[1], c * p[2] + s * u[2], c * p[3] + s * u[3]];
}

export { unitFromHalfAngle };
