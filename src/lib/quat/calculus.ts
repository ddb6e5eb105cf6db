/**
 * Differential calculus of unit quaternion curves after Kim, Kim & Shin (second seed): the 4×3 Jacobian of
 * exp (Theorems 2, 3), its left inverse (section 3.5), and the passage between angular velocity, the
 * derivative q̇ of a unit quaternion curve and the velocity of its log-space curve p(t) = log q(t).
 *
 * Conventions. The seed's exp: R³ → S³ (its Definition 2) is exp(v) = [cos|v|, sin|v| v/|v|], which is our
 * `exp([0, v])` exactly, with no halving; so the seed's dexp_v is the Jacobian of our exp restricted to pure
 * quaternions, and its log is the vector part of our `log`. Rotation by unit q is r ↦ q r q* and the angle of
 * rotation is 2|log q| (report prop. 21, cor. 4), so an angular velocity ω in radians per unit of curve
 * parameter corresponds to q̇ = ½ [0, ω] q when ω is given in the fixed (space) frame, and to
 * q̇ = ½ q [0, ω] when it is given in the rotating (body) frame. The seed's 4D "tangential velocity" w_i ∈ T_qS³
 * is our q̇; its canonical velocity v_i = w_i q_i⁻¹ (eq. 7) is ½ω_space.
 */
import { checkQuat, checkVec3 } from './check.ts';
import { InputError } from './errors.ts';
import { conj, mul } from './algebra.ts';
import { exp, log, sinc, vectorLength } from './explog.ts';
import type { Quat, Vec3 } from './types.ts';

/** In which frame an angular velocity vector is expressed. */
export type AngularVelocityFrame = 'space' | 'body';

function checkFrame(frame: unknown, fn: string): void {
  if (frame !== 'space' && frame !== 'body') throw new InputError(`${fn}: frame is ${String(frame)}, not "space" or "body"`);
}

/**
 * (θ cos θ − sin θ)/θ³ = (cos θ − sinc θ)/θ², the coefficient of v vᵀ in dexp (seed Theorem 2, where it is
 * written c/|v|² − s/|v|³). The closed form cancels catastrophically as θ → 0, so below θ = 0.1 its Taylor
 * series −1/3 + θ²/30 − θ⁴/840 + θ⁶/45360 − θ⁸/3991680 is used; the first omitted term, θ¹⁰/≈4.7e8, is below
 * 1e-18 there, while the closed form's rounding error (≈ 2e-16/θ²) stays under 3e-14 above it.
 */
function dexpCoefficient(theta: number): number {
  const t2 = theta * theta;
  if (theta < 0.1) {
    return -1 / 3 + t2 * (1 / 30 + t2 * (-1 / 840 + t2 * (1 / 45360 - t2 / 3991680)));
  }
  return (Math.cos(theta) - Math.sin(theta) / theta) / t2;
}

function assertFiniteVec(v: Vec3, fn: string, what: string): void {
  checkVec3(v, fn, what);
}

/**
 * The 4×3 Jacobian dexp_v of exp at the pure quaternion [0, v] (seed Theorem 2):
 * row 0 is −sinc|v| · vᵀ, rows 1–3 are g(|v|) v vᵀ + sinc|v| · I with g = cos|v|/|v|² − sin|v|/|v|³.
 * At v = 0 this is [0; I] (seed Theorem 3); the same formula reaches it smoothly because sinc and g are
 * evaluated by series near 0, so there is no 0/0 for any v and tiny |v| keeps full relative accuracy.
 * Valid for every v, including |v| ≥ π; the Jacobian has singular values 1, sinc|v|, sinc|v|, so it is
 * singular exactly where sin|v| = 0, |v| ≠ 0 (|v| = π is q = −1).
 */
export function dexp(v: Vec3): number[][] {
  assertFiniteVec(v, 'dexp', 'v');
  const [x, y, z] = v;
  const theta = vectorLength(x, y, z);
  const s = sinc(theta);
  const g = dexpCoefficient(theta);
  return [
    [-s * x, -s * y, -s * z],
    [g * x * x + s, g * x * y, g * x * z],
    [g * x * y, g * y * y + s, g * y * z],
    [g * x * z, g * y * z, g * z * z + s],
  ];
}

