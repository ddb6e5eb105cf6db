/** One sampler for every interpolation method: validates keys, aligns, distributes frames, fills a Curve. */
import { InputError } from '../quat/errors.ts';
import type { Quat, Vec3 } from '../quat/types.ts';
import { alignHemispheres } from './align.ts';
import { bezierControlPoints, deCasteljauFlat } from './bezier.ts';
import type { Curve } from './curve.ts';
import { distributeFrames, type Distribution } from './distribute.ts';
import { validateKeys } from './keys.ts';
import { lerp, nlerp } from './lerp.ts';
import { slerpFlat } from './slerp.ts';
import { squadControlPoints, squadFlat, type SquadEnds } from './squad.ts';

/** The interpolation methods of report chapter 6 and the second seed that {@link sampleCurve} knows. */
export type InterpMethod = 'lerp' | 'nlerp' | 'slerp' | 'squad' | 'bezier';

/** Every method name, in the order the report introduces them. */
export const INTERP_METHODS: readonly InterpMethod[] = ['lerp', 'nlerp', 'slerp', 'squad', 'bezier'];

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
  /** Squad's end control points (report 6.2.1); default `clamp`. */
  squadEnds?: SquadEnds;
  /** Angular velocity at the first key, space frame, radians per unit h of the first interval (Hermite). */
  omega0?: Vec3;
  /** Angular velocity at the last key, space frame, radians per unit h of the last interval (Hermite). */
  omega1?: Vec3;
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
  lerp: fromTuple(lerp),
  nlerp: fromTuple(nlerp),
  slerp: (keys) => {
    const k = flatten(keys);
    return (out, o, i, h) => slerpFlat(out, o, k, 4 * i, k, 4 * i + 4, h);
  },
  squad: (keys, opts) => {
    const q = flatten(keys);
    const s = flatten(squadControlPoints(keys, opts.squadEnds ?? 'clamp'));
    return (out, o, i, h) => squadFlat(out, o, q, 4 * i, s, 4 * i, h);
  },
  bezier: (keys) => {
    const b = flatten(bezierControlPoints(keys));
    const work = new Float64Array(16);
    return (out, o, i, h) => deCasteljauFlat(out, o, b, 16 * i, 4, h, work);
  },
};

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
