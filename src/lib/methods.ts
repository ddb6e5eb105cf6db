/**
 * The one dispatcher over every interpolation method, Spring included, used by the command line, the
 * worker and the widgets: a method name, keys and a frame count in; a curve, its energy, iteration count
 * and time out.
 */
import { energy } from './analysis/curvature.ts';
import type { Curve } from './interp/curve.ts';
import { INTERP_METHODS, isInterpMethod, sampleCurve, type InterpMethod, type SampleOptions } from './interp/sample.ts';
import { InputError } from './quat/errors.ts';
import type { Quat } from './quat/types.ts';
import { createSpringSolver, type SpringOptions } from './spring/create.ts';
import type { SolverStatus } from './spring/solver.ts';

/** Every method: the closed-form ones of the interpolation layer, and Spring (report 6.3.7). */
export type Method = InterpMethod | 'spring';

/** Every method name, in the report's order, Spring last. */
export const METHODS: readonly Method[] = [...INTERP_METHODS, 'spring'];

/** True when s names a method of {@link METHODS}. */
export function isMethod(s: string): s is Method {
  return s === 'spring' || isInterpMethod(s);
}

/** Options of every method; each reads the ones it needs. */
export type MethodOptions = SampleOptions & SpringOptions;

/** What {@link computeCurve} returns. */
export interface MethodResult {
  curve: Curve;
  /**
   * Report eq. 6.23 with l = 1 (eq. 6.43) and c_k = 1 on the returned frames, the measure every method is
   * compared by; null only when a frame is the zero quaternion (raw Lerp through the origin).
   */
  energy: number | null;
  /** Iterations of an iterative method (Spring); 0 for closed-form ones. */
  iterations: number;
  /** Wall time of the computation in ms. */
  ms: number;
  /** Why Spring stopped; absent for closed-form methods. */
  status?: SolverStatus;
}

/** Milliseconds from the host's monotonic clock (performance.now in browsers, workers and Node); Date.now otherwise. */
const perf = (globalThis as { performance?: { now(): number } }).performance;
const now = (): number => (perf ? perf.now() : Date.now());

/** Eq. 6.23 with l = 1, c_k = 1 on the frames (see MethodResult.energy). */
export function comparisonEnergy(frames: Float64Array): number | null {
  if (frames.length < 12) return 0;
  for (let o = 0; o < frames.length; o += 4) {
    if (frames[o] === 0 && frames[o + 1] === 0 && frames[o + 2] === 0 && frames[o + 3] === 0) return null;
  }
  return energy(frames, { l: 'one' });
}

/**
 * Spring (report 6.3.7) over n frames, key frames included: the `fast` solver by default, or the
 * report's `paper` gradient descent with `solver: 'paper'`. Returned frames are unit (projected at the
 * end if the paper solver ran without projection). Throws InputError for bad keys or options.
 */
export function spring(keys: readonly Quat[], n: number, opts: SpringOptions = {}): MethodResult {
  const t0 = now();
  const solver = createSpringSolver(keys, n, opts);
  const state = solver.step();
  const frames = Float64Array.from(state.frames);
  for (let i = 0; i < frames.length; i += 4) {
    const r = Math.hypot(frames[i], frames[i + 1], frames[i + 2], frames[i + 3]);
    if (r !== 1) for (let c = 0; c < 4; c++) frames[i + c] /= r;
  }
  // Key frames exactly as the solver holds them (unit keys; the division above is skipped for them).
  for (const k of state.keyIndices) frames.set(state.frames.subarray(4 * k, 4 * k + 4), 4 * k);
  const ms = now() - t0;
  const curve: Curve = { frames, keyIndices: Int32Array.from(state.keyIndices) };
  return { curve, energy: comparisonEnergy(frames), iterations: state.iteration, ms, status: state.status };
}

/** Any method by name over n frames (key frames included). Throws InputError on an unknown name or bad input. */
export function computeCurve(method: Method, keys: readonly Quat[], n: number, opts: MethodOptions = {}): MethodResult {
  if (method === 'spring') return spring(keys, n, opts);
  if (!isInterpMethod(method)) throw new InputError(`method: unknown method "${String(method)}" (one of ${METHODS.join(', ')})`);
  const t0 = now();
  const curve = sampleCurve(method, keys, n, opts);
  const ms = now() - t0;
  return { curve, energy: comparisonEnergy(curve.frames), iterations: 0, ms };
}

/** Parses a comma-separated method list ("slerp,squad,spring"); InputError naming an unknown or empty entry. */
export function parseMethodList(s: string): Method[] {
  if (typeof s !== 'string') throw new InputError(`methods: expected a comma-separated list of method names, got ${typeof s}`);
  const names = s.split(',').map((t) => t.trim());
  return names.map((name, i) => {
    if (name === '') throw new InputError(`methods: entry ${i} of "${s}" is empty`);
    if (!isMethod(name)) throw new InputError(`methods: unknown method "${name}" (one of ${METHODS.join(', ')})`);
    return name;
  });
}
