/** Squad, Shoemake's spherical quadrangle (report section 6.2.1, def. 17, eqs. 6.14–6.16, prop. 30). */
import { checkNumber, checkQuat, checkQuatList } from '../quat/check.ts';
import { InputError } from '../quat/errors.ts';
import { conj, mul } from '../quat/algebra.ts';
import { exp, log } from '../quat/explog.ts';
import type { Quat } from '../quat/types.ts';
import { slerpArc, slerpArcAt, slerpFlat } from './slerp.ts';

/** How s_0 and s_n are chosen where eq. 6.15 would need the missing q_{−1} and q_{n+1} (report 6.2.1). */
export type SquadEnds = 'clamp' | 'phantom';

/** The end choices, for option parsing. */
export const SQUAD_ENDS: readonly SquadEnds[] = ['clamp', 'phantom'];

/**
 * Vector part of log(a* b) for unit a, b: the tangent at a pointing to b, as a pure quaternion.
 * The scalar ln‖a* b‖ is dropped: it is rounding noise for unit inputs and would make s_i non-unit.
 * log of the identity (repeated keys) is exactly zero, so there is no division by zero.
 */
function logRel(a: Quat, b: Quat): Quat {
  const l = log(mul(conj(a), b));
  return [0, l[1], l[2], l[3]];
}

/**
 * Report eq. 6.15 (= 6.16): Squad's inner control point
 *   s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4),
 * the choice that makes the one-sided derivatives agree at q_i (prop. 30). Unit keys assumed (q⁻¹ = q*).
 */
export function squadInnerPoint(prev: Quat, qi: Quat, next: Quat): Quat {
  checkQuat(prev, 'squadInnerPoint', 'prev');
  checkQuat(qi, 'squadInnerPoint', 'qi');
  checkQuat(next, 'squadInnerPoint', 'next');
  const a = logRel(qi, next);
  const b = logRel(qi, prev);
  return mul(qi, exp([0, -(a[1] + b[1]) / 4, -(a[2] + b[2]) / 4, -(a[3] + b[3]) / 4]));
}

/**
 * The control points s_0 … s_n of eq. 6.15 for keys q_0 … q_n (unit, aligned by the caller if wanted).
 * Ends (report 6.2.1, "an implementation detail"):
 * - `clamp`: s_0 = q_0 and s_n = q_n, the report's simplest choice; the end segment starts like Slerp.
 * - `phantom`: phantom keys q_{−1}, q_{n+1} are defined and eq. 6.15 applied. Reflecting q_1 through q_0
 *   (q_{−1} = q_0 q_1* q_0) would give s_0 = q_0 again, so the phantom continues the parabola through
 *   q_0, q_1, q_2 in the tangent space at q_0: with L_k = log(q_0* q_k), q_{−1} = q_0 exp(L_2 − 3 L_1),
 *   which makes Squad's start velocity q_0 (2 L_1 − L_2 / 2), the second-order one-sided difference
 *   (and symmetrically at q_n). With only two keys there is no q_2 and the reflection (= clamp) is used.
 */
export function squadControlPoints(keys: readonly Quat[], ends: SquadEnds = 'clamp'): Quat[] {
  checkQuatList(keys, 'squadControlPoints', 'keys');
  const n = keys.length - 1;
  if (n < 1) throw new InputError(`squadControlPoints: need at least two keys, got ${keys.length}`);
  if (ends !== 'clamp' && ends !== 'phantom') {
    throw new InputError(`squadControlPoints: unknown end choice "${String(ends)}" (clamp or phantom)`);
  }
  const s: Quat[] = [];
  for (let i = 0; i <= n; i++) {
    if (i > 0 && i < n) s.push(squadInnerPoint(keys[i - 1]!, keys[i]!, keys[i + 1]!));
    else if (ends === 'clamp' || n < 2) s.push(keys[i]!);
    else {
      const q = keys[i]!;
      const l1 = logRel(q, keys[i === 0 ? 1 : n - 1]!);
      const l2 = logRel(q, keys[i === 0 ? 2 : n - 2]!);
      const phantom = mul(q, exp([0, l2[1] - 3 * l1[1], l2[2] - 3 * l1[2], l2[3] - 3 * l1[3]]));
      s.push(i === 0 ? squadInnerPoint(phantom, q, keys[1]!) : squadInnerPoint(keys[n - 1]!, q, phantom));
    }
  }
  return s;
}

