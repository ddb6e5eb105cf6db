/** The computations a widget store needs, as one interface, so the store is tested against it and the app wires the real library. */
import type { Quat } from '../lib/quat/types.ts';
import type { Distribution, SpringSolver } from './url-state.ts';
import type { KeyFields } from './key-fields.ts';

/** A sampled curve in DESIGN.md's flat form: 4N numbers wxyz, and the frame index of each key. */
export interface FlatCurve {
  readonly frames: Float64Array;
  readonly keyIndices: Int32Array;
}

export interface CurveOptions {
  readonly distribution: Distribution;
  readonly ck: number;
  readonly solver: SpringSolver;
  /** A previous solution with the same frame and key counts: the iterative solver's warm start. */
  readonly warm?: FlatCurve;
  /** The keys' times, ω and TCB; with times every method samples N equally spaced times (issue 15). */
  readonly fields?: KeyFields;
  /** Catmull–Rom / Kochanek–Bartels knot spacing exponent without key times (0 uniform). */
  readonly alpha?: number;
}

export interface ComputedCurve {
  readonly curve: FlatCurve;
  /** Report eq. 6.23 with l = 1, c_k = 1, on the returned frames. */
  readonly energy: number;
  /** An iterative solve only: its solver's own energy F at the end, the quantity of `SolveProgress.energy`. */
  readonly objective?: number;
  readonly iterations: number;
  readonly ms: number;
}

export interface SolveProgress {
  readonly iteration: number;
  /** The solver's own energy F (with c_k, and for `paper` its unit-norm penalty), not eq. 6.23 alone. */
  readonly energy: number;
  /** The current iterate, when the worker sends one (throttled). */
  readonly frames?: Float64Array;
  readonly keyIndices?: Int32Array;
}

export interface Engine {
  /** Method names `computeCurve` accepts, in display order. */
  readonly methods: readonly string[];
  /** Methods solved iteratively off the main thread (Spring). */
  readonly iterative: readonly string[];
  /** A closed-form method, synchronously. Throws InputError/RangeError on keys it cannot interpolate. */
  compute(method: string, keys: readonly Quat[], frames: number, opts: CurveOptions): ComputedCurve;
  /**
   * `compute` in steps: `step(count)` samples at least `count` more frames and returns the curve after the
   * last one (null before), the same curve as `compute`'s. Throws as `compute` does, when created or in a step.
   */
  computeSteps(method: string, keys: readonly Quat[], frames: number, opts: CurveOptions): { step(count: number): ComputedCurve | null };
  /**
   * An iterative method in the background. A newer call supersedes older ones: a superseded call
   * resolves to `null` and its progress stops.
   */
  solve(method: string, keys: readonly Quat[], frames: number, opts: CurveOptions, onProgress: (p: SolveProgress) => void): Promise<ComputedCurve | null>;
  /** Report eq. 5.1: V(q_i) for i = 1..N−2. */
  velocity(frames: Float64Array): Float64Array;
  /** Report eq. 6.23 (l = 1, c_k = 1) on the frames normalized, as `ComputedCurve.energy`; NaN for a frame at the origin. */
  energy(frames: Float64Array): number;
  /** Where the keys sit among N frames (report section 6.2). */
  keyIndices(keys: readonly Quat[], frames: number, distribution: Distribution): Int32Array;
  /** Key-frame JSON (DESIGN.md's file format) → unit keys; InputError naming the entry otherwise. */
  parseKeyText(text: string, source: string): Quat[];
  /** Key-frame JSON with its per-key fields (`t`, `omega`, `tcb`); InputError naming key and field otherwise. */
  parseKeyFields(text: string, source: string): { keys: Quat[]; fields?: KeyFields };
  /** Unit keys → key-frame JSON. */
  keysToJson(keys: readonly Quat[]): string;
  /** Frees the worker. */
  dispose(): void;
  /** Frees the worker while no solve is running; the next `solve` starts a new one. */
  release?(): void;
}
