/** 3×3 rotation matrices and their conversions to and from quaternions (report appendix B.1, B.3, B.4). */
import { canonicalSign } from './canonical.ts';
import { checkMat3, checkNumber, checkRotationQuat, checkVec3 } from './check.ts';
import { InputError } from './errors.ts';
import type { Mat3, Quat, Vec3 } from './types.ts';

/** Matrix product a·b. */
export function matMul(a: Mat3, b: Mat3): Mat3 {
  checkMat3(a, 'matMul', 'a');
  checkMat3(b, 'matMul', 'b');
  const row = (r: Vec3): Vec3 => [
    r[0] * b[0][0] + r[1] * b[1][0] + r[2] * b[2][0],
    r[0] * b[0][1] + r[1] * b[1][1] + r[2] * b[2][1],
    r[0] * b[0][2] + r[1] * b[1][2] + r[2] * b[2][2],
  ];
  return [row(a[0]), row(a[1]), row(a[2])];
}

/** Transpose mᵀ (the inverse of a rotation). */
export function transpose(m: Mat3): Mat3 {
  checkMat3(m, 'transpose');
  return [
    [m[0][0], m[1][0], m[2][0]],
    [m[0][1], m[1][1], m[2][1]],
    [m[0][2], m[1][2], m[2][2]],
  ];
}

