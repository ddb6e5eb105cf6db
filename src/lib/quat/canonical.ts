/** The canonical one of the two quaternions ±q of a rotation (report prop. 18), one rule for the whole library. */
import { checkQuat } from './check.ts';
import type { Quat } from './types.ts';

/**
 * +1 or −1: the sign that makes the first non-zero of w, x, y, z positive, so that w ≥ 0, and for a
 * half turn (w = 0) the first non-zero axis component is positive (scipy's `as_quat(canonical=True)`).
 * The zero quaternion gets +1.
 */
export function canonicalSign(w: number, x: number, y: number, z: number): 1 | -1 {
  const lead = w !== 0 ? w : x !== 0 ? x : y !== 0 ? y : z;
  // Arithmetic on the comparison, not a branch: the sign of unrelated quaternions (matrixToQuatBatch's
  // items) is a coin toss, which a branch mispredicts half the time.
  return (1 - 2 * +(lead < 0)) as 1 | -1;
}

/**
 * The canonical representative of the rotation of q: q or −q, whichever has its first non-zero
 * component (in the order w, x, y, z) positive. q and −q give the same result, bit for bit.
 * `matrixToQuat`, `toAxisAngle`, `meanRotation` and `alignVectors` all return this form.
 */
export function canonical(q: Quat): Quat {
  checkQuat(q, 'canonical');
  const s = canonicalSign(q[0], q[1], q[2], q[3]);
  return s === 1 ? [q[0], q[1], q[2], q[3]] : [-q[0], -q[1], -q[2], -q[3]];
}
