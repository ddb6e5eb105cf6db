/**
 * The Spring energy restricted to unit quaternions, in tangent coordinates: its exact Riemannian gradient
 * and block-banded Riemannian Hessian, assembled in O(N) for the `fast` solver's Newton steps.
 *
 * Each free frame moves as q_i ← normalize(q_i + B_i δ_i), where the columns of B_i are q_i·i, q_i·j,
 * q_i·k (an orthonormal basis of the tangent space at q_i; key frames have δ = 0). This retraction agrees
 * with the geodesic to second order, so the Hessian of δ ↦ F(normalize(q + Bδ)) at δ = 0 is
 *   Bᵀ ∇²F̃ B − diag((q_i · ∇_i F̃) I₃)
 * for any function F̃ that equals F on the sphere. On unit frames the curvature term of eqs. 6.23/6.25 is
 * W·(d·d − (d·q)²)·l^{-3} and the unit-norm penalty g of eq. 6.27 is identically zero, so F̃ drops the
 * q·q denominators and the penalty: a polynomial in the frames for l = 1, easy to differentiate twice.
 * Frame i's terms involve q_{i−1}, q_i, q_{i+1}, so the Hessian couples frames at most two apart:
 * 3×3 blocks, half-bandwidth 8 in the 3N tangent coordinates.
 */
import type { BandMatrix } from './banded.ts';
import { enforceConstraints } from './constraints.ts';
import { MIN_WIDTH } from './energy.ts';
import type { SpringProblem } from './problem.ts';

/** Half-bandwidth of the tangent Hessian: frames two apart, three coordinates each. */
export const TANGENT_BANDWIDTH = 8;

/** Chord lengths below this contribute no derivative (see energy.ts). */
const MIN_CHORD = 1e-300;

// Scratch, reused by every call (hot path): projected 9-vectors and the local 9×9 block.
const gh = new Float64Array(9); // B̂ᵀγ, γ = ∂(d·q) = (q, d − 2q, q)
const kh = new Float64Array(9); // B̂ᵀ∇K
const h1 = new Float64Array(9); // B̂ᵀ(−e1, e1, 0)
const h2 = new Float64Array(9); // B̂ᵀ(0, e2, −e2)
const H = new Float64Array(81);

/** Writes Bᵀv (3 numbers) at out[o..o+2] for the frame q = f[qo..qo+3] and the 4-vector v. */
function project(f: Float64Array, qo: number, vw: number, vx: number, vy: number, vz: number, out: Float64Array, o: number): void {
  const w = f[qo], x = f[qo + 1], y = f[qo + 2], z = f[qo + 3];
  // q·i = (−x, w, z, −y), q·j = (−y, −z, w, x), q·k = (−z, y, −x, w).
  out[o] = -x * vw + w * vx + z * vy - y * vz;
  out[o + 1] = -y * vw - z * vx + w * vy + x * vz;
  out[o + 2] = -z * vw + y * vx - x * vy + w * vz;
}

const gTmp = new Float64Array(9);

/** Adds s·u uᵀ to the lower triangle of the local 9×9 block (only the lower half is scattered). */
function addOuter(s: number, u: Float64Array): void {
  if (s === 0) return;
  for (let r = 0; r < 9; r++) {
    const ur = u[r] * s;
    const row = r * 9;
    for (let c = 0; c <= r; c++) H[row + c] += ur * u[c];
  }
}

/** Adds s·(u vᵀ + v uᵀ) to the lower triangle of the local block. */
function addSym(s: number, u: Float64Array, v: Float64Array): void {
  if (s === 0) return;
  for (let r = 0; r < 9; r++) {
    const ur = u[r] * s, vr = v[r] * s;
    const row = r * 9;
    for (let c = 0; c <= r; c++) H[row + c] += ur * v[c] + vr * u[c];
  }
}

/** Writes the lower triangle of diagonal block (bj, bj) of the local block: α I − 2wl·(B_jᵀγ_j)(B_jᵀγ_j)ᵀ. */
function diagonalBlock(bj: number, alpha: number, g2: number): void {
  const o = bj * 3;
  const m0 = o * 9 + o, m1 = m0 + 9, m2 = m0 + 18;
  const x = gh[o], y = gh[o + 1], z = gh[o + 2];
  const gx = g2 * x, gy = g2 * y, gz = g2 * z;
  H[m0] = gx * x + alpha;
  H[m1] = gy * x; H[m1 + 1] = gy * y + alpha;
  H[m2] = gz * x; H[m2 + 1] = gz * y; H[m2 + 2] = gz * z + alpha;
}

