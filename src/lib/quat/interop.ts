/**
 * The layouts other libraries use, to and from quatlab's scalar-first [w, x, y, z]: scalar-last
 * [x, y, z, w] (three.js, gl-matrix, scipy, glTF, Unity), flat xyzw curves for `THREE.Quaternion.fromArray`
 * and `AnimationClip` tracks, column-major 3×3 and 4×4 matrices (three.js's `Matrix3/Matrix4.elements`,
 * gl-matrix's `mat3`/`mat4`), and three.js's Euler angles.
 */
import { checkQuat, checkTuple, describeValue } from './check.ts';
import { InputError } from './errors.ts';
import { checkRotation, quatToMatrix } from './matrix.ts';
import { EULER_ORDERS, isEulerOrder, type EulerOrder } from './euler.ts';
import type { Mat3, Quat, Vec3 } from './types.ts';

/** [w, x, y, z] → [x, y, z, w] (three.js `q.fromArray(toXYZW(q))`, gl-matrix, scipy `from_quat`, glTF). */
export function toXYZW(q: Quat): [number, number, number, number] {
  checkQuat(q, 'toXYZW');
  return [q[1], q[2], q[3], q[0]];
}

/**
 * [x, y, z, w] (or the four numbers from `offset` on) → [w, x, y, z]: three.js's `q.toArray()`, a
 * gl-matrix `quat`, scipy's `as_quat()`, a glTF rotation.
 */
export function fromXYZW(xyzw: ArrayLike<number>, offset = 0): Quat {
  if (!Number.isInteger(offset) || offset < 0) throw new InputError(`fromXYZW: offset is ${describeValue(offset)}, not a whole number ≥ 0`);
  if (!(Array.isArray(xyzw) || ArrayBuffer.isView(xyzw)) || xyzw.length < offset + 4) {
    throw new InputError(`fromXYZW: needs four numbers x, y, z, w from offset ${offset}, got ${describeValue(xyzw)}`);
  }
  const q: Quat = [xyzw[offset + 3]!, xyzw[offset]!, xyzw[offset + 1]!, xyzw[offset + 2]!];
  checkQuat(q, 'fromXYZW', 'the quaternion [w, x, y, z]');
  return q;
}

function checkFlat(frames: unknown, fn: string): ArrayLike<number> {
  if (!(Array.isArray(frames) || (ArrayBuffer.isView(frames) && !(frames instanceof DataView))) || (frames as ArrayLike<number>).length % 4 !== 0) {
    throw new InputError(`${fn}: expected a flat array of 4N numbers, got ${describeValue(frames)}`);
  }
  const f = frames as ArrayLike<number>;
  for (let i = 0; i < f.length; i++) {
    if (typeof f[i] !== 'number' || !Number.isFinite(f[i]!)) throw new InputError(`${fn}: entry ${i} (frame ${i >> 2}) is ${describeValue(f[i])}, not a finite number`);
  }
  return f;
}

/**
 * A flat curve in quatlab's layout (`Curve.frames`: w, x, y, z per frame) as a flat x, y, z, w array,
 * Float32Array by default: the `values` of a `THREE.QuaternionKeyframeTrack`, or frame i of it read by
 * `new THREE.Quaternion().fromArray(values, 4 * i)`. Pass `Float64Array` to keep every digit.
 */
export function framesToXYZW(frames: ArrayLike<number>, type: Float32ArrayConstructor | Float64ArrayConstructor = Float32Array): Float32Array | Float64Array {
  const f = checkFlat(frames, 'framesToXYZW');
  if (type !== Float32Array && type !== Float64Array) throw new InputError('framesToXYZW: type must be Float32Array or Float64Array');
  const out = new type(f.length);
  for (let o = 0; o < f.length; o += 4) {
    out[o] = f[o + 1]!;
    out[o + 1] = f[o + 2]!;
    out[o + 2] = f[o + 3]!;
    out[o + 3] = f[o]!;
  }
  return out;
}

/** A flat x, y, z, w array (three.js track values, glTF accessors) as quatlab's flat w, x, y, z frames. */
export function framesFromXYZW(xyzw: ArrayLike<number>): Float64Array {
  const f = checkFlat(xyzw, 'framesFromXYZW');
  const out = new Float64Array(f.length);
  for (let o = 0; o < f.length; o += 4) {
    out[o] = f[o + 3]!;
    out[o + 1] = f[o]!;
    out[o + 2] = f[o + 1]!;
    out[o + 3] = f[o + 2]!;
  }
  return out;
}

/** The rotation matrix of q (report B.3) as 9 numbers column-major: three.js's `Matrix3.elements`, gl-matrix's `mat3`. */
export function quatToMatrix3ColumnMajor(q: Quat): number[] {
  const m = quatToMatrix(q);
  return [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]];
}

/**
 * The homogeneous 4×4 matrix of the rotation of q (report B.3 and B.1's homogeneous form), 16 numbers
 * column-major: three.js's `Matrix4.elements` (`new Matrix4().fromArray(…)` or `makeRotationFromQuaternion`),
 * gl-matrix's `mat4.fromQuat`.
 */
