/** Euler angles as a chain of three elementary rotations, outermost first (the nesting of a gimbal). */
import { mul } from '../../lib/quat/algebra.ts';
import { EULER_ORDERS, isEulerOrder, type EulerOrder } from '../../lib/quat/euler.ts';
import { fromAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';

export { EULER_ORDERS, type EulerOrder };

export const AXES: Readonly<Record<string, Vec3>> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

export interface Link {
  readonly axis: 'x' | 'y' | 'z';
  readonly angle: number;
  /** Index of the angle among (a1, a2, a3). */
  readonly index: number;
}

/**
 * The three rotations, outermost first: extrinsic `abc` is R = R_c(a3) R_b(a2) R_a(a1) (DESIGN.md: the first
 * letter is applied first, about the fixed axes), so c is outermost; intrinsic `ABC` is R_A(a1) R_B(a2) R_C(a3).
 */
export function chain(angles: Vec3, order: EulerOrder): Link[] {
  const l = order.toLowerCase() as string;
  const link = (i: number): Link => ({ axis: l[i] as Link['axis'], angle: angles[i], index: i });
  return order === l ? [link(2), link(1), link(0)] : [link(0), link(1), link(2)];
}

/** Rotation of each gimbal stage: prefix products of the chain (stage k carries links 0..k). */
export function stages(links: readonly Link[]): Quat[] {
  const out: Quat[] = [];
  let q: Quat = [1, 0, 0, 0];
  for (const k of links) {
    q = mul(q, fromAxisAngle(AXES[k.axis], k.angle));
    out.push(q);
  }
  return out;
}

export function parseOrder(text: string, what: string): EulerOrder {
  if (!isEulerOrder(text)) throw new Error(`${what}: "${text}" is not one of the ${EULER_ORDERS.length} Euler order codes (${EULER_ORDERS.join(', ')})`);
  return text;
}
