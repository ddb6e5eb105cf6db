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
import { validatePerKeyTriples } from '../quat/keyframes.ts';
import type { Quat } from '../quat/types.ts';
import { deCasteljauFlat } from './bezier.ts';
import { slerpArc } from './slerp.ts';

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
  return tcb === undefined ? [] : validatePerKeyTriples(tcb, keyCount, 'tcb', '[T, C, B]');
}

/** Samples between exact re-evaluations of the recurrences in {@link cubicSlerpRange}. */
const RESYNC = 128;
/**
 * Largest angle difference taken by the series of {@link cubicSlerpRange}: their truncation errors are then below
 * 3e-20 (asin, to δ⁷), 2.5e-21 (1 − cos, to δ⁶) and 2e-18 (sin, to δ⁵; a fiftieth of an ulp of 1).
 */
const SMALL = 0.01;

/** Scratch size of {@link cubicSlerpRange}. */
export const CUBIC_RANGE_WORK = 43;

/**
 * The frames of the cubic De Casteljau Slerp curve of control points b[bo..bo+15] (a segment of
 * {@link kbControlPoints}) at h = h0 + j·dh, j = 0 … count − 1, into out from offset o: the curve of
 * `deCasteljauFlat` (report 6.2.1's construction) to about 1e-15, for dense sampling. The first level's
 * three points move on fixed great circles (slerpArc), so their cos/sin(hΩ) follow the angle-addition
 * recurrence. On the two upper levels, Slerp(A, B, h) = cos(hφ) A + sin(hφ) r/‖r‖ with r = B − (A·B)A and
 * φ = atan2(‖r‖, A·B); between dense samples φ changes by δφ = asin(‖r‖d′ − (A·B)s′)
 * (d′, s′ of the previous sample), whose sine is the numerator (both points are unit), and hφ by a small δθ,
 * so asin, cos and sin are needed only of those tiny differences, by their series (see SMALL). The
 * rotation by δθ is applied as c − (c(1 − cos δθ) + s sin δθ), with 1 − cos δθ from its own series: the
 * form c cos δθ − s sin δθ rounds cos δθ to an ulp of 1 the same way at every sample, so (c, s) drifts off
 * the unit circle in step (together with the split series described below it doubled the worst difference
 * from deCasteljauFlat, to 1.2e-14; this form keeps it at 5e-15, for 3–4% of the speed). Every 128th sample, and whenever a
 * difference is not small, everything is computed exactly instead, so rounding cannot accumulate; (nearly)
 * antipodal points fall back to `deCasteljauFlat`. The three upper Slerps are written out in full, one
 * block each with its own state variables, rather than as a helper: as a small class with fields the kernel
 * ran at about two thirds of this speed (the issue-15 goal is half the Slerp kernel's throughput), and a
 * unit test holds the blocks to the exact De Casteljau curve. Shorter chains of dependent operations
 * paid even at an equal operation count (issue 16, interleaved runs against the previous kernel): the
 * series are split into independent halves, x + x³((1/6 + 3x²/40) + x⁴·5/112) rather than Horner's
 * nesting (with sin to δ⁵: 7% faster); 1/‖r‖ is taken as soon as ‖r‖ is known, so the division runs
 * beside the series instead of after them (5%); t²/720 and t²/5040 are multiplications (V8 keeps a
 * division by a constant that is not a power of two: 7%); the resync test is a countdown rather than
 * j % 128 (2%). Running level 3 one sample behind levels 1–2 (software pipelining) gained nothing.
 */
