/** One sampler for every interpolation method: validates keys, aligns, distributes frames, fills a Curve. */
import type { EulerOrder } from '../quat/euler.ts';
import { InputError } from '../quat/errors.ts';
import { quatToMatrix } from '../quat/matrix.ts';
import type { Quat, Vec3 } from '../quat/types.ts';
import { alignHemispheres } from './align.ts';
import { bezierControlPoints, deCasteljauFlat } from './bezier.ts';
import type { Curve } from './curve.ts';
import { distributeFrames, type Distribution } from './distribute.ts';
import { hermiteAngularVelocities, hermiteLog, hermitePoints, hermiteTangents, type HermiteVariant } from './hermite.ts';
import { validateKeys } from './keys.ts';
import { lerp, nlerp } from './lerp.ts';
import { keysToEuler, linEulerQuat } from './lineuler.ts';
import { linMatDefect, linMatQuat, linMatRaw } from './linmat.ts';
import { slerpArc, slerpArcAt } from './slerp.ts';
import { squadArcs, squadArcsAt, squadControlPoints, type SquadEnds } from './squad.ts';
import { alphaGrid, CUBIC_RANGE_WORK, cubicSlerpRange, kbControlPoints, validateTcb, type Tcb } from './kochanek-bartels.ts';
import { fitRotationSpline, rotationSplineAt, rotationSplineDerivatives } from './rotation-spline.ts';
import { validateKeyTimes, validatePerKeyTriples } from '../quat/keyframes.ts';

/** The interpolation methods of report chapter 6 and the second seed that {@link sampleCurve} knows. */
export type InterpMethod =
  | 'lineuler' | 'linmat' | 'lerp' | 'nlerp' | 'slerp' | 'squad' | 'bezier' | 'hermite'
  | 'catmull-rom' | 'kochanek-bartels' | 'rotation-spline';

/**
 * Every method name, in the order the report introduces them, then the rotation splines beyond the report
 * (issue 15): `splines`' Catmull–Rom-like and Kochanek–Bartels-like splines and scipy's RotationSpline.
 */
export const INTERP_METHODS: readonly InterpMethod[] = [
  'lineuler', 'linmat', 'lerp', 'nlerp', 'slerp', 'squad', 'bezier', 'hermite',
  'catmull-rom', 'kochanek-bartels', 'rotation-spline',
];

/** True when s names a method of {@link INTERP_METHODS}. */
export function isInterpMethod(s: string): s is InterpMethod {
  return (INTERP_METHODS as readonly string[]).includes(s);
}

/**
 * The most frames a sampler produces (32 MB of Float64Array). Chosen so that the benchmark's 1e6-sample runs
 * fit and a mistyped `--frames` cannot exhaust memory.
 */
export const MAX_FRAMES = 1_000_000;

/** Options shared by every method; each method reads the ones it needs and ignores the rest. */
export interface SampleOptions {
  /** Frame distribution over the intervals (report 6.2); default `angle`. */
  distribute?: Distribution;
  /** Flip q_{i+1} when q_i·q_{i+1} < 0 before interpolating (report footnote 7); default true. */
  align?: boolean;
  /** Euler order for LinEuler (DESIGN.md naming); default `xyz`, the report's. */
  order?: EulerOrder;
  /** Squad's end control points (report 6.2.1); default `clamp`. */
  squadEnds?: SquadEnds;
  /** Angular velocity at the first key, space frame, radians per unit h of the first interval (Hermite). */
  omega0?: Vec3;
  /** Angular velocity at the last key, space frame, radians per unit h of the last interval (Hermite). */
  omega1?: Vec3;
  /** Hermite's log-space tangents: `exact` (seed 3.5, default) or Hanotaux–Peroche's `naive` ones. */
  hermite?: HermiteVariant;
  /**
   * Key times t_k, strictly increasing (issue 15). With them every closed-form method is a function of
   * time: {@link sampleCurve} samples n equally spaced times from t_0 to t_last (ends included), `at` samples
   * the given times instead, and key k is at frame keyIndices[k] when a sample falls on t_k (else −1).
   */
  times?: readonly number[];
  /** Sample times (with `times`): each within [t_0, t_last], any order; the frame count is at.length. */
  at?: readonly number[];
  /**
   * Per key: the spatial angular velocity [x, y, z] the curve must have there, radians per unit time (one
   * frame is one unit of time when the keys carry no times), or null. Read by Hermite and Spring.
   */
  omega?: readonly (Vec3 | null)[];
  /** Per key: Kochanek–Bartels [tension, continuity, bias], or null for [0, 0, 0]. Read by `kochanek-bartels`. */
  tcb?: readonly (Tcb | null)[];
  /**
   * Catmull–Rom / Kochanek–Bartels parameterization without key times: knot spacing (rotation angle)^α, so 0
   * uniform (default), 0.5 centripetal, 1 chordal (`splines`' `alpha`). Giving it together with `times` is an
   * InputError, as in `splines`.
   */
  alpha?: number;
}

