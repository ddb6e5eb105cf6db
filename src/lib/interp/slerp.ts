/** Spherical linear interpolation, report section 6.1.5: the four power forms of prop. 27 and the sine form (6.13). */
import { conj, mul } from '../quat/algebra.ts';
import { pow } from '../quat/explog.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Allocation-free Slerp of unit quaternions a[ao..ao+3] and b[bo..bo+3] into out[o..o+3]
 * (report eq. 6.13, rearranged). With cos Ω = p·q, eq. 6.13 reads
 *   (p sin((1 − h)Ω) + q sin(hΩ)) / sin Ω = p cos(hΩ) + r · sin(hΩ) / ‖r‖,   r = q − (p·q) p,
 * since ‖r‖ = sin Ω. The right-hand form is used because it has no 0/0 as p → q (sin(hΩ)/‖r‖ → h with
 * no cancellation), Ω = atan2(‖r‖, p·q) never sees a dot product rounded above 1 (unlike acos), and r/‖r‖
 * is a unit vector perpendicular to p, so the result has unit norm to rounding for every h. r is
 * orthogonalized against p twice (Gram–Schmidt, "twice is enough"): one pass leaves a rounding-sized part
 * along p, harmless when ‖r‖ ≈ 1 but as large as ‖r‖ itself for (nearly) equal or antipodal keys, which
 * would throw the result off the sphere or, for far extrapolation, off the circle.
 * For p = −q every great circle through p is a shortest path; when ‖r‖ ≤ 3e-16 (q equals −p to rounding,
 * so r's direction is noise) the one through p·i is taken (r = p·[0, (1, 0, 0)]), the choice the power
 * form 6.4 makes with the library's log(−1) = [0, (π, 0, 0)]. This is the only branch on the angle: there
 * is no small-angle switch to Lerp, so h outside [0, 1] extrapolates along the great circle at any scale.
 * No hemisphere alignment happens here (report footnote 7): the caller aligns, see alignHemispheres.
 * h = 0 and h = 1 return p and q bit for bit.
 */
export function slerpFlat(
  out: Float64Array,
  o: number,
  a: ArrayLike<number>,
  ao: number,
  b: ArrayLike<number>,
  bo: number,
  h: number,
): void {
  const pw = a[ao]!, px = a[ao + 1]!, py = a[ao + 2]!, pz = a[ao + 3]!;
  const qw = b[bo]!, qx = b[bo + 1]!, qy = b[bo + 2]!, qz = b[bo + 3]!;
  if (h === 0 || h === 1) {
    const src = h === 0 ? a : b;
    const so = h === 0 ? ao : bo;
    out[o] = src[so]!; out[o + 1] = src[so + 1]!; out[o + 2] = src[so + 2]!; out[o + 3] = src[so + 3]!;
    return;
  }
  const d = pw * qw + px * qx + py * qy + pz * qz;
  let rw = qw - d * pw, rx = qx - d * px, ry = qy - d * py, rz = qz - d * pz;
  const e = pw * rw + px * rx + py * ry + pz * rz;
  rw -= e * pw; rx -= e * px; ry -= e * py; rz -= e * pz;
  const r2 = rw * rw + rx * rx + ry * ry + rz * rz;
  let c: number, k: number;
  if (d < 0 && r2 <= 1e-31) {
    rw = -px; rx = pw; ry = pz; rz = -py;
    c = Math.cos(h * Math.PI);
    k = Math.sin(h * Math.PI);
  } else if (r2 > 0) {
    const r = Math.sqrt(r2);
    const t = h * Math.atan2(r, d);
    c = Math.cos(t);
    k = Math.sin(t) / r;
  } else {
    c = 1; k = 0;
  }
  out[o] = c * pw + k * rw;
  out[o + 1] = c * px + k * rx;
  out[o + 2] = c * py + k * ry;
  out[o + 3] = c * pz + k * rz;
}

const scratch = new Float64Array(4);

/**
 * Report eq. 6.13: Slerp(p, q, h), the great-arc interpolation of unit p and q (prop. 28: on the unit sphere,
 * constant angular speed; prop. 29: the shorter great arc between p and q themselves, not between their
 * rotations, unless the caller aligned them). Stable as p → q, defined for p = −q, extrapolates along the
 * great circle for h outside [0, 1]. See {@link slerpFlat} for the form used and why.
 */
export function slerp(p: Quat, q: Quat, h: number): Quat {
  slerpFlat(scratch, 0, p, 0, q, 0, h);
  return [scratch[0]!, scratch[1]!, scratch[2]!, scratch[3]!];
}

/** Report eq. 6.4 (prop. 27 (1)): Slerp(p, q, h) = p (p* q)^h, for unit p and q. */
export function slerpPow64(p: Quat, q: Quat, h: number): Quat {
  return mul(p, pow(mul(conj(p), q), h));
}

/** Report eq. 6.5 (prop. 27 (2)): Slerp(p, q, h) = (p q*)^(1−h) q, for unit p and q. */
export function slerpPow65(p: Quat, q: Quat, h: number): Quat {
  return mul(pow(mul(p, conj(q)), 1 - h), q);
}

/** Report eq. 6.6 (prop. 27 (3)): Slerp(p, q, h) = (q p*)^h p, for unit p and q. */
export function slerpPow66(p: Quat, q: Quat, h: number): Quat {
  return mul(pow(mul(q, conj(p)), h), p);
}

/** Report eq. 6.7 (prop. 27 (4)): Slerp(p, q, h) = q (q* p)^(1−h), for unit p and q. */
export function slerpPow67(p: Quat, q: Quat, h: number): Quat {
  return mul(q, pow(mul(conj(q), p), 1 - h));
}

/** The five Slerp forms by name, so tests and the chapter pages can run the same checks on each. */
export const SLERP_FORMS = {
  'sine (6.13)': slerp,
  'p(p*q)^h (6.4)': slerpPow64,
  '(pq*)^(1-h)q (6.5)': slerpPow65,
  '(qp*)^h p (6.6)': slerpPow66,
  'q(q*p)^(1-h) (6.7)': slerpPow67,
} as const satisfies Record<string, (p: Quat, q: Quat, h: number) => Quat>;