/**
 * dexp_v(dv): the derivative of exp([0, p(t)]) when p(t) = v and p′(t) = dv (seed Theorem 5), without
 * building the matrix: [−sinc|v| (v·dv), g(|v|) (v·dv) v + sinc|v| dv].
 */
export function applyDexp(v: Vec3, dv: Vec3): Quat {
  assertFiniteVec(v, 'applyDexp', 'v');
  assertFiniteVec(dv, 'applyDexp', 'dv');
  const theta = vectorLength(v[0], v[1], v[2]);
  const s = sinc(theta);
  const vd = v[0] * dv[0] + v[1] * dv[1] + v[2] * dv[2];
  const gd = dexpCoefficient(theta) * vd;
  return [-s * vd, gd * v[0] + s * dv[0], gd * v[1] + s * dv[1], gd * v[2] + s * dv[2]];
}

/**
 * Left inverse (AᵀA)⁻¹Aᵀ of a 4×3 matrix of full column rank (seed section 3.5): for w in A's column space
 * it returns the unique x with A x = w, otherwise the least-squares solution. AᵀA is inverted by its
 * adjugate; it counts as singular, and an InputError is thrown, when its determinant is not positive or its
 * Frobenius condition number ‖G‖·‖G⁻¹‖ exceeds 1e14 (A's condition number above ≈ 1e7, where the answer
 * would keep fewer than half the digits).
 */
export function leftInverse(A: readonly (readonly number[])[]): number[][] {
  if (A.length !== 4 || A.some((row) => row.length !== 3)) {
    throw new InputError(`leftInverse: expected a 4×3 matrix, got ${A.length} rows of lengths ${A.map((r) => r.length).join(', ')}`);
  }
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 3; j++) {
      if (!Number.isFinite(A[i][j])) throw new InputError(`leftInverse: entry A[${i}][${j}] = ${A[i][j]} is not finite`);
    }
  }
  // G = AᵀA, symmetric 3×3.
  const G = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += A[k][r] * A[k][c];
      G[3 * r + c] = sum;
    }
  }
  const [a, b, c, d, e, f, g, h, i] = G;
  const adj = [e * i - f * h, c * h - b * i, b * f - c * e, f * g - d * i, a * i - c * g, c * d - a * f, d * h - e * g, b * g - a * h, a * e - b * d];
  const det = a * adj[0] + b * adj[3] + c * adj[6];
  const normG = Math.hypot(...G);
  const normAdj = Math.hypot(...adj);
  if (!(det > 0) || !Number.isFinite(det) || (normG * normAdj) / det > 1e14) {
    throw new InputError(
      `leftInverse: AᵀA is singular or nearly so (det = ${det}, condition ≈ ${det > 0 ? ((normG * normAdj) / det).toExponential(2) : 'infinite'}); A lacks full column rank`,
    );
  }
  const out: number[][] = [
    [0, 0, 0, 0],
    [0, 0, 0, 0],
    [0, 0, 0, 0],
  ];
  for (let r = 0; r < 3; r++) {
    for (let k = 0; k < 4; k++) {
      out[r][k] = (adj[3 * r] * A[k][0] + adj[3 * r + 1] * A[k][1] + adj[3 * r + 2] * A[k][2]) / det;
    }
  }
  return out;
}

function assertUnit(q: Quat, fn: string): void {
  checkQuat(q, fn);
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(Math.abs(n - 1) <= 1e-9)) {
    throw new InputError(`${fn}: q = [${q.join(', ')}] must be a unit quaternion (norm ${n})`);
  }
}

/**
 * The rotation's derivative q̇ of a unit quaternion curve at q that turns with angular velocity ω (it takes ω
 * and returns q̇): q̇ = ½ [0, ω] q for ω in
 * the space frame, q̇ = ½ q [0, ω] in the body frame (from r′ = q r q*, report prop. 21; the ½ because the
 * rotation angle is twice |log q|). q̇ is tangent to S³ at q: q · q̇ = 0. q must be unit.
 */
export function quatDerivative(q: Quat, omega: Vec3, frame: AngularVelocityFrame = 'space'): Quat {
  assertUnit(q, 'quatDerivative');
  assertFiniteVec(omega, 'quatDerivative', 'omega');
  checkFrame(frame, 'quatDerivative');
  const h: Quat = [0, omega[0] / 2, omega[1] / 2, omega[2] / 2];
  return frame === 'space' ? mul(h, q) : mul(q, h);
}