/**
 * Writes the frame of interval i at parameter h ∈ [0, 1) to out[o..o+3]. A method may add `range`, which
 * writes `count` frames of interval i at h = h0 + j·dh (j = 0 … count − 1) from out[o] on: the same curve,
 * faster for dense sampling.
 */
export type SegmentFn = ((out: Float64Array, o: number, i: number, h: number) => void) & {
  range?: (out: Float64Array, o: number, i: number, h0: number, dh: number, count: number) => void;
};

/**
 * Builds a method's segment function once per curve from the validated (and possibly aligned) keys and the
 * knot times of the keys ({@link knotGrid}); only the methods whose shape or speed depends on time read them.
 */
export type PrepareFn = (keys: readonly Quat[], opts: SampleOptions, grid: Float64Array) => SegmentFn;

function flatten(qs: readonly Quat[]): Float64Array {
  const f = new Float64Array(4 * qs.length);
  qs.forEach((q, i) => f.set(q, 4 * i));
  return f;
}

function fromTuple(fn: (q0: Quat, q1: Quat, h: number) => Quat): PrepareFn {
  return (keys) => (out, o, i, h) => out.set(fn(keys[i]!, keys[i + 1]!, h), o);
}

const PREPARE: Record<InterpMethod, PrepareFn> = {
  lineuler: (keys, opts) => {
    const order = opts.order ?? 'xyz';
    const e = keysToEuler(keys, order);
    return (out, o, i, h) => out.set(linEulerQuat(e[i]!, e[i + 1]!, keys[i]!, keys[i + 1]!, h, order), o);
  },
  linmat: (keys) => {
    const m = keys.map(quatToMatrix);
    return (out, o, i, h) => out.set(linMatQuat(m[i]!, m[i + 1]!, keys[i]!, keys[i + 1]!, h), o);
  },
  lerp: fromTuple(lerp),
  nlerp: fromTuple(nlerp),
  // Slerp and Squad build each interval's great circles once (slerpArc) and evaluate them per frame: the
  // same numbers as slerpFlat / squadFlat, without a dot product, square root and atan2 per frame and arc.
  slerp: (keys) => {
    const k = flatten(keys);
    const arc = new Float64Array(9);
    let at = -1;
    return (out, o, i, h) => {
      if (i !== at) slerpArc(arc, 0, k, 4 * i, k, 4 * i + 4);
      at = i;
      slerpArcAt(out, o, arc, 0, h);
    };
  },
  squad: (keys, opts) => {
    const q = flatten(keys);
    const s = flatten(squadControlPoints(keys, opts.squadEnds ?? 'clamp'));
    const arcs = new Float64Array(18);
    let at = -1;
    return (out, o, i, h) => {
      if (i !== at) squadArcs(arcs, 0, q, 4 * i, s, 4 * i);
      at = i;
      squadArcsAt(out, o, arcs, 0, h);
    };
  },
  bezier: (keys) => {
    const b = flatten(bezierControlPoints(keys));
    const work = new Float64Array(16);
    return (out, o, i, h) => deCasteljauFlat(out, o, b, 16 * i, 4, h, work);
  },
  hermite: (keys, opts, grid) => {
    const p = hermitePoints(keys);
    const { incoming, outgoing } = hermiteKeyTangents(keys, grid, opts);
    return (out, o, i, h) => out.set(hermiteLog(p[i]!, outgoing[i]!, p[i + 1]!, incoming[i + 1]!, h), o);
  },
  // De Casteljau with Slerp on the control quaternions of `splines.quaternion.KochanekBartels`.
  'catmull-rom': (keys, _opts, grid) => deCasteljauSegments(kbControlPoints(keys, grid)),
  'kochanek-bartels': (keys, opts, grid) => deCasteljauSegments(kbControlPoints(keys, grid, validateTcb(opts.tcb, keys.length))),
  'rotation-spline': (keys, _opts, grid) => {
    const s = fitRotationSpline(keys, grid);
    return (out, o, i, h) => rotationSplineAt(s, i, h * (grid[i + 1]! - grid[i]!), out, o);
  },
};