export function cubicSlerpRange(out: Float64Array, o: number, b: Float64Array, bo: number, h0: number, dh: number, count: number, work: Float64Array): void {
  for (let k = 0; k < 3; k++) slerpArc(work, 9 * k, b, bo + 4 * k, b, bo + 4 * k + 4);
  const a0w = work[0]!, a0x = work[1]!, a0y = work[2]!, a0z = work[3]!, u0w = work[4]!, u0x = work[5]!, u0y = work[6]!, u0z = work[7]!, w0 = work[8]!;
  const a1w = work[9]!, a1x = work[10]!, a1y = work[11]!, a1z = work[12]!, u1w = work[13]!, u1x = work[14]!, u1y = work[15]!, u1z = work[16]!, w1 = work[17]!;
  const a2w = work[18]!, a2x = work[19]!, a2y = work[20]!, a2z = work[21]!, u2w = work[22]!, u2x = work[23]!, u2y = work[24]!, u2z = work[25]!, w2 = work[26]!;
  const cd0 = Math.cos(dh * w0), sd0 = Math.sin(dh * w0);
  const cd1 = Math.cos(dh * w1), sd1 = Math.sin(dh * w1);
  const cd2 = Math.cos(dh * w2), sd2 = Math.sin(dh * w2);
  let C0 = 1, S0 = 0, C1 = 1, S1 = 0, C2 = 1, S2 = 0;
  let d2 = 0, s2 = 0, phi2 = 0, th2 = 0, c2 = 1, sn2 = 0;
  let d3 = 0, s3 = 0, phi3 = 0, th3 = 0, c3 = 1, sn3 = 0;
  let d4 = 0, s4 = 0, phi4 = 0, th4 = 0, c4 = 1, sn4 = 0;
  let q0w = 0, q0x = 0, q0y = 0, q0z = 0, q1w = 0, q1x = 0, q1y = 0, q1z = 0;
  const scratch = work.subarray(27, 43);
  let left = 0;
  for (let j = 0; j < count; j++) {
    const h = h0 + j * dh;
    const exact = left === 0;
    left = exact ? RESYNC - 1 : left - 1;
    if (exact) {
      C0 = Math.cos(h * w0); S0 = Math.sin(h * w0);
      C1 = Math.cos(h * w1); S1 = Math.sin(h * w1);
      C2 = Math.cos(h * w2); S2 = Math.sin(h * w2);
    } else {
      let t = C0 * cd0 - S0 * sd0; S0 = S0 * cd0 + C0 * sd0; C0 = t;
      t = C1 * cd1 - S1 * sd1; S1 = S1 * cd1 + C1 * sd1; C1 = t;
      t = C2 * cd2 - S2 * sd2; S2 = S2 * cd2 + C2 * sd2; C2 = t;
    }
    // Level 1: the three points on the control polygon's great circles.
    const p0w = C0 * a0w + S0 * u0w, p0x = C0 * a0x + S0 * u0x, p0y = C0 * a0y + S0 * u0y, p0z = C0 * a0z + S0 * u0z;
    const p1w = C1 * a1w + S1 * u1w, p1x = C1 * a1x + S1 * u1x, p1y = C1 * a1y + S1 * u1y, p1z = C1 * a1z + S1 * u1z;
    const p2w = C2 * a2w + S2 * u2w, p2x = C2 * a2x + S2 * u2x, p2y = C2 * a2y + S2 * u2y, p2z = C2 * a2z + S2 * u2z;
    let antipodal = false;
    const oo = o + 4 * j;
      {
        // Level 2: Slerp(p0, p1, h), its angle carried from the previous sample.
        const d = p0w * p1w + p0x * p1x + p0y * p1y + p0z * p1z;
        let rw = p1w - d * p0w, rx = p1x - d * p0x, ry = p1y - d * p0y, rz = p1z - d * p0z;
        let r2 = rw * rw + rx * rx + ry * ry + rz * rz;
        if (r2 < 1e-8) {
          // Second Gram–Schmidt pass, as slerpFlat does, where the first leaves a part along A comparable to r.
          const e = p0w * rw + p0x * rx + p0y * ry + p0z * rz;
          rw -= e * p0w; rx -= e * p0x; ry -= e * p0y; rz -= e * p0z;
          r2 = rw * rw + rx * rx + ry * ry + rz * rz;
          if (d < 0 && r2 <= 1e-31) antipodal = true;
        }
        const sq = Math.sqrt(r2);
        const inv = sq > 0 ? 1 / sq : 0;
        // sin δφ = ‖r‖d′ − (A·B)s′ to rounding, since (A·B)² + ‖r‖² = 1 for unit A and B.
        const den = d * d2 + sq * s2;
        const x = sq * d2 - d * s2;
        let c: number, sn: number;
        if (!exact && den > 0 && x < SMALL && x > -SMALL) {
          const x2 = x * x;
          phi2 += x + x * x2 * ((1 / 6 + x2 * (3 / 40)) + x2 * x2 * (5 / 112));
          const theta = h * phi2;
          const dt = theta - th2;
          th2 = theta;
          if (dt < SMALL && dt > -SMALL) {
            const t2 = dt * dt;
            const e = t2 * (1 / 2) - t2 * t2 * (1 / 24 - t2 * (1 / 720));
            const sd = dt - dt * t2 * (1 / 6 - t2 * (1 / 120));
            c = c2 - (c2 * e + sn2 * sd);
            sn = sn2 + (c2 * sd - sn2 * e);
          } else {
            c = Math.cos(theta);
            sn = Math.sin(theta);
          }
        } else {
          phi2 = Math.atan2(sq, d);
          th2 = h * phi2;
          c = Math.cos(th2);
          sn = Math.sin(th2);
        }
        d2 = d; s2 = sq; c2 = c; sn2 = sn;
        const k = sn * inv;
        q0w = c * p0w + k * rw;
        q0x = c * p0x + k * rx;
        q0y = c * p0y + k * ry;
        q0z = c * p0z + k * rz;
      }
      {
        // Level 2: Slerp(p1, p2, h), its angle carried from the previous sample.
        const d = p1w * p2w + p1x * p2x + p1y * p2y + p1z * p2z;
        let rw = p2w - d * p1w, rx = p2x - d * p1x, ry = p2y - d * p1y, rz = p2z - d * p1z;
        let r2 = rw * rw + rx * rx + ry * ry + rz * rz;
        if (r2 < 1e-8) {
          // Second Gram–Schmidt pass, as slerpFlat does, where the first leaves a part along A comparable to r.
          const e = p1w * rw + p1x * rx + p1y * ry + p1z * rz;
          rw -= e * p1w; rx -= e * p1x; ry -= e * p1y; rz -= e * p1z;
          r2 = rw * rw + rx * rx + ry * ry + rz * rz;
          if (d < 0 && r2 <= 1e-31) antipodal = true;
        }
        const sq = Math.sqrt(r2);
        const inv = sq > 0 ? 1 / sq : 0;
        // sin δφ = ‖r‖d′ − (A·B)s′ to rounding, since (A·B)² + ‖r‖² = 1 for unit A and B.
        const den = d * d3 + sq * s3;
        const x = sq * d3 - d * s3;
        let c: number, sn: number;
        if (!exact && den > 0 && x < SMALL && x > -SMALL) {
          const x2 = x * x;
          phi3 += x + x * x2 * ((1 / 6 + x2 * (3 / 40)) + x2 * x2 * (5 / 112));
          const theta = h * phi3;
          const dt = theta - th3;
          th3 = theta;
          if (dt < SMALL && dt > -SMALL) {
            const t2 = dt * dt;
            const e = t2 * (1 / 2) - t2 * t2 * (1 / 24 - t2 * (1 / 720));
            const sd = dt - dt * t2 * (1 / 6 - t2 * (1 / 120));
            c = c3 - (c3 * e + sn3 * sd);
            sn = sn3 + (c3 * sd - sn3 * e);
          } else {
            c = Math.cos(theta);
            sn = Math.sin(theta);
          }
        } else {
          phi3 = Math.atan2(sq, d);
          th3 = h * phi3;
          c = Math.cos(th3);
          sn = Math.sin(th3);
        }
        d3 = d; s3 = sq; c3 = c; sn3 = sn;
        const k = sn * inv;
        q1w = c * p1w + k * rw;
        q1x = c * p1x + k * rx;
        q1y = c * p1y + k * ry;
        q1z = c * p1z + k * rz;
      }
      {
        // Level 3: Slerp(q0, q1, h), the curve's frame, its angle carried from the previous sample.
        const d = q0w * q1w + q0x * q1x + q0y * q1y + q0z * q1z;
        let rw = q1w - d * q0w, rx = q1x - d * q0x, ry = q1y - d * q0y, rz = q1z - d * q0z;
        let r2 = rw * rw + rx * rx + ry * ry + rz * rz;
        if (r2 < 1e-8) {
          // Second Gram–Schmidt pass, as slerpFlat does, where the first leaves a part along A comparable to r.
          const e = q0w * rw + q0x * rx + q0y * ry + q0z * rz;
          rw -= e * q0w; rx -= e * q0x; ry -= e * q0y; rz -= e * q0z;
          r2 = rw * rw + rx * rx + ry * ry + rz * rz;
          if (d < 0 && r2 <= 1e-31) antipodal = true;
        }
        const sq = Math.sqrt(r2);
        const inv = sq > 0 ? 1 / sq : 0;
        // sin δφ = ‖r‖d′ − (A·B)s′ to rounding, since (A·B)² + ‖r‖² = 1 for unit A and B.
        const den = d * d4 + sq * s4;
        const x = sq * d4 - d * s4;
        let c: number, sn: number;
        if (!exact && den > 0 && x < SMALL && x > -SMALL) {
          const x2 = x * x;
          phi4 += x + x * x2 * ((1 / 6 + x2 * (3 / 40)) + x2 * x2 * (5 / 112));
          const theta = h * phi4;
          const dt = theta - th4;
          th4 = theta;
          if (dt < SMALL && dt > -SMALL) {
            const t2 = dt * dt;
            const e = t2 * (1 / 2) - t2 * t2 * (1 / 24 - t2 * (1 / 720));
            const sd = dt - dt * t2 * (1 / 6 - t2 * (1 / 120));
            c = c4 - (c4 * e + sn4 * sd);
            sn = sn4 + (c4 * sd - sn4 * e);
          } else {
            c = Math.cos(theta);
            sn = Math.sin(theta);
          }
        } else {
          phi4 = Math.atan2(sq, d);
          th4 = h * phi4;
          c = Math.cos(th4);
          sn = Math.sin(th4);
        }
        d4 = d; s4 = sq; c4 = c; sn4 = sn;
        const k = sn * inv;
        out[oo] = c * q0w + k * rw;
        out[oo + 1] = c * q0x + k * rx;
        out[oo + 2] = c * q0y + k * ry;
        out[oo + 3] = c * q0z + k * rz;
      }
    if (antipodal) {
      deCasteljauFlat(out, oo, b, bo, 4, h, scratch);
      d2 = d3 = d4 = 0; s2 = s3 = s4 = 0;
    }
  }
}
