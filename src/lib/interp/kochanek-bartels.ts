/**
 * The rotation splines of the `splines` package (`splines.quaternion.KochanekBartels` and `CatmullRom`,
 * version 0.3.3): cubic Bézier-like segments evaluated by De Casteljau's algorithm with Slerp (report
 * 6.2.1's construction of Bézier curves on S³), whose inner control quaternions come from
 * Kochanek–Bartels tension/continuity/bias tangents, and natural end conditions. The report names both as
 * future work (section 8.1: spherical Catmull–Rom splines; 8.2: Kochanek–Bartels). Everything follows the
 * package's code line by line so the curves agree to rounding (tests/fixtures/make-beyond-fixtures.py).
 */
import { conj, mul } from '../quat/algebra.ts';
import { InputError } from '../quat/errors.ts';
import { exp, log, pow } from '../quat/explog.ts';
import type { Quat } from '../quat/types.ts';

/** Tension, continuity and bias of one key. */
export type Tcb = readonly [number, number, number];

/**
 * The knot grid of `splines`' `_check_grid` when the keys carry no times: t_0 = 0 and
 * t_{i+1} = t_i + (rotation angle between q_i and q_{i+1})^α, so α = 0 is uniform (0, 1, 2, …),
 * ½ centripetal and 1 chordal. Repeated keys with α ≠ 0 would give two knots at one time: InputError.
 */
export function alphaGrid(keys: readonly Quat[], alpha: number): Float64Array {
  if (typeof alpha !== 'number' || !Number.isFinite(alpha)) throw new InputError(`alpha: ${String(alpha)} is not a finite number`);
  const g = new Float64Array(keys.length);
  for (let i = 0; i + 1 < keys.length; i++) {
    // The package's (2·acos(q_i·q_{i+1}))^α on canonicalized keys, i.e. with |q_i·q_{i+1}|, acos as it computes it.
    const a = keys[i]!, b = keys[i + 1]!;
    const d = Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
    const delta = Math.pow(2 * Math.acos(d), alpha);
    if (!(delta > 0) || !Number.isFinite(delta)) {
      throw new InputError(`alpha: keys ${i} and ${i + 1} are the same rotation, which alpha ${alpha} cannot parameterize (use alpha 0 or key times)`);
    }
    g[i + 1] = g[i]! + delta;
  }
  return g;
}

/** The vector part of log q: `splines`' `log_map` (axis times half the rotation angle). */
function logMap(q: Quat): [number, number, number] {
  const l = log(q);
  return [l[1], l[2], l[3]];
}

function expMap(x: number, y: number, z: number): Quat {
  return exp([0, x, y, z]);
}

/**
 * `KochanekBartels._calculate_control_quaternions`: the incoming and outgoing control quaternions of the
 * interior key q0 with neighbours q_1, q1 at times t_1 < t0 < t1. With a = (1−T)(1+C)(1+B),
 * b = (1−T)(1−C)(1−B), c = (1−T)(1−C)(1+B), d = (1−T)(1+C)(1−B), ρ_in = log(q0 q_1⁻¹)/(t0 − t_1),
 * ρ_out = log(q1 q0⁻¹)/(t1 − t0) and ω(u, v) = (u (t1 − t0) ρ_in + v (t0 − t_1) ρ_out)/(t1 − t_1):
 * before = exp(−ω(c, d)(t0 − t_1)/3) q0, after = exp(ω(a, b)(t1 − t0)/3) q0.
 */
export function kbControlQuaternions(q_1: Quat, q0: Quat, q1: Quat, t_1: number, t0: number, t1: number, tcb: Tcb): [Quat, Quat] {
  const [T, C, B] = tcb;
  const a = (1 - T) * (1 + C) * (1 + B);
  const b = (1 - T) * (1 - C) * (1 - B);
  const c = (1 - T) * (1 - C) * (1 + B);
  const d = (1 - T) * (1 + C) * (1 - B);
  const li = logMap(mul(q0, conj(q_1)));
  const lo = logMap(mul(q1, conj(q0)));
  const rin = li.map((v) => v / (t0 - t_1));
  const rout = lo.map((v) => v / (t1 - t0));
  const omega = (u: number, v: number): number[] => rin.map((ri, k) => (u * (t1 - t0) * ri + v * (t0 - t_1) * rout[k]!) / (t1 - t_1));
  const wb = omega(c, d).map((v) => (-v * (t0 - t_1)) / 3);
  const wa = omega(a, b).map((v) => (v * (t1 - t0)) / 3);
  return [mul(expMap(wb[0]!, wb[1]!, wb[2]!), q0), mul(expMap(wa[0]!, wa[1]!, wa[2]!), q0)];
}