/** Determinant det m, expanded along the first row. */
export function determinant(m: Mat3): number {
  checkMat3(m, 'determinant');
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/** Matrix–vector product m·v (v a column). */
export function matVec(m: Mat3, v: Vec3): Vec3 {
  checkMat3(m, 'matVec');
  checkVec3(v, 'matVec');
  return [
    m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
    m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
    m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
  ];
}

/**
 * The elementary rotation Rx(θ), Ry(θ) or Rz(θ) of report appendix B.1 (the 3×3 blocks of its
 * homogeneous matrices): a right-handed rotation by θ radians about a coordinate axis.
 */
export function elementaryRotation(axis: 'x' | 'y' | 'z', angle: number): Mat3 {
  checkNumber(angle, 'elementaryRotation', 'angle');
  if (axis !== 'x' && axis !== 'y' && axis !== 'z') throw new InputError(`elementaryRotation: axis is ${String(axis)}, not "x", "y" or "z"`);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  switch (axis) {
    case 'x':
      return [
        [1, 0, 0],
        [0, c, -s],
        [0, s, c],
      ];
    case 'y':
      return [
        [c, 0, s],
        [0, 1, 0],
        [-s, 0, c],
      ];
    case 'z':
      return [
        [c, -s, 0],
        [s, c, 0],
        [0, 0, 1],
      ];
  }
}

/**
 * Report B.3: the matrix M with M p = q [0, p] q⁻¹,
 * M = [[1 − 2(y² + z²), 2xy − 2wz, 2wy + 2xz], [2xy + 2wz, 1 − 2(x² + z²), 2yz − 2wx], [2xz − 2wy, 2wx + 2yz, 1 − 2(x² + y²)]].
 * The report assumes unit q; here the factor 2 is 2/‖q‖², which is the same for unit q and gives the
 * rotation of q/‖q‖ for any other non-zero q (prop. 18: scaling q does not change the rotation).
 * q and −q give the same matrix. Throws an InputError for the zero quaternion or a non-finite one.
 */
export function quatToMatrix(q: Quat): Mat3 {
  const [w, x, y, z] = checkRotationQuat(q, 'quatToMatrix');
  quatToMatrixFlat(w, x, y, z, flat, 0);
  return [
    [flat[0]!, flat[1]!, flat[2]!],
    [flat[3]!, flat[4]!, flat[5]!],
    [flat[6]!, flat[7]!, flat[8]!],
  ];
}

const flat = new Float64Array(9);
/** matrixToQuat's result. */
const quatOut = new Float64Array(4);

/**
 * The kernel of {@link quatToMatrix} (report B.3 with 2/‖q‖² for the report's 2): the matrix of q = [w, x, y, z]
 * written row-major to m[mo..mo+8]. A q so small or large that 2/‖q‖² under- or overflows is divided by its
 * norm first. Returns false, writing nothing, for a zero or non-finite q.
 */
export function quatToMatrixFlat(w: number, x: number, y: number, z: number, m: Float64Array, mo: number): boolean {
  let s = 2 / (w * w + x * x + y * y + z * z);
  if (!(s > 0 && s < Infinity)) {
    const n = Math.hypot(w, x, y, z);
    if (!(n > 0 && n < Infinity)) return false;
    w /= n; x /= n; y /= n; z /= n;
    s = 2 / (w * w + x * x + y * y + z * z);
  }
  const xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const wx = s * w * x, wy = s * w * y, wz = s * w * z;
  m[mo] = 1 - (yy + zz); m[mo + 1] = xy - wz; m[mo + 2] = xz + wy;
  m[mo + 3] = xy + wz; m[mo + 4] = 1 - (xx + zz); m[mo + 5] = yz - wx;
  m[mo + 6] = xz - wy; m[mo + 7] = yz + wx; m[mo + 8] = 1 - (xx + yy);
  return true;
}

/**
 * The conversion kernel of {@link matrixToQuat}: the unit quaternion [w, x, y, z] of the rotation matrix
 * stored row-major as the 9 numbers m[mo], …, m[mo + 8], written to out[oo], …, out[oo + 3].
 * No checks and no allocation (it serves batch conversions on flat arrays as well).
 *
 * Report B.4 takes w = ½√(1 + tr M) and divides the antisymmetric part by 4w, which loses every digit
 * as w → 0, i.e. for turns near 180°. This is the largest-pivot form (Shepperd 1978): of the four numbers
 * 4w² = 1 + tr M, 4x² = 1 + m00 − m11 − m22, 4y² = 1 − m00 + m11 − m22, 4z² = 1 − m00 − m11 + m22
 * the largest (at least 1) is taken as the pivot, and the other three components follow from the
 * symmetric and antisymmetric parts of M (4wx = m21 − m12, 4xy = m01 + m10, and so on), so nothing is
 * ever divided by a small number. The vector "4 × pivot × q" is then scaled by its own norm, which makes
 * the output unit length even when M is slightly off a rotation.
 *
 * Sign: the report picks the positive root for w; here the result is the canonical one of ±q
 * ({@link canonical}: w ≥ 0, and for an exact 180° turn, w = 0, the first non-zero of x, y, z positive),
 * the same rule as `toAxisAngle`.
 *
 * Returns f (w + x + y + z) of the parts and their scale f, NaN exactly when an output component is (a part
 * NaN, or infinite and scaled by 0: a non-finite entry): the batch sums these, from registers, instead of
 * reading its outputs back (which cost it about 10%).
 */
export function matrixToQuatFlat(m: ArrayLike<number>, mo: number, out: Float64Array, oo: number): number {
  const m00 = m[mo]!, m01 = m[mo + 1]!, m02 = m[mo + 2]!;
  const m10 = m[mo + 3]!, m11 = m[mo + 4]!, m12 = m[mo + 5]!;
  const m20 = m[mo + 6]!, m21 = m[mo + 7]!, m22 = m[mo + 8]!;
  const tr = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    w = 1 + tr;
    x = m21 - m12;
    y = m02 - m20;
    z = m10 - m01;
  } else if (m00 >= m11 && m00 >= m22) {
    w = m21 - m12;
    x = 1 + m00 - m11 - m22;
    y = m01 + m10;
    z = m02 + m20;
  } else if (m11 >= m22) {
    w = m02 - m20;
    x = m01 + m10;
    y = 1 - m00 + m11 - m22;
    z = m12 + m21;
  } else {
    w = m10 - m01;
    x = m02 + m20;
    y = m12 + m21;
    z = 1 - m00 - m11 + m22;
  }
  const f = canonicalSign(w, x, y, z) / Math.sqrt(w * w + x * x + y * y + z * z);
  out[oo] = w * f;
  out[oo + 1] = x * f;
  out[oo + 2] = y * f;
  out[oo + 3] = z * f;
  return f * (w + x + y + z);
}

/** How far m is from a rotation: the largest entry of |mᵀm − I| and the determinant (1 for a rotation). */
export function rotationError(m: Mat3): { orthonormality: number; determinant: number } {
  checkMat3(m, 'rotationError');
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const g = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
      const e = Math.abs(g - (i === j ? 1 : 0));
      // A NaN entry must not hide behind Math.max's ordering: report it as infinitely far off.
      worst = Number.isNaN(e) ? Infinity : Math.max(worst, e);
    }
  }
  const det = determinant(m);
  return { orthonormality: worst, determinant: Number.isNaN(det) ? Infinity : det };
}