/** The segment function of cubic Bézier segments on S³, 16 numbers (4 control quaternions) per interval. */
function deCasteljauSegments(b: Float64Array): SegmentFn {
  const work = new Float64Array(16);
  const seg: SegmentFn = (out, o, i, h) => deCasteljauFlat(out, o, b, 16 * i, 4, h, work);
  const rangeWork = new Float64Array(CUBIC_RANGE_WORK);
  seg.range = (out, o, i, h0, dh, count) => cubicSlerpRange(out, o, b, 16 * i, h0, dh, count, rangeWork);
  return seg;
}

/**
 * The knot time of each key a method's segments are built on: the key times when given; otherwise the
 * `alpha` grid of {@link alphaGrid} for Catmull–Rom and Kochanek–Bartels (uniform 0, 1, 2, … by default), and
 * for every other method the frame index of the key (one frame is one unit of time, so Hermite's ω and
 * the rotation spline's derivatives are per frame), or the key's index when there are no frames
 * (`keyIndices` null, {@link createInterpCurve}). `alpha` together with key times is an InputError.
 */
export function knotGrid(method: InterpMethod, keys: readonly Quat[], keyIndices: ArrayLike<number> | null, opts: SampleOptions): Float64Array {
  const spline = method === 'catmull-rom' || method === 'kochanek-bartels';
  if (opts.alpha !== undefined && opts.times !== undefined && spline) {
    throw new InputError('alpha: the keys carry times, which fix the parameterization (give alpha or times, not both)');
  }
  if (opts.times !== undefined) return Float64Array.from(validateKeyTimes(opts.times as number[], keys.length));
  if (spline) return alphaGrid(keys, opts.alpha ?? 0);
  const g = new Float64Array(keys.length);
  for (let k = 0; k < keys.length; k++) g[k] = keyIndices ? keyIndices[k]! : k;
  return g;
}

/**
 * Hermite's log-space tangents at each key, incoming (end of interval k − 1) and outgoing (start of
 * interval k), per unit h of that interval. A key with a prescribed `omega[k]` (radians per unit time)
 * gets ω·Δt of each adjacent interval (Δt from the knot grid: key times, or frames), so the curve has
 * exactly that angular velocity at the key from both sides; every other key keeps the default of
 * {@link hermiteAngularVelocities} (the Squad-like central difference ω_k = vec log(q_{k+1} q_{k−1}⁻¹), one-sided
 * at the ends, or `omega0`/`omega1`) per unit h on both sides, exactly as without `omega`.
 */
export function hermiteKeyTangents(keys: readonly Quat[], grid: Float64Array, opts: SampleOptions): { incoming: Vec3[]; outgoing: Vec3[] } {
  const variant = opts.hermite ?? 'exact';
  const om = opts.omega === undefined ? [] : validateOmega(opts.omega, keys.length);
  const n = keys.length - 1;
  if (om[0] && opts.omega0) throw new InputError('omega: key 0 has an omega and omega0 is given too (give one)');
  if (om[n] && opts.omega1) throw new InputError(`omega: key ${n} has an omega and omega1 is given too (give one)`);
  const v = hermiteTangents(keys, hermiteAngularVelocities(keys, opts.omega0, opts.omega1), variant);
  const incoming = v.slice(), outgoing = v.slice();
  om.forEach((w, k) => {
    if (!w) return;
    const u = hermiteTangents([keys[k]!], [w], variant)[0]!;
    const scale = (s: number): Vec3 => [u[0] * s, u[1] * s, u[2] * s];
    if (k > 0) incoming[k] = scale(grid[k]! - grid[k - 1]!);
    if (k < n) outgoing[k] = scale(grid[k + 1]! - grid[k]!);
  });
  return { incoming, outgoing };
}

/** Checks per-key angular velocities: null or three finite numbers; InputError naming the key and field. */
export function validateOmega(omega: readonly (Vec3 | null | undefined)[], keyCount: number): (Vec3 | null)[] {
  return validatePerKeyTriples(omega, keyCount, 'omega', '[x, y, z]');
}

/**
 * Calls fn(frame, interval, h) for every frame of a curve with these keyIndices: interval i covers frames
 * keyIndices[i] … keyIndices[i+1] − 1 at h = j / steps_i; the last frame is interval K − 2 at h = 1.
 */
