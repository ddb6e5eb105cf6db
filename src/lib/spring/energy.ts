/**
 * The Spring energy F of report eqs. 6.28 / 6.41 and its exact gradient (eqs. 6.29–6.39, 6.42, 6.45) on
 * flat frame arrays (4N numbers, [w, x, y, z] per frame), allocation-free.
 *
 * Notation, per interior frame i (1 ≤ i ≤ N − 2; the end frames have no second difference):
 *   d_i = q_{i−1} − 2q_i + q_{i+1}          (numerator of q_i″, eq. 6.26)
 *   K_i = ‖d_i − (d_i·q_i / q_i·q_i) q_i‖² = d_i·d_i − (d_i·q_i)² / (q_i·q_i)
 * so κ̃(q_i) = (d_i − …)/l_i² (eq. 6.25) and the curvature term is l_i‖κ̃(q_i)‖² = K_i / l_i³.
 * The gradient below is the report's chain (6.29) with the sub-derivatives 6.30–6.39 collected through
 * u = ∂K/∂d = 2(d − (d·q/q·q) q), which is 2l²κ̃: the same numbers, fewer operations.
 */
import { gatherGradient } from './constraints.ts';
import type { SpringProblem } from './problem.ts';

/** Parameter widths below this are clamped (eq. 6.24 can vanish between coincident frames). */
export const MIN_WIDTH = 1e-12;
/** Chord lengths below this have no direction: their derivative is taken as zero. */
const MIN_CHORD = 1e-300;

/**
 * Report eqs. 6.23/6.24/6.25/6.26 (curvature), 6.27/6.28 (penalty c_g) and 6.40/6.41 (speed term c_w):
 * F = Σ_i c_k,i · l(q_i)‖κ̃(q_i)‖² + c_g Σ_i g(q_i)² + c_w Σ_i w(q_i)²,
 * with c_k,i = c_k at interior key frames and 1 elsewhere (see `curvatureWeights`). Frames need not be
 * unit length (that is what c_g is for). Returns NaN only if the frames contain NaN.
 */
export function springEnergy(problem: SpringProblem, frames: Float64Array): number {
  return springEnergyGradient(problem, frames, null);
}

/**
 * F (as `springEnergy`) and its gradient ∂F/∂q_{i,x} written into `out` (4N), zero at key frames as the
 * report's algorithm sets it. The constant-speed term uses the correct derivative of eq. 6.40,
 * ∂w/∂q_i = (q_i − q_{i−1})/‖q_i − q_{i−1}‖ − (q_i − q_{i+1})/‖q_i − q_{i+1}‖ (the report's eq. 6.42
 * prints + before the second term and omits the terms of w(q_{i±1})); both are included here.
 */
export function springGradient(problem: SpringProblem, frames: Float64Array, out: Float64Array): number {
  return springEnergyGradient(problem, frames, out);
}