/**
 * Writes block (bj, bk), bj > bk, of the local block: α·B_jᵀB_k − 2wl·(B_jᵀγ_j)(B_kᵀγ_k)ᵀ, where
 * [s, (u, v, t)] = conj(q_k)·q_j gives B_kᵀB_j = sI + [w]× and so B_jᵀB_k = sI − [w]×.
 */
function offDiagonalBlock(bj: number, bk: number, alpha: number, s: number, u: number, v: number, t: number, g2: number): void {
  // sI − [w]× = [[s, t, −v], [−t, s, u], [v, −u, s]].
  const ro = bj * 3, co = bk * 3;
  const m0 = (ro) * 9 + co, m1 = (ro + 1) * 9 + co, m2 = (ro + 2) * 9 + co;
  const g0 = g2 * gh[ro], g1 = g2 * gh[ro + 1], gg2 = g2 * gh[ro + 2];
  const k0 = gh[co], k1 = gh[co + 1], k2 = gh[co + 2];
  H[m0] = alpha * s + g0 * k0; H[m0 + 1] = alpha * t + g0 * k1; H[m0 + 2] = -alpha * v + g0 * k2;
  H[m1] = -alpha * t + g1 * k0; H[m1 + 1] = alpha * s + g1 * k1; H[m1 + 2] = alpha * u + g1 * k2;
  H[m2] = alpha * v + gg2 * k0; H[m2 + 1] = -alpha * u + gg2 * k1; H[m2 + 2] = alpha * s + gg2 * k2;
}

/**
 * Riemannian gradient (3N, into `grad`; zero at key frames) and Hessian (into `hess`, a band matrix of
 * size 3N and bandwidth `TANGENT_BANDWIDTH`; identity rows at key frames) of the Spring energy on unit
 * frames, with `ambient` (4N) receiving the Euclidean gradient of F̃. Returns the energy. `frames` must be
 * unit quaternions; the penalty c_g is ignored (it is zero on the sphere).
 */
