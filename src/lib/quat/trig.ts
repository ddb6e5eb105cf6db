/**
 * sin and cos of one angle together, for the hot loops that need both (Slerp's cos(hΩ) p + sin(hΩ) u,
 * exp's [cos θ, sin θ n], the half-angle factors of Euler angles → quaternion). `Math.sin` and `Math.cos`
 * each reduce the argument and each are a call out of the compiled loop; here one reduction serves both
 * and the polynomials are inlined, about twice as fast for the pair (tests/bench/quat.bench.ts).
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
 * Writes sin x to out[k] and cos x to out[k + 1]. For |x| ≤ 2^19: x = n·π/2 + r with |r| ≤ π/4 (Cody–Waite
 * reduction with the three-piece π/2 above), the fdlibm polynomials for sin r and cos r, and the quadrant
 * n mod 4 to place them; each result is within one ulp of `Math.sin(x)` / `Math.cos(x)` (a unit test holds
 * 2^-52 absolute over [−2^19, 2^19]); sin 0 = 0 and cos 0 = 1 exactly (the sign of a zero x is not kept). Larger |x|, ±∞ and NaN go to
 * `Math.sin`/`Math.cos` (so ±∞ and NaN give NaN).
 */
export function sinCos(out: Float64Array, k: number, x: number): void {
  if (!(Math.abs(x) <= REDUCTION_LIMIT)) {
    out[k] = Math.sin(x);
    out[k + 1] = Math.cos(x);
    return;
  }
  const n = Math.round(x * INV_PIO2);
  const r = x - n * PIO2_1 - n * PIO2_2 - n * PIO2_2T;
  const z = r * r;
  const s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const c = 1 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  switch (n & 3) {
    case 0:
      out[k] = s;
      out[k + 1] = c;
      return;
    case 1:
      out[k] = c;
      out[k + 1] = -s;
      return;
    case 2:
      out[k] = -s;
      out[k + 1] = -c;
      return;
    default:
      out[k] = -c;
      out[k + 1] = s;
  }
}