export function forEachFrame(keyIndices: Int32Array, fn: (frame: number, interval: number, h: number) => void): void {
  const last = keyIndices.length - 1;
  for (let i = 0; i < last; i++) {
    const start = keyIndices[i]!;
    const steps = keyIndices[i + 1]! - start;
    for (let j = 0; j < steps; j++) fn(start + j, i, j / steps);
  }
  fn(keyIndices[last]!, last - 1, 1);
}

/** Checks n against the key count and {@link MAX_FRAMES}; throws an InputError naming the bound. */
export function validateFrameCount(n: number, keyCount: number): void {
  if (!Number.isInteger(n)) throw new InputError(`frames: ${n} is not a whole number`);
  if (n < keyCount) throw new InputError(`frames: ${n} is fewer than the ${keyCount} key frames`);
  if (n > MAX_FRAMES) throw new InputError(`frames: ${n} exceeds the cap of ${MAX_FRAMES}`);
}

/** The keys a method actually interpolates: validated, normalized and (unless `align: false`) aligned. */
export function prepareKeys(keys: readonly Quat[], opts: SampleOptions = {}): Quat[] {
  const valid = validateKeys(keys);
  return opts.align === false ? valid : alignHemispheres(valid);
}

/**
 * Samples `method` over the keys into n frames (key frames included, DESIGN.md): keys are validated and
 * normalized, aligned unless `align: false`, placed by {@link distributeFrames}; interval i is evaluated at
 * h = j / steps_i for j = 0 … steps_i − 1, and key k is written at frame keyIndices[k] exactly as the
 * (aligned) key, so every method meets its key frames. Raw Lerp is returned as computed (not unit).
 */
export function sampleCurve(method: InterpMethod, keys: readonly Quat[], n: number, opts: SampleOptions = {}): Curve {
  const s = createCurveSampler(method, keys, n, opts);
  s.fill(Infinity);
  return s.curve;
}

/**
 * {@link sampleCurve} (with `times` or `at`, {@link sampleCurveTimed}'s frames) written into the caller's
 * `out`, a Float64Array of exactly 4 numbers per frame, which becomes the result's `frames`: for loops that
 * sample the same number of frames again and again without a new array each time (what `slerpFlat` and the
 * batch kernels do with their `out`). The frames are bit for bit those of a `sampleCurve` call. Throws
 * InputError when `out` is not a Float64Array of that length (nothing is written then).
 */
export function sampleCurveInto(out: Float64Array, method: InterpMethod, keys: readonly Quat[], n: number, opts: SampleOptions = {}): Curve {
  if (!(out instanceof Float64Array)) throw new InputError(`out: expected a Float64Array, got ${out === null ? 'null' : typeof out}`);
  const s = createCurveSampler(method, keys, n, opts, out);
  s.fill(Infinity);
  return s.curve;
}

/** The frames array of a sampler: a new one, or the caller's `into` after checking it holds exactly m frames. */
function frameBuffer(m: number, into: Float64Array | undefined): Float64Array {
  if (into === undefined) return new Float64Array(4 * m);
  if (into.length !== 4 * m) throw new InputError(`out: has ${into.length} numbers; ${m} frames need ${4 * m}`);
  return into;
}

/**
 * {@link sampleCurve} (or, with `times` or `at`, {@link sampleCurveTimed}) a run of frames at a time, for
 * callers that must not hold a thread for the whole curve (the widgets: 5000 frames of LinMat). Keys are
 * validated, aligned and placed, and the method's segments built, when the sampler is created; `fill(count)`
 * then writes at least `count` more frames (a method's `range` run of one interval is never split, every
 * other method is evaluated frame by frame, so the frames are exactly those of one call) and returns true
 * once every frame is written, the keys exactly as in {@link sampleCurve}.
 */
export interface CurveSampler {
  /** The curve being filled: `frames` is complete once `fill` returned true; `keyIndices` is final from the start. */
  readonly curve: Curve;
  /** With key times: the time of each frame (see {@link sampleCurveTimed}). */
  readonly times?: Float64Array;
  /** With key times: each sample's interval. */
  readonly interval?: Int32Array;
  /** Frames written so far, of `curve.frames.length / 4`. */
  readonly written: number;
  fill(count: number): boolean;
}

