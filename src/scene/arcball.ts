/**
 * Arcball rotation from pointer drags (Shoemake, "ARCBALL", Graphics Interface 1992), as pure math:
 * the pointer is lifted onto a virtual ball and two lifted points give a rotation.
 *
 * Convention: the rotation carries the first lifted point to the second along their great circle,
 * through the arc's own angle, so the grabbed point of the ball stays under the pointer and a drag
 * from the centre to the rim turns by 90°. Shoemake's original quaternion [p0·p1, p0 × p1] turns by
 * twice the arc (180° for the same drag); ours is its square root. Coordinates are view space: x to
 * the right, y up, z towards the viewer.
 */
import { conj, mul } from '../lib/quat/algebra.ts';
import type { Quat, Vec3 } from '../lib/quat/types.ts';

/** A screen rectangle in client coordinates (a DOMRect fits). */
export interface ClientRect {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/**
 * Shoemake's lift: the normalized pointer (x, y), measured from the ball's centre in units of its
 * radius, y up, goes to (x, y, √(1 − x² − y²)) on the front hemisphere of the unit ball, or to the
 * nearest rim point (x, y, 0)/r when it falls outside.
 */
export function arcballPoint(x: number, y: number): Vec3 {
  if (!Number.isFinite(x) || !Number.isFinite(y)) throw new RangeError(`arcballPoint: (${x}, ${y}) must be finite`);
  const r2 = x * x + y * y;
  if (r2 <= 1) return [x, y, Math.sqrt(1 - r2)];
  const r = Math.sqrt(r2);
  return [x / r, y / r, 0];
}

/**
 * The normalized arcball coordinates of a client point over `rect`: centred in the rectangle, y up,
 * with the ball's radius `radiusFraction` of half the rectangle's shorter side.
 */
export function clientToArcball(clientX: number, clientY: number, rect: ClientRect, radiusFraction = 0.9): [number, number] {
  const radius = (Math.min(rect.width, rect.height) / 2) * radiusFraction;
  if (!(radius > 0)) throw new RangeError(`clientToArcball: rectangle ${rect.width}×${rect.height} has no area`);
  const cx = rect.left + rect.width / 2;
  const cy = rect.top + rect.height / 2;
  return [(clientX - cx) / radius, (cy - clientY) / radius];
}

/**
 * The unit quaternion turning unit vector `p0` into unit vector `p1` about their common normal
 * p0 × p1, by the angle between them: normalize([1 + p0·p1, p0 × p1]) (the half-angle form of
 * [cos θ, sin θ n] = [p0·p1, p0 × p1], report cor. 4). For opposite vectors the axis is any one
 * perpendicular to p0.
 */
export function arcRotation(p0: Vec3, p1: Vec3): Quat {
  const d = p0[0] * p1[0] + p0[1] * p1[1] + p0[2] * p1[2];
  let cx = p0[1] * p1[2] - p0[2] * p1[1];
  let cy = p0[2] * p1[0] - p0[0] * p1[2];
  let cz = p0[0] * p1[1] - p0[1] * p1[0];
  let w = 1 + d;
  if (w < 1e-12) {
    // Opposite points: a half turn about an axis perpendicular to p0.
    const ax = Math.abs(p0[0]) < 0.9 ? [0, -p0[2], p0[1]] : [p0[2], 0, -p0[0]];
    [cx, cy, cz] = ax;
    w = 0;
  }
  const n = Math.hypot(w, cx, cy, cz);
  return [w / n, cx / n, cy / n, cz / n];
}

/** The arcball rotation, in view space, of a drag from client point a to client point b over `rect`. */
export function arcballDrag(a: readonly [number, number], b: readonly [number, number], rect: ClientRect, radiusFraction = 0.9): Quat {
  const [x0, y0] = clientToArcball(a[0], a[1], rect, radiusFraction);
  const [x1, y1] = clientToArcball(b[0], b[1], rect, radiusFraction);
  return arcRotation(arcballPoint(x0, y0), arcballPoint(x1, y1));
}

/**
 * A view-space rotation r expressed in world space, for a camera whose orientation (camera to world)
 * is the unit quaternion c: c r c⁻¹ (conjugation, report prop. 22).
 */
export function viewToWorld(r: Quat, c: Quat): Quat {
  return mul(mul(c, r), conj(c));
}
