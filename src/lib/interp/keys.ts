/** Validation of key-frame sequences handed to the samplers: at least two, finite, non-zero, normalized. */
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Checks a key sequence and returns it with every key at unit length (a non-unit key is normalized, as the
 * key-frame file format does; unit keys are returned unchanged). Throws an InputError naming the first
 * offending key: fewer than two keys, not four numbers, a non-finite component, or a zero quaternion.
 */
export function validateKeys(keys: readonly Quat[], where = 'keys'): Quat[] {
  if (!Array.isArray(keys)) throw new InputError(`${where}: expected an array of quaternions`);
  if (keys.length < 2) throw new InputError(`${where}: need at least two key frames, got ${keys.length}`);
  return keys.map((q, i): Quat => {
    if (!Array.isArray(q as unknown) || q.length !== 4) throw new InputError(`${where}[${i}]: expected [w, x, y, z]`);
    if (!q.every((c: unknown) => typeof c === 'number' && Number.isFinite(c))) {
      throw new InputError(`${where}[${i}]: [${q.join(', ')}] has a non-finite component`);
    }
    const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (n2 === 1) return q;
    const n = Math.hypot(q[0], q[1], q[2], q[3]);
    if (!(n > 0) || !Number.isFinite(n)) throw new InputError(`${where}[${i}]: the zero quaternion is no rotation`);
    return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  });
}