export function createCurveSampler(method: InterpMethod, keys: readonly Quat[], n: number, opts: SampleOptions = {}, into?: Float64Array): CurveSampler {
  if (opts.times !== undefined || opts.at !== undefined) return timedSampler(method, keys, n, opts, into);
  const prepare = preparer(method);
  const q = prepareKeys(keys, opts);
  validateFrameCount(n, q.length);
  const keyIndices = distributeFrames(q, n, opts.distribute ?? 'angle');
  return samplerAtKeyIndices(prepare(q, opts, knotGrid(method, q, keyIndices, opts)), q, keyIndices, into);
}

function preparer(method: InterpMethod): PrepareFn {
  const prepare = PREPARE[method];
  if (prepare === undefined || !Object.hasOwn(PREPARE, method)) {
    throw new InputError(`method: unknown interpolation method "${String(method)}" (one of ${INTERP_METHODS.join(', ')})`);
  }
  return prepare;
}

/**
 * A sampler over runs of frames: run r covers frames start(r) … start(r) + count(r) − 1 of one interval;
 * `write(r, j0, j1)` writes its frames j0 … j1 − 1 (all of them, j0 = 0, when `whole(r)`: a `range` run).
 * `finish` writes what must be exact at the end (the keys).
 */
function runSampler(
  frames: Float64Array,
  runs: number,
  count: (r: number) => number,
  whole: (r: number) => boolean,
  write: (r: number, j0: number, j1: number) => void,
  finish: () => void,
): Pick<CurveSampler, 'written' | 'fill'> {
  let r = 0, j = 0, written = 0, complete = false;
  return {
    get written() {
      return written;
    },
    fill(budget) {
      let left = budget;
      while (r < runs && left > 0) {
        const c = count(r);
        const j1 = whole(r) ? c : Math.min(c, j + Math.max(1, Math.ceil(Math.min(left, c))));
        if (j1 > j) write(r, j, j1);
        written += j1 - j;
        left -= j1 - j;
        j = j1;
        if (j >= c) {
          r++;
          j = 0;
        }
      }
      if (r >= runs && !complete) {
        complete = true;
        finish();
        written = frames.length >> 2;
      }
      return complete;
    },
  };
}

/** Frames at h = j / steps_i of each interval (keyIndices given), then the keys written exactly. */
function samplerAtKeyIndices(seg: SegmentFn, q: readonly Quat[], keyIndices: Int32Array, into?: Float64Array): CurveSampler {
  const frames = frameBuffer(keyIndices[keyIndices.length - 1]! + 1, into);
  const steps = (i: number): number => keyIndices[i + 1]! - keyIndices[i]!;
  const run = runSampler(
    frames,
    q.length - 1,
    steps,
    () => seg.range !== undefined,
    (i, j0, j1) => {
      const start = keyIndices[i]!, st = steps(i);
      if (seg.range) seg.range(frames, 4 * start, i, 0, 1 / st, st);
      else for (let j = j0; j < j1; j++) seg(frames, 4 * (start + j), i, j / st);
    },
    () => q.forEach((key, k) => frames.set(key, 4 * keyIndices[k]!)),
  );
  return { curve: { frames, keyIndices }, get written() { return run.written; }, fill: run.fill };
}

/** Fills a curve with frames at h = j / steps_i of each interval (keyIndices given) and writes the keys exactly. */
function sampleAtKeyIndices(seg: SegmentFn, q: readonly Quat[], keyIndices: Int32Array): Curve {
  const s = samplerAtKeyIndices(seg, q, keyIndices);
  s.fill(Infinity);
  return s.curve;
}

/**
 * {@link sampleCurve} at given key indices instead of a frame distribution (Spring's initial guess when the
 * keys carry times and sit at their nearest frames). keyIndices must start at 0 and increase strictly.
 */
export function sampleCurveAtKeyIndices(method: InterpMethod, keys: readonly Quat[], keyIndices: Int32Array, opts: SampleOptions = {}): Curve {
  const q = prepareKeys(keys, opts);
  return sampleAtKeyIndices(preparer(method)(q, opts, knotGrid(method, q, keyIndices, { ...opts, times: undefined })), q, keyIndices);
}

/**
 * n equally spaced times from t0 to t1, both ends exact: t0 + (t1 − t0)·j/(n − 1). Issue 15: what
 * `--frames N` samples when the keys carry times.
 */
export function equallySpacedTimes(t0: number, t1: number, n: number): Float64Array {
  const out = new Float64Array(n);
  const span = t1 - t0;
  for (let j = 0; j < n; j++) out[j] = j === n - 1 ? t1 : t0 + (span * j) / (n - 1);
  return out;
}

