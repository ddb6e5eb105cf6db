/** Frame distribution of report section 6.2: how many of N frames each key interval gets. */
import { checkQuat, checkQuatList } from '../quat/check.ts';
import { InputError } from '../quat/errors.ts';
import { halfAngleUnit } from '../quat/geometry.ts';
import type { Quat } from '../quat/types.ts';

/** `angle`: steps in proportion to each interval's angle (report 6.2); `uniform`: equal steps per interval. */
export type Distribution = 'angle' | 'uniform';

/** The distributions, for option parsing. */
export const DISTRIBUTIONS: readonly Distribution[] = ['angle', 'uniform'];

/**
 * The half angle θ ∈ [0, π/2] between the rotations of unit p and q, cos θ = |p·q|: the angle of the arc
 * on S³ that report 6.2 distributes frames by (the sign ignored, since p and −p rotate alike). The
 * rotation from p to q turns by 2θ, the full angle of `angleBetween`. Accurate near 0 (see halfAngleUnit).
 */
export function intervalAngle(p: Quat, q: Quat): number {
  checkQuat(p, 'intervalAngle', 'p');
  checkQuat(q, 'intervalAngle', 'q');
  return halfAngleUnit(p, q);
}

/**
 * Splits `steps` whole steps over intervals in proportion to `weights`, each interval getting at least one:
 * the quota x_i = steps · w_i / Σw is rounded down (at least 1), then the shortfall goes one step each to
 * the largest remainders x_i − c_i (ties to the earlier interval); if the floors of one overshoot, steps are
 * taken back from the intervals with the smallest remainder that still have more than one.
 * Each count is within one step of its quota except where the floor of one forces more.
 * All weights zero (or not finite) means equal weights.
 */
export function apportion(weights: readonly number[], steps: number): Int32Array {
  const m = weights.length;
  if (m === 0) throw new InputError('apportion: no intervals to distribute over');
  if (!Number.isInteger(steps) || steps < m) {
    throw new InputError(`apportion: ${steps} steps cannot give each of ${m} intervals at least one`);
  }
  let total = 0;
  for (const w of weights) total += w;
  const equal = !(total > 0) || !Number.isFinite(total);
  const quota = weights.map((w) => (equal ? steps / m : (steps * w) / total));
  const c = new Int32Array(m);
  let sum = 0;
  for (let i = 0; i < m; i++) {
    c[i] = Math.max(1, Math.floor(quota[i]!));
    sum += c[i]!;
  }
  while (sum !== steps) {
    let best = -1;
    for (let i = 0; i < m; i++) {
      const r = quota[i]! - c[i]!;
      if (sum < steps) {
        if (best < 0 || r > quota[best]! - c[best]!) best = i;
      } else if (c[i]! > 1 && (best < 0 || r < quota[best]! - c[best]!)) best = i;
    }
    const delta = sum < steps ? 1 : -1;
    c[best] = c[best]! + delta;
    sum += delta;
  }
  return c;
}

/**
 * Report section 6.2: places K keys among n frames (key frames included) and returns keyIndices:
 * [0] = 0, last = n − 1, strictly increasing, so interval i gets keyIndices[i+1] − keyIndices[i] ≥ 1 steps
 * and the steps total n − 1. `angle` makes the steps proportional to θ_i with cos θ_i = |q_i·q_{i+1}|
 * (the report's reparameterization for near-constant speed); `uniform` gives each interval the same.
 * Zero-angle intervals (repeated keys) still get one step. Needs n ≥ K ≥ 2.
 */
export function distributeFrames(keys: readonly Quat[], n: number, mode: Distribution = 'angle'): Int32Array {
  checkQuatList(keys, 'distributeFrames', 'keys');
  const k = keys.length;
  if (k < 2) throw new InputError(`distributeFrames: need at least two keys, got ${k}`);
  if (!Number.isInteger(n) || n < k) {
    throw new InputError(`distributeFrames: ${n} frames cannot hold ${k} key frames (need an integer ≥ ${k})`);
  }
  if (mode !== 'angle' && mode !== 'uniform') {
    throw new InputError(`distributeFrames: unknown distribution "${String(mode)}" (angle or uniform)`);
  }
  const weights: number[] = [];
  for (let i = 0; i + 1 < k; i++) weights.push(mode === 'angle' ? intervalAngle(keys[i]!, keys[i + 1]!) : 1);
  const steps = apportion(weights, n - 1);
  const out = new Int32Array(k);
  for (let i = 1; i < k; i++) out[i] = out[i - 1]! + steps[i - 1]!;
  return out;
}
