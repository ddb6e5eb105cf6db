/** Linear interpolation of rotation matrices, report section 6.1.2 (eq. 6.2): the raw matrix and its rotational part. */
import { determinant, nearestRotationQuat, rotationError } from '../quat/matrix.ts';
import type { Mat3, Quat } from '../quat/types.ts';
import { signNearChord } from './lineuler.ts';

/**
 * Report eq. 6.2: LinMat(M_0, M_1, h) = M_0 (1 − h) + M_1 h, element by element. Returned raw: in general
 * not orthonormal (its determinant dips below 1 and can reach 0, e.g. halfway between turns 180° apart).
 */
export function linMatRaw(m0: Mat3, m1: Mat3, h: number): Mat3 {
  const g = 1 - h;
  const row = (r: number): [number, number, number] => [
    m0[r]![0] * g + m1[r]![0] * h,
    m0[r]![1] * g + m1[r]![1] * h,
    m0[r]![2] * g + m1[r]![2] * h,
  ];
  return [row(0), row(1), row(2)];
}

/** What the raw LinMat matrix is besides a rotation: its determinant and max |MᵀM − I| entry. */
export interface LinMatDefect {
  determinant: number;
  orthonormality: number;
}

/** Determinant and orthonormality error of a LinMat matrix (report 6.1.2: not a rotation in general). */
export function linMatDefect(m: Mat3): LinMatDefect {
  return { determinant: determinant(m), orthonormality: rotationError(m).orthonormality };
}

/**
 * The rotational part of the LinMat matrix (report 6.1.2: "by converting matrices to quaternions we
 * preserve only the rotational part"): the nearest rotation in the Frobenius norm (polar decomposition,
 * Shoemake & Duff) as a unit quaternion, its sign on the side of the chord between the keys q_0 and q_1
 * (see `signNearChord`). Where the matrix is singular the nearest rotation is not unique and one of them
 * is returned. The quaternion is the foundation's `nearestRotationQuat` (Horn's top eigenvector) taken
 * directly: the round trip through a matrix and its re-validation (`matrixToQuat(nearestRotation(m))`)
 * gave the same rotation to rounding at three times the cost, per frame (issue 13). The raw matrix needs
 * no scaling: its entries are convex combinations of rotation entries, within [−1, 1].
 */
export function linMatQuat(m0: Mat3, m1: Mat3, q0: Quat, q1: Quat, h: number): Quat {
  return signNearChord(nearestRotationQuat(linMatRaw(m0, m1, h)), q0, q1, h);
}