/** The tolerance within which a sample time counts as a key time: 1e-12 of the times' magnitude. */
export function timeTolerance(t0: number, t1: number): number {
  return 1e-12 * Math.max(Math.abs(t0), Math.abs(t1), t1 - t0);
}

/**
 * Where each key time falls among sample times (sorted or not): the first sample within
 * {@link timeTolerance} of t_k, whose time is then set to t_k exactly, or −1 when none does.
 */
export function matchKeyTimes(grid: ArrayLike<number>, samples: Float64Array): Int32Array {
  const K = grid.length;
  const tol = timeTolerance(grid[0]!, grid[K - 1]!);
  const out = new Int32Array(K).fill(-1);
  const n = samples.length;
  const sorted = samples.every((t, j) => j === 0 || t >= samples[j - 1]!);
  for (let k = 0; k < K; k++) {
    const t = grid[k]!;
    let j = -1;
    if (sorted) {
      // First sample ≥ t − tol.
      let lo = 0, hi = n;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (samples[mid]! < t - tol) lo = mid + 1;
        else hi = mid;
      }
      if (lo < n && Math.abs(samples[lo]! - t) <= tol) j = lo;
    } else {
      for (let s = 0; s < n; s++) if (Math.abs(samples[s]! - t) <= tol) { j = s; break; }
    }
    if (j >= 0) {
      samples[j] = t;
      out[k] = j;
    }
  }
  return out;
}

/** Largest interval index i ≤ K − 2 with grid[i] ≤ t (t within [grid_0, grid_last]), by bisection from `hint`. */
export function intervalOf(grid: Float64Array, t: number, hint = 0): number {
  const last = grid.length - 2;
  let i = hint >= 0 && hint <= last ? hint : 0;
  if (grid[i]! <= t && (i === last || t < grid[i + 1]!)) return i;
  let lo = 0, hi = last;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (grid[mid]! <= t) lo = mid;
    else hi = mid - 1;
  }
  i = lo;
  return i;
}

/** Checks sample times against the knot range; InputError naming the entry. */
function validateSampleTimes(at: readonly number[], t0: number, t1: number): Float64Array {
  if (!Array.isArray(at) || at.length === 0) throw new InputError('at: expected a non-empty array of times');
  if (at.length > MAX_FRAMES) throw new InputError(`at: ${at.length} times exceed the cap of ${MAX_FRAMES}`);
  const tol = timeTolerance(t0, t1);
  return Float64Array.from(at, (t, j) => {
    if (typeof t !== 'number' || !Number.isFinite(t)) throw new InputError(`at[${j}] is ${String(t)}, not a finite time`);
    if (t < t0 - tol || t > t1 + tol) throw new InputError(`at[${j}] = ${t} is outside the key times [${t0}, ${t1}]`);
    return Math.min(t1, Math.max(t0, t));
  });
}

/** A curve sampled at times, with those times (issue 15). */
export interface TimedCurveSample {
  curve: Curve;
  times: Float64Array;
  /** The interval of each sample and its h ∈ [0, 1] there (for derivatives). */
  interval: Int32Array;
}

/**
 * Issue 15, key times: `method` as a function of time through keys at `opts.times`, sampled at n equally
 * spaced times from t_0 to t_last (ends included) or at `opts.at` (then n is not used). Sample j in interval
 * i (t_i ≤ t < t_{i+1}; the last key time belongs to the last interval) is the segment at h = (t − t_i)/(t_{i+1} − t_i).
 * keyIndices[k] is the sample at t_k (that sample is the key exactly, and its time is t_k), or −1 when no
 * sample falls on t_k. `at` without key times is an InputError.
 */
export function sampleCurveTimed(method: InterpMethod, keys: readonly Quat[], n: number, opts: SampleOptions = {}): TimedCurveSample {
  const s = timedSampler(method, keys, n, opts);
  s.fill(Infinity);
  return { curve: s.curve, times: s.times!, interval: s.interval! };
}

