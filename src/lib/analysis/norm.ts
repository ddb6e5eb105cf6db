/** How far each frame is from the unit sphere H₁ (report 5.3: curves that "dip below the surface"). */
import { checkFrames } from './frames.ts';

/** ‖q_i‖ − 1 for every frame (negative inside the sphere, as raw Lerp between keys). */
export function unitNormDeviation(frames: Float64Array): Float64Array {
  const n = checkFrames(frames, 1, 'unitNormDeviation');
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    out[i] = Math.hypot(frames[o]!, frames[o + 1]!, frames[o + 2]!, frames[o + 3]!) - 1;
  }
  return out;
}

/** max |‖q_i‖ − 1| over all frames. */
export function maxUnitNormDeviation(frames: Float64Array): number {
  let worst = 0;
  for (const d of unitNormDeviation(frames)) worst = Math.max(worst, Math.abs(d));
  return worst;
}
