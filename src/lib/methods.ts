/**
 * The one dispatcher over every interpolation method, Spring included, used by the command line, the
 * worker and the widgets: a method name, keys and a frame count in; a curve, its energy, iteration count
 * and time out.
 */
import { energy } from './analysis/curvature.ts';
import type { Curve } from './interp/curve.ts';
import {
  createCurveSampler,
  createInterpCurve,
  INTERP_METHODS,
  intervalOf,
  isInterpMethod,
  rotationSplineRates,
  timeTolerance,
  type InterpMethod,
  type SampleOptions,
  type TimedCurve,
} from './interp/sample.ts';
import { slerpFlat } from './interp/slerp.ts';
import { InputError } from './quat/errors.ts';
import type { Quat } from './quat/types.ts';
import { createSpringSolver, type SpringOptions } from './spring/create.ts';
import { springFrameTimes } from './spring/solver.ts';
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
export type MethodOptions = SampleOptions &
  SpringOptions & {
    /** rotation-spline: also return `angularVelocity` and `angularAcceleration` (other methods ignore it). */
    derivatives?: boolean;
  };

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
  /**
   * With key times (`times`): the time of each frame (issue 15). keyIndices[k] is then the frame at key k's
   * time, or −1 when no frame falls on it; Spring places each key at its nearest frame (see {@link computeCurve}).
   */
  times?: Float64Array;
  /** rotation-spline with `derivatives`: the spatial angular velocity per frame (3 numbers), radians per unit time. */
  angularVelocity?: Float64Array;
  /** rotation-spline with `derivatives`: the spatial angular acceleration per frame (3 numbers), radians per unit time². */
  angularAcceleration?: Float64Array;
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
  // The solver is not stepped again, so its buffer is the result (a warm re-solve from it finds the
  // fast solver's last Hessian factor by this array: see FastOptions.warm).
  const frames = state.frames;
  const ki = state.keyIndices;
  const keyFrames = new Float64Array(4 * ki.length);
  for (let k = 0; k < ki.length; k++) keyFrames.set(frames.subarray(4 * ki[k], 4 * ki[k] + 4), 4 * k);
  for (let i = 0; i < frames.length; i += 4) {
    const w = frames[i], x = frames[i + 1], y = frames[i + 2], z = frames[i + 3];
    const r = Math.sqrt(w * w + x * x + y * y + z * z);
    if (r !== 1) {
      frames[i] = w / r; frames[i + 1] = x / r; frames[i + 2] = y / r; frames[i + 3] = z / r;
    }
  }
  // Key frames exactly as the solver holds them (unit keys; the division above may move them by an ulp).
  for (let k = 0; k < ki.length; k++) frames.set(keyFrames.subarray(4 * k, 4 * k + 4), 4 * ki[k]);
  const ms = now() - t0;
  const curve: Curve = { frames, keyIndices: Int32Array.from(state.keyIndices) };
  return { curve, energy: comparisonEnergy(frames), iterations: state.iteration, ms, status: state.status };
}

/**
 * Any method by name over n frames (key frames included). Throws InputError on an unknown name or bad input.
 * With key times (`opts.times`) the closed-form methods are sampled at n equally spaced times from the first
 * to the last key time, or at `opts.at` (see {@link sampleCurveTimed}), and the result carries `times`;
 * Spring is solved on n frames at equally spaced times with each key at its nearest frame
 * ({@link springFrameTimes}; `at` does not apply to Spring: use {@link createCurve}). `derivatives` adds the
 * rotation spline's angular velocity and acceleration.
 */
export function computeCurve(method: Method, keys: readonly Quat[], n: number, opts: MethodOptions = {}): MethodResult {
  if (method === 'spring') {
    if (opts.at !== undefined) throw new InputError('at: Spring is solved on equally spaced frames, not at given times (use frames, or createCurve to evaluate between them)');
    if (opts.times === undefined) return spring(keys, n, opts);
    const r = spring(keys, n, opts);
    return { ...r, times: springFrameTimes(opts.times, n).times };
  }
  if (!isInterpMethod(method)) throw new InputError(`method: unknown method "${String(method)}" (one of ${METHODS.join(', ')})`);
  return computeCurveInSteps(method, keys, n, opts).step(Infinity)!;
}

/** A closed-form {@link computeCurve} done a run of frames at a time (see {@link computeCurveInSteps}). */
export interface CurveSteps {
  /** Frames in the curve. */
  readonly frames: number;
  /**
   * Samples at least `count` more frames (see {@link CurveSampler.fill}); returns the result once every frame
   * is sampled (energy and derivatives computed then), null before.
   */
  step(count: number): MethodResult | null;
}

