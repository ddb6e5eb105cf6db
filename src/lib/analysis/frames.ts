/** Checks shared by the analysis functions: a flat frame array of whole, finite quaternions, enough of them. */
import { InputError } from '../quat/errors.ts';

/** Number of frames in `frames` after checking it holds whole finite quaternions, at least `min` of them. */
export function checkFrames(frames: Float64Array, min: number, fn: string): number {
  if (!(frames instanceof Float64Array) || frames.length % 4 !== 0) {
    throw new InputError(`${fn}: frames must be a Float64Array of 4N numbers (w, x, y, z per frame)`);
  }
  const n = frames.length >> 2;
  if (n < min) throw new InputError(`${fn}: needs at least ${min} frames, got ${n}`);
  for (let k = 0; k < frames.length; k++) {
    if (!Number.isFinite(frames[k]!)) throw new InputError(`${fn}: frame ${k >> 2} has a non-finite component`);
  }
  return n;
}
