/** The shared value types of quatlab's math layer. */

/**
 * A quaternion `[w, x, y, z]`, scalar first, as the report writes `[s, v]` with v = (x, y, z)
 * (report def. 2). three.js stores `(x, y, z, w)`: convert only at the view boundary.
 */
export type Quat = readonly [number, number, number, number];

/** A vector of R³. */
export type Vec3 = readonly [number, number, number];

/** A 3×3 matrix as nested rows `[[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]`. */
export type Mat3 = readonly [Vec3, Vec3, Vec3];

/** Default tolerance for approximate comparisons in the math layer. */
export const EPSILON = 1e-12;
