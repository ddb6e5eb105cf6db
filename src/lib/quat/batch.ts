/**
 * Batch forms of the core quaternion operations on flat Float64Arrays, for animation buffers and other hot
 * loops: no allocation, `fn(out, ...inputs, count)` returning `out` (gl-matrix's habit, three.js's `*Flat`).
 *
 * Layout: a quaternion is 4 numbers [w, x, y, z] (scalar first, like `Quat`), a vector 3 numbers, a 3×3
 * matrix 9 numbers row-major (like `Mat3`'s rows); item i starts at 4i, 3i or 9i. `out` may be the same
 * array as an input: every item is read completely before it is written.
 *
 * Each function computes what its tuple counterpart computes, term for term, so results agree bit for bit.
 * Every function checks that its arrays are Float64Arrays long enough for `count` items. log, exp and
 * matrix → quaternion throw an InputError naming the item for an item they cannot handle, and rotate for a
 * zero or non-finite quaternion; `out` then holds the items before it (matrix → quaternion, which finds a
 * bad matrix after its loop, holds them all, the bad ones as NaN). Unchecked, unlike the tuple API:
 * mulBatch checks no item and rotateBatch no vector, so a NaN there comes out as NaN (the hot paths).
 */
import { describeValue } from './check.ts';
import { InputError } from './errors.ts';
import { sincOf, vectorLength } from './explog.ts';
import { matrixToQuatFlat } from './matrix.ts';
import { ROTATE_NORM_SQ_MAX, ROTATE_NORM_SQ_MIN, twoOverNormSq } from './rotation.ts';
import { arcTan2, sinCos } from './trig.ts';

/** InputError unless count is a non-negative integer. */
export function checkCount(fn: string, count: number): void {
  if (!Number.isInteger(count) || count < 0) throw new InputError(`${fn}: count must be a non-negative integer, got ${count}`);
}

/** InputError unless a is a Float64Array holding at least stride × count numbers. */
export function checkLength(fn: string, name: string, a: ArrayLike<number>, stride: number, count: number): void {
  if (!(a instanceof Float64Array)) throw new InputError(`${fn}: ${name} must be a Float64Array, got ${describeValue(a)}`);
  if (a.length < stride * count) {
    throw new InputError(`${fn}: ${name} holds ${a.length} numbers, fewer than ${stride} × ${count} = ${stride * count}`);
  }
}

/** Hamilton product out_i = a_i b_i (report prop. 4), the same expression as `mul`. */
export function mulBatch(out: Float64Array, a: Float64Array, b: Float64Array, count: number): Float64Array {
  checkCount('mulBatch', count);
  checkLength('mulBatch', 'out', out, 4, count);
  checkLength('mulBatch', 'a', a, 4, count);
  checkLength('mulBatch', 'b', b, 4, count);
  for (let o = 0, end = 4 * count; o < end; o += 4) {
    const qa = a[o], qb = a[o + 1], qc = a[o + 2], qd = a[o + 3];
    const e = b[o], f = b[o + 1], g = b[o + 2], h = b[o + 3];
    out[o] = qa * e - qb * f - qc * g - qd * h;
    out[o + 1] = qa * f + qb * e + qc * h - qd * g;
    out[o + 2] = qa * g - qb * h + qc * e + qd * f;
    out[o + 3] = qa * h + qb * g - qc * f + qd * e;
  }
  return out;
}

/**
 * out_i = v_i rotated by q_i, the vector part of q [0, v] q⁻¹ (report prop. 21), the same expression as
 * `rotate`, r + (2/‖q‖²)(w t + u × t) with t = u × r: exact for unit q, the rotation of q/‖q‖ otherwise (a q_i
 * far from unit length is divided by its norm first, as in `rotate`). A zero or non-finite q_i is an
 * InputError. `out` holds 3 numbers per item.
 */
