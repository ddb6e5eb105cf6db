/** Euler angles in all 12 axis orders, extrinsic and intrinsic, to and from matrices and quaternions (report B.1, B.2, B.5). */
import { mul } from './algebra.ts';
import { checkMat3, checkNumber, checkRotationQuat, describeValue } from './check.ts';
import { checkCount, checkLength } from './batch.ts';
import { InputError } from './errors.ts';
import { elementaryRotation, matMul, quatToMatrix, quatToMatrixFlat } from './matrix.ts';
import { arcTan2, sinCos } from './trig.ts';
import { vectorLength } from './explog.ts';
import type { Mat3, Quat, Vec3 } from './types.ts';

type Lower = 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx' | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz';

/**
 * An Euler angle order, named as scipy names them. Lower case is extrinsic (rotations about the fixed
 * axes, first letter first): `xyz` with angles [a1, a2, a3] is R = Rz(a3) Ry(a2) Rx(a1), the report's
 * convention (B.1). Upper case is intrinsic (about the moving axes): `XYZ` is R = Rx(a1) Ry(a2) Rz(a3).
 * Six Tait–Bryan orders use three different axes, six proper Euler orders repeat the first axis.
 */
export type EulerOrder = Lower | Uppercase<Lower>;

const LOWER: readonly Lower[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];

/** All 24 orders: the 12 extrinsic (lower case), then the 12 intrinsic (upper case). */
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  ...LOWER,
  ...LOWER.map((o) => o.toUpperCase() as Uppercase<Lower>),
]);

type Axis = 'x' | 'y' | 'z';
type Pair = 'xy' | 'xz' | 'yx' | 'yz' | 'zx' | 'zy';

/**
 * A sequence of one, two or three axes for building a rotation from angles, as scipy's `from_euler`
 * accepts them: `'z'` with one angle is Rz(a1), `'zx'` with two angles is Rx(a2) Rz(a1) (extrinsic; the
 * intrinsic `'ZX'` is Rz(a1) Rx(a2)). Consecutive axes differ. Reading angles back (`matrixToEuler`,
 * `quatToEuler`) needs a full {@link EulerOrder}: a general rotation has three degrees of freedom.
 */
export type EulerSequence = EulerOrder | Axis | Uppercase<Axis> | Pair | Uppercase<Pair>;

/** True when s is one of the 24 order names (case matters: it tells extrinsic from intrinsic). */
export function isEulerOrder(s: string): s is EulerOrder {
  return (EULER_ORDERS as readonly string[]).includes(s);
}

/**
 * Below this value of cos a2 (Tait–Bryan) or |sin a2| (proper Euler) the matrix is treated as gimbal
 * locked. Setting a3 = 0 there changes the rotation by at most about this much, so round trips stay
 * within 1e-12; and it is ~1000 times the rounding noise (a few 1e-16) that an exactly locked rotation,
 * built in floating point, shows in those entries, so such inputs get the documented angles.
 * Above it the general formulas are used; they lose relative accuracy in a1 and a3 as the lock nears
 * (the split between a1 and a3 is ill-conditioned there), but the rotation they describe stays exact
 * because a3 is solved from what a1 leaves over.
 */
export const GIMBAL_LOCK_EPS = 1e-13;

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;
const AXIS_NAME = ['x', 'y', 'z'] as const;

interface Parsed {
  /** Axis indices of the intrinsic product R = R_p(θ1) R_q(θ2) R_p'(θ3) (p' = r for Tait–Bryan, p for proper Euler). */
  readonly axes: readonly [number, number, number];
  readonly extrinsic: boolean;
}

function checkAngles(angles: readonly number[], count: number, seq: string, fn: string): void {
  if (!(Array.isArray(angles) || ArrayBuffer.isView(angles)) || angles.length !== count) {
    throw new InputError(`${fn}: the sequence "${seq}" needs ${count} angle${count === 1 ? '' : 's'}, got ${describeValue(angles)}`);
  }
  for (let i = 0; i < count; i++) checkNumber(angles[i], fn, `angles[${i}]`);
}

