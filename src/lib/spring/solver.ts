/**
 * What the two Spring solvers share: their options, their step-function interface, the initial guess
 * (Slerp or Squad through the aligned keys) and the optional deterministic symmetry break.
 */
import { mulberry32 } from '../quat/random.ts';
import { InputError } from '../quat/errors.ts';
import type { Quat, Vec3 } from '../quat/types.ts';
import type { Curve } from '../interp/curve.ts';
import type { Distribution } from '../interp/distribute.ts';
import { equallySpacedTimes, prepareKeys, sampleCurve, sampleCurveAtKeyIndices, validateFrameCount } from '../interp/sample.ts';
import { validateKeyTimes } from '../quat/keyframes.ts';
import type { SpringEnergyOptions } from './problem.ts';

/** Options of both solvers. Those a solver does not use are ignored. */
export interface SpringSolverOptions extends SpringEnergyOptions {
  /** Initial guess (report 6.3.7 "Initialization"): `slerp` (the report's choice, default) or `squad`. */
  readonly initial?: 'slerp' | 'squad';
  /** Frame distribution over the key intervals (report 6.2.1, which Spring uses); default `angle`. */
  readonly distribute?: Distribution;
  /** Flip keys into one hemisphere first (report footnote 7); default true. */
  readonly align?: boolean;
  /** Iteration cap. `fast`: Newton steps (default 100). `paper`: see PaperOptions.schedule. */
  readonly maxIterations?: number;
  /**
   * Stop tolerance. `fast`: stop when the Newton model predicts a decrease below tolerance·F (default
   * 1e-10, i.e. F within about that fraction of the local minimum), or when two successive chord steps'
   * linear rate puts what remains below a tenth of that. `paper`: see PaperOptions.
   */
  readonly tolerance?: number;
  /**
   * Size (radians) of a deterministic, smooth perturbation of the free frames of the initial guess (see
   * `breakSymmetry`); 0 (default) = none.
   *
   * The pendulum A, B, A (report 7.4–7.5): the keys and the Slerp guess lie on one great circle, and
   * reflecting S³ across that circle's plane maps F to itself, so ∇F has no component out of the plane
   * (for the `pendulum` preset, whose keys have y = z = 0, those components are exactly 0.0) and both
   * solvers stay on the arc, as the report observed. What the arc is depends on l: with l = 1 (eq. 6.43)
   * it is a local minimum; `fast` returns it as `converged` (Hessian positive definite) and a symmetry
   * break decays back onto it. With l of eq. 6.24 it is a saddle: without a break `fast` stays on the arc
   * (and ends at its iteration cap), with a break of 0.01 it leaves the plane for a rounded turn
   * of about a ninth of the energy (200 frames). The paper solver behaves alike, only slowly.
   */
  readonly breakSymmetry?: number;
  /** Seed of the symmetry break's directions (mulberry32); default 1. */
  readonly seed?: number;
  /**
   * The frame of each key instead of a frame distribution (issue 15: keys with times sit at their nearest
   * frame): starts at 0, ends at n − 1, increases strictly. `distribute` is then not read.
   */
  readonly keyIndices?: ArrayLike<number>;
  /**
   * Per key: the spatial angular velocity [x, y, z] the curve must have there (radians per unit time), or
   * null. Honoured exactly in its discrete form (see `springConstraints`).
   */
  readonly omega?: readonly (Vec3 | null)[];
  /** The time of one frame, Δt, for `omega` (default 1: one frame is one unit of time). */
  readonly frameTime?: number;
  /**
   * Key times (issue 15): the n frames are equally spaced in time from the first to the last key time,
   * each key at its nearest frame ({@link springFrameTimes}); sets `keyIndices` and `frameTime`.
   */
  readonly times?: readonly number[];
}

/** Why a solver stopped (or `running`). */
export type SolverStatus = 'running' | 'converged' | 'max-iterations' | 'stalled' | 'stationary';

/** The observable state of a solver after a call to `step`. `frames` is the solver's live buffer. */
export interface SolverState {
  /** Current frames (unit for `fast`; for `paper` as the report's iteration leaves them). */
  frames: Float64Array;
  keyIndices: Int32Array;
  /** Iterations done so far (all stages). */
  iteration: number;
  /** F of the solver's own energy on the current frames. */
  energy: number;
  /** Largest absolute gradient component (Riemannian, per frame, for `fast`; Euclidean for `paper`). */
  gradientNorm: number;
  /** Current stage of a multi-step schedule (0-based) and number of stages (1 for `fast`). */
  stage: number;
  stages: number;
  done: boolean;
  status: SolverStatus;
}