export function tangentNewtonSystem(
  problem: SpringProblem,
  f: Float64Array,
  grad: Float64Array,
  hess: BandMatrix,
  ambient: Float64Array,
): number {
  const { n, weight, averageWidth, cw, isKey } = problem;
  const vars = problem.constraints ? problem.constraints.vars : null;
  const needChords = averageWidth || cw > 0;
  const band = hess.data;
  const bw = hess.b + 1;
  band.fill(0);
  ambient.fill(0, 0, 4 * n);
  let energy = 0;

  for (let i = 1; i < n - 1; i++) {
    const a0 = 4 * (i - 1), b0 = 4 * i, c0 = 4 * (i + 1);
    const pw = f[a0], px = f[a0 + 1], py = f[a0 + 2], pz = f[a0 + 3];
    const qw = f[b0], qx = f[b0 + 1], qy = f[b0 + 2], qz = f[b0 + 3];
    const rw = f[c0], rx = f[c0 + 1], ry = f[c0 + 2], rz = f[c0 + 3];
    const dw = pw - 2 * qw + rw, dx = px - 2 * qx + rx, dy = py - 2 * qy + ry, dz = pz - 2 * qz + rz;
    const a = dw * qw + dx * qx + dy * qy + dz * qz;
    const K = dw * dw + dx * dx + dy * dy + dz * dz - a * a;
    const W = weight[i];

    let r1 = 0, r2 = 0, i1 = 0, i2 = 0;
    let e1w = 0, e1x = 0, e1y = 0, e1z = 0, e2w = 0, e2x = 0, e2y = 0, e2z = 0;
    if (needChords) {
      e1w = qw - pw; e1x = qx - px; e1y = qy - py; e1z = qz - pz;
      e2w = qw - rw; e2x = qx - rx; e2y = qy - ry; e2z = qz - rz;
      r1 = Math.sqrt(e1w * e1w + e1x * e1x + e1y * e1y + e1z * e1z);
      r2 = Math.sqrt(e2w * e2w + e2x * e2x + e2y * e2y + e2z * e2z);
      i1 = r1 > MIN_CHORD ? 1 / r1 : 0;
      i2 = r2 > MIN_CHORD ? 1 / r2 : 0;
      e1w *= i1; e1x *= i1; e1y *= i1; e1z *= i1;
      e2w *= i2; e2x *= i2; e2y *= i2; e2z *= i2;
    }
    // L = l^{-3} and its first two derivatives in l (eq. 6.24; L ≡ 1 for eq. 6.43).
    let L = 1, dL = 0, d2L = 0;
    if (averageWidth) {
      const lRaw = 0.5 * (r1 + r2);
      const l = lRaw > MIN_WIDTH ? lRaw : MIN_WIDTH;
      L = 1 / (l * l * l);
      if (lRaw > MIN_WIDTH) {
        dL = -3 * L / l;
        d2L = 12 * L / (l * l);
      }
    }
    const w = cw > 0 ? r1 - r2 : 0;
    energy += W * K * L + cw * w * w;

    // Ambient ∇K: (2d − 2a q, −4d − 2a(d − 2q), 2d − 2a q).
    const Gpw = 2 * dw - 2 * a * qw, Gpx = 2 * dx - 2 * a * qx, Gpy = 2 * dy - 2 * a * qy, Gpz = 2 * dz - 2 * a * qz;
    const Gqw = -4 * dw - 2 * a * (dw - 2 * qw), Gqx = -4 * dx - 2 * a * (dx - 2 * qx);
    const Gqy = -4 * dy - 2 * a * (dy - 2 * qy), Gqz = -4 * dz - 2 * a * (dz - 2 * qz);
    // ∇l = ½(h1 + h2), h1 = (−e1, e1, 0), h2 = (0, e2, −e2); ∇w = h1 − h2.
    const cl = W * K * dL * 0.5, cww = 2 * cw * w;
    ambient[a0 + 0] += W * L * Gpw - cl * e1w - cww * e1w;
    ambient[a0 + 1] += W * L * Gpx - cl * e1x - cww * e1x;
    ambient[a0 + 2] += W * L * Gpy - cl * e1y - cww * e1y;
    ambient[a0 + 3] += W * L * Gpz - cl * e1z - cww * e1z;
    ambient[a0 + 4] += W * L * Gqw + cl * (e1w + e2w) + cww * (e1w - e2w);
    ambient[a0 + 5] += W * L * Gqx + cl * (e1x + e2x) + cww * (e1x - e2x);
    ambient[a0 + 6] += W * L * Gqy + cl * (e1y + e2y) + cww * (e1y - e2y);
    ambient[a0 + 7] += W * L * Gqz + cl * (e1z + e2z) + cww * (e1z - e2z);
    ambient[a0 + 8] += W * L * Gpw - cl * e2w + cww * e2w;
    ambient[a0 + 9] += W * L * Gpx - cl * e2x + cww * e2x;
    ambient[a0 + 10] += W * L * Gpy - cl * e2y + cww * e2y;
    ambient[a0 + 11] += W * L * Gpz - cl * e2z + cww * e2z;

    // Skip the Hessian of terms that touch no free frame.
    if (vars ? vars[i - 1]! < 0 && vars[i]! < 0 && vars[i + 1]! < 0 : isKey[i - 1] && isKey[i] && isKey[i + 1]) continue;

    // The tangent bases meet in ρ_ab = conj(q_a)·q_b = [s_ab, w_ab]: B_aᵀB_b = s_ab I + [w_ab]× (3×3, with
    // [w]× v = w × v), and the projections of γ = ∂(d·q) = (q, d − 2q, q) are B_pᵀq = w_01,
    // B_qᵀ(p + r − 4q) = w_12 − w_01 and B_rᵀq = −w_12 (B_qᵀq = 0).
    const s01 = pw * qw + px * qx + py * qy + pz * qz;
    const u01 = pw * qx - qw * px - (py * qz - pz * qy);
    const v01 = pw * qy - qw * py - (pz * qx - px * qz);
    const t01 = pw * qz - qw * pz - (px * qy - py * qx);
    const s12 = qw * rw + qx * rx + qy * ry + qz * rz;
    const u12 = qw * rx - rw * qx - (qy * rz - qz * ry);
    const v12 = qw * ry - rw * qy - (qz * rx - qx * rz);
    const t12 = qw * rz - rw * qz - (qx * ry - qy * rx);
    const s02 = pw * rw + px * rx + py * ry + pz * rz;
    const u02 = pw * rx - rw * px - (py * rz - pz * ry);
    const v02 = pw * ry - rw * py - (pz * rx - px * rz);
    const t02 = pw * rz - rw * pz - (px * ry - py * rx);
    gh[0] = u01; gh[1] = v01; gh[2] = t01;
    gh[3] = u12 - u01; gh[4] = v12 - v01; gh[5] = t12 - t01;
    gh[6] = -u12; gh[7] = -v12; gh[8] = -t12;

    // ∇²K = Σ_jk 2(c_j c_k − a M_jk) I − 2γγᵀ with c = (1, −2, 1), M_01 = M_12 = 1, M_11 = −4.
    const wl = W * L;
    let a00 = 2 * wl, a10 = (-4 - 2 * a) * wl, a20 = 2 * wl, a11 = (8 + 8 * a) * wl, a21 = (-4 - 2 * a) * wl, a22 = 2 * wl;
    if (needChords) {
      // ∇²l = ½[(P1 − h1h1ᵀ)/r1 + (P2 − h2h2ᵀ)/r2], ∇²w = (P1 − h1h1ᵀ)/r1 − (P2 − h2h2ᵀ)/r2, where P1, P2
      // are the identity patterns [[I, −I], [−I, I]] on frames (i−1, i) and (i, i+1).
      const s1 = W * K * dL * 0.5 * i1 + cww * i1;
      const s2 = W * K * dL * 0.5 * i2 - cww * i2;
      a00 += s1; a10 -= s1; a11 += s1 + s2; a21 -= s2; a22 += s2;
    }
    // The local 9×9 block (lower triangle): block (j, k) = α_jk B_jᵀB_k − 2wl (B_jᵀγ_j)(B_kᵀγ_k)ᵀ, where
    // B_jᵀB_k = (B_kᵀB_j)ᵀ = s I − [w]× for j > k.
    const g2 = -2 * wl;
    diagonalBlock(0, a00, g2);
    diagonalBlock(1, a11, g2);
    diagonalBlock(2, a22, g2);
    offDiagonalBlock(1, 0, a10, s01, u01, v01, t01, g2);
    offDiagonalBlock(2, 1, a21, s12, u12, v12, t12, g2);
    offDiagonalBlock(2, 0, a20, s02, u02, v02, t02, g2);
    if (needChords) {
      project(f, a0, -e1w, -e1x, -e1y, -e1z, h1, 0);
      project(f, b0, e1w, e1x, e1y, e1z, h1, 3);
      h1[6] = 0; h1[7] = 0; h1[8] = 0;
      h2[0] = 0; h2[1] = 0; h2[2] = 0;
      project(f, b0, e2w, e2x, e2y, e2z, h2, 3);
      project(f, c0, -e2w, -e2x, -e2y, -e2z, h2, 6);
      if (averageWidth) {
        project(f, a0, Gpw, Gpx, Gpy, Gpz, kh, 0);
        project(f, b0, Gqw, Gqx, Gqy, Gqz, kh, 3);
        project(f, c0, Gpw, Gpx, Gpy, Gpz, kh, 6);
        // W[∇K∇Lᵀ + ∇L∇Kᵀ] with ∇L = dL·½(h1 + h2); W K d2L ∇l∇lᵀ.
        for (let t = 0; t < 9; t++) gTmp[t] = 0.5 * (h1[t] + h2[t]);
        addSym(W * dL, kh, gTmp);
        addOuter(W * K * d2L, gTmp);
      }
      // Rank-one parts of ∇²l and ∇²w, and 2c_w ∇w∇wᵀ.
      addOuter(-(W * K * dL * 0.5 + cww) * i1, h1);
      addOuter(-(W * K * dL * 0.5 - cww) * i2, h2);
      if (cw > 0) {
        for (let t = 0; t < 9; t++) gTmp[t] = h1[t] - h2[t];
        addOuter(2 * cw, gTmp);
      }
    }

    // A term touching a frame that moves with another frame's δ (angular-velocity constraints) scatters
    // through the variable map; every other term as usual.
    if (vars && ((vars[i - 1]! >= 0 && vars[i - 1] !== i - 1) || (vars[i]! >= 0 && vars[i] !== i) || (vars[i + 1]! >= 0 && vars[i + 1] !== i + 1))) {
      scatterMapped(vars, i, band, bw);
      continue;
    }
    // Scatter the lower half of the local block into the band, skipping key frames: unrolled when no
    // frame of the term is a key frame and the band is the unconstrained one (the usual term).
    if (bw === 9 && !isKey[i - 1] && !isKey[i] && !isKey[i + 1]) {
      const R0 = 27 * (i - 1);
      band[R0 + 0] += H[0]; band[R0 + 10] += H[9]; band[R0 + 9] += H[10]; band[R0 + 20] += H[18]; band[R0 + 19] += H[19];
      band[R0 + 18] += H[20]; band[R0 + 30] += H[27]; band[R0 + 29] += H[28]; band[R0 + 28] += H[29]; band[R0 + 27] += H[30];
      band[R0 + 40] += H[36]; band[R0 + 39] += H[37]; band[R0 + 38] += H[38]; band[R0 + 37] += H[39]; band[R0 + 36] += H[40];
      band[R0 + 50] += H[45]; band[R0 + 49] += H[46]; band[R0 + 48] += H[47]; band[R0 + 47] += H[48]; band[R0 + 46] += H[49];
      band[R0 + 45] += H[50]; band[R0 + 60] += H[54]; band[R0 + 59] += H[55]; band[R0 + 58] += H[56]; band[R0 + 57] += H[57];
      band[R0 + 56] += H[58]; band[R0 + 55] += H[59]; band[R0 + 54] += H[60]; band[R0 + 70] += H[63]; band[R0 + 69] += H[64];
      band[R0 + 68] += H[65]; band[R0 + 67] += H[66]; band[R0 + 66] += H[67]; band[R0 + 65] += H[68]; band[R0 + 64] += H[69];
      band[R0 + 63] += H[70]; band[R0 + 80] += H[72]; band[R0 + 79] += H[73]; band[R0 + 78] += H[74]; band[R0 + 77] += H[75];
      band[R0 + 76] += H[76]; band[R0 + 75] += H[77]; band[R0 + 74] += H[78]; band[R0 + 73] += H[79]; band[R0 + 72] += H[80];

      continue;
    }
    for (let bj = 0; bj < 3; bj++) {
      const fj = i - 1 + bj;
      if (isKey[fj]) continue;
      for (let bk = 0; bk <= bj; bk++) {
        const fk = i - 1 + bk;
        if (isKey[fk]) continue;
        for (let r = 0; r < 3; r++) {
          const row = 3 * fj + r;
          const cMax = bj === bk ? r : 2;
          for (let c = 0; c <= cMax; c++) {
            band[row * bw + (row - (3 * fk + c))] += H[(bj * 3 + r) * 9 + bk * 3 + c];
          }
        }
      }
    }
  }

  // Riemannian gradient Bᵀ∇F̃ and the curvature correction −(q·∇F̃) I of the retraction.
  for (let j = 0; j < n; j++) {
    const o = 4 * j, r0 = 3 * j;
    if (isKey[j]) {
      grad[r0] = 0; grad[r0 + 1] = 0; grad[r0 + 2] = 0;
      for (let r = 0; r < 3; r++) {
        const row = r0 + r;
        for (let k = 0; k < bw; k++) band[row * bw + k] = 0;
        band[row * bw] = 1;
      }
      continue;
    }
    project(f, o, ambient[o], ambient[o + 1], ambient[o + 2], ambient[o + 3], grad, r0);
    const qg = f[o] * ambient[o] + f[o + 1] * ambient[o + 1] + f[o + 2] * ambient[o + 2] + f[o + 3] * ambient[o + 3];
    for (let r = 0; r < 3; r++) band[(r0 + r) * bw] -= qg;
  }
  if (problem.constraints) {
    // A dependent frame q_j = T_j q_r moves with q_r's δ: its gradient and curvature correction go to q_r.
    for (const j of problem.constraints.dependent) {
      const o = 4 * j, r0 = 3 * vars![j]!;
      project(f, o, ambient[o], ambient[o + 1], ambient[o + 2], ambient[o + 3], gTmp, 0);
      grad[r0] += gTmp[0]; grad[r0 + 1] += gTmp[1]; grad[r0 + 2] += gTmp[2];
      const qg = f[o] * ambient[o] + f[o + 1] * ambient[o + 1] + f[o + 2] * ambient[o + 2] + f[o + 3] * ambient[o + 3];
      for (let r = 0; r < 3; r++) band[(r0 + r) * bw] -= qg;
    }
  }
  return energy;
}