/**
 * Axis indices of a 1–3 axis sequence, in the order the angles are given, and whether it is extrinsic.
 * InputError for anything else, with the rule broken.
 */
function parseSequence(seq: unknown, fn: string): { letters: number[]; extrinsic: boolean } {
  if (typeof seq !== 'string' || !/^([xyz]{1,3}|[XYZ]{1,3})$/.test(seq)) {
    throw new InputError(
      `${fn}: the Euler sequence ${describeValue(seq)} is not 1 to 3 axes, all lower case (extrinsic: ${EULER_ORDERS.slice(0, 12).join(', ')}, or shorter, e.g. "z", "zx") or all upper case (intrinsic)`,
    );
  }
  const lower = seq.toLowerCase();
  const letters = [...lower].map((c) => AXIS_INDEX[c as Axis]);
  for (let i = 1; i < letters.length; i++) {
    if (letters[i] === letters[i - 1]) throw new InputError(`${fn}: the Euler sequence "${seq}" turns twice in a row about ${lower[i]}; consecutive axes must differ`);
  }
  return { letters, extrinsic: seq === lower };
}

function parseOrder(order: EulerOrder, fn = 'Euler angles'): Parsed {
  const o: unknown = order;
  if (typeof o === 'string' && /^([xyz]{1,2}|[XYZ]{1,2})$/.test(o)) {
    const full = o.length === 1 ? `${o}${o === o.toLowerCase() ? (o === 'x' ? 'yx' : 'xz') : o === 'X' ? 'YX' : 'XZ'}` : `${o}${o[0]}`;
    throw new InputError(
      `${fn}: reading angles needs three axes, and "${o}" has ${o.length}; use a three-axis order that starts with it, e.g. "${full}"`,
    );
  }
  if (!isEulerOrder(order)) throw new InputError(`${fn}: unknown Euler order ${describeValue(order)} (one of ${EULER_ORDERS.join(', ')})`);
  const lower = order.toLowerCase();
  const a = [...lower].map((c) => AXIS_INDEX[c as 'x' | 'y' | 'z']) as [number, number, number];
  const extrinsic = order === lower;
  // Extrinsic abc with angles (a1, a2, a3) is R_c(a3) R_b(a2) R_a(a1): the intrinsic product of the
  // reversed axes with the reversed angles.
  return { axes: extrinsic ? [a[2], a[1], a[0]] : a, extrinsic };
}

/**
 * Report B.1 for any order: the product of the elementary rotations, R = R_c(a3) R_b(a2) R_a(a1) for the
 * extrinsic order `abc` (for `xyz` exactly the report's R(α, β, γ) = Rz(γ) Ry(β) Rx(α)) and
 * R = R_A(a1) R_B(a2) R_C(a3) for the intrinsic order `ABC`. Angles in radians, one per axis of the
 * sequence: a one- or two-axis {@link EulerSequence} takes one or two angles, as scipy's `from_euler`.
 */
export function eulerToMatrix(angles: readonly number[], order: EulerSequence = 'xyz'): Mat3 {
  const { letters, extrinsic } = parseSequence(order, 'eulerToMatrix');
  checkAngles(angles, letters.length, order, 'eulerToMatrix');
  // The factors left to right: an extrinsic sequence's last axis is the leftmost factor.
  const f = letters.map((a, i) => elementaryRotation(AXIS_NAME[a]!, angles[i]!));
  if (extrinsic) f.reverse();
  return f.reduce((m, e) => matMul(m, e));
}

/** An angle in [−π, π] mapped into ]−π, π] and with −0 turned into 0. */
function principal(a: number): number {
  return a === -Math.PI ? Math.PI : a + 0;
}

/** atan2 ({@link arcTan2}, fdlibm's, inlined) mapped into ]−π, π] and with −0 turned into 0. */
function angle(y: number, x: number): number {
  return principal(arcTan2(y, x));
}

