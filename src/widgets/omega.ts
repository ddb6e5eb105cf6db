/**
 * Where a key's prescribed angular velocity ω is drawn, and back: the arrows of the rotating object
 * (ω itself) and of the sphere view (the key's velocity dq/dt = ½ ω q for a spatial ω, the derivative
 * of q(t) = exp(ω t / 2) q₀, report eq. 5.4 with the angular velocity on the left), and the inverse maps
 * used when a person drags an arrow's tip. Lengths are ω times the mean key interval τ, so an arrow of
 * length 1 is one radian turned over one mean interval between keys.
 */
import { mul } from '../lib/quat/algebra.ts';
import type { Quat, Vec3 } from '../lib/quat/types.ts';
import { DROPPED, type Dropped, type WidgetState } from './url-state.ts';

/**
 * The keys' times: the `t` fields, or without them the key's frame index, since one frame is one unit
 * of time then (DESIGN.md). `keyIndices` are those of a curve of the current state.
 */
export function keyTimes(state: WidgetState, keyIndices: ArrayLike<number> | undefined): number[] {
  if (state.fields?.times) return state.fields.times.slice();
  const n = state.keys.length;
  if (keyIndices && keyIndices.length === n) return Array.from(keyIndices);
  // No curve yet: keys spread evenly over the frames.
  return state.keys.map((_, k) => Math.round((k * (state.frames - 1)) / Math.max(1, n - 1)));
}

/** Time of one frame step: the span over N − 1 frames with times, 1 without (one frame is one unit). */
export function frameStep(state: WidgetState): number {
  const t = state.fields?.times;
  return t ? (t[t.length - 1] - t[0]) / Math.max(1, state.frames - 1) : 1;
}

/** The time of frame f: N equally spaced times from the first key's to the last's, or f itself without times. */
export function frameTime(state: WidgetState, f: number): number {
  const t = state.fields?.times;
  return t ? t[0] + f * frameStep(state) : f;
}

/** The frame nearest to time t (clamped to 0..N−1). */
export function nearestFrame(state: WidgetState, t: number): number {
  const times = state.fields?.times;
  const f = times ? (t - times[0]) / frameStep(state) : t;
  return Math.max(0, Math.min(state.frames - 1, Math.round(f)));
}

/** Mean interval between consecutive keys, the arrows' length unit (τ > 0). */
export function meanKeyInterval(times: readonly number[]): number {
  const tau = (times[times.length - 1] - times[0]) / Math.max(1, times.length - 1);
  return tau > 0 ? tau : 1;
}

/** The pure quaternion (0, v). */
const pure = (v: Vec3): Quat => [0, v[0], v[1], v[2]];

/** The kept three of four coordinates, in order (as the sphere view projects, scene/convert.ts). */
function keep(q: readonly number[], dropped: Dropped): Vec3 {
  const d = DROPPED.indexOf(dropped);
  const out = [0, 1, 2, 3].filter((k) => k !== d).map((k) => q[k]);
  return [out[0], out[1], out[2]];
}

/**
 * The sphere arrow of a key q with spatial angular velocity ω: from the projected key along the
 * projected velocity ½ ω q, times τ. `sign` is −1 when the view draws the key as −q.
 */
export function sphereArrow(q: Quat, omega: Vec3, tau: number, dropped: Dropped, sign: 1 | -1): { origin: Vec3; vector: Vec3 } {
  const v = mul(pure(omega), q).map((c) => (0.5 * tau * sign * c)) as unknown as Quat;
  const p = keep(q.map((c) => sign * c), dropped);
  return { origin: p, vector: keep(v, dropped) };
}

/**
 * The ω whose sphere arrow ends at `tip` (projection coordinates): the inverse of {@link sphereArrow}
 * for velocities along the sphere shown, ω = 2 vec(v q̄) with v the tip's offset lifted back to 4-D (the
 * dropped coordinate's rate 0) and made tangent to S³ at q. The part of ω that moves the dropped
 * coordinate is not seen on this sphere; it is kept from `previous`.
 */
export function omegaFromSphereTip(q: Quat, tip: Vec3, tau: number, dropped: Dropped, sign: 1 | -1, previous: Vec3 | null): Vec3 {
  const d = DROPPED.indexOf(dropped);
  const p = keep(q.map((c) => sign * c), dropped);
  const off = [tip[0] - p[0], tip[1] - p[1], tip[2] - p[2]].map((c) => (sign * c) / (0.5 * tau));
  const v4 = [0, 0, 0, 0];
  for (let k = 0, j = 0; k < 4; k++) if (k !== d) v4[k] = off[j++];
  // The dropped coordinate's rate as the previous ω had it, so dragging on this sphere changes only what it shows.
  if (previous) v4[d] = mul(pure(previous), q)[d];
  const along = v4[0] * q[0] + v4[1] * q[1] + v4[2] * q[2] + v4[3] * q[3];
  const t = v4.map((c, k) => c - along * q[k]) as unknown as Quat;
  const w = mul(t, [q[0], -q[1], -q[2], -q[3]]);
  return [w[1], w[2], w[3]];
}

/** Euclidean length of a 3-vector. */
export const length3 = (v: Vec3): number => Math.hypot(v[0], v[1], v[2]);
