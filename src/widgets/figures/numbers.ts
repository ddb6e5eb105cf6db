/**
 * The numbers four chapter figures print, as pure functions of their settings (no DOM), so that unit
 * tests check exactly what the reader sees: the complex plane (`<quat-complex-plane>`), the sandwich
 * (`<quat-sandwich>`), the long way round (`<quat-long-way>`) and the worked example
 * (`<quat-worked-example>`). Every quaternion operation is the library's; this file only arranges it.
 */
import { conj, dot, inverse, mul, negate } from '../../lib/quat/algebra.ts';
import { exp, log, pow } from '../../lib/quat/explog.ts';
import { fromAxisAngle, toAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { sampleCurve } from '../../lib/interp/sample.ts';
import { alignHemispheres } from '../../lib/interp/align.ts';
import { slerp, SLERP_FORMS } from '../../lib/interp/slerp.ts';
import { squadInnerPoint } from '../../lib/interp/squad.ts';
import { angularSpeed, arcLength } from '../../lib/analysis/speed.ts';

export const dotv = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const crossv = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const scalev = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const addv = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const lenv = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);
/** The vector part of a quaternion. */
export const vec = (q: Quat): Vec3 => [q[1], q[2], q[3]];

// ---------------------------------------------------------------- the complex plane

/** a + bi as the quaternion [a, (b, 0, 0)]: the complex numbers are the quaternions with no j and k part. */
export const complex = (a: number, b: number): Quat => [a, b, 0, 0];
/** e^{iφ} = cos φ + i sin φ. */
export const unitComplex = (phi: number): Quat => complex(Math.cos(phi), Math.sin(phi));
/** The angle from complex a to complex b (how far multiplying turned a), in (−π, π]. */
export const turnedBy = (a: Quat, b: Quat) => Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);

// ---------------------------------------------------------------- the sandwich

/** The signed angle about unit n from a to b, both seen in the plane across n (their parts along n dropped). */
export function angleAbout(n: Vec3, a: Vec3, b: Vec3): number {
  const pa = addv(a, scalev(n, -dotv(a, n)));
  const pb = addv(b, scalev(n, -dotv(b, n)));
  return Math.atan2(dotv(n, crossv(pa, pb)), dotv(pa, pb));
}

/**
 * For a unit axis n, the angle θ of q = [cos θ, sin θ n] and a vector p: the plain product q p and the
 * sandwich q p q* (report prop. 14), how far each turns p about n, and q's rotation angle (cor. 4).
 */
export function sandwichNumbers(n: Vec3, theta: number, p: Vec3) {
  // fromAxisAngle takes the rotation angle: the quaternion [cos θ, sin θ n] is the rotation by 2θ.
  const q = fromAxisAngle(n, 2 * theta);
  const P: Quat = [0, p[0], p[1], p[2]];
  const qp = mul(q, P);
  const qpq = mul(qp, conj(q));
  return {
    q,
    qp,
    qpq,
    /** Angle about n from p to the vector part of q p (θ), and to q p q* (2θ). */
    turnPlain: angleAbout(n, p, vec(qp)),
    turnSandwich: angleAbout(n, p, vec(qpq)),
    /** The rotation angle of q by corollary 4, in [0, π]. */
    rotationAngle: toAxisAngle(q).angle,
  };
}

// ---------------------------------------------------------------- the long way round

/** Frames per curve of the long-way figure (keys included): 30 per interval. */
export const LONG_WAY_FRAMES = 61;
export const LONG_WAY_METHODS = ['slerp', 'squad'] as const;

/** The three keys: q₀ = 1, q₁ a turn by `angle` about z, q₂ a further turn by `angle` about (0.3, 1, 0) in q₁'s frame. */
export function longWayKeys(angle: number, flip: boolean): Quat[] {
  const q0: Quat = [1, 0, 0, 0];
  const q1 = fromAxisAngle([0, 0, 1], angle);
  const q2 = mul(q1, fromAxisAngle([0.3, 1, 0], angle));
  return [q0, flip ? negate(q1) : q1, q2];
}

export interface LongWayCurve {
  readonly curve: ReturnType<typeof sampleCurve>;
  /** Rotation angle turned in all (sum of the per-frame angles, cor. 4), and per interval. */
  readonly turned: number;
  readonly turnedFirst: number;
  readonly turnedSecond: number;
  /** Length of the curve on S³. */
  readonly arc: number;
}

/** Slerp and Squad through the keys with the library's alignment on or off, and what they turn. */
export function longWayNumbers(angle: number, flip: boolean, align: boolean) {
  const keys = longWayKeys(angle, flip);
  const used = align ? alignHemispheres(keys) : keys;
  const curves = {} as Record<(typeof LONG_WAY_METHODS)[number], LongWayCurve>;
  for (const m of LONG_WAY_METHODS) {
    const c = sampleCurve(m, keys, LONG_WAY_FRAMES, { align });
    const steps = angularSpeed(c.frames);
    const k1 = c.keyIndices[1]!;
    let first = 0;
    let total = 0;
    steps.forEach((s, i) => {
      total += s;
      if (i < k1) first += s;
    });
    curves[m] = { curve: c, turned: total, turnedFirst: first, turnedSecond: total - first, arc: arcLength(c.frames) };
  }
  return { keys, used, dots: [dot(keys[0]!, keys[1]!), dot(keys[1]!, keys[2]!)], usedDots: [dot(used[0]!, used[1]!), dot(used[1]!, used[2]!)], curves };
}

// ---------------------------------------------------------------- the worked example

/** The worked example's default keys: four rotations, the pair followed is q₁, q₂. */
export const WORKED_KEYS: readonly Quat[] = [
  fromAxisAngle([1, 0, 0], 0.4),
  fromAxisAngle([1, 0.5, 0], 1.2),
  fromAxisAngle([0.2, 1, 0], 1.5),
  fromAxisAngle([0, 1, 0.6], 0.9),
];

/**
 * One pair of keys q₁, q₂ (of four, aligned as the library aligns them) with its numbers: the relative
 * rotation q₁⁻¹q₂, its log (def. 14) and exp back (def. 15); Slerp at h as q₁(q₁⁻¹q₂)^h (eq. 6.4) and by
 * the sine form (eq. 6.13); Squad's control points s₁, s₂ (eq. 6.15) with the tangent vectors at each key
 * that build them, log(q_i⁻¹q_{i±1}) and log(q_i⁻¹s_i) = −(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4.
 */
export function workedNumbers(keys: readonly Quat[], h: number) {
  const q = alignHemispheres(keys);
  const [, q1, q2] = q as [Quat, Quat, Quat, Quat];
  const rel = mul(inverse(q1), q2);
  const L = log(rel);
  const back = exp(L);
  const powForm = SLERP_FORMS['p(p*q)^h (6.4)'](q1, q2, h);
  const sineForm = slerp(q1, q2, h);
  const tangent = [1, 2].map((i) => {
    const qi = q[i]!;
    const toNext = log(mul(inverse(qi), q[i + 1]!));
    const toPrev = log(mul(inverse(qi), q[i - 1]!));
    const s = squadInnerPoint(q[i - 1]!, qi, q[i + 1]!);
    return { i, toNext: vec(toNext), toPrev: vec(toPrev), toS: vec(log(mul(inverse(qi), s))), s };
  });
  return {
    keys: q,
    rel,
    log: L,
    angle: lenv(vec(L)),
    back,
    relPowH: pow(rel, h),
    powForm,
    sineForm,
    slerpDiff: Math.max(...powForm.map((c, k) => Math.abs(c - sineForm[k]!))),
    tangent,
  };
}