export function rotateBatch(out: Float64Array, q: Float64Array, v: Float64Array, count: number): Float64Array {
  checkCount('rotateBatch', count);
  checkLength('rotateBatch', 'out', out, 3, count);
  checkLength('rotateBatch', 'q', q, 4, count);
  checkLength('rotateBatch', 'v', v, 3, count);
  for (let i = rotateItems(out, q, v, 0, count); i >= 0; i = rotateItems(out, q, v, i + 1, count)) rotateFarFromUnit(out, q, v, i);
  return out;
}

/**
 * rotateBatch's loop from item `start`: stops at the first q_i far from unit length and returns its index
 * (−1 when all are done). Such items are rare, and leaving the loop for them keeps it as fast as it was
 * with only a zero/non-finite check (a call or a rescale inside it cost about 10%).
 */
function rotateItems(out: Float64Array, q: Float64Array, v: Float64Array, start: number, count: number): number {
  const lo = ROTATE_NORM_SQ_MIN, hi = ROTATE_NORM_SQ_MAX;
  for (let i = start, qo = 4 * start, vo = 3 * start; i < count; i++, qo += 4, vo += 3) {
    const w = q[qo]!, x = q[qo + 1]!, y = q[qo + 2]!, z = q[qo + 3]!;
    const a = v[vo]!, b = v[vo + 1]!, c = v[vo + 2]!;
    const n2 = w * w + x * x + y * y + z * z;
    if (!(n2 > lo && n2 < hi)) return i;
    const s = twoOverNormSq(n2);
    const tx = y * c - z * b;
    const ty = z * a - x * c;
    const tz = x * b - y * a;
    out[vo] = a + s * (w * tx + (y * tz - z * ty));
    out[vo + 1] = b + s * (w * ty + (z * tx - x * tz));
    out[vo + 2] = c + s * (w * tz + (x * ty - y * tx));
  }
  return -1;
}

/** rotateFarFromUnit's q_i/‖q_i‖, v_i and result. */
const farQ = new Float64Array(4);
const farV = new Float64Array(3);
const farOut = new Float64Array(3);

/**
 * rotateBatch's item i when ‖q_i‖² is outside [ROTATE_NORM_SQ_MIN, ROTATE_NORM_SQ_MAX]: as `rotate` (and its
 * checkRotationQuat), the loop's own formula on q_i/‖q_i‖, or an InputError for a zero or non-finite q_i.
 * A function of its own, so that the main loop keeps its constants.
 */
function rotateFarFromUnit(out: Float64Array, q: Float64Array, v: Float64Array, i: number): void {
  const qo = 4 * i, vo = 3 * i;
  const n = Math.hypot(q[qo]!, q[qo + 1]!, q[qo + 2]!, q[qo + 3]!);
  if (!(n > 0 && n < Infinity)) throw new InputError(`rotateBatch: quaternion ${i} is not a rotation (norm ${n})`);
  for (let k = 0; k < 4; k++) farQ[k] = q[qo + k]! / n;
  for (let k = 0; k < 3; k++) farV[k] = v[vo + k]!;
  rotateItems(farOut, farQ, farV, 0, 1);
  out.set(farOut, vo);
}

/** expBatch's sin θ and cos θ (sinCos's output). */
const expSinCos = new Float64Array(2);

/**
 * out_i = log q_i (report def. 14), as `log`: [ln‖q‖, θ n] with θ = atan2(|v|, w) ∈ [0, π], accurate near the
 * identity and near w = −1; log(−1) = [0, (π, 0, 0)] by convention. A zero or non-finite q_i is an InputError.
 */