/** {@link sampleCurveTimed} as a {@link CurveSampler}: one run per interval's samples. */
function timedSampler(method: InterpMethod, keys: readonly Quat[], n: number, opts: SampleOptions, into?: Float64Array): CurveSampler {
  if (typeof opts !== 'object' || opts === null) throw new InputError(`options: expected an object with "times", got ${String(opts)}`);
  if (opts.times === undefined) throw new InputError('at: sampling at given times needs key times ("t" on every key)');
  const prepare = preparer(method);
  const q = prepareKeys(keys, opts);
  const grid = knotGrid(method, q, null, opts);
  const K = q.length;
  const t0 = grid[0]!, t1 = grid[K - 1]!;
  let times: Float64Array;
  if (opts.at !== undefined) times = validateSampleTimes(opts.at, t0, t1);
  else {
    if (!Number.isInteger(n) || n < 2) throw new InputError(`frames: ${n} must be a whole number ≥ 2 to span the key times`);
    if (n > MAX_FRAMES) throw new InputError(`frames: ${n} exceeds the cap of ${MAX_FRAMES}`);
    times = equallySpacedTimes(t0, t1, n);
  }
  const keyIndices = matchKeyTimes(grid, times);
  const seg = prepare(q, opts, grid);
  const m = times.length;
  const frames = frameBuffer(m, into);
  const interval = new Int32Array(m);
  let i = 0;
  for (let j = 0; j < m; j++) {
    const t = times[j]!;
    i = intervalOf(grid, t, i);
    interval[j] = i;
  }
  // Runs: the samples of one interval, consecutive in the sample order.
  const runStart: number[] = [];
  for (let j = 0; j < m; j++) if (j === 0 || interval[j] !== interval[j - 1]) runStart.push(j);
  runStart.push(m);
  // Equally spaced times: one `range` call per run.
  const ranged = (r: number): boolean => seg.range !== undefined && opts.at === undefined && runStart[r + 1]! - runStart[r]! > 1;
  const run = runSampler(
    frames,
    runStart.length - 1,
    (r) => runStart[r + 1]! - runStart[r]!,
    ranged,
    (r, j0, j1) => {
      const j = runStart[r]!, e = runStart[r + 1]!;
      const iv = interval[j]!;
      const span = grid[iv + 1]! - grid[iv]!;
      if (ranged(r)) seg.range!(frames, 4 * j, iv, (times[j]! - grid[iv]!) / span, (times[j + 1]! - times[j]!) / span, e - j);
      else for (let s = j + j0; s < j + j1; s++) seg(frames, 4 * s, iv, (times[s]! - grid[iv]!) / span);
    },
    () =>
      q.forEach((key, k) => {
        if (keyIndices[k]! >= 0) frames.set(key, 4 * keyIndices[k]!);
      }),
  );
  return { curve: { frames, keyIndices }, times, interval, get written() { return run.written; }, fill: run.fill };
}

/** A method as a function of time (issue 15): evaluate at any t in [t0, t1]. */
export interface TimedCurve {
  /** The rotation at time t ∈ [t0, t1] (InputError outside, or for a non-finite t). */
  evaluate(t: number): Quat;
  /** The rotations at times ts (4 numbers each, w x y z) into `out` (allocated when absent), returned. */
  evaluateMany(ts: ArrayLike<number>, out?: Float64Array): Float64Array;
  /** The first and last key time. */
  readonly t0: number;
  readonly t1: number;
  /** The knot time of each key. */
  readonly knots: Float64Array;
  /** rotation-spline only: the spatial angular velocity at t, radians per unit time. */
  angularVelocity?(t: number): Vec3;
  /** rotation-spline only: the spatial angular acceleration at t, radians per unit time squared. */
  angularAcceleration?(t: number): Vec3;
}

/**
 * A closed-form method through the keys as a function of time: key k at `opts.times[k]`, or without key
 * times at the method's own knots ({@link knotGrid} with no frames: key k at t = k, or the `alpha` grid of
 * Catmull–Rom and Kochanek–Bartels). evaluate(t) at a key time returns that key exactly.
 */