/**
 * Scatters the local 9×9 block of the term at frame i (lower triangle in H) into the band in the variables'
 * coordinates: frame f moves with the δ of frame vars[f] (−1: fixed), so the band gets PᵀHP with P the
 * 0/1 map from variables to frames; only entries on or below the diagonal are stored.
 */
function scatterMapped(vars: Int32Array, i: number, band: Float64Array, bw: number): void {
  for (let bj = 0; bj < 3; bj++) {
    const vj = vars[i - 1 + bj]!;
    if (vj < 0) continue;
    for (let bk = 0; bk < 3; bk++) {
      const vk = vars[i - 1 + bk]!;
      if (vk < 0 || vk > vj) continue;
      for (let r = 0; r < 3; r++) {
        const R = 3 * vj + r;
        const x = bj * 3 + r;
        for (let c = 0; c < 3; c++) {
          const C = 3 * vk + c;
          if (C > R) continue;
          const y = bk * 3 + c;
          band[R * bw + (R - C)] += x >= y ? H[x * 9 + y] : H[y * 9 + x];
        }
      }
    }
  }
}

/**
 * The Riemannian gradient Bᵀ∇F (3N, into `grad`; zero at key frames) from an ambient gradient (4N) of F
 * or of any function equal to F on the sphere: only the tangent part counts, so `springGradient` (with
 * its q·q denominators) and the polynomial F̃ of `tangentNewtonSystem` give the same numbers.
 */
