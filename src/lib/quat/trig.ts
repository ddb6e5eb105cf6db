/**
 * Trigonometry for the hot loops, inlined instead of called: {@link sinCos}, sin and cos of one angle
 * together (Slerp's cos(hΩ) p + sin(hΩ) u, exp's [cos θ, sin θ n], the half angles of Euler angles →
 * quaternion), one argument reduction for both instead of one in each of `Math.sin` and `Math.cos`; and
 * {@link arcTan2} (log's θ, the Euler decomposition's angles). Both are fdlibm's algorithms, the ones V8's
 * own `Math` functions use, so they agree with those to 2^-52; what they save is the call out of the
 * compiled loop, for sinCos the second reduction, and the branches a random argument mispredicts (both
 * choose their range and quadrant arithmetically). They pay off only where the compiler inlines them: a
 * call that is not inlined passes its numbers boxed, which costs more than `Math.atan2` (Slerp's kernel,
 * too large to be inlined into its callers' loops with arcTan2 inside, keeps `Math.atan2`).
 */

// fdlibm's minimax polynomials on [−π/4, π/4] (k_sin.c, k_cos.c): sin r = r + r³ S(r²), error below
// 2^-58 relative; cos r = 1 − r²/2 + r⁴ C(r²), error below 2^-58 absolute.
const S1 = -1.66666666666666324348e-1;
const S2 = 8.33333333332248946124e-3;
const S3 = -1.98412698298579493134e-4;
const S4 = 2.75573137070700676789e-6;
const S5 = -2.50507602534068634195e-8;
const S6 = 1.58969099521155010221e-10;
const C1 = 4.16666666666666019037e-2;
const C2 = -1.38888888888741095749e-3;
const C3 = 2.48015872894767294178e-5;
const C4 = -2.75573143513906633035e-7;
const C5 = 2.08757232129817482790e-9;
const C6 = -1.13596475577881948265e-11;

// π/2 in three pieces (fdlibm's e_rem_pio2.c): PIO2_1 and PIO2_2 have 33 significant bits, so n·PIO2_1
// and n·PIO2_2 are exact for |n| < 2^20, and x − n·PIO2_1 is exact (Sterbenz); the three sum to π/2
// within 2^-118.
const INV_PIO2 = 6.36619772367581382433e-1;
const PIO2_1 = 1.57079632673412561417;
const PIO2_2 = 6.07710050630396597660e-11;
const PIO2_2T = 2.02226624879595063154e-21;

/** Above this |x| the three-piece reduction is no longer exact enough: `Math.sin`/`Math.cos` take over. */
const REDUCTION_LIMIT = 2 ** 19;

/**
 * 1.5 · 2^52: for |t| < 2^51, (t + ROUNDER) − ROUNDER is t rounded to the nearest integer (ties to even),
 * since the sum's ulp is 1. It replaces `Math.round`, which V8 compiles to a much slower sequence: sinCos
 * ran about 1.45× faster with it (interleaved runs on 1e6 random angles).
 */
const ROUNDER = 6755399441055744;

/** sin r for |r| ≤ π/4, given z = r² (fdlibm's k_sin.c polynomial above). */
export function sinKernel(r: number, z: number): number {
  return r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
}

/** cos r for |r| ≤ π/4, given z = r² (fdlibm's k_cos.c polynomial above). */
export function cosKernel(z: number): number {
  return 1 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
}

/**
 * x − π/2 for π/4 ≤ x ≤ 3π/4 (the reduction of {@link sinCos} with n = 1; x − PIO2_1 is exact there), to
 * within an ulp: then sin x = cosKernel(r²) and cos x = −sinKernel(r, r²) for r = reduceHalfPi(x), the
 * bits sinCos gives wherever it takes n = 1 too (all of the range but its ends, where its rounding of
 * x·2/π may pick the neighbouring quadrant: the same values to an ulp). A kernel that needs one angle's sin and cos in two variables (the
 * Slerp kernel, where sinCos's array costs about a tenth of the call) takes these three pieces.
 */
export function reduceHalfPi(x: number): number {
  return x - PIO2_1 - PIO2_2 - PIO2_2T;
}

/**
 * Writes sin x to out[k] and cos x to out[k + 1]. For |x| ≤ 2^19: x = n·π/2 + r with |r| ≤ π/4 (Cody–Waite
 * reduction with the three-piece π/2 above, n the nearest integer to x·2/π, ties to even), the fdlibm polynomials for sin r and cos r, and the quadrant
 * n mod 4 to place them; each result is within 2^-52 of `Math.sin(x)` / `Math.cos(x)` (a unit test holds
 * this over [−2^19, 2^19], and two ulps of the value near the zeros of sin and cos); sin 0 = 0 and
 * cos 0 = 1 exactly (the sign of a zero x is not kept).
 * Larger |x|, ±∞ and NaN go to `Math.sin`/`Math.cos` (so ±∞ and NaN give NaN).
 */