function assertFinite(m: Mat3, what: string): void {
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      if (!Number.isFinite(m[i][j])) throw new InputError(`${what}: entry [${i}][${j}] is ${m[i][j]}, not a finite number`);
    }
  }
}

/**
 * Throws an InputError unless m is a rotation within `tol`: every entry of mᵀm − I at most `tol` in
 * size and |det m − 1| ≤ `tol`. The message says what is off: a reflection (det ≈ −1), a scaled matrix
 * (mᵀm ≈ s²I, det ≈ s³) or plain non-orthonormality, with the measured numbers.
 */
export function checkRotation(m: Mat3, tol = 1e-6): void {
  checkMat3(m, 'checkRotation');
  checkNumber(tol, 'checkRotation', 'tol');
  const { orthonormality, determinant: det } = rotationError(m);
  if (orthonormality <= tol && Math.abs(det - 1) <= tol) return;
  let kind: string;
  if (det < 0 && Math.abs(Math.abs(det) - 1) <= Math.max(tol, 1e-3) && orthonormality <= Math.max(tol, 1e-3)) {
    kind = 'a reflection, not a rotation';
  } else if (isScaled(m, tol)) {
    kind = `scaled by ${Math.cbrt(det).toPrecision(6)}`;
  } else {
    kind = det <= 0 ? 'not a rotation (determinant ≤ 0)' : 'not orthonormal';
  }
  throw new InputError(
    `not a rotation matrix: ${kind} (orthonormality off by ${orthonormality.toExponential(2)}, ` +
      `determinant ${det.toPrecision(12)}; tolerance ${tol})`,
  );
}

/** True when mᵀm is (within tol, relative) a multiple s²I with s ≠ 1: a rotation times a scale factor. */
function isScaled(m: Mat3, tol: number): boolean {
  const det = determinant(m);
  if (!(det > 0)) return false;
  const s2 = Math.cbrt(det) ** 2;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const g = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
      if (Math.abs(g - (i === j ? s2 : 0)) > tol * s2) return false;
    }
  }
  return true;
}

/**
 * Unit eigenvector of the largest eigenvalue of the symmetric 4×4 matrix k (row-major, 16 numbers),
 * by cyclic Jacobi rotations: unconditionally convergent and accurate to rounding for symmetric matrices.
 * Overwrites k; the eigenvector is returned in the canonical sign (see `canonical`).
 */
export function topEigenvector(k: Float64Array): Quat {
  const a = k;
  const v = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0;
    let diag = 0;
    for (let i = 0; i < 4; i++) {
      diag += a[5 * i] * a[5 * i];
      for (let j = i + 1; j < 4; j++) off += a[4 * i + j] * a[4 * i + j];
    }
    if (off <= 1e-32 * diag || off === 0) break;
    for (let p = 0; p < 3; p++) {
      for (let q = p + 1; q < 4; q++) {
        const apq = a[4 * p + q];
        if (apq === 0) continue;
        const theta = (a[5 * q] - a[5 * p]) / (2 * apq);
        const t = (theta >= 0 ? 1 : -1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        // A ← Jᵀ A J with J the Givens rotation in the (p, q) plane that zeroes a_pq.
        for (let r = 0; r < 4; r++) {
          const arp = a[4 * r + p], arq = a[4 * r + q];
          a[4 * r + p] = c * arp - s * arq;
          a[4 * r + q] = s * arp + c * arq;
        }
        for (let r = 0; r < 4; r++) {
          const apr = a[4 * p + r], aqr = a[4 * q + r];
          a[4 * p + r] = c * apr - s * aqr;
          a[4 * q + r] = s * apr + c * aqr;
        }
        for (let r = 0; r < 4; r++) {
          const vrp = v[4 * r + p], vrq = v[4 * r + q];
          v[4 * r + p] = c * vrp - s * vrq;
          v[4 * r + q] = s * vrp + c * vrq;
        }
      }
    }
  }
  let best = 0;
  for (let i = 1; i < 4; i++) if (a[5 * i] > a[5 * best]) best = i;
  const q: [number, number, number, number] = [v[best], v[4 + best], v[8 + best], v[12 + best]];
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  const f = canonicalSign(q[0], q[1], q[2], q[3]) / n;
  return [q[0] * f, q[1] * f, q[2] * f, q[3] * f];
}