/** `_natural_control_quaternion(first, third)`: (third first⁻¹)^½ first. */
function naturalControl(first: Quat, third: Quat): Quat {
  return mul(pow(mul(third, conj(first)), 0.5), first);
}

/**
 * The control quaternions of `splines.quaternion.KochanekBartels(keys, grid, tcb=…, endconditions='natural')`:
 * 4 per segment, 16 numbers per segment in the returned array ([q_i, after_i, before_{i+1}, q_{i+1}]), with
 * the package's natural end controls on the first and last segment (see below) and, for two keys, the Slerp-like cubic
 * [q0, r q0, r⁻¹ q1, q1], r = (q1 q0⁻¹)^⅓. Keys must be unit and hemisphere-aligned (the package's
 * `canonicalized`); `tcb[i]` is read for interior keys only (the ends have natural conditions).
 */
export function kbControlPoints(keys: readonly Quat[], grid: ArrayLike<number>, tcb: readonly (Tcb | null | undefined)[] = []): Float64Array {
  const K = keys.length;
  const out = new Float64Array(16 * (K - 1));
  const put = (seg: number, j: number, q: Quat) => out.set(q, 16 * seg + 4 * j);
  if (K === 2) {
    const [q0, q1] = [keys[0]!, keys[1]!];
    const r = pow(mul(q1, conj(q0)), 1 / 3);
    put(0, 0, q0); put(0, 1, mul(r, q0)); put(0, 2, mul(conj(r), q1)); put(0, 3, q1);
    return out;
  }
  const before: Quat[] = [], after: Quat[] = [];
  for (let i = 1; i < K - 1; i++) {
    const t = tcb[i] ?? [0, 0, 0];
    const [bq, aq] = kbControlQuaternions(keys[i - 1]!, keys[i]!, keys[i + 1]!, grid[i - 1]!, grid[i]!, grid[i + 1]!, t);
    before[i] = bq;
    after[i] = aq;
  }
  for (let s = 0; s < K - 1; s++) {
    put(s, 0, keys[s]!);
    // The package's `_end_control_quaternion(start, [q_0, control_points[0], control_points[1]])` unpacks
    // `first, _, third` and so passes q_0 and q_1 (not the inner control): its natural end control is the
    // Slerp midpoint (q_1 q_0⁻¹)^½ q_0 of the segment's keys, and likewise (q_{n−1} q_n⁻¹)^½ q_n at the end.
    put(s, 1, s === 0 ? naturalControl(keys[0]!, keys[1]!) : after[s]!);
    put(s, 2, s === K - 2 ? naturalControl(keys[K - 1]!, keys[K - 2]!) : before[s + 1]!);
    put(s, 3, keys[s + 1]!);
  }
  for (let i = 0; i < out.length; i++) {
    if (!Number.isFinite(out[i]!)) throw new InputError(`kochanek-bartels: the control quaternions are not finite at segment ${Math.floor(i / 16)}`);
  }
  return out;
}

/** Checks per-key TCB triples: null or three finite numbers; InputError naming the key and field. */
export function validateTcb(tcb: readonly (Tcb | null | undefined)[] | undefined, keyCount: number): (Tcb | null)[] {
  if (tcb === undefined) return [];
  if (!Array.isArray(tcb) || tcb.length !== keyCount) throw new InputError(`tcb: expected one entry (or null) per key, ${keyCount} in all`);
  return tcb.map((t, i) => {
    if (t === null || t === undefined) return null;
    if (!Array.isArray(t) || t.length !== 3 || !t.every((v) => typeof v === 'number' && Number.isFinite(v))) {
      throw new InputError(`key ${i}.tcb must be three finite numbers [T, C, B]`);
    }
    return [t[0], t[1], t[2]];
  });
}
