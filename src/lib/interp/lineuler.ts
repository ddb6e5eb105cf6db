/** Linear interpolation of Euler angles, report section 6.1.1 (eq. 6.1). */
import { checkNumber, checkVec3 } from '../quat/check.ts';
import { eulerToQuat, quatToEuler, type EulerOrder } from '../quat/euler.ts';
import type { Quat, Vec3 } from '../quat/types.ts';

/** Report eq. 6.1: LinEuler(v_0, v_1, h) = v_0 (1 − h) + v_1 h on Euler-angle triples (radians). */
export function linEuler(v0: Vec3, v1: Vec3, h: number): Vec3 {
  checkVec3(v0, 'linEuler', 'v0');
  checkVec3(v1, 'linEuler', 'v1');
  checkNumber(h, 'linEuler', 'h');
  const g = 1 - h;
  return [v0[0] * g + v1[0] * h, v0[1] * g + v1[1] * h, v0[2] * g + v1[2] * h];
}

/**
 * The Euler angles LinEuler interpolates for quaternion keys. Branch: each key is converted with the
 * foundation's `quatToEuler` (principal ranges: a1, a3 ∈ ]−π, π], a2 ∈ [−π/2, π/2] for Tait–Bryan orders,
 * [0, π] for proper Euler orders; a3 = 0 at gimbal lock); then consecutive keys are unwrapped, each angle
 * shifted by a multiple of 2π to lie within π of the same angle of the previous key, so that a key pair
 * either side of ±π does not spin the long way round. The alternative Tait–Bryan branch
 * (a1 + π, π − a2, a3 + π) is not used.
 */
export function keysToEuler(keys: readonly Quat[], order: EulerOrder = 'xyz'): Vec3[] {
  const out: Vec3[] = [];
  for (const q of keys) {
    const e = quatToEuler(q, order);
    const prev = out[out.length - 1];
    if (prev === undefined) {
      out.push(e);
      continue;
    }
    const unwrap = (a: number, b: number): number => a + 2 * Math.PI * Math.round((b - a) / (2 * Math.PI));
    out.push([unwrap(e[0], prev[0]), unwrap(e[1], prev[1]), unwrap(e[2], prev[2])]);
  }
  return out;
}

/**
 * LinEuler as a quaternion curve: the unit quaternion of the interpolated angles (report B.5 via
 * `eulerToQuat`). It is unit but in general leaves the 3-D hyperplane the keys share (figure 5.3:
 * "leaves the sphere" of the z = 0 picture). Its sign is chosen so that it lies on the side of the chord
 * Lerp(q_0, q_1, h) (dot ≥ 0), which makes it continuous and equal to the given keys at h = 0 and 1.
 */
export function linEulerQuat(v0: Vec3, v1: Vec3, q0: Quat, q1: Quat, h: number, order: EulerOrder = 'xyz'): Quat {
  const q = eulerToQuat(linEuler(v0, v1, h), order);
  return signNearChord(q, q0, q1, h);
}

/**
 * ±q, whichever lies on the side of the chord point (1 − h) q_0 + h q_1 (dot ≥ 0). The rotation is the same
 * (report prop. 18); the sign only matters for drawing the curve in quaternion space.
 */
export function signNearChord(q: Quat, q0: Quat, q1: Quat, h: number): Quat {
  const g = 1 - h;
  const d = q[0] * (q0[0] * g + q1[0] * h) + q[1] * (q0[1] * g + q1[1] * h) + q[2] * (q0[2] * g + q1[2] * h) + q[3] * (q0[3] * g + q1[3] * h);
  return d < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}
