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

/** The interpolation methods of report chapter 6 and the second seed that {@link sampleCurve} knows. */
export type InterpMethod = 'lineuler' | 'linmat' | 'lerp' | 'nlerp' | 'slerp' | 'squad' | 'bezier' | 'hermite';

/** Every method name, in the order the report introduces them. */
export const INTERP_METHODS: readonly InterpMethod[] = ['lineuler', 'linmat', 'lerp', 'nlerp', 'slerp', 'squad', 'bezier', 'hermite'];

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
}

/** Writes the frame of interval i at parameter h ∈ [0, 1) to out[o..o+3]. */
export type SegmentFn = (out: Float64Array, o: number, i: number, h: number) => void;

/** Builds a method's segment function once per curve from the validated (and possibly aligned) keys. */
export type PrepareFn = (keys: readonly Quat[], opts: SampleOptions) => SegmentFn;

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
  hermite: (keys, opts) => {
    const p = hermitePoints(keys);
    const v = hermiteTangents(keys, hermiteAngularVelocities(keys, opts.omega0, opts.omega1), opts.hermite ?? 'exact');
    return (out, o, i, h) => out.set(hermiteLog(p[i]!, v[i]!, p[i + 1]!, v[i + 1]!, h), o);
  },
};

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
  const prepare = PREPARE[method];
  if (prepare === undefined || !Object.hasOwn(PREPARE, method)) {
    throw new InputError(`method: unknown interpolation method "${String(method)}" (one of ${INTERP_METHODS.join(', ')})`);
  }
  const q = prepareKeys(keys, opts);
  validateFrameCount(n, q.length);
  const keyIndices = distributeFrames(q, n, opts.distribute ?? 'angle');
  const seg = prepare(q, opts);
  const frames = new Float64Array(4 * n);
  for (let i = 0; i + 1 < q.length; i++) {
    const start = keyIndices[i]!;
    const steps = keyIndices[i + 1]! - start;
    for (let j = 0; j < steps; j++) seg(frames, 4 * (start + j), i, j / steps);
  }
  q.forEach((key, k) => frames.set(key, 4 * keyIndices[k]!));
  return { frames, keyIndices };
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
