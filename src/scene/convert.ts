/**
 * The view boundary: quatlab's `[w, x, y, z]` to three.js `(x, y, z, w)` and back, and the report's
 * hyperplane projection of quaternion space onto R³ (report section 5.3).
 */
import type { Quaternion } from 'three';
import type { Quat, Vec3 } from '../lib/quat/types.ts';

/** A quaternion coordinate; the one dropped by the hyperplane projection. */
export type Coord = 'w' | 'x' | 'y' | 'z';

/** The four coordinates in quatlab's storage order. */
export const COORDS: readonly Coord[] = ['w', 'x', 'y', 'z'];

/** Index of each coordinate in `[w, x, y, z]`. */
const INDEX: Readonly<Record<Coord, number>> = { w: 0, x: 1, y: 2, z: 3 };

function checkCoord(dropped: Coord): number {
  const i = INDEX[dropped];
  if (i === undefined) throw new RangeError(`dropped coordinate must be one of w, x, y, z, not ${String(dropped)}`);
  return i;
}

/**
 * The kept coordinates, in order, when `dropped` is left out: the names of the projection's three
 * axes (for dropped z: w, x, y).
 */
export function keptCoords(dropped: Coord): [Coord, Coord, Coord] {
  checkCoord(dropped);
  return COORDS.filter((c) => c !== dropped) as [Coord, Coord, Coord];
}

/**
 * Our scalar-first `[w, x, y, z]` written into `target`, a three.js Quaternion `(x, y, z, w)`. The
 * target is required so that this module needs no three.js at run time (the widgets import it before
 * three.js is loaded). This and {@link fromThree} are the only places the two orders meet.
 */
export function toThree<T extends Pick<Quaternion, 'set'>>(q: Quat, target: T): T {
  target.set(q[1], q[2], q[3], q[0]);
  return target;
}

/** A three.js Quaternion `(x, y, z, w)` as our scalar-first `[w, x, y, z]`. */
export function fromThree(q3: { x: number; y: number; z: number; w: number }): Quat {
  return [q3.w, q3.x, q3.y, q3.z];
}

/**
 * Report section 5.3: a quaternion seen in the 3-D hyperplane that leaves out one coordinate. The
 * other three are kept in storage order (dropped z gives (w, x, y); dropped w gives (x, y, z)). A unit
 * quaternion whose dropped coordinate is 0 lands on the unit sphere; one with a non-zero dropped
 * coordinate, or a non-unit one (LinEuler, Lerp), lands inside it — which is how figure 5.3 shows a
 * curve leaving S³.
 */
export function project(q: Quat, dropped: Coord = 'z'): Vec3 {
  const d = checkCoord(dropped);
  const a = d === 0 ? 1 : 0;
  const b = d <= 1 ? 2 : 1;
  const c = d <= 2 ? 3 : 2;
  return [q[a], q[b], q[c]];
}

/**
 * {@link project} for a whole flat curve (`4N` numbers, wxyz): writes `3N` numbers into `out`
 * (allocated when absent or too short) and returns it. Used on every redraw while a key is dragged.
 */
export function projectFrames(frames: ArrayLike<number>, dropped: Coord = 'z', out?: Float32Array): Float32Array {
  const d = checkCoord(dropped);
  if (frames.length % 4 !== 0) throw new RangeError(`projectFrames: frames has ${frames.length} numbers, not a multiple of 4`);
  const n = frames.length / 4;
  const dst = out && out.length >= 3 * n ? out : new Float32Array(3 * n);
  for (let i = 0, j = 0; i < n; i++) {
    for (let k = 0; k < 4; k++) {
      if (k === d) continue;
      dst[j++] = frames[4 * i + k];
    }
  }
  return dst;
}

/**
 * Inverse of {@link project} for dragging a key on the sphere: the unit quaternion whose dropped
 * coordinate is `keepValue` and whose kept coordinates point along `p` (scaled to length
 * √(1 − keepValue²)). `p` need not be unit length (a hit slightly off the sphere is fine) but must
 * not be zero; |keepValue| must be below 1 so that the hyperplane meets S³ in a sphere.
 */
export function liftFromSphere(p: Vec3, dropped: Coord = 'z', keepValue = 0): Quat {
  const d = checkCoord(dropped);
  const n = Math.hypot(p[0], p[1], p[2]);
  if (!Number.isFinite(n) || n === 0) {
    throw new RangeError(`liftFromSphere: point [${p.join(', ')}] must be finite and non-zero`);
  }
  if (!Number.isFinite(keepValue) || Math.abs(keepValue) >= 1) {
    throw new RangeError(`liftFromSphere: keepValue ${keepValue} must lie strictly between -1 and 1`);
  }
  const r = Math.sqrt(1 - keepValue * keepValue) / n;
  const out = [0, 0, 0, 0];
  for (let k = 0, j = 0; k < 4; k++) out[k] = k === d ? keepValue : r * p[j++];
  return out as unknown as Quat;
}

/** A hyperplane of quaternion space: one coordinate held at one value. */
export interface Hyperplane {
  readonly dropped: Coord;
  readonly value: number;
}

/**
 * The hyperplane all `keys` share, if any: a coordinate equal (within `tol`) in every key, as the
 * report arranges its figures (section 5.3, "fixing one of the quaternion coordinates in all key
 * frames"). z is preferred, then w, x, y; the value is the keys' mean. Returns null when no coordinate
 * is fixed, for then the explorer shows the rotation-vector ball instead. Keys are taken as given:
 * q and −q are different points here.
 */
export function findHyperplane(keys: readonly Quat[], tol = 1e-9): Hyperplane | null {
  if (keys.length === 0) return { dropped: 'z', value: 0 };
  for (const c of ['z', 'w', 'x', 'y'] as const) {
    const i = INDEX[c];
    let lo = Infinity;
    let hi = -Infinity;
    let sum = 0;
    for (const q of keys) {
      lo = Math.min(lo, q[i]);
      hi = Math.max(hi, q[i]);
      sum += q[i];
    }
    if (hi - lo <= tol) return { dropped: c, value: sum / keys.length };
  }
  return null;
}
