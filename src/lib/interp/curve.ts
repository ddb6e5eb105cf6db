/** The flat curve type every sampler returns: frames as one Float64Array of w, x, y, z, and the key frames' indices. */
import { checkQuatList, describeValue } from '../quat/check.ts';
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';

/**
 * A sampled quaternion curve (DESIGN.md "Data"): frame i is `frames[4i .. 4i + 3]` as w, x, y, z,
 * and key k sits at frame `keyIndices[k]`. Flat so it can be transferred to a worker without copying.
 */
export interface Curve {
  frames: Float64Array;
  keyIndices: Int32Array;
}

/** Throws an InputError unless c is a curve: `frames` a Float64Array of 4N finite numbers, `keyIndices` an Int32Array. */
function checkCurve(c: unknown, fn: string): asserts c is Curve {
  const f = (c as Curve | null)?.frames;
  if (typeof c !== 'object' || c === null || !(f instanceof Float64Array) || f.length % 4 !== 0 || !((c as Curve).keyIndices instanceof Int32Array)) {
    throw new InputError(`${fn}: expected a curve { frames: Float64Array of 4N numbers, keyIndices: Int32Array }, got ${describeValue(c)}`);
  }
  for (let k = 0; k < f.length; k++) if (!Number.isFinite(f[k]!)) throw new InputError(`${fn}: frame ${k >> 2} has a non-finite component`);
}

/** Number of frames N of a curve (its `frames` hold 4N numbers). */
export function frameCount(c: Curve): number {
  checkCurve(c, 'frameCount');
  return c.frames.length >> 2;
}

/** Frame i of a curve as a tuple; throws an InputError naming i when it is not a frame index. */
export function frameAt(c: Curve, i: number): Quat {
  checkCurve(c, 'frameAt');
  const n = frameCount(c);
  if (!Number.isInteger(i) || i < 0 || i >= n) {
    throw new InputError(`frameAt: index ${i} is not a frame of this curve (0 … ${n - 1})`);
  }
  const f = c.frames;
  const o = 4 * i;
  return [f[o]!, f[o + 1]!, f[o + 2]!, f[o + 3]!];
}

/** Every frame of a curve as tuples (cold paths: tests, tables, the CLI). */
export function curveToQuats(c: Curve): Quat[] {
  checkCurve(c, 'curveToQuats');
  const f = c.frames;
  const out: Quat[] = [];
  for (let o = 0; o < f.length; o += 4) out.push([f[o]!, f[o + 1]!, f[o + 2]!, f[o + 3]!]);
  return out;
}

/**
 * Packs tuples into a curve. `keyIndices` must start at 0, end at N − 1 and increase strictly,
 * since every sampler places key 0 first and the last key last; anything else is an InputError.
 */
export function curveFromQuats(qs: readonly Quat[], keyIndices: ArrayLike<number>): Curve {
  checkQuatList(qs, 'curveFromQuats', 'qs');
  if (!(Array.isArray(keyIndices) || ArrayBuffer.isView(keyIndices))) throw new InputError(`curveFromQuats: keyIndices must be an array of frame indices, got ${describeValue(keyIndices)}`);
  Array.from(keyIndices as ArrayLike<unknown>).forEach((k, i) => {
    if (!Number.isInteger(k)) throw new InputError(`curveFromQuats: keyIndices[${i}] is ${describeValue(k)}, not a whole number`);
  });
  const n = qs.length;
  const frames = new Float64Array(4 * n);
  qs.forEach((q, i) => frames.set(q, 4 * i));
  const ki = Int32Array.from(keyIndices);
  for (let k = 0; k < ki.length; k++) {
    const prev = k === 0 ? -1 : ki[k - 1]!;
    if (!(ki[k]! > prev) || ki[k]! >= n) {
      throw new InputError(`curveFromQuats: keyIndices[${k}] = ${ki[k]} must increase strictly within 0 … ${n - 1}`);
    }
  }
  if (ki.length > 0 && (ki[0] !== 0 || ki[ki.length - 1] !== n - 1)) {
    throw new InputError(`curveFromQuats: keyIndices must start at 0 and end at ${n - 1}`);
  }
  return { frames, keyIndices: ki };
}