/**
 * Below this cos θ2 (Tait–Bryan) or sin θ2 (proper Euler) {@link decompose} solves θ3 from M′ = R_p(θ1)ᵀ m;
 * above it, directly from row p of m, whose two entries then carry a factor of at least 1/8 and lose at most
 * three bits to it.
 */
const DIRECT_THETA3_ABOVE = 0.125;

/** quatToEulerTaitBryan's two atan2 arguments (y, x for θ1, then for θ3). */
const twoAtan = new Float64Array(4);

/**
 * decompose's working numbers: the three atan2 arguments y, x (θ2, θ1, θ3 away from the lock) at 0..5, the
 * lock measure (cos θ2, resp. sin θ2) at 6 and the three atan2 at 7..9. The steps pass them in this array,
 * not as arguments and results: a call the compiler does not inline boxes every number it passes.
 */
const work = new Float64Array(10);

/**
 * Angles (θ1, θ2, θ3) with m = R_p(θ1) R_q(θ2) R_s(θ3), (p, q, s) = axes, for the row-major matrix m[0..8];
 * θ1 is written to out[oo + i1], θ2 to out[oo + 1], θ3 to out[oo + i3]. At gimbal lock θ1 is zeroed
 * when `zeroFirst`, θ3 otherwise. Derivation, with r the axis other than p and q, and e = ±1 the parity
 * of (p, q, r) so that e_p × e_q = e·e_r:
 *  - Tait–Bryan (s = r): m_pr = e sin θ2 and (m_qr, m_rr) = cos θ2 (−e sin θ1, cos θ1); by the same
 *    rule for mᵀ = R_r(−θ3) R_q(−θ2) R_p(−θ1), (m_pq, m_pp) = cos θ2 (−e sin θ3, cos θ3);
 *  - proper Euler (s = p): m_pp = cos θ2 and (m_qp, m_rp) = sin θ2 (sin θ1, −e cos θ1); for mᵀ,
 *    (m_pq, m_pr) = sin θ2 (sin θ3, e cos θ3);
 *  - near the lock (cos θ2, resp. sin θ2, below 1/8) those entries of row p lose their digits, and θ3 is
 *    solved instead from M′ = R_p(θ1)ᵀ m = R_q(θ2) R_s(θ3), whose row q = e_qᵀ R_s(θ3) gives θ3 by atan2:
 *    this keeps the rotation exact even where θ1 is inaccurate;
 *  - at lock (θ3 := 0) column q of m = R_p(θ1) e_q = (cos θ1) e_q + e (sin θ1) e_r gives θ1.
 */
function decompose(
  m: Float64Array, p: number, q: number, s: number, zeroFirst: boolean, out: Float64Array, oo: number, i1: number, i3: number,
): void {
  const r = 3 - p - q;
  const e = (q - p + 3) % 3 === 1 ? 1 : -1;
  const proper = s === p;
  atanArguments(m, p, q, r, e, proper, work);
  // One call site of arcTan2 for the three angles: with three sites the compiler's inlining budget runs out,
  // and a call that is not inlined boxes the numbers it passes. Near the lock nearLock finds θ3 itself, so
  // row p's θ3 (the third) is not computed there.
  const angles = work[6]! >= DIRECT_THETA3_ABOVE ? 3 : 2;
  for (let k = 0; k < angles; k++) work[7 + k] = angle(work[2 * k]!, work[2 * k + 1]!);
  finishAngles(m, p, q, r, e, proper, zeroFirst, work, out, oo, i1, i3);
}

/**
 * decompose's first step: the (y, x) pairs whose atan2 are θ2, θ1 and θ3 away from the lock, written to
 * w[0..5], and cos θ2 (Tait–Bryan) or sin θ2 (proper Euler), which tells how near the lock m is, to w[6].
 */