export function sinCos(out: Float64Array, k: number, x: number): void {
  if (!(Math.abs(x) <= REDUCTION_LIMIT)) {
    out[k] = Math.sin(x);
    out[k + 1] = Math.cos(x);
    return;
  }
  const n = x * INV_PIO2 + ROUNDER - ROUNDER;
  const r = x - n * PIO2_1 - n * PIO2_2 - n * PIO2_2T;
  const z = r * r;
  const s = sinKernel(r, z);
  const c = cosKernel(z);
  // Place s and c by the quadrant n mod 4 without a branch (the quadrant of random angles is random, and a
  // mispredicted branch costs as much as the polynomials): sin x = ±(s or c), cos x = ±(c or s), the choice
  // made by multiplying with 0 and 1, which is exact.
  const q = n | 0;
  const swap = q & 1;
  const keep = 1 - swap;
  out[k] = (1 - (q & 2)) * (keep * s + swap * c);
  out[k + 1] = (1 - ((q + 1) & 2)) * (keep * c + swap * s);
}


// fdlibm's s_atan.c: atan on [0, 7/16] by an odd polynomial of degree 23 (error below 2^-57 relative),
// larger arguments reduced to it around the breakpoints atan(1/2), atan(1), atan(3/2) and π/2, whose
// values are stored in two pieces (hi + lo).
const AT0 = 3.33333333333329318027e-1;
const AT1 = -1.99999999998764832476e-1;
const AT2 = 1.42857142725034663711e-1;
const AT3 = -1.11111104054623557880e-1;
const AT4 = 9.09088713343650656196e-2;
const AT5 = -7.69187620504482999495e-2;
const AT6 = 6.66107313738753120669e-2;
const AT7 = -5.83357013379057348645e-2;
const AT8 = 4.97687799461593236017e-2;
const AT9 = -3.65315727442169155270e-2;
const AT10 = 1.62858201153657823623e-2;
const PI_LO = 1.2246467991473531772e-16;

/**
 * fdlibm's five ranges of t = |y/x| (below 7/16, 11/16, 19/16, 39/16, and above), six numbers each: the
 * reduced argument u = (A t − B) / (D + E t) — t, (2t − 1)/(2 + t), (t − 1)/(t + 1), (t − 1.5)/(1 + 1.5t) and
 * −1/t, fdlibm's expressions exactly (the factors 1 and 0 are exact) — and atan of the breakpoint as hi, lo
 * (0, 0 for the first range, where fdlibm's u − u·S is what hi − ((u·S − lo) − u) gives too).
 */
const ATAN_RANGES = new Float64Array([
  1, 0, 1, 0, 0, 0,
  2, 1, 2, 1, 4.63647609000806093515e-1, 2.26987774529616870924e-17,
  1, 1, 1, 1, 7.85398163397448278999e-1, 3.06161699786838301793e-17,
  1, 1.5, 1, 1.5, 9.82793723247329054082e-1, 1.39033110312309984516e-17,
  0, 1, 0, 1, 1.57079632679489655800, 6.12323399573676603587e-17,
]);

/**
 * atan2(y, x), the angle of the point (x, y) in [−π, π], computed as fdlibm's e_atan2.c does (atan of
 * |y/x| by s_atan.c's reduction and polynomial, then the quadrant, π taken in two pieces) but inlined into
 * the caller's loop: within 2^-52 of `Math.atan2` (a unit test holds this, and one ulp of the value for tiny
 * and huge ratios). Zero, infinite and NaN arguments go to `Math.atan2`, which has the IEEE rules for signed
 * zeros and infinities. The range of |y/x| and the quadrant are chosen without a branch (comparisons
 * summed as 0 or 1, a table row, products with 0 and 1, all exact): on random points a branch per choice
 * is mispredicted often enough that the branchy form ran no faster than `Math.atan2`, and this one ran
 * about 1.4× faster (interleaved runs, 1e6 random angles).
 */
export function arcTan2(y: number, x: number): number {
  const ay = Math.abs(y);
  const ax = Math.abs(x);
  if (!(ay > 0 && ay < Infinity && ax > 0 && ax < Infinity)) return Math.atan2(y, x);
  // Capped at 2^66, where fdlibm returns π/2 outright (and −1/t would be NaN for t = ∞): hi − ((u·S − lo) − u)
  // rounds to the same hi there.
  const t = Math.min(ay / ax, 2 ** 66);
  const k = 6 * (+(t >= 0.4375) + +(t >= 0.6875) + +(t >= 1.1875) + +(t >= 2.4375));
  const T = ATAN_RANGES;
  const u = (T[k]! * t - T[k + 1]!) / (T[k + 2]! + T[k + 3]! * t);
  const z = u * u;
  const w = z * z;
  const s1 = z * (AT0 + w * (AT2 + w * (AT4 + w * (AT6 + w * (AT8 + w * AT10)))));
  const s2 = w * (AT1 + w * (AT3 + w * (AT5 + w * (AT7 + w * AT9))));
  const a = T[k + 4]! - (u * (s1 + s2) - T[k + 5]! - u);
  // x < 0: π − a, as fdlibm's pi − (z − pi_lo); y < 0: the negative.
  const left = +(x < 0);
  const b = left * (Math.PI - (a - PI_LO)) + (1 - left) * a;
  return (1 - 2 * +(y < 0)) * b;
}