/**
 * {@link computeCurve} of a closed-form method split into steps, so a caller on a thread that must stay
 * responsive (the widgets: 5000 frames × every method) samples a bounded run of frames per task. The keys
 * are checked and the method's segments built here (InputError as from computeCurve); the frames, energy
 * and `ms` (sampling time summed over the steps) are exactly computeCurve's.
 */
export function computeCurveInSteps(method: Method, keys: readonly Quat[], n: number, opts: MethodOptions = {}): CurveSteps {
  if (method === 'spring' || !isInterpMethod(method)) throw new InputError(`method: unknown closed-form method "${String(method)}" (one of ${INTERP_METHODS.join(', ')})`);
  let t0 = now();
  const timed = opts.times !== undefined || opts.at !== undefined;
  const s = createCurveSampler(method, keys, n, opts);
  let ms = now() - t0;
  let result: MethodResult | null = null;
  return {
    frames: s.curve.frames.length >> 2,
    step(count) {
      if (result) return result;
      t0 = now();
      if (!s.fill(count)) {
        ms += now() - t0;
        return null;
      }
      const r: MethodResult = { curve: s.curve, energy: 0, iterations: 0, ms: 0, ...(timed ? { times: s.times } : {}) };
      if (method === 'rotation-spline' && opts.derivatives) {
        Object.assign(r, rotationSplineRates(keys, opts, timed ? { keyIndices: s.curve.keyIndices, times: s.times, interval: s.interval } : { keyIndices: s.curve.keyIndices }));
      }
      r.ms = ms + now() - t0;
      r.energy = comparisonEnergy(r.curve.frames);
      result = r;
      return r;
    },
  };
}

/**
 * Any method as a function of time (issue 15): `evaluate(t)` for t in [t0, t1] and `evaluateMany` for a batch.
 * Closed-form methods are evaluated exactly at any t ({@link createInterpCurve}; without key times key k
 * sits at t = k, or at the `alpha` knots for Catmull–Rom and Kochanek–Bartels). Spring is not closed-form:
 * it is solved on `frames` frames ({@link computeCurve}; required) and evaluate(t) is the Slerp between the two
 * frames around t, with frame j at time times[j] (with key times) or at t = j (one frame, one unit of time).
 */
export function createCurve(method: Method, keys: readonly Quat[], opts: MethodOptions & { frames?: number } = {}): TimedCurve {
  if (method !== 'spring') {
    if (!isInterpMethod(method)) throw new InputError(`method: unknown method "${String(method)}" (one of ${METHODS.join(', ')})`);
    return createInterpCurve(method, keys, opts);
  }
  if (opts.frames === undefined) throw new InputError('frames: Spring is solved on frames; createCurve needs opts.frames');
  const r = computeCurve('spring', keys, opts.frames, { ...opts, at: undefined });
  const f = r.curve.frames;
  const m = f.length >> 2;
  const times = r.times ?? Float64Array.from({ length: m }, (_, j) => j);
  const t0 = times[0]!, t1 = times[m - 1]!;
  const knots = Float64Array.from(r.curve.keyIndices, (j) => times[j]!);
  const tol = timeTolerance(t0, t1);
  let hint = 0;
  const into = (t: number, out: Float64Array, o: number): void => {
    if (typeof t !== 'number' || !Number.isFinite(t)) throw new InputError(`t: ${String(t)} is not a finite time`);
    if (t < t0 - tol || t > t1 + tol) throw new InputError(`t: ${t} is outside the key times [${t0}, ${t1}]`);
    const c = Math.min(t1, Math.max(t0, t));
    hint = intervalOf(times, c, hint);
    slerpFlat(out, o, f, 4 * hint, f, 4 * hint + 4, Math.min(1, (c - times[hint]!) / (times[hint + 1]! - times[hint]!)));
  };
  const one = new Float64Array(4);
  return {
    t0,
    t1,
    knots,
    evaluate(t) {
      into(t, one, 0);
      return [one[0]!, one[1]!, one[2]!, one[3]!];
    },
    evaluateMany(ts, out) {
      const res = out ?? new Float64Array(4 * ts.length);
      if (res.length < 4 * ts.length) throw new RangeError(`evaluateMany: out holds ${res.length >> 2} rotations, ${ts.length} needed`);
      for (let j = 0; j < ts.length; j++) into(ts[j]!, res, 4 * j);
      return res;
    },
  };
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
