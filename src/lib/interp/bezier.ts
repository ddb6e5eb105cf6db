/** Bézier quaternion curves by de Casteljau's algorithm on S³ (Shoemake; second seed, section 3.2), with Catmull-Rom-style control points. */
import { checkNumber, checkQuatList } from '../quat/check.ts';
import { InputError } from '../quat/errors.ts';
import { conj, mul } from '../quat/algebra.ts';
import { exp, log } from '../quat/explog.ts';
import type { Quat } from '../quat/types.ts';
import { slerpFlat } from './slerp.ts';

/**
 * Second seed, section 3.2: the Bézier quaternion curve q_{n,1}(t) of n unit control points, de Casteljau's
 * algorithm with geodesic arcs (Slerp) in place of line segments. Its end derivatives are
 * (n − 1)·γ′_{q1,q2}(0) and (n − 1)·γ′_{q_{n−1},q_n}(1), which the seed proves by induction.
 * `work` must hold at least 4n numbers; the control points are read from `points` at offset `po`.
 */
export function deCasteljauFlat(
  out: Float64Array,
  o: number,
  points: Float64Array,
  po: number,
  count: number,
  t: number,
  work: Float64Array,
): void {
  work.set(points.subarray(po, po + 4 * count));
  for (let level = count - 1; level > 0; level--) {
    for (let j = 0; j < level; j++) slerpFlat(work, 4 * j, work, 4 * j, work, 4 * j + 4, t);
  }
  out[o] = work[0]!; out[o + 1] = work[1]!; out[o + 2] = work[2]!; out[o + 3] = work[3]!;
}

/** Tuple version of {@link deCasteljauFlat} for any number n ≥ 1 of unit control points. */
export function deCasteljau(points: readonly Quat[], t: number): Quat {
  checkQuatList(points, 'deCasteljau', 'points', 1);
  checkNumber(t, 'deCasteljau', 't');
  if (points.length < 1) throw new InputError('deCasteljau: need at least one control point');
  const flat = new Float64Array(4 * points.length);
  points.forEach((p, i) => flat.set(p, 4 * i));
  const out = new Float64Array(4);
  deCasteljauFlat(out, 0, flat, 0, points.length, t, new Float64Array(4 * points.length));
  return [out[0]!, out[1]!, out[2]!, out[3]!];
}

function tangentTo(a: Quat, b: Quat): [number, number, number] {
  const l = log(mul(conj(a), b));
  return [l[1], l[2], l[3]];
}

/**
 * Cubic control points [q_i, b_i⁺, b_{i+1}⁻, q_{i+1}] per interval, Catmull-Rom style in the tangent space at
 * each key: with T_i = ½ (log(q_i* q_{i+1}) − log(q_i* q_{i−1})) (a central difference; one-sided at the two
 * ends, T_0 = log(q_0* q_1), T_n = −log(q_n* q_{n−1})), b_i⁺ = q_i exp(T_i / 3) and b_i⁻ = q_i exp(−T_i / 3).
 * By section 3.2 (n = 4) the curve then leaves q_i with derivative 3·γ′_{q_i, b_i⁺}(0) = q_i T_i and arrives
 * with the same q_i T_i from the previous interval: C¹ at every key. Returns 4 quaternions per interval.
 */
export function bezierControlPoints(keys: readonly Quat[]): Quat[] {
  checkQuatList(keys, 'bezierControlPoints', 'keys');
  const n = keys.length - 1;
  if (n < 1) throw new InputError(`bezierControlPoints: need at least two keys, got ${keys.length}`);
  const T: [number, number, number][] = [];
  for (let i = 0; i <= n; i++) {
    const fwd = i < n ? tangentTo(keys[i]!, keys[i + 1]!) : null;
    const bwd = i > 0 ? tangentTo(keys[i]!, keys[i - 1]!) : null;
    if (fwd && bwd) T.push([(fwd[0] - bwd[0]) / 2, (fwd[1] - bwd[1]) / 2, (fwd[2] - bwd[2]) / 2]);
    else if (fwd) T.push(fwd);
    else T.push([-bwd![0], -bwd![1], -bwd![2]]);
  }
  const out: Quat[] = [];
  for (let i = 0; i < n; i++) {
    const a = T[i]!;
    const b = T[i + 1]!;
    out.push(keys[i]!, mul(keys[i]!, exp([0, a[0] / 3, a[1] / 3, a[2] / 3])));
    out.push(mul(keys[i + 1]!, exp([0, -b[0] / 3, -b[1] / 3, -b[2] / 3])), keys[i + 1]!);
  }
  return out;
}