/**
 * The two great circles of one Squad segment (eq. 6.14), built once: arc (q_i, q_{i+1}) at arcs[ao..ao+8] and
 * arc (s_i, s_{i+1}) at arcs[ao+9..ao+17] (see slerpArc), with q_i at q[qo..], q_{i+1} at q[qo+4..],
 * s_i at s[so..] and s_{i+1} at s[so+4..].
 */
export function squadArcs(arcs: Float64Array, ao: number, q: Float64Array, qo: number, s: Float64Array, so: number): void {
  slerpArc(arcs, ao, q, qo, q, qo + 4);
  slerpArc(arcs, ao + 9, s, so, s, so + 4);
}

const ends = new Float64Array(8);

/**
 * Report eq. 6.14 on a segment's arcs from {@link squadArcs}:
 * out[o..] = Slerp(Slerp(q_i, q_{i+1}, h), Slerp(s_i, s_{i+1}, h), 2h(1 − h)). Samplers build the arcs once
 * per interval and call this per frame.
 */
export function squadArcsAt(out: Float64Array, o: number, arcs: Float64Array, ao: number, h: number): void {
  slerpArcAt(ends, 0, arcs, ao, h);
  slerpArcAt(ends, 4, arcs, ao + 9, h);
  slerpFlat(out, o, ends, 0, ends, 4, 2 * h * (1 - h));
}

const arcScratch = new Float64Array(18);

/**
 * Allocation-free eq. 6.14 on flat arrays: {@link squadArcs} then {@link squadArcsAt}, with q_i at q[qo..],
 * q_{i+1} at q[qo+4..], s_i at s[so..], s_{i+1} at s[so+4..]. h = 0 and h = 1 return q_i and q_{i+1}
 * bit for bit (prop. 30's first step: Squad passes through its keys).
 */
export function squadFlat(out: Float64Array, o: number, q: Float64Array, qo: number, s: Float64Array, so: number, h: number): void {
  if (h === 0 || h === 1) {
    const k = h === 0 ? qo : qo + 4;
    out[o] = q[k]!; out[o + 1] = q[k + 1]!; out[o + 2] = q[k + 2]!; out[o + 3] = q[k + 3]!;
    return;
  }
  squadArcs(arcScratch, 0, q, qo, s, so);
  squadArcsAt(out, o, arcScratch, 0, h);
}

const pair = new Float64Array(16);
const result = new Float64Array(4);

/**
 * Report eq. 6.14 (def. 17): Squad(q_i, q_{i+1}, s_i, s_{i+1}, h), the spherical analogue of a cubic Bézier
 * segment (Slerp in place of linear interpolation). Unit inputs; C¹ across keys when s_i is eq. 6.15 (prop. 30).
 */
export function squad(qi: Quat, qi1: Quat, si: Quat, si1: Quat, h: number): Quat {
  checkQuat(qi, 'squad', 'qi');
  checkQuat(qi1, 'squad', 'qi1');
  checkQuat(si, 'squad', 'si');
  checkQuat(si1, 'squad', 'si1');
  checkNumber(h, 'squad', 'h');
  pair.set(qi, 0);
  pair.set(qi1, 4);
  pair.set(si, 8);
  pair.set(si1, 12);
  squadFlat(result, 0, pair, 0, pair, 8, h);
  return [result[0]!, result[1]!, result[2]!, result[3]!];
}
