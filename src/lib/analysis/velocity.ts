/** The report's velocity approximation V(q_i) (eq. 5.1), as drawn in its velocity graphs. */
import { checkFrames } from './frames.ts';

/**
 * Report eq. 5.1: V(q_i) = (‖q_i − q_{i−1}‖ + ‖q_i − q_{i+1}‖) / 2 for the interior frames.
 * As in the report (5.2), the first and last frames are omitted: entry j of the result is V at frame j + 1,
 * j = 0 … N − 3. The distance is Euclidean in R⁴, so it is not sign-insensitive: it measures the curve
 * as drawn, which is what the report's graphs show (a chord, ≈ the angle for close unit frames).
 */
export function velocity(frames: Float64Array): Float64Array {
  const n = checkFrames(frames, 3, 'velocity');
  const out = new Float64Array(n - 2);
  let prev = 0;
  {
    const a = frames[0]! - frames[4]!, b = frames[1]! - frames[5]!, c = frames[2]! - frames[6]!, d = frames[3]! - frames[7]!;
    prev = Math.sqrt(a * a + b * b + c * c + d * d);
  }
  for (let i = 1; i + 1 < n; i++) {
    const o = 4 * i;
    const a = frames[o]! - frames[o + 4]!, b = frames[o + 1]! - frames[o + 5]!;
    const c = frames[o + 2]! - frames[o + 6]!, d = frames[o + 3]! - frames[o + 7]!;
    const next = Math.sqrt(a * a + b * b + c * c + d * d);
    out[i - 1] = (prev + next) / 2;
    prev = next;
  }
  return out;
}

/**
 * The per-frame steps that report eq. 5.1 averages: entry i is the chord ‖q_{i+1} − q_i‖ in R⁴ between
 * frames i and i + 1, i = 0 … N − 2 (as drawn, not sign-insensitive). V(q_i) of {@link velocity} is the
 * mean of steps i − 1 and i; the steps themselves show on which side of a key frame the speed changes.
 */
export function frameSteps(frames: Float64Array): Float64Array {
  const n = checkFrames(frames, 2, 'frameSteps');
  const out = new Float64Array(n - 1);
  for (let i = 0; i + 1 < n; i++) {
    const o = 4 * i;
    const a = frames[o + 4]! - frames[o]!, b = frames[o + 5]! - frames[o + 1]!;
    const c = frames[o + 6]! - frames[o + 2]!, d = frames[o + 7]! - frames[o + 3]!;
    out[i] = Math.sqrt(a * a + b * b + c * c + d * d);
  }
  return out;
}