/**
 * Angular velocity of a unit quaternion curve at q from the rotation's derivative q̇ (not from an angular
 * velocity; inverse of {@link quatDerivative}):
 * the vector part of 2 q̇ q* (space frame) or of 2 q* q̇ (body frame). The scalar part, 2 q·q̇, is 0 for a
 * curve on S³ and is dropped. q must be unit.
 */
export function angularVelocity(q: Quat, qdot: Quat, frame: AngularVelocityFrame = 'space'): Vec3 {
  assertUnit(q, 'angularVelocity');
  checkQuat(qdot, 'angularVelocity', 'qdot');
  checkFrame(frame, 'angularVelocity');
  const w = frame === 'space' ? mul(qdot, conj(q)) : mul(conj(q), qdot);
  return [2 * w[1], 2 * w[2], 2 * w[3]];
}

/** An end condition of a log-space Hermite segment: p(t₀) = point = log q, p′(t₀) = tangent. */
export interface LogTangent {
  /** log q, the vector part of the principal logarithm (|point| ≤ π). */
  readonly point: Vec3;
  /** p′(t₀): the velocity of the log-space curve that makes exp(p(t)) turn with the given ω. */
  readonly tangent: Vec3;
  /** q̇ = dexp_point(tangent), the derivative of the quaternion curve at q. */
  readonly qdot: Quat;
}

/**
 * The seed's section-3.5 construction: the log-space end condition of a curve q(t) = exp(p(t)) that passes
 * through unit q with angular velocity ω (radians per unit of t; `frame` says whether ω is in space or body
 * coordinates). It solves dexp_{log q}(v) = q̇ for v by the left inverse, v = (AᵀA)⁻¹Aᵀ q̇ with
 * A = dexp_{log q}. Hanotaux and Peroche's guess v = q̇ q⁻¹ = ½ω_space, which the seed shows to be wrong,
 * agrees with it only when ω is parallel to the rotation axis of q, q = 1 included (seed Theorem 3).
 * A's singular values are 1, sinc|log q|, sinc|log q|, so the tangent grows like 1/sinc as q approaches −1;
 * an InputError is thrown when |log q| is within ≈4e-7 of π (see {@link leftInverse}). Callers that may pick
 * the sign should use the representative with w ≥ 0 (report prop. 18: the same rotation), where
 * |log q| ≤ π/2 and A's condition number is at most π/2.
 */
export function angularVelocityToTangent(q: Quat, omega: Vec3, frame: AngularVelocityFrame = 'space'): LogTangent {
  const qdot = quatDerivative(q, omega, frame);
  const l = log(q);
  const point: Vec3 = [l[1], l[2], l[3]];
  let L: number[][];
  try {
    L = leftInverse(dexp(point));
  } catch (err) {
    throw new InputError(
      `angularVelocityToTangent: q = [${q.join(', ')}] is too close to −1 (|log q| = ${Math.hypot(...point)}), where dexp is singular; use −q, the same rotation (${(err as Error).message})`,
    );
  }
  const tangent: Vec3 = [
    L[0][0] * qdot[0] + L[0][1] * qdot[1] + L[0][2] * qdot[2] + L[0][3] * qdot[3],
    L[1][0] * qdot[0] + L[1][1] * qdot[1] + L[1][2] * qdot[2] + L[1][3] * qdot[3],
    L[2][0] * qdot[0] + L[2][1] * qdot[1] + L[2][2] * qdot[2] + L[2][3] * qdot[3],
  ];
  return { point, tangent, qdot };
}

/**
 * Angular velocity of the curve q(t) = exp([0, p(t)]) at p(t) = point, p′(t) = tangent: ω from
 * q̇ = dexp_point(tangent) (seed Theorem 5), in the requested frame. Inverse of {@link angularVelocityToTangent}.
 */
export function tangentToAngularVelocity(point: Vec3, tangent: Vec3, frame: AngularVelocityFrame = 'space'): Vec3 {
  assertFiniteVec(point, 'tangentToAngularVelocity', 'point');
  assertFiniteVec(tangent, 'tangentToAngularVelocity', 'tangent');
  const q = exp([0, point[0], point[1], point[2]]);
  return angularVelocity(q, applyDexp(point, tangent), frame);
}