export function logBatch(out: Float64Array, q: Float64Array, count: number): Float64Array {
  checkCount('logBatch', count);
  checkLength('logBatch', 'out', out, 4, count);
  checkLength('logBatch', 'q', q, 4, count);
  for (let i = 0, o = 0; i < count; i++, o += 4) {
    const w = q[o], x = q[o + 1], y = q[o + 2], z = q[o + 3];
    const s = vectorLength(x, y, z);
    const n = vectorLength(w, s, 0);
    if (!(n > 0 && n < Infinity && w === w && s === s)) {
      throw new InputError(n === 0 ? `logBatch: quaternion ${i} is zero and has no logarithm` : `logBatch: quaternion ${i} has a non-finite component`);
    }
    out[o] = Math.abs(n - 1) < 4e-16 ? 0 : Math.log(n);
    if (s === 0) {
      out[o + 1] = w > 0 ? 0 : Math.PI;
      out[o + 2] = 0;
      out[o + 3] = 0;
      continue;
    }
    // As in `log`: a vector part below 2^-600 is scaled up by 2^600 (exactly) before dividing by its length.
    const up = s < 2 ** -600 ? 2 ** 600 : 1;
    const su = up === 1 ? s : Math.hypot(x * up, y * up, z * up);
    const k = arcTan2(s, w) / su;
    out[o + 1] = k * (x * up);
    out[o + 2] = k * (y * up);
    out[o + 3] = k * (z * up);
  }
  return out;
}

/**
 * out_i = exp u_i (report def. 15), as `exp`: for u = [s, θ n], e^s [cos θ, sin θ n], smooth at θ = 0 and
 * correct for θ ≥ π. A non-finite u_i, or one whose e^s overflows, is an InputError.
 */
export function expBatch(out: Float64Array, u: Float64Array, count: number): Float64Array {
  checkCount('expBatch', count);
  checkLength('expBatch', 'out', out, 4, count);
  checkLength('expBatch', 'u', u, 4, count);
  for (let i = 0, o = 0; i < count; i++, o += 4) {
    const s = u[o], x = u[o + 1], y = u[o + 2], z = u[o + 3];
    const theta = vectorLength(x, y, z);
    const es = s === 0 ? 1 : Math.exp(s);
    if (!(theta < Infinity && es < Infinity && Math.abs(s) < Infinity)) {
      throw new InputError(`expBatch: item ${i} ${Math.abs(s) < Infinity && theta < Infinity ? 'overflows (e^s = ∞)' : 'has a non-finite component'}`);
    }
    sinCos(expSinCos, 0, theta);
    const k = sincOf(theta, expSinCos[0]!);
    out[o] = es * expSinCos[1]!;
    out[o + 1] = es * k * x;
    out[o + 2] = es * k * y;
    out[o + 3] = es * k * z;
  }
  return out;
}

/**
 * out_i = the unit quaternion (w ≥ 0) of the rotation matrix m_i, by `matrixToQuatFlat`, the largest-pivot
 * kernel that `matrixToQuat` uses (report B.4 made safe for 180° turns). Unlike `matrixToQuat` the matrices
 * are not checked for being rotations: check untrusted input with `checkRotation` first. A matrix with a
 * non-finite entry is an InputError naming the first such matrix (found after the loop, from the NaN it
 * leaves in its output: `out` then holds every item, those as NaN).
 */
export function matrixToQuatBatch(out: Float64Array, m: Float64Array, count: number): Float64Array {
  checkCount('matrixToQuatBatch', count);
  checkLength('matrixToQuatBatch', 'out', out, 4, count);
  checkLength('matrixToQuatBatch', 'm', m, 9, count);
  // Any ±∞ or NaN entry reaches at least one output component as NaN (∞ · 0 or ∞ − ∞), and the output of a
  // finite matrix is unit: the sum of what matrixToQuatFlat returns is NaN exactly when some matrix had a
  // non-finite entry.
  let acc = 0;
  for (let mo = 0, o = 0, end = 4 * count; o < end; mo += 9, o += 4) acc += matrixToQuatFlat(m, mo, out, o);
  if (acc !== acc) {
    for (let i = 0; i < count; i++) {
      const sum = out[4 * i] + out[4 * i + 1] + out[4 * i + 2] + out[4 * i + 3];
      if (sum !== sum) throw new InputError(`matrixToQuatBatch: matrix ${i} has a non-finite entry`);
    }
  }
  return out;
}
