/** Quaternion algebra of report section 3.3.2–3.3.4: the operations of the division ring H. */
import { InputError } from './errors.ts';
import { checkNumber, checkQuat } from './check.ts';
import { EPSILON, type Quat } from './types.ts';

/** Builds a quaternion from its scalar and vector parts (report def. 2: q = [s, (x, y, z)]). */
export function quat(w: number, x: number, y: number, z: number): Quat {
  checkNumber(w, 'quat', 'w'); checkNumber(x, 'quat', 'x'); checkNumber(y, 'quat', 'y'); checkNumber(z, 'quat', 'z');
  return [w, x, y, z];
}

/** The multiplicative identity I = [1, 0] (report def. 11, lemma 1). */
export const IDENTITY: Quat = Object.freeze([1, 0, 0, 0]) as Quat;

/** Returns the identity quaternion [1, (0, 0, 0)] (report def. 11). */
export function identity(): Quat {
  return [1, 0, 0, 0];
}

/** Sum p + q (report def. 3, prop. 3). */
export function add(p: Quat, q: Quat): Quat {
  checkQuat(p, 'add', 'p');
  checkQuat(q, 'add', 'q');
  return [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]];
}

/** Difference p − q (report def. 6, prop. 7). */
export function sub(p: Quat, q: Quat): Quat {
  checkQuat(p, 'sub', 'p');
  checkQuat(q, 'sub', 'q');
  return [p[0] - q[0], p[1] - q[1], p[2] - q[2], p[3] - q[3]];
}

/** Scalar multiple s·q (report def. 5, prop. 6). */
export function scale(q: Quat, s: number): Quat {
  checkQuat(q, 'scale');
  checkNumber(s, 'scale', 's');
  return [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
}

/**
 * Hamilton product pq = [s s′ − v·v′, v × v′ + s v′ + s′ v] (report def. 4, prop. 4).
 * Not commutative (cor. 1): pq ≠ qp in general.
 */
export function mul(p: Quat, q: Quat): Quat {
  checkQuat(p, 'mul', 'p');
  checkQuat(q, 'mul', 'q');
  const [a, b, c, d] = p;
  const [e, f, g, h] = q;
  return [
    a * e - b * f - c * g - d * h,
    a * f + b * e + c * h - d * g,
    a * g - b * h + c * e + d * f,
    a * h + b * g - c * f + d * e,
  ];
}

/** Conjugate q* = [s, −v] (report def. 7); (pq)* = q* p* (prop. 8). */
export function conj(q: Quat): Quat {
  checkQuat(q, 'conj');
  return [q[0], -q[1], -q[2], -q[3]];
}

/** Dot product p·q = s s′ + v·v′ (report def. 9; cos of the angle between unit p and q, prop. 10). */
export function dot(p: Quat, q: Quat): number {
  checkQuat(p, 'dot', 'p');
  checkQuat(q, 'dot', 'q');
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

/** Squared norm ‖q‖² = q q* = s² + v·v (report def. 8, eq. 3.1 squared). */
export function normSq(q: Quat): number {
  checkQuat(q, 'normSq');
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
}

/**
 * Norm ‖q‖ = √(s² + x² + y² + z²) (report def. 8, eq. 3.1); multiplicative, ‖pq‖ = ‖p‖‖q‖ (eq. 3.3).
 * Uses `Math.hypot` so that very large or very small components neither overflow nor underflow.
 */
export function norm(q: Quat): number {
  checkQuat(q, 'norm');
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

/**
 * Inverse q⁻¹ = q* / ‖q‖² (report def. 10, lemma 2). Throws for the zero quaternion, which has none.
 */
export function inverse(q: Quat): Quat {
  checkQuat(q, 'inverse');
  const n2 = normSq(q);
  if (!(n2 > 0) || !Number.isFinite(n2)) {
    throw new InputError(`inverse: quaternion [${q.join(', ')}] has no inverse (norm² = ${n2})`);
  }
  return [q[0] / n2, -q[1] / n2, -q[2] / n2, -q[3] / n2];
}

/**
 * Unit quaternion q / ‖q‖ (report def. 12, prop. 12: every non-zero quaternion scales onto H₁).
 * Throws for the zero quaternion or a non-finite one: there is no direction to keep.
 * Components far from 1 in size are first divided by the largest |component|: ‖q‖ of subnormal
 * components is itself subnormal, with few digits ([1e-320, 0, 0, 1e-320] came out at norm 1.000129),
 * and of components near 1e308 it overflows. Within 2^±500 the plain quotient is exact to rounding.
 */
export function normalize(q: Quat): Quat {
  checkQuat(q, 'normalize');
  let [w, x, y, z] = q;
  const big = Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(big > 0) || !Number.isFinite(big)) {
    throw new InputError(`normalize: quaternion [${q.join(', ')}] cannot be normalized (norm = ${norm(q)})`);
  }
  if (big < 2 ** -500 || big > 2 ** 500) {
    w /= big; x /= big; y /= big; z /= big;
  }
  const n = Math.hypot(w, x, y, z);
  return [w / n, x / n, y / n, z / n];
}

/** Negation −q: the same rotation as q (report prop. 18 with r = −1). */
export function negate(q: Quat): Quat {
  checkQuat(q, 'negate');
  return [-q[0], -q[1], -q[2], -q[3]];
}

/** Largest absolute component difference max |p_k − q_k|. */
export function maxAbsDiff(p: Quat, q: Quat): number {
  checkQuat(p, 'maxAbsDiff', 'p');
  checkQuat(q, 'maxAbsDiff', 'q');
  return Math.max(Math.abs(p[0] - q[0]), Math.abs(p[1] - q[1]), Math.abs(p[2] - q[2]), Math.abs(p[3] - q[3]));
}

/**
 * True when p and q are equal as quaternions: every component within `tol`.
 * For "the same rotation" use {@link sameRotation}, which ignores the sign.
 */
export function approxEqual(p: Quat, q: Quat, tol = EPSILON): boolean {
  checkNumber(tol, 'approxEqual', 'tol');
  return maxAbsDiff(p, q) <= tol;
}

/**
 * Distance between the rotations of unit p and q: min(max|p − q|, max|p + q|), since q and −q rotate alike
 * (report prop. 18).
 */
export function rotationDistance(p: Quat, q: Quat): number {
  checkQuat(p, 'rotationDistance', 'p');
  checkQuat(q, 'rotationDistance', 'q');
  const plus = Math.max(Math.abs(p[0] + q[0]), Math.abs(p[1] + q[1]), Math.abs(p[2] + q[2]), Math.abs(p[3] + q[3]));
  return Math.min(maxAbsDiff(p, q), plus);
}

/** True when unit p and q describe the same rotation within `tol` (q ≡ −q, report prop. 18). */
export function sameRotation(p: Quat, q: Quat, tol = EPSILON): boolean {
  checkNumber(tol, 'sameRotation', 'tol');
  return rotationDistance(p, q) <= tol;
}

/** True when q is an array of four finite numbers; false for anything else (it never throws). */
export function isFiniteQuat(q: Quat): boolean {
  const a = q as unknown;
  if (!(Array.isArray(a) || ArrayBuffer.isView(a)) || (a as ArrayLike<unknown>).length !== 4) return false;
  return Number.isFinite(q[0]) && Number.isFinite(q[1]) && Number.isFinite(q[2]) && Number.isFinite(q[3]);
}