function springEnergyGradient(problem: SpringProblem, f: Float64Array, out: Float64Array | null): number {
  const { n, weight, averageWidth, cg, cw, isKey } = problem;
  if (out) out.fill(0, 0, 4 * n);
  let energy = 0;
  const needChords = averageWidth || cw > 0;
  for (let i = 1; i < n - 1; i++) {
    const a0 = 4 * (i - 1), b0 = 4 * i, c0 = 4 * (i + 1);
    const pw = f[a0], px = f[a0 + 1], py = f[a0 + 2], pz = f[a0 + 3];
    const qw = f[b0], qx = f[b0 + 1], qy = f[b0 + 2], qz = f[b0 + 3];
    const rw = f[c0], rx = f[c0 + 1], ry = f[c0 + 2], rz = f[c0 + 3];
    const dw = pw - 2 * qw + rw, dx = px - 2 * qx + rx, dy = py - 2 * qy + ry, dz = pz - 2 * qz + rz;
    const s = qw * qw + qx * qx + qy * qy + qz * qz;
    const a = dw * qw + dx * qx + dy * qy + dz * qz;
    const dd = dw * dw + dx * dx + dy * dy + dz * dz;
    const as = a / s;
    const K = dd - a * as;
    const W = weight[i];

    // Chords q_i − q_{i−1} and q_i − q_{i+1}, their lengths and unit directions (eqs. 6.24, 6.40).
    let r1 = 0, r2 = 0;
    let e1w = 0, e1x = 0, e1y = 0, e1z = 0, e2w = 0, e2x = 0, e2y = 0, e2z = 0;
    if (needChords) {
      e1w = qw - pw; e1x = qx - px; e1y = qy - py; e1z = qz - pz;
      e2w = qw - rw; e2x = qx - rx; e2y = qy - ry; e2z = qz - rz;
      r1 = Math.sqrt(e1w * e1w + e1x * e1x + e1y * e1y + e1z * e1z);
      r2 = Math.sqrt(e2w * e2w + e2x * e2x + e2y * e2y + e2z * e2z);
      const i1 = r1 > MIN_CHORD ? 1 / r1 : 0, i2 = r2 > MIN_CHORD ? 1 / r2 : 0;
      e1w *= i1; e1x *= i1; e1y *= i1; e1z *= i1;
      e2w *= i2; e2x *= i2; e2y *= i2; e2z *= i2;
    }

    // Curvature term W·K·l^{-3}: l = 1 (eq. 6.43) or the centred average (eq. 6.24).
    let Lf = 1, dLdl = 0;
    if (averageWidth) {
      const lRaw = 0.5 * (r1 + r2);
      const l = lRaw > MIN_WIDTH ? lRaw : MIN_WIDTH;
      Lf = 1 / (l * l * l);
      dLdl = lRaw > MIN_WIDTH ? -3 * Lf / l : 0;
    }
    energy += W * K * Lf;

    let w = 0;
    if (cw > 0) {
      w = r1 - r2;
      energy += cw * w * w;
    }

    if (!out) continue;
    // ∂K/∂q_{i±1} = u and ∂K/∂q_i = −2u − 2(a/s) d + 2(a/s)² q, with u = 2(d − (a/s) q).
    const uw = 2 * (dw - as * qw), ux = 2 * (dx - as * qx), uy = 2 * (dy - as * qy), uz = 2 * (dz - as * qz);
    const as2 = 2 * as * as;
    const kq = W * Lf;
    let gpw = kq * uw, gpx = kq * ux, gpy = kq * uy, gpz = kq * uz;
    let grw = gpw, grx = gpx, gry = gpy, grz = gpz;
    let gqw = kq * (-2 * uw - 2 * as * dw + as2 * qw);
    let gqx = kq * (-2 * ux - 2 * as * dx + as2 * qx);
    let gqy = kq * (-2 * uy - 2 * as * dy + as2 * qy);
    let gqz = kq * (-2 * uz - 2 * as * dz + as2 * qz);
    if (averageWidth && dLdl !== 0) {
      // K · ∂(l^{-3}) with ∂l/∂q_{i−1} = −e1/2, ∂l/∂q_i = (e1 + e2)/2, ∂l/∂q_{i+1} = −e2/2 (eqs. 6.31–6.33).
      const c = 0.5 * W * K * dLdl;
      gpw -= c * e1w; gpx -= c * e1x; gpy -= c * e1y; gpz -= c * e1z;
      grw -= c * e2w; grx -= c * e2x; gry -= c * e2y; grz -= c * e2z;
      gqw += c * (e1w + e2w); gqx += c * (e1x + e2x); gqy += c * (e1y + e2y); gqz += c * (e1z + e2z);
    }
    if (cw > 0) {
      // 2c_w w ∂w with ∂w/∂q_{i−1} = −e1, ∂w/∂q_i = e1 − e2, ∂w/∂q_{i+1} = e2.
      const c = 2 * cw * w;
      gpw -= c * e1w; gpx -= c * e1x; gpy -= c * e1y; gpz -= c * e1z;
      grw += c * e2w; grx += c * e2x; gry += c * e2y; grz += c * e2z;
      gqw += c * (e1w - e2w); gqx += c * (e1x - e2x); gqy += c * (e1y - e2y); gqz += c * (e1z - e2z);
    }
    out[a0] += gpw; out[a0 + 1] += gpx; out[a0 + 2] += gpy; out[a0 + 3] += gpz;
    out[b0] += gqw; out[b0 + 1] += gqx; out[b0 + 2] += gqy; out[b0 + 3] += gqz;
    out[c0] += grw; out[c0 + 1] += grx; out[c0 + 2] += gry; out[c0 + 3] += grz;
  }

  if (cg > 0) {
    // c_g g(q_i)², g = q·q − 1 (eq. 6.27); ∂(g²)/∂q = 2g · 2q (eq. 6.30).
    for (let i = 0; i < n; i++) {
      const o = 4 * i;
      const qw = f[o], qx = f[o + 1], qy = f[o + 2], qz = f[o + 3];
      const g = qw * qw + qx * qx + qy * qy + qz * qz - 1;
      energy += cg * g * g;
      if (out) {
        const c = 4 * cg * g;
        out[o] += c * qw; out[o + 1] += c * qx; out[o + 2] += c * qy; out[o + 3] += c * qz;
      }
    }
  }

  if (out) {
    // Angular-velocity constraints (issue 15): a frame q_j = T_j q_r passes its gradient on to q_r.
    if (problem.constraints) gatherGradient(problem.constraints, out);
    // The report's algorithm: "We set the gradient to zero in all key frames."
    for (let i = 0; i < n; i++) {
      if (isKey[i]) {
        const o = 4 * i;
        out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 0;
      }
    }
  }
  return energy;
}