function atanArguments(m: Float64Array, p: number, q: number, r: number, e: number, proper: boolean, w: Float64Array): void {
  const P = 3 * p, Q = 3 * q, R = 3 * r;
  if (proper) {
    const sin2 = vectorLength(m[Q + p]!, m[R + p]!, 0);
    w[0] = sin2; w[1] = m[P + p]!;
    w[2] = m[Q + p]!; w[3] = -e * m[R + p]!;
    w[4] = m[P + q]!; w[5] = e * m[P + r]!;
    w[6] = sin2;
  } else {
    const cos2 = vectorLength(m[Q + r]!, m[R + r]!, 0);
    w[0] = e * m[P + r]!; w[1] = cos2;
    w[2] = -e * m[Q + r]!; w[3] = m[R + r]!;
    w[4] = -e * m[P + q]!; w[5] = m[P + p]!;
    w[6] = cos2;
  }
}

/**
 * decompose's last step, from w[6..9] (see `work`): writes θ2 = w[7] (in [−π/2, π/2], resp. [0, π], which
 * `angle`'s mapping leaves as atan2 gives it) and, when the lock measure w[6] is at least 1/8, θ1 = w[8]
 * and θ3 = w[9]; otherwise θ1 and θ3 from {@link nearLock}.
 */
function finishAngles(
  m: Float64Array, p: number, q: number, r: number, e: number, proper: boolean, zeroFirst: boolean, w: Float64Array,
  out: Float64Array, oo: number, i1: number, i3: number,
): void {
  out[oo + 1] = w[7]!;
  if (w[6]! >= DIRECT_THETA3_ABOVE) {
    out[oo + i1] = w[8]!;
    out[oo + i3] = w[9]!;
  } else {
    nearLock(m, p, q, r, e, proper, w[6]! < GIMBAL_LOCK_EPS, zeroFirst, w, out, oo, i1, i3);
  }
}

/**
 * θ1 and θ3 of {@link decompose} when cos θ2 (Tait–Bryan) or sin θ2 (proper Euler) is below 1/8: θ3 from
 * M′ = R_p(θ1)ᵀ m, or at lock, unless θ1 is the one zeroed, θ1 from column q with θ3 := 0. θ1 is w[8],
 * the general formula's, or 0 at lock.
 */
function nearLock(
  m: Float64Array, p: number, q: number, r: number, e: number, proper: boolean, locked: boolean, zeroFirst: boolean, w: Float64Array,
  out: Float64Array, oo: number, i1: number, i3: number,
): void {
  const Q = 3 * q, R = 3 * r;
  let t1 = locked ? 0 : w[8]!;
  let t3: number;
  if (locked && !zeroFirst) {
    t1 = angle(e * m[R + q]!, m[Q + q]!);
    t3 = 0;
  } else {
    // cos θ1 and sin θ1 of the θ1 in w[8]: its atan2 pair (w[3], w[2]) over its length w[6], equal to
    // Math.cos and Math.sin of it to an ulp or two and much cheaper (the Tait–Bryan batch loop on data with
    // 7% of its items this near the lock ran about 1.2× faster); at lock θ1 = 0.
    const c1 = locked ? 1 : w[3]! / w[6]!;
    const s1 = locked ? 0 : w[2]! / w[6]!;
    // Row q of M′ = R_p(θ1)ᵀ m is cos θ1 · (row q of m) + e sin θ1 · (row r of m).
    const mqq = c1 * m[Q + q]! + e * s1 * m[R + q]!;
    t3 = proper
      ? angle(-e * (c1 * m[Q + r]! + e * s1 * m[R + r]!), mqq)
      : angle(e * (c1 * m[Q + p]! + e * s1 * m[R + p]!), mqq);
  }
  out[oo + i1] = t1;
  out[oo + i3] = t3;
}

/** matrixToEuler's matrix (row-major) and angles; quatToEuler's quaternion. */
const flatM = new Float64Array(9);
const flatAngles = new Float64Array(3);
const oneQuat = new Float64Array(4);