export function createInterpCurve(method: InterpMethod, keys: readonly Quat[], opts: SampleOptions = {}): TimedCurve {
  const prepare = preparer(method);
  const q = prepareKeys(keys, opts);
  const grid = knotGrid(method, q, null, opts);
  const seg = prepare(q, opts, grid);
  const K = q.length;
  const t0 = grid[0]!, t1 = grid[K - 1]!;
  let hint = 0;
  const tol = timeTolerance(t0, t1);
  /** t within [t0, t1] (a time within the tolerance outside is taken as the end), its interval in `hint`. */
  const check = (t: number): number => {
    if (typeof t !== 'number' || !Number.isFinite(t)) throw new InputError(`t: ${String(t)} is not a finite time`);
    if (t < t0 - tol || t > t1 + tol) throw new InputError(`t: ${t} is outside the key times [${t0}, ${t1}]`);
    const c = t < t0 ? t0 : t > t1 ? t1 : t;
    hint = intervalOf(grid, c, hint);
    return c;
  };
  const one = new Float64Array(4);
  const into = (time: number, out: Float64Array, o: number): void => {
    const t = check(time);
    const i = hint;
    if (t === grid[i]) out.set(q[i]!, o);
    else if (t === t1) out.set(q[K - 1]!, o);
    else seg(out, o, i, (t - grid[i]!) / (grid[i + 1]! - grid[i]!));
  };
  const curve: TimedCurve = {
    t0,
    t1,
    knots: grid,
    evaluate(t) {
      into(t, one, 0);
      return [one[0]!, one[1]!, one[2]!, one[3]!];
    },
    evaluateMany(ts, out) {
      const m = ts.length;
      const res = out ?? new Float64Array(4 * m);
      if (res.length < 4 * m) throw new RangeError(`evaluateMany: out holds ${res.length >> 2} rotations, ${m} needed`);
      for (let j = 0; j < m; j++) into(ts[j]!, res, 4 * j);
      return res;
    },
  };
  if (method === 'rotation-spline') {
    const s = fitRotationSpline(q, grid);
    const w = new Float64Array(3), a = new Float64Array(3);
    const at = (time: number): void => {
      const t = check(time);
      rotationSplineDerivatives(s, hint, t - grid[hint]!, w, a, 0);
    };
    curve.angularVelocity = (t) => (at(t), [w[0]!, w[1]!, w[2]!]);
    curve.angularAcceleration = (t) => (at(t), [a[0]!, a[1]!, a[2]!]);
  }
  return curve;
}

/**
 * scipy RotationSpline's angular velocity and acceleration (space frame, radians per unit time and per
 * unit time squared) at every frame of a rotation-spline curve, 3 numbers per frame: at the key times when
 * the keys carry them (`times`), else with one frame as one unit of time. Frames are those of
 * {@link sampleCurve} / {@link sampleCurveTimed} with the same keys and options.
 */
export function rotationSplineRates(
  keys: readonly Quat[],
  opts: SampleOptions,
  sample: { keyIndices: Int32Array; times?: Float64Array; interval?: Int32Array },
): { angularVelocity: Float64Array; angularAcceleration: Float64Array } {
  const q = prepareKeys(keys, opts);
  const timed = sample.times !== undefined;
  const grid = knotGrid('rotation-spline', q, timed ? null : sample.keyIndices, opts);
  const s = fitRotationSpline(q, grid);
  const m = timed ? sample.times!.length : sample.keyIndices[sample.keyIndices.length - 1]! + 1;
  const w = new Float64Array(3 * m), a = new Float64Array(3 * m);
  let i = 0;
  for (let j = 0; j < m; j++) {
    const t = timed ? sample.times![j]! : j;
    i = sample.interval ? sample.interval[j]! : intervalOf(grid, t, i);
    rotationSplineDerivatives(s, i, t - grid[i]!, w, a, 3 * j);
  }
  return { angularVelocity: w, angularAcceleration: a };
}

/** A LinMat curve with what its raw matrices are besides rotations, one number per frame. */
export interface LinMatSample {
  /** The rotational parts (nearest rotations) as a curve, exactly `sampleCurve('linmat', …)`. */
  curve: Curve;
  /** det M(h) of the raw eq. 6.2 matrix at each frame (1 at the keys). */
  determinant: Float64Array;
  /** max |M(h)ᵀM(h) − I| entry at each frame (0 at the keys up to rounding). */
  orthonormality: Float64Array;
}

/** Report 6.1.2: LinMat sampled like {@link sampleCurve}, keeping the raw matrices' determinant and orthonormality error. */
export function sampleLinMat(keys: readonly Quat[], n: number, opts: SampleOptions = {}): LinMatSample {
  const curve = sampleCurve('linmat', keys, n, opts);
  const m = prepareKeys(keys, opts).map(quatToMatrix);
  const det = new Float64Array(n);
  const ortho = new Float64Array(n);
  forEachFrame(curve.keyIndices, (f, i, h) => {
    const d = linMatDefect(linMatRaw(m[i]!, m[i + 1]!, h));
    det[f] = d.determinant;
    ortho[f] = d.orthonormality;
  });
  return { curve, determinant: det, orthonormality: ortho };
}
