/**
 * The Spring problem: N frames, which of them are key frames, and the energy's options, validated once
 * and turned into the flat per-frame arrays the hot loops read.
 */
import { InputError } from '../quat/errors.ts';
import type { SpringConstraints } from './constraints.ts';

/** Options of the Spring energy F (report eqs. 6.23–6.28, 6.40–6.43). */
export interface SpringEnergyOptions {
  /**
   * Parameter width l(q_i): `'one'` is report eq. 6.43 (the report's implementation; the default),
   * `'average'` the centred average of eq. 6.24.
   */
  readonly l?: 'one' | 'average';
  /**
   * Key-frame weight c_k ("considerate neighbours", report 6.3.7), ≥ 0; 1 = none. It multiplies the
   * curvature term l‖κ̃‖² of every interior key frame; see `curvatureWeights`.
   */
  readonly ck?: number;
  /** Penalty c (c_g) of the unit-norm term c·g(q_i)² (report eqs. 6.27, 6.28, 6.41), ≥ 0. Default 0. */
  readonly cg?: number;
  /** Weight c_w of the constant-speed term c_w·w(q_i)² (report eqs. 6.40, 6.41), ≥ 0. Default 0. */
  readonly cw?: number;
}

/** A validated Spring problem on flat arrays. */
export interface SpringProblem {
  /** Number of frames N, key frames included (≥ 2). */
  readonly n: number;
  /** Frame index of each key, strictly increasing, first 0 and last N − 1. */
  readonly keyIndices: Int32Array;
  /**
   * 1 at frames that are not variables of their own: key frames (held fixed, gradient zero there) and, with
   * angular-velocity constraints, the frames they pin or make follow another (`constraints`); 0 elsewhere.
   */
  readonly isKey: Uint8Array;
  /** Angular-velocity constraints at keys (issue 15), or null. */
  readonly constraints: SpringConstraints | null;
  /** Weight of frame i's curvature term: c_k at interior key frames, 1 elsewhere. */
  readonly weight: Float64Array;
  /** True for l of eq. 6.24, false for l = 1 (eq. 6.43). */
  readonly averageWidth: boolean;
  readonly cg: number;
  readonly cw: number;
  readonly ck: number;
}

function nonNegative(name: string, v: number | undefined, dflt: number): number {
  if (v === undefined) return dflt;
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0) {
    throw new InputError(`Spring option ${name} must be a finite number ≥ 0, got ${String(v)}`);
  }
  return v;
}

/**
 * Report 6.3.7, "considerate neighbours": the report multiplies the term 2κ̃(q_{i∓1})·∂κ̃(q_{i∓1})/∂q_i of
 * the gradient at q_i by c_k when q_{i∓1} is a key frame. The gradient is zero at key frames, so the
 * only places where the curvature term of a key frame q_k enters the iteration are the gradients at its
 * neighbours q_{k±1} (and, for l of eq. 6.24, q_{k±1} again through l(q_k)). Multiplying the energy term
 * l(q_k)‖κ̃(q_k)‖² by c_k therefore gives exactly the report's weighted gradient, and makes it the
 * gradient of an energy, which the `fast` solver needs. End frames have no curvature term.
 */
export function curvatureWeights(n: number, keyIndices: Int32Array, ck: number): Float64Array {
  const w = new Float64Array(n).fill(1);
  for (let k = 1; k < keyIndices.length - 1; k++) w[keyIndices[k]] = ck;
  return w;
}

/** Validates key indices and options and builds the problem. Throws InputError naming what is wrong. */
export function createSpringProblem(
  n: number,
  keyIndices: ArrayLike<number>,
  opts: SpringEnergyOptions = {},
  constraints: SpringConstraints | null = null,
): SpringProblem {
  if (!Number.isInteger(n) || n < 2) throw new InputError(`Spring needs at least 2 frames, got ${String(n)}`);
  const m = keyIndices.length;
  if (m < 2) throw new InputError(`Spring needs at least 2 key frames, got ${m}`);
  const ki = Int32Array.from(keyIndices);
  if (ki[0] !== 0 || ki[m - 1] !== n - 1) {
    throw new InputError(`Spring key indices must start at 0 and end at ${n - 1}, got ${ki[0]} … ${ki[m - 1]}`);
  }
  for (let k = 1; k < m; k++) {
    if (!(ki[k] > ki[k - 1])) {
      throw new InputError(`Spring key indices must increase strictly: key ${k} sits at ${ki[k]} after ${ki[k - 1]}`);
    }
  }
  if (opts.l !== undefined && opts.l !== 'one' && opts.l !== 'average') {
    throw new InputError(`Spring option l must be 'one' or 'average', got ${String(opts.l)}`);
  }
  const ck = nonNegative('ck', opts.ck, 1);
  const isKey = new Uint8Array(n);
  for (let k = 0; k < m; k++) isKey[ki[k]] = 1;
  if (constraints) {
    if (constraints.vars.length !== n) throw new InputError(`Spring constraints are for ${constraints.vars.length} frames, not ${n}`);
    for (let j = 0; j < n; j++) if (constraints.vars[j] !== j) isKey[j] = 1;
  }
  return {
    constraints,
    n,
    keyIndices: ki,
    isKey,
    weight: curvatureWeights(n, ki, ck),
    averageWidth: opts.l === 'average',
    cg: nonNegative('cg', opts.cg, 0),
    cw: nonNegative('cw', opts.cw, 0),
    ck,
  };
}