export function quatToMatrix4(q: Quat): number[] {
  const m = quatToMatrix(q);
  return [m[0][0], m[1][0], m[2][0], 0, m[0][1], m[1][1], m[2][1], 0, m[0][2], m[1][2], m[2][2], 0, 0, 0, 0, 1];
}

/**
 * A column-major 3×3 (9 numbers) or 4×4 (16 numbers; its upper-left 3×3 block) matrix as quatlab's
 * nested rows, for `matrixToQuat`. A 4×4 must be affine (last row 0, 0, 0, 1); its translation is ignored.
 */
export function matrixFromColumnMajor(elements: ArrayLike<number>): Mat3 {
  const n = (Array.isArray(elements) || ArrayBuffer.isView(elements)) ? elements.length : -1;
  if (n !== 9 && n !== 16) throw new InputError(`matrixFromColumnMajor: expected 9 (3×3) or 16 (4×4) numbers, got ${describeValue(elements)}`);
  checkTuple(elements, n, 'matrixFromColumnMajor', 'elements', n === 9 ? 'a column-major 3×3 matrix' : 'a column-major 4×4 matrix');
  const e = elements;
  const s = n === 9 ? 3 : 4;
  if (n === 16 && !(e[3] === 0 && e[7] === 0 && e[11] === 0 && e[15] === 1)) {
    throw new InputError(`matrixFromColumnMajor: the last row of the 4×4 matrix is [${e[3]}, ${e[7]}, ${e[11]}, ${e[15]}], not [0, 0, 0, 1] (not affine)`);
  }
  const row = (r: number): Vec3 => [e[r]!, e[s + r]!, e[2 * s + r]!];
  return [row(0), row(1), row(2)];
}

/** A rotation matrix (nested rows, checked to be a rotation) as 9 numbers column-major. */
export function matrixToColumnMajor(m: Mat3): number[] {
  checkRotation(m);
  return [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]];
}

/** three.js's six Euler orders (all intrinsic Tait–Bryan). */
export type ThreeEulerOrder = 'XYZ' | 'YZX' | 'ZXY' | 'XZY' | 'YXZ' | 'ZYX';

/** A three.js `Euler`'s fields: the angle about each axis in radians, and the intrinsic order. */
export interface ThreeEuler {
  x: number;
  y: number;
  z: number;
  order: ThreeEulerOrder;
}

const AXES = ['x', 'y', 'z'] as const;

/**
 * Euler angles in one of quatlab's Tait–Bryan orders as a three.js `Euler` (`new THREE.Euler(e.x, e.y,
 * e.z, e.order)`), the same rotation. three.js stores the angle about each axis in that axis's field and
 * names the intrinsic order, so the intrinsic `XYZ` is three's `XYZ` and the extrinsic `xyz` (the
 * report's) is three's `ZYX`, with x = a1, y = a2, z = a3 either way. Proper Euler orders (`zxz`…)
 * have no three.js counterpart: InputError.
 */
export function toThreeEuler(angles: Vec3, order: EulerOrder = 'xyz'): ThreeEuler {
  if (!isEulerOrder(order)) throw new InputError(`toThreeEuler: unknown Euler order ${describeValue(order)} (one of ${EULER_ORDERS.join(', ')})`);
  checkTuple(angles, 3, 'toThreeEuler', 'angles', '[a1, a2, a3]');
  const lower = order.toLowerCase();
  if (lower[0] === lower[2]) throw new InputError(`toThreeEuler: "${order}" repeats an axis; three.js has only the six orders of three different axes`);
  const e = { x: 0, y: 0, z: 0 };
  for (let i = 0; i < 3; i++) e[lower[i] as 'x' | 'y' | 'z'] = angles[i]!;
  const intrinsic = (order === lower ? [...lower].reverse().join('') : lower).toUpperCase() as ThreeEulerOrder;
  return { ...e, order: intrinsic };
}

/**
 * A three.js `Euler` (its x, y, z and order) as angles in quatlab's order `order` of the same axes:
 * by default the intrinsic order of the same name (three's `XYZ` → quatlab's `XYZ`); pass the extrinsic
 * reverse (`zyx` for `XYZ`) to get the report's convention.
 */
export function fromThreeEuler(e: ThreeEuler, order?: EulerOrder): { angles: Vec3; order: EulerOrder } {
  const valid = ['XYZ', 'YZX', 'ZXY', 'XZY', 'YXZ', 'ZYX'];
  if (typeof e !== 'object' || e === null || !valid.includes(e.order)) {
    throw new InputError(`fromThreeEuler: expected { x, y, z, order } with order one of ${valid.join(', ')}, got ${describeValue(e?.order ?? e)}`);
  }
  checkTuple([e.x, e.y, e.z], 3, 'fromThreeEuler', '[x, y, z]', 'three angles');
  const target = order ?? (e.order as EulerOrder);
  const same = target === e.order || (target === target.toLowerCase() && [...target].reverse().join('').toUpperCase() === e.order);
  if (!isEulerOrder(target) || !same) {
    throw new InputError(`fromThreeEuler: three's "${e.order}" is quatlab's "${e.order}" or "${[...e.order.toLowerCase()].reverse().join('')}", not "${String(order)}"`);
  }
  const angles = [...target.toLowerCase()].map((c) => e[c as (typeof AXES)[number]]) as unknown as Vec3;
  return { angles, order: target };
}