/**
 * Report B.2 generalized to every order: Euler angles [a1, a2, a3] of the rotation matrix m, so that
 * `eulerToMatrix(matrixToEuler(m, order), order)` is m. m is assumed to be a rotation (check it with
 * `checkRotation`); a non-finite entry is an InputError. Ranges, as in the report: a1, a3 ∈ ]−π, π];
 * a2 ∈ [−π/2, π/2] for Tait–Bryan orders (the report's choice cos β ≥ 0) and a2 ∈ [0, π] for proper
 * Euler orders. Every angle is found with atan2 of a sine and a cosine, never with asin or acos alone,
 * so it is accurate across its range (the report's β = arcsin(−R31) loses digits near ±π/2).
 *
 * Gimbal lock (cos a2 or sin a2 below {@link GIMBAL_LOCK_EPS}): only a1 ± a3 is determined, and, as the
 * report does with γ ≡ 0 for `xyz`, the third angle a3 is set to 0 in every order (scipy does the same);
 * a1 carries the whole remaining turn.
 */
export function matrixToEuler(m: Mat3, order: EulerOrder = 'xyz'): Vec3 {
  const { axes, extrinsic } = parseOrder(order, 'matrixToEuler');
  checkMat3(m, 'matrixToEuler');
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) flatM[3 * i + j] = m[i]![j]!;
  // For an extrinsic order a3 is the leftmost factor θ1 of the intrinsic product, for an intrinsic one θ3.
  decompose(flatM, axes[0], axes[1], axes[2], extrinsic, flatAngles, 0, extrinsic ? 2 : 0, extrinsic ? 0 : 2);
  return [flatAngles[0]!, flatAngles[1]!, flatAngles[2]!];
}

function elementaryQuat(axis: number, a: number): Quat {
  const v: [number, number, number, number] = [Math.cos(a / 2), 0, 0, 0];
  v[axis + 1] = Math.sin(a / 2);
  return v;
}

/**
 * Report B.5, done directly: the product of the elementary unit quaternions [cos(a/2), sin(a/2) e_axis]
 * (report cor. 4) in the order of {@link eulerToMatrix}, q = q_c(a3) q_b(a2) q_a(a1) for extrinsic `abc`
 * and q_A(a1) q_B(a2) q_C(a3) for intrinsic `ABC` (prop. 22: the product composes the rotations); a one-
 * or two-axis sequence takes one or two angles. The sign is left as the product gives it (not made
 * w ≥ 0), so the result is continuous in the angles.
 */
export function eulerToQuat(angles: readonly number[], order: EulerSequence = 'xyz'): Quat {
  const { letters, extrinsic } = parseSequence(order, 'eulerToQuat');
  checkAngles(angles, letters.length, order, 'eulerToQuat');
  const f = letters.map((a, i) => elementaryQuat(a, angles[i]!));
  if (extrinsic) f.reverse();
  return f.reduce((q, e) => mul(q, e));
}

/**
 * Report B.5: Euler angles of the rotation of q (any non-zero q, as {@link quatToMatrix}), via the matrix
 * as the report does; the ranges and the gimbal-lock rule of {@link matrixToEuler} apply.
 */
export function quatToEuler(q: Quat, order: EulerOrder = 'xyz'): Vec3 {
  const { axes, extrinsic } = parseOrder(order, 'quatToEuler');
  const [w, x, y, z] = checkRotationQuat(q, 'quatToEuler');
  // quatToEulerBatch's kernel on one item, so that the two agree bit for bit.
  oneQuat[0] = w; oneQuat[1] = x; oneQuat[2] = y; oneQuat[3] = z;
  quatToEulerItems(flatAngles, oneQuat, 1, axes[0], axes[1], axes[2], extrinsic, extrinsic ? 2 : 0, extrinsic ? 0 : 2);
  return [flatAngles[0]!, flatAngles[1]!, flatAngles[2]!];
}

const halfAngles = new Float64Array(6);

