/** The exponential, logarithm and power of report section 3.3.5 (defs. 14–16, props. 15–17). */
import { InputError } from './errors.ts';
import { checkNumber, checkQuat } from './check.ts';
import { arcTan2, sinCos } from './trig.ts';
import type { Quat } from './types.ts';

/**
 * sin(θ)/θ, exact at θ = 0 and accurate for tiny θ: below 1e-4 the Taylor series
 * 1 − θ²/6 + θ⁴/120 is used, whose truncation error θ⁶/5040 is far under one ulp.
 */
export function sinc(theta: number): number {
  return sincOf(theta, Math.sin(theta));
}

/** {@link sinc} for a caller that has sin θ already (`exp`'s one {@link sinCos} for sin θ and cos θ). */
export function sincOf(theta: number, sinTheta: number): number {
  const t2 = theta * theta;
  if (Math.abs(theta) < 1e-4) return 1 - t2 / 6 + (t2 * t2) / 120;
  return sinTheta / theta;
}

/** exp's sin θ and cos θ (sinCos's output). */
const expSinCos = new Float64Array(2);

/**
 * Length √(x² + y² + z²) of a 3-vector. The plain square root is used while the sum of squares lies in
 * [2^-1000, 2^1000], where it is accurate to an ulp and several times faster than `Math.hypot`; outside
 * that range (components below ≈1e-150 or above ≈1e150) `Math.hypot` avoids the under- or overflow.
 */
export function vectorLength(x: number, y: number, z: number): number {
  const ss = x * x + y * y + z * z;
  return ss > 2 ** -1000 && ss < 2 ** 1000 ? Math.sqrt(ss) : Math.hypot(x, y, z);
}

/**
 * Quaternion exponential (report def. 15): for a pure quaternion [0, θv] with |v| = 1,
 * exp = [cos θ, sin θ · v], a unit quaternion. Written as [cos θ, sinc(θ) · θv] (sin θ and cos θ from one
 * {@link sinCos}) so that it is smooth and exact at θ = 0, and correct for any θ, including θ ≥ π (the result wraps around S³).
 * A non-zero scalar part s is honoured as exp([s, u]) = e^s · exp([0, u]), the series definition.
 * Throws an InputError for a non-finite component, or when e^s overflows, rather than return NaN or ∞.
 */
export function exp(q: Quat): Quat {
  checkQuat(q, 'exp');
  const [s, x, y, z] = q;
  const theta = vectorLength(x, y, z);
  const es = s === 0 ? 1 : Math.exp(s);
  if (!(theta < Infinity && es < Infinity && Math.abs(s) < Infinity)) {
    throw new InputError(`exp: [${q.join(', ')}] ${Math.abs(s) < Infinity && theta < Infinity ? 'overflows (e^s = ∞)' : 'has a non-finite component'}`);
  }
  sinCos(expSinCos, 0, theta);
  const k = sincOf(theta, expSinCos[0]!);
  return [es * expSinCos[1]!, es * k * x, es * k * y, es * k * z];
}

/**
 * Quaternion logarithm (report def. 14): for unit q = [cos θ, sin θ · v] with θ ∈ [0, π],
 * log q = [0, θv]. θ = atan2(|v|, w) ({@link arcTan2}) is used instead of acos(w): it stays accurate near
 * the identity
 * (where acos loses half the digits) and near w = −1, and it never sees |w| > 1 from rounding.
 * At exactly q = −1 the axis is undefined; by convention the x axis is chosen, log(−1) = [0, (π, 0, 0)].
 * A non-unit q gets the scalar part ln‖q‖, so that exp(log q) = q for every non-zero q.
 * Throws an InputError for the zero quaternion and for a non-finite one.
 */
export function log(q: Quat): Quat {
  checkQuat(q, 'log');
  const [w, x, y, z] = q;
  const s = vectorLength(x, y, z);
  const n = vectorLength(w, s, 0);
  if (!(n > 0 && n < Infinity && w === w && s === s)) {
    throw new InputError(n === 0 ? 'log: the zero quaternion has no logarithm' : `log: [${q.join(', ')}] has a non-finite component`);
  }
  const scalar = Math.abs(n - 1) < 4e-16 ? 0 : Math.log(n);
  if (s === 0) return w > 0 ? [scalar, 0, 0, 0] : [scalar, Math.PI, 0, 0];
  // A vector part shorter than 2^-600 is first scaled by 2^600 (exact): otherwise its subnormal length would
  // lose digits of the direction, and near w = −1 the factor π/|v| would overflow to ∞.
  const up = s < 2 ** -600 ? 2 ** 600 : 1;
  const su = up === 1 ? s : Math.hypot(x * up, y * up, z * up);
  const k = arcTan2(s, w) / su;
  return up === 1 ? [scalar, k * x, k * y, k * z] : [scalar, k * (x * up), k * (y * up), k * (z * up)];
}

/**
 * Power q^t = exp(t log q) (report def. 16) for unit q and real t. Satisfies q^a q^b = q^(a+b)
 * (prop. 16) and (q^a)^b = q^(ab) (prop. 17). Uses the principal logarithm (θ ∈ [0, π]).
 *
 * This is the quaternion power, not the rotation power: for w < 0 the principal log has θ > π/2, so the
 * path t ↦ q^t turns by 2θ > π, the long way round to the rotation of q (q^½ of a 270° turn is a 135°
 * turn, not the −45° one). {@link rotationPower} takes the short way.
 */
export function pow(q: Quat, t: number): Quat {
  checkNumber(t, 'pow', 't');
  const l = log(q);
  return exp([t * l[0], t * l[1], t * l[2], t * l[3]]);
}

/**
 * The rotation power: the rotation that turns t times as far as q about the same axis, the short way
 * (scipy's `Rotation.__pow__`). It is {@link pow} of the representative of ±q with w ≥ 0 (report prop.
 * 18), normalized first, so its angle is t times q's angle in [0, π]: `rotationPower(q, 0.5)` halves
 * the turn, `rotationPower(q, -1)` is the inverse rotation. Unit output for any non-zero q.
 */
export function rotationPower(q: Quat, t: number): Quat {
  checkQuat(q, 'rotationPower');
  checkNumber(t, 'rotationPower', 't');
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (n === 0) throw new InputError('rotationPower: q is the zero quaternion, which is no rotation');
  const s = q[0] < 0 ? -1 / n : 1 / n;
  const l = log([q[0] * s, q[1] * s, q[2] * s, q[3] * s]);
  return exp([0, t * l[1], t * l[2], t * l[3]]);
}
