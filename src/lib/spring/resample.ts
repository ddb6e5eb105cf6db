/**
 * Resampling a Spring curve to more frames between the steps of the report's multi-step algorithm
 * (report 6.3.7, "Multi-step minimization": each step's result is the next step's initial guess).
 */
import { slerpFlat } from '../interp/slerp.ts';

/**
 * Resamples the coarse curve (frames `coarse`, key indices `coarseKeys`) at the fine key indices
 * `fineKeys` (same key count). Fine frame j of key interval k sits at the fraction u = (j − K_k)/(K_{k+1} − K_k)
 * of that interval; the coarse curve is read at the same fraction of its own interval k, i.e. at the
 * fractional coarse index x = C_k + u·(C_{k+1} − C_k), by Slerp between the two coarse frames around x
 * (normalized first: the report's iteration may leave frames off the unit sphere). So the parameter of
 * each key interval is kept, key frames are copied bit for bit, and the result is unit.
 */
export function resampleCurve(
  coarse: Float64Array,
  coarseKeys: Int32Array,
  fineKeys: Int32Array,
  out: Float64Array,
): Float64Array {
  const nc = coarse.length >> 2;
  const unit = new Float64Array(4 * nc);
  for (let i = 0; i < nc; i++) {
    const o = 4 * i;
    const r = Math.hypot(coarse[o], coarse[o + 1], coarse[o + 2], coarse[o + 3]);
    for (let c = 0; c < 4; c++) unit[o + c] = coarse[o + c] / r;
  }
  for (let k = 0; k + 1 < fineKeys.length; k++) {
    const f0 = fineKeys[k], f1 = fineKeys[k + 1];
    const c0 = coarseKeys[k], c1 = coarseKeys[k + 1];
    for (let j = f0; j < f1; j++) {
      const x = c0 + ((j - f0) / (f1 - f0)) * (c1 - c0);
      const i = Math.min(Math.floor(x), c1 - 1);
      slerpFlat(out, 4 * j, unit, 4 * i, unit, 4 * (i + 1), x - i);
    }
  }
  for (let k = 0; k < fineKeys.length; k++) {
    const src = 4 * coarseKeys[k], dst = 4 * fineKeys[k];
    for (let c = 0; c < 4; c++) out[dst + c] = coarse[src + c];
  }
  return out;
}