/** A Spring solver as a pure step function (STYLE.md habit 9): the worker and the tests drive it. */
export interface SpringSolver {
  readonly state: SolverState;
  /** Runs at most `iterations` more iterations (default: to the end) and returns the state. */
  step(iterations?: number): SolverState;
}

/**
 * The caps that keep every accepted Spring solve to seconds (measured on 2 shared cores): at most
 * MAX_SPRING_FRAMES frames (the `fast` solver converges on 20,000 frames of a preset in about a second);
 * for `paper`, at most MAX_PAPER_WORK frame-iterations Σ frames × iterations over its schedule (one
 * iteration is one O(frames) gradient: 100,000 iterations on 550 frames, the benchmark's run, take about
 * 10 s); for `fast`, at most MAX_FAST_ITERATIONS Newton steps and MAX_FAST_WORK frame-factorizations
 * (each damping try factors the banded Hessian once, O(frames)), after which it stops as `max-iterations`.
 */
export const MAX_SPRING_FRAMES = 20_000;
export const MAX_PAPER_WORK = 60_000_000;
export const MAX_FAST_ITERATIONS = 1000;
export const MAX_FAST_WORK = 500_000;

/** The keys Spring holds fixed: validated, normalized once and aligned (unless `align: false`); n checked against them. */
export function springKeys(keys: readonly Quat[], n: number, opts: SpringSolverOptions): Quat[] {
  const q = prepareKeys(keys, { align: opts.align });
  validateFrameCount(n, q.length);
  if (n > MAX_SPRING_FRAMES) throw new InputError(`frames: ${n} exceeds Spring's cap of ${MAX_SPRING_FRAMES}`);
  return q;
}

/** The aligned, validated keys, the key indices and the initial guess for n frames. */
export function initialCurve(keys: readonly Quat[], n: number, opts: SpringSolverOptions): { keys: Quat[]; curve: Curve } {
  const initial = opts.initial ?? 'slerp';
  if (initial !== 'slerp' && initial !== 'squad') {
    throw new InputError(`Spring option initial must be 'slerp' or 'squad', got ${String(initial)}`);
  }
  const q = springKeys(keys, n, opts);
  const curve = opts.keyIndices
    ? sampleCurveAtKeyIndices(initial, q, validKeyIndices(opts.keyIndices, q.length, n), { align: false })
    : sampleCurve(initial, q, n, { distribute: opts.distribute, align: false });
  // The sampler normalizes its keys again, which can move a key that is unit only to rounding by an
  // ulp; the solvers hold the keys of `prepareKeys(keys)` fixed bit for bit, so write those.
  q.forEach((key, k) => curve.frames.set(key, 4 * curve.keyIndices[k]));
  // A key sequence with a key repeated back to back is allowed; antipodal neighbours are the same
  // rotation, aligned above (unless align: false, when Slerp takes a half great circle).
  for (let i = 0; i < curve.frames.length; i++) {
    if (!Number.isFinite(curve.frames[i])) throw new InputError(`Spring: the ${initial} initial guess is not finite at frame ${i >> 2}`);
  }
  return { keys: q, curve };
}

/**
 * Spring through keys with times (issue 15): n frames at equally spaced times from t_0 to t_last, one frame
 * lasting Δt = (t_last − t_0)/(n − 1), key k at the frame nearest its time, round((t_k − t_0)/Δt). Two keys
 * on one frame is an InputError asking for more frames.
 */
export function springFrameTimes(times: readonly number[], n: number): { times: Float64Array; keyIndices: Int32Array; frameTime: number } {
  const t = validateKeyTimes(times as number[], times.length);
  if (!Number.isInteger(n) || n < t.length) throw new InputError(`frames: ${n} frames cannot hold the ${t.length} key frames`);
  const t0 = t[0]!, t1 = t[t.length - 1]!;
  const dt = (t1 - t0) / (n - 1);
  const keyIndices = Int32Array.from(t, (tk, k) => (k === t.length - 1 ? n - 1 : Math.round((tk - t0) / dt)));
  for (let k = 1; k < t.length; k++) {
    if (!(keyIndices[k]! > keyIndices[k - 1]!)) {
      throw new InputError(`frames: with ${n} frames, key ${k - 1}.t = ${t[k - 1]} and key ${k}.t = ${t[k]} fall on one frame (give more frames)`);
    }
  }
  return { times: equallySpacedTimes(t0, t1, n), keyIndices, frameTime: dt };
}

