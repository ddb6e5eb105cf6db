/** A numerical C¹ check: the jump between the one-sided derivatives of a sampled curve at each interior key. */
import { InputError } from '../quat/errors.ts';
import type { Curve } from '../interp/curve.ts';
import { checkFrames } from './frames.ts';

/** One-sided derivatives at an interior key and the size of their difference. */
export interface KeyJump {
  /** Index k of the key (1 … K − 2). */
  key: number;
  /** Its frame index. */
  frame: number;
  /** dq/dh from the left, per unit parameter h of the interval before the key. */
  left: [number, number, number, number];
  /** dq/dh from the right, per unit h of the interval after the key. */
  right: [number, number, number, number];
  /** ‖right − left‖ (R⁴). */
  jump: number;
  /** jump / max(‖left‖, ‖right‖), 0 when both vanish. */
  relative: number;
}

/**
 * One-sided derivatives dq/dh at every interior key of a sampled curve, h ∈ [0, 1] on each interval
 * (the parameter of the report's definitions, so Squad's C¹ of prop. 30 shows as a jump → 0 and Slerp's
 * kinks as a jump that stays). Second-order one-sided differences, (±3q_f ∓ 4q_{f∓1} ± q_{f∓2}) / (2Δh),
 * are used where the interval has at least two steps (error O(Δh²)), first-order ones otherwise.
 * Frames are compared as stored, so the curve must not flip sign at a key (samplers keep aligned keys).
 */
export function keyDerivativeJumps(curve: Curve): KeyJump[] {
  if (typeof curve !== 'object' || curve === null || !(curve.keyIndices instanceof Int32Array)) {
    throw new InputError('keyDerivativeJumps: expected a curve { frames: Float64Array, keyIndices: Int32Array }');
  }
  const f = curve.frames;
  const n = checkFrames(f, 2, 'keyDerivativeJumps');
  const ki = curve.keyIndices;
  const out: KeyJump[] = [];
  for (let k = 1; k + 1 < ki.length; k++) {
    const c = ki[k]!;
    const a = ki[k - 1]!;
    const b = ki[k + 1]!;
    if (!(a < c && c < b && b < n)) throw new InputError(`keyDerivativeJumps: keyIndices around key ${k} are not increasing frame indices`);
    const left: [number, number, number, number] = [0, 0, 0, 0];
    const right: [number, number, number, number] = [0, 0, 0, 0];
    const sl = c - a;
    const sr = b - c;
    for (let j = 0; j < 4; j++) {
      const q = f[4 * c + j]!;
      left[j] = sl >= 2 ? ((3 * q - 4 * f[4 * (c - 1) + j]! + f[4 * (c - 2) + j]!) * sl) / 2 : (q - f[4 * (c - 1) + j]!) * sl;
      right[j] = sr >= 2 ? ((-3 * q + 4 * f[4 * (c + 1) + j]! - f[4 * (c + 2) + j]!) * sr) / 2 : (f[4 * (c + 1) + j]! - q) * sr;
    }
    const jump = Math.hypot(right[0] - left[0], right[1] - left[1], right[2] - left[2], right[3] - left[3]);
    const scale = Math.max(Math.hypot(...left), Math.hypot(...right));
    out.push({ key: k, frame: c, left, right, jump, relative: scale > 0 ? jump / scale : 0 });
  }
  return out;
}
