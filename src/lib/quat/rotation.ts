/** Quaternions as rotations of R³: report section 3.3.6 (props. 18–22, cor. 4). */
import { InputError } from './errors.ts';
import { mul } from './algebra.ts';
import { canonicalSign } from './canonical.ts';
import { checkNumber, checkRotationQuat, checkVec3 } from './check.ts';
import { log, exp } from './explog.ts';
import type { Quat, Vec3 } from './types.ts';

/**
 * 2/‖q‖² for the rotation formulas. When ‖q‖² = 1 + δ with |δ| < 2^-26 — every unit quaternion up to
 * rounding — 1/(1 + δ) = 1 − δ + δ² − … and δ² is below half an ulp of 1, so 2(2 − ‖q‖²) is within an ulp of
 * 2/‖q‖² without a division; other norms divide.
 */
export function twoOverNormSq(n2: number): number {
  const d = n2 - 1;
  return d < 2 ** -26 && d > -(2 ** -26) ? 2 * (1 - d) : 2 / n2;
}

/**
 * The ‖q‖² between which `rotate` and `rotateBatch` use q as it is. Outside, q is first divided by its
 * norm (Math.hypot, which neither overflows nor underflows): otherwise 2/‖q‖² overflows for ‖q‖ below
 * about 1e-154 (a NaN result: ∞ · 0) and the products of the formula overflow for a large q and v (‖q‖ =
 * 1e150 and a vector of length 1e10 gave ∞), and the tuple and batch forms treated ‖q‖² = ∞ differently.
 */
export const ROTATE_NORM_SQ_MIN = 2 ** -500;
export const ROTATE_NORM_SQ_MAX = 2 ** 500;

/**
 * Rotates the vector r by q: the vector part of q [0, r] q⁻¹ (report prop. 21), a rotation of 2θ about n
 * for q = [cos θ, sin θ n]. The report expands it as ((w² − u·u) r + 2 (u·r) u + 2w (u × r)) / ‖q‖²; with
 * w² = ‖q‖² − u·u and u × (u × r) = (u·r) u − (u·u) r this is
 * r′ = r + (2/‖q‖²) (w t + u × t),  t = u × r,
 * the same vector in about half the multiplications. The division by ‖q‖² makes any non-zero multiple of a
 * unit q give the same rotation (prop. 18); a q far from unit length is normalized first
 * ({@link ROTATE_NORM_SQ_MIN}). Throws an InputError for the zero quaternion or a non-finite one.
 */
export function rotate(q: Quat, r: Vec3): Vec3 {
  let [w, x, y, z] = checkRotationQuat(q, 'rotate');
  checkVec3(r, 'rotate', 'r');
  const [a, b, c] = r;
  let n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > ROTATE_NORM_SQ_MIN && n2 < ROTATE_NORM_SQ_MAX)) {
    const n = Math.hypot(w, x, y, z);
    w /= n; x /= n; y /= n; z /= n;
    n2 = w * w + x * x + y * y + z * z;
  }
  const s = twoOverNormSq(n2);
  const tx = y * c - z * b;
  const ty = z * a - x * c;
  const tz = x * b - y * a;
  return [
    a + s * (w * tx + (y * tz - z * ty)),
    b + s * (w * ty + (z * tx - x * tz)),
    c + s * (w * tz + (x * ty - y * tx)),
  ];
}

/**
 * Unit quaternion [cos(θ/2), sin(θ/2) n] for a rotation of `angle` θ about `axis` (report cor. 4).
 * The axis need not be unit length. A zero axis is accepted only with a zero angle (the identity);
 * with a non-zero angle it is an error, since no rotation is described.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  checkVec3(axis, 'fromAxisAngle', 'axis');
  checkNumber(angle, 'fromAxisAngle', 'angle');
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (!Number.isFinite(n)) throw new InputError(`fromAxisAngle: axis [${axis.join(', ')}] is too long (length ${n})`);
  if (n === 0) {
    if (angle === 0) return [1, 0, 0, 0];
    throw new InputError(`fromAxisAngle: zero axis with non-zero angle ${angle}`);
  }
  const h = angle / 2;
  const s = Math.sin(h) / n;
  return [Math.cos(h), s * axis[0], s * axis[1], s * axis[2]];
}

/** A rotation as a unit axis and an angle in [0, π]. */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: number;
}

/**
 * Axis and angle of the rotation of unit q (report cor. 4 read backwards): angle ∈ [0, π], unit axis.
 * q and −q give the same answer (prop. 18), half turns included: the axis is that of {@link canonical}(q),
 * so a half turn gives the axis of `matrixToQuat`'s quaternion of its matrix. For the identity the axis is undefined and (1, 0, 0) is
 * returned with angle 0. The angle is 2·atan2(|v|, |w|), accurate for tiny and near-π angles alike.
 * A non-unit q gives the axis and angle of q/‖q‖; the zero quaternion or a non-finite one is an InputError.
 */
export function toAxisAngle(q: Quat): AxisAngle {
  const [w, x, y, z] = checkRotationQuat(q, 'toAxisAngle');
  const s = Math.hypot(x, y, z);
  if (s === 0) return { axis: [1, 0, 0], angle: 0 };
  // q and −q must agree: the axis is that of the canonical representative (w ≥ 0; for a half turn, w = 0,
  // the first non-zero axis component positive), the rule matrixToQuat uses too.
  const sign = canonicalSign(w, x, y, z);
  // A vector part shorter than 2^-600 is scaled by 2^600 (exact) so that its subnormal length keeps the
  // direction's digits and the axis comes out unit.
  const up = s < 2 ** -600 ? 2 ** 600 : 1;
  const d = up === 1 ? s : Math.hypot(x * up, y * up, z * up);
  const k = sign * up;
  return { axis: [(k * x) / d, (k * y) / d, (k * z) / d], angle: 2 * Math.atan2(s, Math.abs(w)) };
}

/**
 * Rotation by `first` followed by rotation by `second` is rotation by second · first (report prop. 22),
 * returned at unit length: the product of two unit quaternions is unit only up to rounding, and long
 * chains of products drift off the sphere (scipy's multiplication-stability test: |‖q‖ − 1| reaches 0.35
 * after 50 steps of r ← r·s·r without it). Non-unit inputs give the unit quaternion of the composed
 * rotation (prop. 18). {@link mul} is the exact Hamilton product, unnormalized.
 */
export function compose(first: Quat, second: Quat): Quat {
  checkRotationQuat(first, 'compose', 'first');
  checkRotationQuat(second, 'compose', 'second');
  const p = mul(second, first);
  const n = Math.hypot(p[0], p[1], p[2], p[3]);
  if (!(n > 0 && n < Infinity)) throw new InputError(`compose: the product [${p.join(', ')}] cannot be normalized (norm ${n})`);
  return [p[0] / n, p[1] / n, p[2] / n, p[3] / n];
}

/**
 * Rotation vector (axis · angle, length in [0, π]) of unit q: 2 log q with q taken in the hemisphere w ≥ 0.
 * This is the coordinate of the rotation-vector ball (radius π) used by the explorer's second view.
 */
export function toRotationVector(q: Quat): Vec3 {
  checkRotationQuat(q, 'toRotationVector');
  const c: Quat = q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
  const l = log(c);
  return [2 * l[1], 2 * l[2], 2 * l[3]];
}

/** Unit quaternion exp([0, r/2]) of the rotation vector r (inverse of {@link toRotationVector}). */
export function fromRotationVector(r: Vec3): Quat {
  checkVec3(r, 'fromRotationVector', 'r');
  return exp([0, r[0] / 2, r[1] / 2, r[2] / 2]);
}