/** Checks given key indices: one per key, 0 first, n − 1 last, strictly increasing; InputError naming the key. */
export function validKeyIndices(ki: ArrayLike<number>, keyCount: number, n: number): Int32Array {
  if (ki.length !== keyCount) throw new InputError(`Spring keyIndices: ${ki.length} indices for ${keyCount} keys`);
  const out = Int32Array.from(ki);
  for (let k = 0; k < keyCount; k++) {
    if (out[k] !== ki[k] || (k === 0 ? out[k] !== 0 : !(out[k]! > out[k - 1]!)) || out[k]! > n - 1 || (k === keyCount - 1 && out[k] !== n - 1)) {
      throw new InputError(`Spring keyIndices: key ${k} at frame ${ki[k]} (indices must start at 0, end at ${n - 1} and increase strictly)`);
    }
  }
  return out;
}

/** mulberry32, the library's seeded generator (src/lib/quat/random.ts), so the symmetry break is deterministic. */
export { mulberry32 };

/**
 * The symmetry break: every free frame j of key interval k moves as q_j ← normalize(q_j·(1 + δ_j)) with
 * δ_j = size·sin(π u_j)·v_k, u_j ∈ (0, 1) its position in the interval and v_k a seeded random unit
 * 3-vector per interval, so the curve stays smooth, still meets every key, and leaves any plane of symmetry.
 */
export function breakSymmetry(frames: Float64Array, keyIndices: Int32Array, size: number, seed = 1): void {
  if (!Number.isFinite(size) || size < 0) throw new InputError(`Spring option breakSymmetry must be a finite number ≥ 0, got ${size}`);
  if (size === 0) return;
  const rand = mulberry32(seed);
  for (let k = 0; k + 1 < keyIndices.length; k++) {
    let vx = 0, vy = 0, vz = 0, r = 0;
    while (!(r > 1e-3 && r <= 1)) {
      vx = 2 * rand() - 1; vy = 2 * rand() - 1; vz = 2 * rand() - 1;
      r = Math.hypot(vx, vy, vz);
    }
    vx /= r; vy /= r; vz /= r;
    const i0 = keyIndices[k], i1 = keyIndices[k + 1];
    for (let j = i0 + 1; j < i1; j++) {
      const s = size * Math.sin((Math.PI * (j - i0)) / (i1 - i0));
      const o = 4 * j;
      const w = frames[o], x = frames[o + 1], y = frames[o + 2], z = frames[o + 3];
      const u = s * vx, v = s * vy, t = s * vz;
      const nw = w - x * u - y * v - z * t, nx = x + w * u - z * v + y * t;
      const ny = y + z * u + w * v - x * t, nz = z - y * u + x * v + w * t;
      const inv = 1 / Math.hypot(nw, nx, ny, nz);
      frames[o] = nw * inv; frames[o + 1] = nx * inv; frames[o + 2] = ny * inv; frames[o + 3] = nz * inv;
    }
  }
}

/** Max of |v_i|. */
export function maxAbs(v: Float64Array): number {
  let m = 0;
  for (let i = 0; i < v.length; i++) {
    const a = Math.abs(v[i]);
    if (a > m || a !== a) m = a;
  }
  return m;
}

/** Validates a positive integer option. */
export function positiveInteger(name: string, v: number | undefined, dflt: number): number {
  if (v === undefined) return dflt;
  if (!Number.isInteger(v) || v < 1) throw new InputError(`Spring option ${name} must be a whole number ≥ 1, got ${String(v)}`);
  return v;
}

/** Validates a finite, positive number option. */
export function positiveNumber(name: string, v: number | undefined, dflt: number): number {
  if (v === undefined) return dflt;
  if (typeof v !== 'number' || !Number.isFinite(v) || !(v > 0)) throw new InputError(`Spring option ${name} must be a finite number > 0, got ${String(v)}`);
  return v;
}
