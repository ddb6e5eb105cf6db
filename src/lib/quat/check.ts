/**
 * Input checks shared by the public functions of the math layer: each one throws an InputError that
 * names the function and the argument, so that no NaN comes out of bad input. They accept anything
 * array-like (plain arrays, tuples, typed arrays) of the right length whose entries are finite numbers.
 */
import { InputError } from './errors.ts';
import type { Mat3, Quat, Vec3 } from './types.ts';

/** A short description of a bad value for an error message (never the whole of a long array). */
export function describeValue(v: unknown): string {
  if (v === null) return 'null';
  if (v === undefined) return 'undefined';
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = v as ArrayLike<unknown>;
    return a.length <= 6 ? `[${Array.from(a, (x) => describeValue(x)).join(', ')}]` : `an array of length ${a.length}`;
  }
  if (typeof v === 'object') return 'an object';
  return String(v);
}

function isArrayLike(v: unknown): v is ArrayLike<unknown> {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** `v` as a finite number, or an InputError: `${fn}: ${name} is …, not a finite number`. */
export function checkNumber(v: unknown, fn: string, name: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new InputError(`${fn}: ${name} is ${describeValue(v)}, not a finite number`);
  return v;
}

/** Throws an InputError unless `v` holds exactly `n` finite numbers. */
export function checkTuple(v: unknown, n: number, fn: string, name: string, shape: string): void {
  if (!isArrayLike(v) || v.length !== n) {
    throw new InputError(`${fn}: ${name} must be ${shape} (${n} numbers), got ${describeValue(v)}`);
  }
  for (let i = 0; i < n; i++) {
    const c = v[i];
    if (typeof c !== 'number' || !Number.isFinite(c)) {
      throw new InputError(`${fn}: ${name} has a non-finite component: ${name}[${i}] is ${describeValue(c)}`);
    }
  }
}

/** Throws an InputError unless q is [w, x, y, z] of four finite numbers. */
export function checkQuat(q: unknown, fn: string, name = 'q'): asserts q is Quat {
  checkTuple(q, 4, fn, name, '[w, x, y, z]');
}

/** Throws an InputError unless v is [x, y, z] of three finite numbers. */
export function checkVec3(v: unknown, fn: string, name = 'v'): asserts v is Vec3 {
  checkTuple(v, 3, fn, name, '[x, y, z]');
}

/** Throws an InputError unless m is three rows of three finite numbers. */
export function checkMat3(m: unknown, fn: string, name = 'm'): asserts m is Mat3 {
  if (!isArrayLike(m) || m.length !== 3) throw new InputError(`${fn}: ${name} must be a 3×3 matrix as 3 rows, got ${describeValue(m)}`);
  for (let i = 0; i < 3; i++) checkTuple(m[i], 3, fn, `${name}[${i}]`, 'a row [a, b, c]');
}

/**
 * q itself after checking it is a rotation: four finite numbers, not all zero. When ‖q‖² under- or
 * overflows (components below ≈1e-154 or above ≈1e154) q/‖q‖ is returned instead, the same rotation
 * (report prop. 18), so that the callers' divisions by ‖q‖² stay finite.
 */
export function checkRotationQuat(q: unknown, fn: string, name = 'q'): Quat {
  checkQuat(q, fn, name);
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (n2 > 0 && n2 < Infinity) return q;
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (n === 0) throw new InputError(`${fn}: ${name} is the zero quaternion, which is no rotation`);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** Throws an InputError unless `list` is an array (of any length ≥ `min`); returns its length. */
export function checkList(list: unknown, fn: string, name: string, min = 0): number {
  if (!Array.isArray(list)) throw new InputError(`${fn}: ${name} must be an array, got ${describeValue(list)}`);
  if (list.length < min) throw new InputError(`${fn}: ${name} needs at least ${min} entries, got ${list.length}`);
  return list.length;
}

/** Throws an InputError unless `list` is an array of at least `min` quaternions [w, x, y, z] of finite numbers. */
export function checkQuatList(list: unknown, fn: string, name: string, min = 0): asserts list is readonly Quat[] {
  checkList(list, fn, name, min);
  (list as unknown[]).forEach((q, i) => checkQuat(q, fn, `${name}[${i}]`));
}
