/** The exponential, logarithm and power of report section 3.3.5 (defs. 14–16, props. 15–17). */
import type { Quat } from './types.ts';

/**
 * sin(θ)/θ, exact at θ = 0 and accurate for tiny θ: below 1e-4 the Taylor series
 * 1 − θ²/6 + θ⁴/120 is used, whose truncation error θ⁶/5040 is far under one ulp.
 */
export function sinc(theta: number): number {
  const t2 = theta * theta;
  if (Math.abs(theta) < 1e-4) return 1 - t2 / 6 + (t2 * t2) / 120;
  return Math.sin(theta) / theta;
}

/**
 * Quaternion exponential (report def. 15): for a pure quaternion [0, θv] with |v| = 1,
 * exp = [cos θ, sin θ · v], a unit quaternion. Written as [cos θ, sinc(θ) · θv] so that it is smooth
 * and exact at θ = 0, and correct for any θ, including θ ≥ π (the result wraps around S³).
 * A non-zero scalar part s is honoured as exp([s, u]) = e^s · exp([0, u]), the series definition.
 */
export function exp(q: Quat): Quat {
  const [s, x, y, z] = q;
  const theta = Math.hypot(x, y, z);
  const k = sinc(theta);
  const es = s === 0 ? 1 : Math.exp(s);
  return [es * Math.cos(theta), es * k * x, es * k * y, es * k * z];
}

/**
 * Quaternion logarithm (report def. 14): for unit q = [cos θ, sin θ · v] with θ ∈ [0, π],
 * log q = [0, θv]. θ = atan2(|v|, w) is used instead of acos(w): it stays accurate near the identity
 * (where acos loses half the digits) and near w = −1, and it never sees |w| > 1 from rounding.
 * At exactly q = −1 the axis is undefined; by convention the x axis is chosen, log(−1) = [0, (π, 0, 0)].
 * A non-unit q gets the scalar part ln‖q‖, so that exp(log q) = q for every non-zero q.
 */
export function log(q: Quat): Quat {
  const [w, x, y, z] = q;
  const s = Math.hypot(x, y, z);
  const n = Math.hypot(w, s);
  if (!(n > 0)) throw new RangeError('log: the zero quaternion has no logarithm');
  const scalar = Math.abs(n - 1) < 4e-16 ? 0 : Math.log(n);
  if (s === 0) return w > 0 ? [scalar, 0, 0, 0] : [scalar, Math.PI, 0, 0];
  const k = Math.atan2(s, w) / s;
  return [scalar, k * x, k * y, k * z];
}

/**
 * Power q^t = exp(t log q) (report def. 16) for unit q and real t. Satisfies q^a q^b = q^(a+b)
 * (prop. 16) and (q^a)^b = q^(ab) (prop. 17). Uses the principal logarithm (θ ∈ [0, π]).
 */
export function pow(q: Quat, t: number): Quat {
  const l = log(q);
  return exp([t * l[0], t * l[1], t * l[2], t * l[3]]);
}
