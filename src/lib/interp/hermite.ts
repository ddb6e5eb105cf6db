/** Hermite quaternion curves in the log chart (second seed, section 3.5): the exact one and Hanotaux–Peroche's naive one. */
import { conj, mul } from '../quat/algebra.ts';
import { angularVelocityToTangent } from '../quat/calculus.ts';
import { InputError } from '../quat/errors.ts';
import { exp, log } from '../quat/explog.ts';
import type { Quat, Vec3 } from '../quat/types.ts';

/** `exact`: log-space tangents solve dexp(v) = q̇ (seed 3.5); `naive`: v = q̇ q⁻¹ as Hanotaux and Peroche do. */
export type HermiteVariant = 'exact' | 'naive';

/** The variants, for option parsing. */
export const HERMITE_VARIANTS: readonly HermiteVariant[] = ['exact', 'naive'];

function vecLog(q: Quat): Vec3 {
  const l = log(q);
  return [l[1], l[2], l[3]];
}

/**
 * Second seed, section 3.5, eq. 8: q(t) = exp(p(t)) with p the cubic Hermite curve in R³ ≅ T₁S³ through
 * p(0) = p0, p(1) = p1 with p′(0) = v0, p′(1) = v1 (basis 2t³ − 3t² + 1, t³ − 2t² + t, −2t³ + 3t², t³ − t²).
 * Defined for every real t (the cubic extrapolates).
 */
export function hermiteLog(p0: Vec3, v0: Vec3, p1: Vec3, v1: Vec3, t: number): Quat {
  const t2 = t * t;
  const t3 = t2 * t;
  const a = 2 * t3 - 3 * t2 + 1;
  const b = t3 - 2 * t2 + t;
  const c = 3 * t2 - 2 * t3;
  const d = t3 - t2;
  return exp([0, a * p0[0] + b * v0[0] + c * p1[0] + d * v1[0], a * p0[1] + b * v0[1] + c * p1[1] + d * v1[1], a * p0[2] + b * v0[2] + c * p1[2] + d * v1[2]]);
}

/**
 * Angular velocities ω_i (space frame, radians per unit parameter of the adjacent interval) at every key:
 * `omega0`/`omega1` at the ends when given; interior keys take the seed's Catmull-Rom tangent
 * w_i = ½ log(q_{i+1} q_{i−1}⁻¹) q_i, i.e. ω_i = the vector of log(q_{i+1} q_{i−1}⁻¹) (since q̇ = ½ [0, ω] q);
 * ungiven ends take the one-sided ω_0 = 2 log(q_1 q_0⁻¹), ω_n = 2 log(q_n q_{n−1}⁻¹).
 */
export function hermiteAngularVelocities(keys: readonly Quat[], omega0?: Vec3, omega1?: Vec3): Vec3[] {
  const n = keys.length - 1;
  const out: Vec3[] = [];
  const two = (v: Vec3): Vec3 => [2 * v[0], 2 * v[1], 2 * v[2]];
  for (let i = 0; i <= n; i++) {
    if (i === 0) out.push(omega0 ?? two(vecLog(mul(keys[1]!, conj(keys[0]!)))));
    else if (i === n) out.push(omega1 ?? two(vecLog(mul(keys[n]!, conj(keys[n - 1]!)))));
    else out.push(vecLog(mul(keys[i + 1]!, conj(keys[i - 1]!))));
  }
  return out;
}

/**
 * The log-space tangent v_i at each key for angular velocity ω_i (space frame). `exact` solves
 * dexp_{log q_i}(v_i) = ½ [0, ω_i] q_i by v = (AᵀA)⁻¹Aᵀ w (seed 3.5, the foundation's
 * `angularVelocityToTangent`); `naive` takes Hanotaux and Peroche's v_i = w_i q_i⁻¹ = ½ ω_i, which the seed
 * shows misses ω_i unless ω_i is parallel to the axis of q_i. A key within ≈1e-7 of −1 has no exact
 * tangent in this chart (dexp is singular there): that is an InputError naming the key.
 */
export function hermiteTangents(keys: readonly Quat[], omegas: readonly Vec3[], variant: HermiteVariant = 'exact'): Vec3[] {
  return keys.map((q, i) => {
    const w = omegas[i]!;
    if (variant === 'naive') return [w[0] / 2, w[1] / 2, w[2] / 2];
    try {
      return angularVelocityToTangent(q, w, 'space').tangent;
    } catch (err) {
      throw new InputError(`hermite: key ${i} is too close to −1 for the log chart (${(err as Error).message})`);
    }
  });
}

/** Log-chart points p_i = log q_i (vector parts) of the keys, for {@link hermiteLog}. */
export function hermitePoints(keys: readonly Quat[]): Vec3[] {
  return keys.map(vecLog);
}