/**
 * The unit quaternion (w ≥ 0) of the rotation R nearest to m in the Frobenius norm. Since
 * ‖R − m‖² = 3 + ‖m‖² − 2 tr(Rᵀm) and, for R = R(q) of report B.3 written homogeneously,
 * tr(Rᵀm) = qᵀKq with the symmetric 4×4 matrix K below (order w, x, y, z), the best q is the eigenvector
 * of K's largest eigenvalue (Horn 1987; Bar-Itzhack 2000). This solves the orthogonal Procrustes problem
 * restricted to det R = +1; for det m > 0 it is the orthogonal factor of m's polar decomposition
 * (Shoemake & Duff 1994, cited by the report for LinMat).
 */
export function nearestRotationQuat(m: Mat3): Quat {
  const [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]] = m;
  const k = new Float64Array([
    m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01,
    m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20,
    m02 - m20, m01 + m10, m11 - m00 - m22, m12 + m21,
    m10 - m01, m02 + m20, m12 + m21, m22 - m00 - m11,
  ]);
  return topEigenvector(k);
}

/**
 * m divided by the power of two nearest below its largest |entry| (exact in binary floating point), so the
 * largest entry is in [1, 2). The nearest rotation of s·m is that of m for every s > 0, and without this
 * the Jacobi sweeps on entries near 1e160 overflow (the stop test becomes Inf ≤ Inf) and the determinant of
 * entries near 1e-150 underflows to 0. Throws an InputError for the zero matrix, which is singular.
 */
function scaledToUnit(m: Mat3): Mat3 {
  let big = 0;
  for (const row of m) for (const v of row) big = Math.max(big, Math.abs(v));
  if (big === 0) throw new InputError('cannot orthonormalize: the zero matrix is singular, no nearest rotation');
  let e = Math.floor(Math.log2(big));
  // log2 can round across a power of two for big just below it; keep big / 2^e in [1, 2).
  if (big / 2 ** e >= 2) e++;
  else if (big / 2 ** e < 1) e--;
  const s = 2 ** e;
  return m.map((row) => row.map((v) => v / s)) as unknown as Mat3;
}

/**
 * The rotation nearest to the general 3×3 matrix m in the Frobenius norm (special-orthogonal Procrustes,
 * see {@link nearestRotationQuat}); for det m > 0 this is the orthogonal polar factor of m, and a rotation
 * is returned unchanged up to rounding. For det m ≤ 0 the nearest rotation may not be unique (e.g. for a
 * reflection); one of the nearest is returned. Throws an InputError for non-finite entries.
 */
export function nearestRotation(m: Mat3): Mat3 {
  checkMat3(m, 'nearestRotation');
  return quatToMatrix(nearestRotationQuat(scaledToUnit(m)));
}

/**
 * Report B.4 made robust: the unit quaternion of the rotation matrix m, with w ≥ 0 (see
 * {@link matrixToQuatFlat} for the largest-pivot method and the sign).
 *
 * m must be a rotation within `opts.tol` (default 1e-6, see {@link checkRotation}); anything else is an
 * InputError. With `opts.orthonormalize` the quaternion of the nearest rotation ({@link nearestRotation})
 * is returned instead, for any m with det m > 0 (at any scale: m is scaled to a largest entry in [1, 2)
 * first); a matrix with det m ≤ 0 (a reflection or a singular one) has no meaningful nearest rotation and
 * is still an InputError.
 */
export function matrixToQuat(m: Mat3, opts: { orthonormalize?: boolean; tol?: number } = {}): Quat {
  checkMat3(m, 'matrixToQuat');
  if (opts.orthonormalize) {
    assertFinite(m, 'not a rotation matrix');
    m = scaledToUnit(m);
    const det = determinant(m);
    if (!(det > 0)) {
      throw new InputError(
        `cannot orthonormalize: determinant ${det.toPrecision(12)} ≤ 0 (${det < 0 ? 'a reflection' : 'singular'}), no nearest rotation`,
      );
    }
    return nearestRotationQuat(m);
  }
  checkRotation(m, opts.tol ?? 1e-6);
  // Through Float64Arrays, as matrixToQuatBatch calls the kernel: a plain array here as well would make
  // the kernel's element loads polymorphic, and the batch form slower.
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) flat[3 * i + j] = m[i][j];
  matrixToQuatFlat(flat, 0, quatOut, 0);
  return [quatOut[0], quatOut[1], quatOut[2], quatOut[3]];
}