/**
 * The order of an Euler batch kernel, parsed, once count and the two arrays are checked, with the places
 * i1, i3 of θ1 and θ3 of the intrinsic product among an item's three angles (reversed for an extrinsic order).
 */
function batchOrder(
  fn: string, order: EulerOrder, count: number, out: Float64Array, outStride: number, input: Float64Array, inputName: string, inputStride: number,
): Parsed & { i1: number; i3: number } {
  const parsed = parseOrder(order, fn);
  checkCount(fn, count);
  checkLength(fn, 'out', out, outStride, count);
  checkLength(fn, inputName, input, inputStride, count);
  return { ...parsed, i1: parsed.extrinsic ? 2 : 0, i3: parsed.extrinsic ? 0 : 2 };
}

/**
 * Batch form of {@link eulerToQuat} for a three-axis order (report B.5 and cor. 4, prop. 22): out_i is the
 * unit quaternion of the angles angles[3i..3i+2] (given in the order's sequence, first letter first, as
 * `eulerToQuat` takes them), written as [w, x, y, z] at out[4i]. The product of the three elementary
 * quaternions is expanded once: with the intrinsic factors q_A(θ1) q_B(θ2) q_C(θ3) (an extrinsic order
 * `abc` is the intrinsic `cba` with the angles reversed), cᵢ = cos(θᵢ/2), sᵢ = sin(θᵢ/2) and e = ±1 the
 * parity with A B = e C for the third axis C (i j = k),
 *  - Tait–Bryan (A, B, C distinct): w = c1c2c3 − e s1s2s3, A: s1c2c3 + e c1s2s3, B: c1s2c3 − e s1c2s3,
 *    C: c1c2s3 + e s1s2c3;
 *  - proper Euler (A, B, A): w = c1c2c3 − s1c2s3, A: s1c2c3 + c1c2s3, B: c1s2c3 + s1s2s3,
 *    C: e (s1s2c3 − c1s2s3).
 * The sign is that of the product, as in `eulerToQuat`, which it equals to rounding (a unit test holds
 * 4e-16). Each half-angle pair comes from one {@link sinCos}. The order and the arrays are checked up
 * front; an item with a non-finite angle is an InputError naming it (found after the loop, from the NaN
 * it leaves in its w: `out` then holds every item, that one as NaN).
 */
export function eulerToQuatBatch(out: Float64Array, angles: Float64Array, count: number, order: EulerOrder = 'xyz'): Float64Array {
  const { axes: [p, q, s], i1, i3 } = batchOrder('eulerToQuatBatch', order, count, out, 4, angles, 'angles', 3);
  const r = 3 - p - q;
  const e = (q - p + 3) % 3 === 1 ? 1 : -1;
  // Where A, B, C go among an item's four numbers. One loop per kind of order, each in its own function, so
  // no item tests the kind and each loop is compiled on its own feedback.
  const acc = s === p
    ? eulerProperToQuat(out, angles, count, i1, i3, 1 + p, 1 + q, 1 + r, e)
    : eulerTaitBryanToQuat(out, angles, count, i1, i3, 1 + p, 1 + q, 1 + r, e);
  if (acc !== acc) {
    for (let i = 0; i < count; i++) {
      for (let k = 0; k < 3; k++) checkNumber(angles[3 * i + k], 'eulerToQuatBatch', `angles[${3 * i + k}] (item ${i})`);
    }
  }
  return out;
}

/**
 * eulerToQuatBatch's loop for a Tait–Bryan order (see there for the expansion); returns the sum of the w's,
 * NaN when some angle was not finite.
 */
