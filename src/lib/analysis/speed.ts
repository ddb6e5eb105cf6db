/** True angular speed between frames and the curve's arc length on S³. */
import { InputError } from '../quat/errors.ts';
import { checkFrames } from './frames.ts';

/**
 * Rotation angle from frame i to frame i + 1, 2|log(q_i* q_{i+1})| (report cor. 4), for i = 0 … N − 2:
 * entry i belongs to the step between frames i and i + 1. Sign-insensitive (q and −q rotate alike, prop. 18),
 * so it lies in [0, π]; non-unit frames are read as the rotations of their directions. Computed as
 * 2·atan2(|vec(q_i* q_{i+1})|, |scalar(q_i* q_{i+1})|), which is accurate for tiny steps, where acos is not.
 * Divide by the step in h to get radians per unit parameter.
 */
export function angularSpeed(frames: Float64Array): Float64Array {
  const n = checkFrames(frames, 2, 'angularSpeed');
  const out = new Float64Array(n - 1);
  for (let i = 0; i + 1 < n; i++) {
    const o = 4 * i;
    const aw = frames[o]!, ax = -frames[o + 1]!, ay = -frames[o + 2]!, az = -frames[o + 3]!;
    const bw = frames[o + 4]!, bx = frames[o + 5]!, by = frames[o + 6]!, bz = frames[o + 7]!;
    const w = aw * bw - ax * bx - ay * by - az * bz;
    const x = aw * bx + ax * bw + ay * bz - az * by;
    const y = aw * by - ax * bz + ay * bw + az * bx;
    const z = aw * bz + ax * by - ay * bx + az * bw;
    out[i] = 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w));
  }
  return out;
}

/**
 * Length on S³ of the polyline through the frames, each projected onto the unit sphere: the sum of the
 * great-arc angles 2·atan2(‖â − b̂‖, ‖â + b̂‖) between consecutive normalized frames. Not sign-insensitive:
 * it is the length of the curve as drawn (for an aligned curve, half the total angle turned).
 */
export function arcLength(frames: Float64Array): number {
  const n = checkFrames(frames, 1, 'arcLength');
  let sum = 0;
  for (let i = 0; i + 1 < n; i++) {
    const o = 4 * i;
    const na = Math.sqrt(frames[o]! ** 2 + frames[o + 1]! ** 2 + frames[o + 2]! ** 2 + frames[o + 3]! ** 2);
    const nb = Math.sqrt(frames[o + 4]! ** 2 + frames[o + 5]! ** 2 + frames[o + 6]! ** 2 + frames[o + 7]! ** 2);
    if (!(na > 0) || !(nb > 0)) throw new InputError(`arcLength: frame ${na > 0 ? i + 1 : i} is zero and has no direction`);
    let dm = 0;
    let dp = 0;
    for (let k = 0; k < 4; k++) {
      const a = frames[o + k]! / na;
      const b = frames[o + 4 + k]! / nb;
      dm += (a - b) * (a - b);
      dp += (a + b) * (a + b);
    }
    sum += 2 * Math.atan2(Math.sqrt(dm), Math.sqrt(dp));
  }
  return sum;
}

/**
 * Largest rotation angle between corresponding frames of two curves of equal length: the maximum over i of
 * 2|log(a_i* b_i)| (report cor. 4), in radians in [0, π], sign-insensitive as {@link angularSpeed} (q and −q
 * rotate alike, prop. 18) and computed the same accurate way. How far apart two solutions of the same keys
 * are (e.g. Spring with and without a key weight c_k).
 */
export function maxRotationBetween(a: Float64Array, b: Float64Array): number {
  const n = checkFrames(a, 1, 'maxRotationBetween');
  if (checkFrames(b, 1, 'maxRotationBetween') !== n) throw new InputError(`maxRotationBetween: the curves have ${n} and ${b.length >> 2} frames; they must have as many`);
  let apart = 0;
  for (let o = 0; o < 4 * n; o += 4) {
    const aw = a[o]!, ax = -a[o + 1]!, ay = -a[o + 2]!, az = -a[o + 3]!;
    const bw = b[o]!, bx = b[o + 1]!, by = b[o + 2]!, bz = b[o + 3]!;
    const w = aw * bw - ax * bx - ay * by - az * bz;
    const x = aw * bx + ax * bw + ay * bz - az * by;
    const y = aw * by - ax * bz + ay * bw + az * bx;
    const z = aw * bz + ax * by - ay * bx + az * bw;
    apart = Math.max(apart, 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w)));
  }
  return apart;
}