export function tangentGradient(problem: SpringProblem, f: Float64Array, ambient: Float64Array, grad: Float64Array): void {
  const { n, isKey } = problem;
  for (let j = 0; j < n; j++) {
    const o = 4 * j, r0 = 3 * j;
    if (isKey[j]) {
      grad[r0] = 0; grad[r0 + 1] = 0; grad[r0 + 2] = 0;
      continue;
    }
    project(f, o, ambient[o], ambient[o + 1], ambient[o + 2], ambient[o + 3], grad, r0);
  }
}

/**
 * The retraction: out_i = normalize(q_i + B_i δ_i) = normalize(q_i·(1 + δ_i)) for free frames, the key
 * frames copied bit for bit. `t` scales δ. Frames must be unit quaternions.
 */
export function retract(
  problem: SpringProblem,
  f: Float64Array,
  delta: Float64Array,
  t: number,
  out: Float64Array,
): void {
  const { n, isKey } = problem;
  for (let j = 0; j < n; j++) {
    const o = 4 * j;
    const w = f[o], x = f[o + 1], y = f[o + 2], z = f[o + 3];
    if (isKey[j]) {
      out[o] = w; out[o + 1] = x; out[o + 2] = y; out[o + 3] = z;
      continue;
    }
    const u = t * delta[3 * j], v = t * delta[3 * j + 1], s = t * delta[3 * j + 2];
    // q + u·(q·i) + v·(q·j) + s·(q·k) = q·(1 + u i + v j + s k).
    const nw = w - x * u - y * v - z * s;
    const nx = x + w * u - z * v + y * s;
    const ny = y + z * u + w * v - x * s;
    const nz = z - y * u + x * v + w * s;
    const inv = 1 / Math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz);
    out[o] = nw * inv; out[o + 1] = nx * inv; out[o + 2] = ny * inv; out[o + 3] = nz * inv;
  }
  if (problem.constraints) enforceConstraints(problem.constraints, out);
}