function eulerTaitBryanToQuat(
  out: Float64Array, angles: Float64Array, count: number, i1: number, i3: number, oa: number, ob: number, oc: number, e: number,
): number {
  const h = halfAngles;
  let acc = 0;
  for (let ao = 0, o = 0, end = 3 * count; ao < end; ao += 3, o += 4) {
    sinCos(h, 0, 0.5 * angles[ao + i1]!);
    sinCos(h, 2, 0.5 * angles[ao + 1]!);
    sinCos(h, 4, 0.5 * angles[ao + i3]!);
    const s1 = h[0]!, c1 = h[1]!, s2 = h[2]!, c2 = h[3]!, s3 = h[4]!, c3 = h[5]!;
    const w = c1 * c2 * c3 - e * (s1 * s2 * s3);
    out[o + oa] = s1 * c2 * c3 + e * (c1 * s2 * s3);
    out[o + ob] = c1 * s2 * c3 - e * (s1 * c2 * s3);
    out[o + oc] = c1 * c2 * s3 + e * (s1 * s2 * c3);
    out[o] = w;
    acc += w;
  }
  return acc;
}

/** eulerToQuatBatch's loop for a proper Euler order, as {@link eulerTaitBryanToQuat}. */
function eulerProperToQuat(
  out: Float64Array, angles: Float64Array, count: number, i1: number, i3: number, oa: number, ob: number, oc: number, e: number,
): number {
  const h = halfAngles;
  let acc = 0;
  for (let ao = 0, o = 0, end = 3 * count; ao < end; ao += 3, o += 4) {
    sinCos(h, 0, 0.5 * angles[ao + i1]!);
    sinCos(h, 2, 0.5 * angles[ao + 1]!);
    sinCos(h, 4, 0.5 * angles[ao + i3]!);
    const s1 = h[0]!, c1 = h[1]!, s2 = h[2]!, c2 = h[3]!, s3 = h[4]!, c3 = h[5]!;
    const w = c1 * c2 * c3 - s1 * c2 * s3;
    out[o + oa] = s1 * c2 * c3 + c1 * c2 * s3;
    out[o + ob] = c1 * s2 * c3 + s1 * s2 * s3;
    out[o + oc] = e * (s1 * s2 * c3 - c1 * s2 * s3);
    out[o] = w;
    acc += w;
  }
  return acc;
}

/** quatToEulerBatch's matrix of the current item (row-major). */
const itemM = new Float64Array(9);

/**
 * quatToMatrixFlat of q[qo..qo+3] into itemM. A function of its own so that, where the compiler does not
 * inline it, the call passes an array and an index rather than four boxed numbers.
 */
function itemMatrix(q: Float64Array, qo: number): boolean {
  return quatToMatrixFlat(q[qo]!, q[qo + 1]!, q[qo + 2]!, q[qo + 3]!, itemM, 0);
}

/**
 * Batch form of {@link quatToEuler} (report B.5): angles[3i..3i+2] are the Euler angles in `order` of the
 * rotation of q_i = q[4i..4i+3] (any non-zero q, as `quatToEuler`), by the same steps, so the results agree
 * bit for bit: the matrix of report B.3 ({@link quatToMatrixFlat}), then the decomposition of
 * {@link matrixToEuler} with its ranges and gimbal-lock rule. The order and the arrays are checked up front;
 * a zero or non-finite q_i is an InputError naming it (`out` then holds the items before it).
 */
export function quatToEulerBatch(out: Float64Array, q: Float64Array, count: number, order: EulerOrder = 'xyz'): Float64Array {
  const { axes: [p, a2, s], extrinsic, i1, i3 } = batchOrder('quatToEulerBatch', order, count, out, 3, q, 'q', 4);
  const bad = quatToEulerItems(out, q, count, p, a2, s, extrinsic, i1, i3);
  if (bad >= 0) {
    const o = 4 * bad;
    throw new InputError(`quatToEulerBatch: quaternion ${bad} is not a rotation (norm ${Math.hypot(q[o]!, q[o + 1]!, q[o + 2]!, q[o + 3]!)})`);
  }
  return out;
}

/**
 * The kernel of quatToEulerBatch and quatToEuler: angles of q_0 … q_{count−1} into out (θ1 at i1, θ2 at 1,
 * θ3 at i3 of each item, θ1 zeroed at lock when `zeroFirst`); returns the index of the first zero or
 * non-finite q_i (the items before it written), or −1.
 */
