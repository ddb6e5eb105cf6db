/** The discrete tangential curvature κ̃ (report eqs. 6.25, 6.26) and the energy E built from it (eqs. 6.23, 6.24, 6.43). */
import { InputError } from '../quat/errors.ts';
import { checkFrames } from './frames.ts';

/**
 * The parameter width l(q_i) of report eq. 6.23: `one` is l = 1 (eq. 6.43, what the report's Spring uses),
 * `average` the centred average (‖q_i − q_{i−1}‖ + ‖q_i − q_{i+1}‖) / 2 (eq. 6.24).
 */
export type ParameterWidth = 'one' | 'average';

function width(f: Float64Array, o: number, l: ParameterWidth): number {
  if (l === 'one') return 1;
  let dm = 0;
  let dp = 0;
  for (let k = 0; k < 4; k++) {
    const c = f[o + k]!;
    dm += (c - f[o - 4 + k]!) ** 2;
    dp += (c - f[o + 4 + k]!) ** 2;
  }
  return (Math.sqrt(dm) + Math.sqrt(dp)) / 2;
}

/**
 * ‖κ̃(q_i)‖² for the interior frame at offset o: q″ = (q_{i−1} − 2q_i + q_{i+1}) / l² (eq. 6.26) and
 * κ̃ = q″ − (q″·q_i)/(q_i·q_i) q_i (eq. 6.25, the denominator kept since frames need not be unit).
 * With l = average and q_{i−1} = q_i = q_{i+1} the width is 0 and so is the second difference; the curve
 * does not bend there and 0 is returned rather than 0/0.
 */
function kappaSq(f: Float64Array, o: number, l: number): number {
  const qw = f[o]!, qx = f[o + 1]!, qy = f[o + 2]!, qz = f[o + 3]!;
  let aw = f[o - 4]! - 2 * qw + f[o + 4]!;
  let ax = f[o - 3]! - 2 * qx + f[o + 5]!;
  let ay = f[o - 2]! - 2 * qy + f[o + 6]!;
  let az = f[o - 1]! - 2 * qz + f[o + 7]!;
  if (aw === 0 && ax === 0 && ay === 0 && az === 0) return 0;
  const l2 = l * l;
  aw /= l2; ax /= l2; ay /= l2; az /= l2;
  const qq = qw * qw + qx * qx + qy * qy + qz * qz;
  const t = (aw * qw + ax * qx + ay * qy + az * qz) / qq;
  const kw = aw - t * qw, kx = ax - t * qx, ky = ay - t * qy, kz = az - t * qz;
  return kw * kw + kx * kx + ky * ky + kz * kz;
}

function checkWidth(l: ParameterWidth, fn: string): void {
  if (l !== 'one' && l !== 'average') throw new InputError(`${fn}: unknown parameter width "${String(l)}" (one or average)`);
}

function checkNonZero(f: Float64Array, n: number, fn: string): void {
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    if (f[o] === 0 && f[o + 1] === 0 && f[o + 2] === 0 && f[o + 3] === 0) {
      throw new InputError(`${fn}: frame ${i} is the zero quaternion, where κ̃ (eq. 6.25) is undefined`);
    }
  }
}

/**
 * Report eq. 6.25 with q″ of eq. 6.26: ‖κ̃(q_i)‖ for each interior frame; entry j is frame j + 1
 * (j = 0 … N − 3), since q″ needs both neighbours. `l` picks the parameter width (eq. 6.43 or 6.24).
 * With l = 1 the values are per frame step, not per unit parameter.
 */
export function curvature(frames: Float64Array, l: ParameterWidth = 'one'): Float64Array {
  checkWidth(l, 'curvature');
  const n = checkFrames(frames, 3, 'curvature');
  checkNonZero(frames, n, 'curvature');
  const out = new Float64Array(n - 2);
  for (let i = 1; i + 1 < n; i++) {
    const o = 4 * i;
    out[i - 1] = Math.sqrt(kappaSq(frames, o, width(frames, o, l)));
  }
  return out;
}

/** Options of {@link energy}. */
export interface EnergyOptions {
  /** Parameter width l(q_i): `one` (eq. 6.43, default) or `average` (eq. 6.24). */
  l?: ParameterWidth;
  /**
   * Weight c_k on the terms of interior key frames (report 6.3.7, "weighting the curvature at the key
   * frames", c_k ≈ 1.2): the gradient of c_k l(q_k)‖κ̃(q_k)‖² with respect to a neighbour q_{k±1} is exactly
   * the report's weighted gradient term. Needs `keyIndices`; default 1 (no weighting).
   */
  ck?: number;
  /** Frame index of each key (as in a Curve); required when ck ≠ 1. */
  keyIndices?: ArrayLike<number>;
}

/**
 * Report eq. 6.23: E = Σ l(q_i) ‖κ̃(q_i)‖² over the interior frames i = 1 … N − 2 (the report's sum runs
 * over all frames, but q″ of eq. 6.26 needs both neighbours, so the first and last frame contribute
 * nothing). With l = 1 this is the energy the report's Spring minimizes (eq. 6.43, the penalty term of
 * eq. 6.28 excluded); with `ck` the terms of interior key frames are weighted by c_k.
 */
export function energy(frames: Float64Array, opts: EnergyOptions = {}): number {
  const l = opts.l ?? 'one';
  checkWidth(l, 'energy');
  const n = checkFrames(frames, 3, 'energy');
  checkNonZero(frames, n, 'energy');
  const ck = opts.ck ?? 1;
  if (!Number.isFinite(ck)) throw new InputError(`energy: ck = ${ck} must be a finite number`);
  const weight = new Float64Array(n).fill(1);
  if (ck !== 1) {
    if (opts.keyIndices === undefined) throw new InputError('energy: ck needs keyIndices to know which frames are keys');
    for (let k = 0; k < opts.keyIndices.length; k++) {
      const f = opts.keyIndices[k]!;
      if (!Number.isInteger(f) || f < 0 || f >= n) throw new InputError(`energy: keyIndices[${k}] = ${f} is not a frame index`);
      weight[f] = ck;
    }
  }
  let sum = 0;
  for (let i = 1; i + 1 < n; i++) {
    const o = 4 * i;
    const w = width(frames, o, l);
    sum += weight[i]! * w * kappaSq(frames, o, w);
  }
  return sum;
}
