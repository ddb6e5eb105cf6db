/** Hemisphere alignment of a key sequence (report footnote 7): q and −q are one rotation, so pick the nearer sign. */
import { checkQuatList } from '../quat/check.ts';
import type { Quat } from '../quat/types.ts';

/**
 * Report footnote 7: Slerp takes the shorter arc between p and q (prop. 29), but −q rotates like q
 * (prop. 18) and may lie nearer. Walking the sequence once, q_{i+1} is negated whenever
 * q_i·q_{i+1} < 0 (i.e. ‖q_i + q_{i+1}‖ < ‖q_i − q_{i+1}‖), comparing with the already aligned q_i.
 * The first key is kept as given. Returns a new array; the input is not modified.
 */
export function alignHemispheres(keys: readonly Quat[]): Quat[] {
  checkQuatList(keys, 'alignHemispheres', 'keys');
  const out: Quat[] = [];
  for (let i = 0; i < keys.length; i++) {
    const q = keys[i]!;
    const p = out[i - 1];
    const d = p === undefined ? 1 : p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
    out.push(d < 0 ? [-q[0], -q[1], -q[2], -q[3]] : [q[0], q[1], q[2], q[3]]);
  }
  return out;
}