function quatToEulerItems(
  out: Float64Array, q: Float64Array, count: number, p: number, a2: number, s: number, zeroFirst: boolean, i1: number, i3: number,
): number {
  if (s === p) {
    for (let i = 0, qo = 0, o = 0; i < count; i++, qo += 4, o += 3) {
      if (!itemMatrix(q, qo)) return i;
      decompose(itemM, p, a2, s, zeroFirst, out, o, i1, i3);
    }
    return -1;
  }
  return quatToEulerTaitBryan(out, q, count, p, a2, 3 - p - a2, (a2 - p + 3) % 3 === 1 ? 1 : -1, zeroFirst, i1, i3);
}

/**
 * quatToEulerItems for a Tait–Bryan order (r the third axis, e the parity of (p, q, r)): decompose's
 * formulas written out for the common case, cos θ2 ≥ 1/8, straight from the quaternion. With a, b, c the
 * components of q along axes p, q, r and s = 2/‖q‖², the five entries of report B.3's matrix that the case
 * needs are m_pr = s(ac + e wb), m_qr = s(bc − e wa), m_rr = 1 − s(a² + b²), m_pq = s(ab − e wc) and
 * m_pp = 1 − s(b² + c²), so θ2 = asin(s(e ac + wb)) (asin instead of atan2(e m_pr, cos θ2): accurate
 * there, it amplifies the rounding of m_pr by 1/cos θ2 ≤ 8, a few ulps, and costs about half an atan2),
 * θ1 = atan2(s(wa − e bc), m_rr) and θ3 = atan2(s(wc − e ab), m_pp). The two atan2 are the largest cost of
 * this loop; they go through one inlined {@link arcTan2} in a loop of two, since two inlined copies exceed
 * the compiler's inlining budget and a call it does not inline boxes every number it passes. On 1e6
 * items, interleaved runs: the matrix written out and `Math.atan2` twice ran at 0.90× three.js's
 * `Euler.setFromQuaternion`, the matrix with the one arcTan2 at 1.09×, this at 1.2–1.27×. Nearer the lock,
 * or for a q whose 2/‖q‖² overflows, the matrix ({@link quatToMatrixFlat}, which rescales) and decompose.
 */
function quatToEulerTaitBryan(
  out: Float64Array, q: Float64Array, count: number, p: number, a2: number, r: number, e: number, zeroFirst: boolean, i1: number, i3: number,
): number {
  const y = twoAtan;
  const A = 1 + p, B = 1 + a2, C = 1 + r;
  for (let i = 0, qo = 0, o = 0; i < count; i++, qo += 4, o += 3) {
    const w = q[qo]!, a = q[qo + A]!, b = q[qo + B]!, c = q[qo + C]!;
    const s = 2 / (w * w + a * a + b * b + c * c);
    if (s > 0 && s < Infinity) {
      const sa = s * a, sb = s * b, sw = s * w;
      const y1 = sw * a - e * (sb * c), x1 = 1 - (sa * a + sb * b);
      // cos θ2 ≥ 1/8 as its square, without the square root: these are entries of a rotation, at most 1,
      // so the sum of squares neither overflows nor, where it matters, underflows.
      if (y1 * y1 + x1 * x1 >= DIRECT_THETA3_ABOVE * DIRECT_THETA3_ABOVE) {
        out[o + 1] = Math.asin(e * (sa * c) + sw * b) + 0;
        y[0] = y1; y[1] = x1; y[2] = sw * c - e * (sa * b); y[3] = 1 - (sb * b + s * c * c);
        for (let k = 0, j = o + i1; k < 4; k += 2, j = o + i3) out[j] = angle(y[k]!, y[k + 1]!);
        continue;
      }
    }
    if (!itemMatrix(q, qo)) return i;
    decompose(itemM, p, a2, r, zeroFirst, out, o, i1, i3);
  }
  return -1;
}
