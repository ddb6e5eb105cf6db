/** Spherical linear interpolation, report section 6.1.5: the four power forms of prop. 27 and the sine form (6.13). */
import { checkNumber, checkQuat } from '../quat/check.ts';
import { conj, mul } from '../quat/algebra.ts';
import { pow } from '../quat/explog.ts';
import { sinCos } from '../quat/trig.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Slerp's second Gram–Schmidt pass runs when ‖r‖² is below this (‖r‖ < 1/2, keys more than 150° or less
 * than 30° apart). One pass leaves a part e·p in r with |e| a few ulps; the result cos(hΩ) p + sin(hΩ) r/‖r‖
 * then carries e·sin(hΩ)/‖r‖, at most 2|e| when ‖r‖ ≥ 1/2: rounding-sized, so the pass is skipped. Below,
 * 1/‖r‖ would amplify e without bound (equal and antipodal keys), and the pass makes r ⊥ p to rounding.
 */
const SECOND_PASS_BELOW = 0.25;

/** sin and cos of the arc angle (sinCos's output), shared by the kernels below; they never run nested. */
const sc = new Float64Array(2);

/**
 * Allocation-free Slerp of unit quaternions p = a[ia..ia+3] and q = b[ib..ib+3] into out[o..o+3]
 * (report eq. 6.13, rearranged). With cos Ω = p·q, eq. 6.13 reads
 *   (p sin((1 − h)Ω) + q sin(hΩ)) / sin Ω = p cos(hΩ) + r · sin(hΩ) / ‖r‖,   r = q − (p·q) p,
 * since ‖r‖ = sin Ω. The right-hand form has no 0/0 as p → q (sin(hΩ)/‖r‖ → h with no cancellation),
 * Ω = atan2(‖r‖, p·q) never sees a dot product rounded above 1 (unlike acos), and r/‖r‖ is a unit vector
 * perpendicular to p, so the result has unit norm to rounding for every h. r is orthogonalized against p
 * once, and a second time (Gram–Schmidt, "twice is enough") when ‖r‖ < 1/2: one pass leaves a
 * rounding-sized part along p, harmless when ‖r‖ is near 1 but as large as ‖r‖ itself for (nearly) equal
 * or antipodal keys, which would throw the result off the sphere or, when extrapolating far, off the
 * circle. cos(hΩ) and sin(hΩ) come from one {@link sinCos}. For p = −q every great circle through p is a
 * shortest path; when ‖r‖ ≤ 3e-16 (q is −p to rounding, so r's direction is noise) the one through p·i is
 * taken (r = p·[0, (1, 0, 0)]), the choice the power form 6.4 makes with the library's
 * log(−1) = [0, (π, 0, 0)]. That is the only branch on the angle: there is no small-angle switch to Lerp,
 * so h outside [0, 1] extrapolates along the great circle at any scale. h = 0 and h = 1 return p and q bit
 * for bit. No hemisphere alignment happens here (report footnote 7): the caller aligns, see alignHemispheres.
 */
export function slerpFlat(out: Float64Array, o: number, a: Float64Array, ia: number, b: Float64Array, ib: number, h: number): void {
  if (h === 0 || h === 1) {
    const src = h === 0 ? a : b;
    const so = h === 0 ? ia : ib;
    out[o] = src[so]!; out[o + 1] = src[so + 1]!; out[o + 2] = src[so + 2]!; out[o + 3] = src[so + 3]!;
    return;
  }
  const pw = a[ia]!, px = a[ia + 1]!, py = a[ia + 2]!, pz = a[ia + 3]!;
  const qw = b[ib]!, qx = b[ib + 1]!, qy = b[ib + 2]!, qz = b[ib + 3]!;
  const d = pw * qw + px * qx + py * qy + pz * qz;
  let rw = qw - d * pw, rx = qx - d * px, ry = qy - d * py, rz = qz - d * pz;
  let r2 = rw * rw + rx * rx + ry * ry + rz * rz;
  if (r2 < SECOND_PASS_BELOW) {
    const e = pw * rw + px * rx + py * ry + pz * rz;
    rw -= e * pw; rx -= e * px; ry -= e * py; rz -= e * pz;
    r2 = rw * rw + rx * rx + ry * ry + rz * rz;
  }
  let c: number, k: number;
  if (d < 0 && r2 <= 1e-31) {
    rw = -px; rx = pw; ry = pz; rz = -py;
    sinCos(sc, 0, h * Math.PI);
    k = sc[0]!;
    c = sc[1]!;
  } else if (r2 > 0) {
    const r = Math.sqrt(r2);
    sinCos(sc, 0, h * Math.atan2(r, d));
    k = sc[0]! / r;
    c = sc[1]!;
  } else {
    c = 1; k = 0;
  }
  out[o] = c * pw + k * rw;
  out[o + 1] = c * px + k * rx;
  out[o + 2] = c * py + k * ry;
  out[o + 3] = c * pz + k * rz;
}

