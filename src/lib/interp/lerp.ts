/** Linear quaternion interpolation, report section 6.1.3 (eq. 6.3), raw and normalized. */
import { checkNumber, checkQuat } from '../quat/check.ts';
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Report eq. 6.3: Lerp(q_0, q_1, h) = q_0 (1 − h) + q_1 h, the chord of the sphere. Returned as computed:
 * its norm dips below 1 between keys (figure 6.3's "short cut"), which is what chapter 6 shows.
 * Exact at h = 0 and h = 1. Zero at h = ½ for q_1 = −q_0.
 */
export function lerp(q0: Quat, q1: Quat, h: number): Quat {
  checkQuat(q0, 'lerp', 'q0');
  checkQuat(q1, 'lerp', 'q1');
  checkNumber(h, 'lerp', 'h');
  const g = 1 - h;
  return [q0[0] * g + q1[0] * h, q0[1] * g + q1[1] * h, q0[2] * g + q1[2] * h, q0[3] * g + q1[3] * h];
}

/**
 * Eq. 6.3 projected onto the unit sphere (report 6.1.3: every non-zero point of the line rotates alike,
 * prop. 18). Its angular speed peaks mid-interval (figure 6.3). Where the chord passes through the origin
 * (q_1 = −q_0 at h = ½) there is no rotation to give, and an InputError says so.
 */
export function nlerp(q0: Quat, q1: Quat, h: number): Quat {
  const l = lerp(q0, q1, h);
  const n = Math.sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2] + l[3] * l[3]);
  if (!(n > 0) || !Number.isFinite(n)) {
    throw new InputError(`nlerp: the chord passes through the origin at h = ${h} (antipodal keys); align hemispheres first`);
  }
  if (h === 0) return q0;
  if (h === 1) return q1;
  return [l[0] / n, l[1] / n, l[2] / n, l[3] / n];
}
