/** Spherical linear interpolation, report section 6.1.5: the four power forms of prop. 27 and the sine form (6.13). */
import { checkNumber, checkQuat } from '../quat/check.ts';
import { conj, mul } from '../quat/algebra.ts';
import { pow } from '../quat/explog.ts';
import { cosKernel, reduceHalfPi, sinKernel } from '../quat/trig.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Slerp's second Gram–Schmidt pass runs when ‖r‖² is below this (‖r‖ < 1/2, keys more than 150° or less
 * than 30° apart). One pass leaves a part e·p in r with |e| a few ulps; the result cos(hΩ) p + sin(hΩ) r/‖r‖
 * then carries e·sin(hΩ)/‖r‖, at most 2|e| when ‖r‖ ≥ 1/2: rounding-sized, so the pass is skipped. Below,
 * 1/‖r‖ would amplify e without bound (equal and antipodal keys), and the pass makes r ⊥ p to rounding.
 */
const SECOND_PASS_BELOW = 0.25;

/**
 * The arc angle Ω = atan2(‖r‖, p·q) ∈ [0, π] of two unit quaternions, from ‖r‖ = sin Ω and d = p·q = cos Ω,
 * by asin or acos, each where it is well-conditioned (slope at most 1.43): asin ‖r‖ for Ω < 45.6°
 * (d > 0.7), π − asin ‖r‖ for Ω > 134.4°, acos d between. It is atan2's value to an ulp or two, and
 * cheaper in V8: the Slerp kernel, which needs Ω for every frame, ran 18% faster with it than with
 * `Math.atan2` (interleaved runs), and with the inline sin/cos of {@link arcPoint} ties or leads
 * three.js's (which takes acos d throughout and switches to a normalized Lerp near d = 1, where acos
 * loses half its digits).
 */
function arcAngle(r: number, d: number): number {
  return d > 0.7 ? Math.asin(r) : d < -0.7 ? Math.PI - Math.asin(r) : Math.acos(d);
}

/**
 * Allocation-free Slerp of unit quaternions p = a[ia..ia+3] and q = b[ib..ib+3] into out[o..o+3]
 * (report eq. 6.13, rearranged). With cos Ω = p·q, eq. 6.13 reads
 *   (p sin((1 − h)Ω) + q sin(hΩ)) / sin Ω = p cos(hΩ) + r · sin(hΩ) / ‖r‖,   r = q − (p·q) p,
 * since ‖r‖ = sin Ω. The right-hand form has no 0/0 as p → q (sin(hΩ)/‖r‖ → h with no cancellation),
 * Ω ({@link arcAngle}) never takes acos of a dot product near ±1 (rounded above 1, or with half its
 * digits lost), and r/‖r‖ is a unit vector perpendicular to p, so the result has unit norm to rounding for
 * every h. r is orthogonalized against p once, and a second time (Gram–Schmidt, "twice is enough") when ‖r‖ < 1/2: one pass leaves a
 * rounding-sized part along p, harmless when ‖r‖ is near 1 but as large as ‖r‖ itself for (nearly) equal
 * or antipodal keys, which would throw the result off the sphere or, when extrapolating far, off the
 * circle. cos(hΩ) and sin(hΩ) come from fdlibm's polynomials, inline for hΩ up to 3π/4 (the values of
 * `sinCos` (../quat/trig.ts), whose array costs more here). For p = −q every great circle through p is a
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
  // The point at angle x on the circle through p along r/n: x = hΩ and n = ‖r‖; for q = −p to rounding,
  // r the chosen direction p·i (unit) and Ω = π; for q = p exactly, r = 0 and x = 0.
  let x = 0, n = 1;
  if (d < 0 && r2 <= 1e-31) {
    rw = -px; rx = pw; ry = pz; rz = -py;
    x = h * Math.PI;
  } else if (r2 > 0) {
    n = Math.sqrt(r2);
    x = h * arcAngle(n, d);
  }
  arcPoint(out, o, x, n, pw, px, py, pz, rw, rx, ry, rz);
}

/**
 * out[o..o+3] = cos x · p + (sin x / n) · r: a point of the great circle through p along r/n (r ⊥ p,
 * ‖r‖ = n), the last step of {@link slerpFlat} and {@link slerpArcAt}. sin x and cos x come from fdlibm's
 * polynomials inline for 0 ≤ x ≤ 3π/4 (h in [0, 1] and Ω up to 135°, nearly every call: the values of
 * `sinCos` (../quat/trig.ts), whose array costs a tenth of the Slerp kernel's call here), from `Math`
 * beyond it (extrapolation, nearly antipodal keys).
 */
function arcPoint(out: Float64Array, o: number, x: number, n: number, pw: number, px: number, py: number, pz: number, rw: number, rx: number, ry: number, rz: number): void {
  let s: number, c: number;
  if (x >= 0 && x <= 2.356194490192345) {
    const turn = x > 0.7853981633974483; // beyond π/4: sin x = cos(x − π/2), cos x = −sin(x − π/2)
    const y = turn ? reduceHalfPi(x) : x;
    const z = y * y;
    const sy = sinKernel(y, z), cy = cosKernel(z);
    s = turn ? cy : sy;
    c = turn ? -sy : cy;
  } else {
    s = Math.sin(x);
    c = Math.cos(x);
  }
  const k = s / n;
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
 * a unit test holds the two to 1e-16 of each other. Both end in the same {@link arcPoint}.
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
    omega = arcAngle(r, d);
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
  arcPoint(out, o, h * arc[ao + 8]!, 1, arc[ao]!, arc[ao + 1]!, arc[ao + 2]!, arc[ao + 3]!, arc[ao + 4]!, arc[ao + 5]!, arc[ao + 6]!, arc[ao + 7]!);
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