/**
 * The great circle of {@link slerpFlat} through unit p = a[ia..ia+3] toward unit q = b[ib..ib+3], written to
 * arc[ao..ao+8] as p (4 numbers), the unit u = r/‖r‖ ⊥ p (4; zero when q = p exactly) and Ω (1), so that
 * Slerp(p, q, h) = cos(hΩ) p + sin(hΩ) u ({@link slerpArcAt}). The r and Ω are computed exactly as in
 * slerpFlat, including the antipodal choice; slerpFlat keeps its own copy of these lines because going
 * through this function and a scratch array costs it about 15% per call (tests/bench/interp.bench.ts), and
 * a unit test holds the two to 1e-16 of each other.
 */
export function slerpArc(arc: Float64Array, ao: number, a: Float64Array, ia: number, b: Float64Array, ib: number): void {
  const pw = a[ia]!, px = a[ia + 1]!, py = a[ia + 2]!, pz = a[ia + 3]!;
  const qw = b[ib]!, qx = b[ib + 1]!, qy = b[ib + 2]!, qz = b[ib + 3]!;
  const d = pw * qw + px * qx + py * qy + pz * qz;
  let rw = qw - d * pw, rx = qx - d * px, ry = qy - d * py, rz = qz - d * pz;
  let r2 = rw * rw + rx * rx + ry * ry + rz * rz;
  if (r2 < SECOND_PASS_BELOW) {
    const e = pw * rw + px * rx + py * ry + pz * rz;
    rw -= e * pw; rx -= e * px; ry -= e * py; rz -= e * pz;
    r2 = rw * rw + rx * rx + ry * ry + rz * rz;
  }
  let omega = 0;
  if (d < 0 && r2 <= 1e-31) {
    rw = -px; rx = pw; ry = pz; rz = -py;
    omega = Math.PI;
  } else if (r2 > 0) {
    const r = Math.sqrt(r2);
    omega = Math.atan2(r, d);
    rw /= r; rx /= r; ry /= r; rz /= r;
  }
  arc[ao] = pw; arc[ao + 1] = px; arc[ao + 2] = py; arc[ao + 3] = pz;
  arc[ao + 4] = rw; arc[ao + 5] = rx; arc[ao + 6] = ry; arc[ao + 7] = rz;
  arc[ao + 8] = omega;
}

/**
 * Evaluates a great circle from {@link slerpArc}: out[o..o+3] = cos(hΩ) p + sin(hΩ) u, i.e. Slerp(p, q, h)
 * for any real h (h outside [0, 1] extrapolates along the circle). Samplers build the arc once per
 * interval and call this per frame, which saves the dot product, square root and atan2 of each frame.
 */
export function slerpArcAt(out: Float64Array, o: number, arc: Float64Array, ao: number, h: number): void {
  sinCos(sc, 0, h * arc[ao + 8]!);
  const k = sc[0]!;
  const c = sc[1]!;
  out[o] = c * arc[ao]! + k * arc[ao + 4]!;
  out[o + 1] = c * arc[ao + 1]! + k * arc[ao + 5]!;
  out[o + 2] = c * arc[ao + 2]! + k * arc[ao + 6]!;
  out[o + 3] = c * arc[ao + 3]! + k * arc[ao + 7]!;
}

const scratch = new Float64Array(12);

/**
 * Report eq. 6.13: Slerp(p, q, h), the great-arc interpolation of unit p and q (prop. 28: on the unit sphere,
 * constant angular speed; prop. 29: the shorter great arc between p and q themselves, not between their
 * rotations, unless the caller aligned them). Stable as p → q, defined for p = −q, extrapolates along the
 * great circle for h outside [0, 1]. See {@link slerpFlat} for the form used and why.
 */
export function slerp(p: Quat, q: Quat, h: number): Quat {
  checkQuat(p, 'slerp', 'p');
  checkQuat(q, 'slerp', 'q');
  checkNumber(h, 'slerp', 'h');
  scratch.set(p, 4);
  scratch.set(q, 8);
  slerpFlat(scratch, 0, scratch, 4, scratch, 8, h);
  return [scratch[0]!, scratch[1]!, scratch[2]!, scratch[3]!];
}

/** Report eq. 6.4 (prop. 27 (1)): Slerp(p, q, h) = p (p* q)^h, for unit p and q. */
export function slerpPow64(p: Quat, q: Quat, h: number): Quat {
  checkNumber(h, 'slerpPow64', 'h');
  return mul(p, pow(mul(conj(p), q), h));
}

/** Report eq. 6.5 (prop. 27 (2)): Slerp(p, q, h) = (p q*)^(1−h) q, for unit p and q. */
export function slerpPow65(p: Quat, q: Quat, h: number): Quat {
  checkNumber(h, 'slerpPow65', 'h');
  return mul(pow(mul(p, conj(q)), 1 - h), q);
}

/** Report eq. 6.6 (prop. 27 (3)): Slerp(p, q, h) = (q p*)^h p, for unit p and q. */
export function slerpPow66(p: Quat, q: Quat, h: number): Quat {
  checkNumber(h, 'slerpPow66', 'h');
  return mul(pow(mul(q, conj(p)), h), p);
}

/** Report eq. 6.7 (prop. 27 (4)): Slerp(p, q, h) = q (q* p)^(1−h), for unit p and q. */
export function slerpPow67(p: Quat, q: Quat, h: number): Quat {
  checkNumber(h, 'slerpPow67', 'h');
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
