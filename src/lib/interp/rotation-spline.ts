/**
 * scipy's `RotationSpline` (scipy.spatial.transform, after Kim, Kim & Shin's "Smooth attitude
 * interpolation"): on each key interval the rotation is q_i·exp(θ(τ)/2) with θ a cubic in τ = t − t_i,
 * θ(0) = 0 and θ(Δt_i) the rotation vector of q_i⁻¹q_{i+1}; the knot angular rates are chosen so that the
 * angular rate and acceleration are continuous at every interior key. This is beyond the report (its
 * section 8.2 future work asks for smooth curves with angular velocity control); the steps, the end
 * conditions (the rate at the first and last key is the chord rate θ_0/Δt_0 and θ_{n−1}/Δt_{n−1}) and the
 * fixed-point iteration with its tolerance 1e-9 and cap of 10 iterations follow scipy 1.17 line by line,
 * so the curves agree to rounding (tests/fixtures/make-beyond-fixtures.py). scipy's rates are in the body
 * frame; {@link rotationSplineDerivatives} turns them into the space frame (ω_s = R(q) ω_b).
 */
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';

/** A fitted rotation spline: knots, keys (sign as given) and per interval the cubic θ(τ) = c3 τ³ + c2 τ² + c1 τ. */
export interface RotationSplineData {
  /** Knot times t_0 < … < t_{n}. */
  readonly grid: Float64Array;
  /** The keys, 4 per key (w, x, y, z). */
  readonly keys: Float64Array;
  /** 9 numbers per interval: c3 (3), c2 (3), c1 (3). */
  readonly coeff: Float64Array;
}

/** Writes J(θ)·v into out[o..o+2]: J = I − k1[θ]× + k2[θ]×², scipy's `_rotvec_dot_to_angular_rate_matrix`. */
function rateFromRotvecDot(tx: number, ty: number, tz: number, vx: number, vy: number, vz: number, out: Float64Array, o: number): void {
  const nm = Math.sqrt(tx * tx + ty * ty + tz * tz);
  let k1: number, k2: number;
  if (nm > 1e-4) {
    k1 = (1 - Math.cos(nm)) / (nm * nm);
    k2 = (nm - Math.sin(nm)) / (nm * nm * nm);
  } else {
    k1 = 0.5 - (nm * nm) / 24;
    k2 = 1 / 6 - (nm * nm) / 120;
  }
  // [θ]×v = θ × v, [θ]×²v = θ × (θ × v).
  const cx = ty * vz - tz * vy, cy = tz * vx - tx * vz, cz = tx * vy - ty * vx;
  const ccx = ty * cz - tz * cy, ccy = tz * cx - tx * cz, ccz = tx * cy - ty * cx;
  out[o] = vx - k1 * cx + k2 * ccx;
  out[o + 1] = vy - k1 * cy + k2 * ccy;
  out[o + 2] = vz - k1 * cz + k2 * ccz;
}

/** Writes J⁻¹(θ)·v: I + ½[θ]× + k[θ]×², scipy's `_angular_rate_to_rotvec_dot_matrix`. */
function rotvecDotFromRate(tx: number, ty: number, tz: number, vx: number, vy: number, vz: number, out: Float64Array, o: number): void {
  const nm = Math.sqrt(tx * tx + ty * ty + tz * tz);
  const k = nm > 1e-4 ? (1 - (0.5 * nm) / Math.tan(0.5 * nm)) / (nm * nm) : 1 / 12 + (nm * nm) / 720;
  const cx = ty * vz - tz * vy, cy = tz * vx - tx * vz, cz = tx * vy - ty * vx;
  const ccx = ty * cz - tz * cy, ccy = tz * cx - tx * cz, ccz = tx * cy - ty * cx;
  out[o] = vx + 0.5 * cx + k * ccx;
  out[o + 1] = vy + 0.5 * cy + k * ccy;
  out[o + 2] = vz + 0.5 * cz + k * ccz;
}

/** The term of the angular acceleration quadratic in θ̇ (scipy's `_angular_acceleration_nonlinear_term`), into out[o..o+2]. */
function nonlinearTerm(tx: number, ty: number, tz: number, dx: number, dy: number, dz: number, out: Float64Array, o: number): void {
  const nm = Math.sqrt(tx * tx + ty * ty + tz * tz);
  const dp = tx * dx + ty * dy + tz * dz;
  const cx = ty * dz - tz * dy, cy = tz * dx - tx * dz, cz = tx * dy - ty * dx;
  const ccx = ty * cz - tz * cy, ccy = tz * cx - tx * cz, ccz = tx * cy - ty * cx;
  const dcx = dy * cz - dz * cy, dcy = dz * cx - dx * cz, dcz = dx * cy - dy * cx;
  let k1: number, k2: number, k3: number;
  if (nm > 1e-4) {
    const s = Math.sin(nm), c = Math.cos(nm), n2 = nm * nm;
    k1 = (-nm * s - 2 * (c - 1)) / (n2 * n2);
    k2 = (-2 * nm + 3 * s - nm * c) / (n2 * n2 * nm);
    k3 = (nm - s) / (n2 * nm);
  } else {
    k1 = 1 / 12 - (nm * nm) / 180;
    k2 = -1 / 60 + (nm * nm) / 12604;
    k3 = 1 / 6 - (nm * nm) / 120;
  }
  out[o] = dp * (k1 * cx + k2 * ccx) + k3 * dcx;
  out[o + 1] = dp * (k1 * cy + k2 * ccy) + k3 * dcy;
  out[o + 2] = dp * (k1 * cz + k2 * ccz) + k3 * dcz;
}

/** Solves the block-tridiagonal system (3×3 blocks: sub L_r, diagonal d_r·I, super U_r) by block elimination. */
function solveBlockTridiagonal(m: number, sub: Float64Array, d: Float64Array, sup: Float64Array, b: Float64Array, x: Float64Array): void {
  // Forward elimination: D'_r = d_r I − L_r D'_{r−1}⁻¹ U_{r−1}, b'_r = b_r − L_r D'_{r−1}⁻¹ b'_{r−1}.
  const Dp = new Float64Array(9 * m);
  const bp = new Float64Array(3 * m);
  const inv = new Float64Array(9 * m);
  const T = new Float64Array(9);
  for (let r = 0; r < m; r++) {
    const D = Dp.subarray(9 * r, 9 * r + 9);
    D.fill(0);
    D[0] = d[r]!; D[4] = d[r]!; D[8] = d[r]!;
    for (let c = 0; c < 3; c++) bp[3 * r + c] = b[3 * r + c]!;
    if (r > 0) {
      const L = sub.subarray(9 * r, 9 * r + 9);
      const Ip = inv.subarray(9 * (r - 1), 9 * r);
      // T = L · Ip
      for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) T[3 * i + j] = L[3 * i]! * Ip[j]! + L[3 * i + 1]! * Ip[3 + j]! + L[3 * i + 2]! * Ip[6 + j]!;
      const U = sup.subarray(9 * (r - 1), 9 * r);
      for (let i = 0; i < 3; i++) {
        for (let j = 0; j < 3; j++) D[3 * i + j] -= T[3 * i]! * U[j]! + T[3 * i + 1]! * U[3 + j]! + T[3 * i + 2]! * U[6 + j]!;
        bp[3 * r + i] -= T[3 * i]! * bp[3 * r - 3]! + T[3 * i + 1]! * bp[3 * r - 2]! + T[3 * i + 2]! * bp[3 * r - 1]!;
      }
    }
    invert3(D, inv.subarray(9 * r, 9 * r + 9), r);
  }
  for (let r = m - 1; r >= 0; r--) {
    const v0 = bp[3 * r]!, v1 = bp[3 * r + 1]!, v2 = bp[3 * r + 2]!;
    let w0 = v0, w1 = v1, w2 = v2;
    if (r + 1 < m) {
      const U = sup.subarray(9 * r, 9 * r + 9);
      const y0 = x[3 * r + 3]!, y1 = x[3 * r + 4]!, y2 = x[3 * r + 5]!;
      w0 -= U[0]! * y0 + U[1]! * y1 + U[2]! * y2;
      w1 -= U[3]! * y0 + U[4]! * y1 + U[5]! * y2;
      w2 -= U[6]! * y0 + U[7]! * y1 + U[8]! * y2;
    }
    const I = inv.subarray(9 * r, 9 * r + 9);
    x[3 * r] = I[0]! * w0 + I[1]! * w1 + I[2]! * w2;
    x[3 * r + 1] = I[3]! * w0 + I[4]! * w1 + I[5]! * w2;
    x[3 * r + 2] = I[6]! * w0 + I[7]! * w1 + I[8]! * w2;
  }
}

function invert3(a: Float64Array, out: Float64Array, r: number): void {
  const c00 = a[4]! * a[8]! - a[5]! * a[7]!, c01 = a[5]! * a[6]! - a[3]! * a[8]!, c02 = a[3]! * a[7]! - a[4]! * a[6]!;
  const det = a[0]! * c00 + a[1]! * c01 + a[2]! * c02;
  if (!(Math.abs(det) > 0) || !Number.isFinite(det)) throw new InputError(`rotation-spline: the rate system is singular at key ${r + 1}`);
  const id = 1 / det;
  out[0] = c00 * id; out[1] = (a[2]! * a[7]! - a[1]! * a[8]!) * id; out[2] = (a[1]! * a[5]! - a[2]! * a[4]!) * id;
  out[3] = c01 * id; out[4] = (a[0]! * a[8]! - a[2]! * a[6]!) * id; out[5] = (a[2]! * a[3]! - a[0]! * a[5]!) * id;
  out[6] = c02 * id; out[7] = (a[1]! * a[6]! - a[0]! * a[7]!) * id; out[8] = (a[0]! * a[4]! - a[1]! * a[3]!) * id;
}

/** Writes the 3×3 matrix of v ↦ f(θ, v) (f linear in v) row-major into out[o..o+8], scaled by s. */
function matrixOf(f: typeof rateFromRotvecDot, tx: number, ty: number, tz: number, s: number, out: Float64Array, o: number): void {
  const col = new Float64Array(3);
  for (let c = 0; c < 3; c++) {
    f(tx, ty, tz, c === 0 ? 1 : 0, c === 1 ? 1 : 0, c === 2 ? 1 : 0, col, 0);
    out[o + c] = s * col[0]!; out[o + 3 + c] = s * col[1]!; out[o + 6 + c] = s * col[2]!;
  }
}

/** scipy's iteration parameters (`RotationSpline.MAX_ITER`, `TOL`). */
const MAX_ITER = 10;
const TOL = 1e-9;

/**
 * Fits scipy's RotationSpline through unit keys at strictly increasing knot times (validated by the caller).
 * θ_i is the rotation vector of q_i⁻¹q_{i+1} (angle in [0, π], the sign of q_i⁻¹q_{i+1} chosen with w ≥ 0
 * as scipy's `as_rotvec` does).
 */
export function fitRotationSpline(keys: readonly Quat[], grid: ArrayLike<number>): RotationSplineData {
  const K = keys.length;
  const segs = K - 1;
  const g = Float64Array.from(grid);
  const kf = new Float64Array(4 * K);
  keys.forEach((q, i) => kf.set(q, 4 * i));
  const dt = new Float64Array(segs);
  const rv = new Float64Array(3 * segs);
  for (let i = 0; i < segs; i++) {
    dt[i] = g[i + 1]! - g[i]!;
    const a = keys[i]!, b = keys[i + 1]!;
    // conj(a)·b
    let w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    let x = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
    let y = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
    let z = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
    if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
    const s = Math.sqrt(x * x + y * y + z * z);
    const k = s > 0 ? (2 * Math.atan2(s, w)) / s : 2;
    rv[3 * i] = k * x; rv[3 * i + 1] = k * y; rv[3 * i + 2] = k * z;
  }
  // rates[j]: the angular rate at knot j + 1 (j < segs − 1: unknowns; j = segs − 1: the last knot, fixed).
  const rates = new Float64Array(3 * segs);
  for (let i = 0; i < 3 * segs; i++) rates[i] = rv[i]! / dt[Math.floor(i / 3)]!;
  const first = Float64Array.from(rates.subarray(0, 3));
  const rvDot = new Float64Array(3 * segs);
  if (K > 2) {
    const m = K - 2;
    const sub = new Float64Array(9 * m), sup = new Float64Array(9 * m), d = new Float64Array(m);
    const b0 = new Float64Array(3 * m);
    const tmp = new Float64Array(3);
    for (let r = 0; r < m; r++) {
      d[r] = 4 * (1 / dt[r]! + 1 / dt[r + 1]!);
      if (r > 0) matrixOf(rateFromRotvecDot, rv[3 * r]!, rv[3 * r + 1]!, rv[3 * r + 2]!, 2 / dt[r]!, sub, 9 * r);
      if (r + 1 < m) matrixOf(rotvecDotFromRate, rv[3 * r + 3]!, rv[3 * r + 4]!, rv[3 * r + 5]!, 2 / dt[r + 1]!, sup, 9 * r);
      for (let c = 0; c < 3; c++) {
        b0[3 * r + c] = 6 * (rv[3 * r + c]! / (dt[r]! * dt[r]!) + rv[3 * r + 3 + c]! / (dt[r + 1]! * dt[r + 1]!));
      }
    }
    rateFromRotvecDot(rv[0]!, rv[1]!, rv[2]!, first[0]!, first[1]!, first[2]!, tmp, 0);
    for (let c = 0; c < 3; c++) b0[c] -= (2 / dt[0]!) * tmp[c]!;
    const L = segs - 1;
    rotvecDotFromRate(rv[3 * L]!, rv[3 * L + 1]!, rv[3 * L + 2]!, rates[3 * L]!, rates[3 * L + 1]!, rates[3 * L + 2]!, tmp, 0);
    for (let c = 0; c < 3; c++) b0[3 * (m - 1) + c] -= (2 / dt[L]!) * tmp[c]!;
    const b = new Float64Array(3 * m);
    const x = new Float64Array(3 * m);
    for (let it = 0; it < MAX_ITER; it++) {
      for (let r = 0; r < m; r++) {
        rotvecDotFromRate(rv[3 * r]!, rv[3 * r + 1]!, rv[3 * r + 2]!, rates[3 * r]!, rates[3 * r + 1]!, rates[3 * r + 2]!, rvDot, 3 * r);
        nonlinearTerm(rv[3 * r]!, rv[3 * r + 1]!, rv[3 * r + 2]!, rvDot[3 * r]!, rvDot[3 * r + 1]!, rvDot[3 * r + 2]!, tmp, 0);
        for (let c = 0; c < 3; c++) b[3 * r + c] = b0[3 * r + c]! - tmp[c]!;
      }
      solveBlockTridiagonal(m, sub, d, sup, b, x);
      let done = true;
      for (let i = 0; i < 3 * m; i++) {
        if (!(Math.abs(x[i]! - rates[i]!) < TOL * (1 + Math.abs(x[i]!)))) done = false;
        rates[i] = x[i]!;
      }
      if (done) break;
    }
  }
  for (let j = 0; j < segs; j++) {
    if (K > 2) rotvecDotFromRate(rv[3 * j]!, rv[3 * j + 1]!, rv[3 * j + 2]!, rates[3 * j]!, rates[3 * j + 1]!, rates[3 * j + 2]!, rvDot, 3 * j);
    else rvDot.set(rates.subarray(3 * j, 3 * j + 3), 3 * j);
  }
  const coeff = new Float64Array(9 * segs);
  for (let j = 0; j < segs; j++) {
    const h = dt[j]!;
    for (let c = 0; c < 3; c++) {
      const w0 = j === 0 ? first[c]! : rates[3 * (j - 1) + c]!;
      const th = rv[3 * j + c]!, te = rvDot[3 * j + c]!;
      coeff[9 * j + c] = (-2 * th + h * w0 + h * te) / (h * h * h);
      coeff[9 * j + 3 + c] = (3 * th - 2 * h * w0 - h * te) / (h * h);
      coeff[9 * j + 6 + c] = w0;
    }
  }
  for (let i = 0; i < coeff.length; i++) {
    if (!Number.isFinite(coeff[i]!)) throw new InputError(`rotation-spline: the fit is not finite on interval ${Math.floor(i / 9)}`);
  }
  return { grid: g, keys: kf, coeff };
}

/**
 * The rotation of interval i at τ = t − t_i into out[o..o+3]: q_i·exp(θ(τ)/2), θ(τ) = ((c3 τ + c2) τ + c1) τ
 * (scipy's `RotationSpline.__call__`, order 0).
 */
export function rotationSplineAt(s: RotationSplineData, i: number, tau: number, out: Float64Array, o: number): void {
  const c = s.coeff, b = 9 * i;
  const tx = ((c[b]! * tau + c[b + 3]!) * tau + c[b + 6]!) * tau;
  const ty = ((c[b + 1]! * tau + c[b + 4]!) * tau + c[b + 7]!) * tau;
  const tz = ((c[b + 2]! * tau + c[b + 5]!) * tau + c[b + 8]!) * tau;
  const nm = Math.sqrt(tx * tx + ty * ty + tz * tz);
  const half = 0.5 * nm;
  const ew = Math.cos(half);
  const k = nm > 1e-8 ? Math.sin(half) / nm : 0.5 - (nm * nm) / 48;
  const ex = k * tx, ey = k * ty, ez = k * tz;
  const q = s.keys, a = 4 * i;
  const pw = q[a]!, px = q[a + 1]!, py = q[a + 2]!, pz = q[a + 3]!;
  out[o] = pw * ew - px * ex - py * ey - pz * ez;
  out[o + 1] = pw * ex + px * ew + py * ez - pz * ey;
  out[o + 2] = pw * ey - px * ez + py * ew + pz * ex;
  out[o + 3] = pw * ez + px * ey - py * ex + pz * ew;
}

const scratch = new Float64Array(12);

/**
 * Angular velocity and acceleration of interval i at τ in the space frame, radians per unit time (and per
 * unit time squared), into w[o..o+2] and a[o..o+2]: scipy's body-frame ω_b = J(θ)θ̇ and
 * α_b = J(θ)θ̈ + N(θ, θ̇) (orders 1 and 2 of `RotationSpline.__call__`), rotated by q(τ): ω_s = R ω_b,
 * α_s = R α_b (ω̇_s = Ṙω_b + Rω̇_b and Ṙω_b = R(ω_b × ω_b) = 0).
 */
export function rotationSplineDerivatives(s: RotationSplineData, i: number, tau: number, w: Float64Array, a: Float64Array, o: number): void {
  const c = s.coeff, b = 9 * i;
  const th = [0, 0, 0], d1 = [0, 0, 0], d2 = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    const c3 = c[b + k]!, c2 = c[b + 3 + k]!, c1 = c[b + 6 + k]!;
    th[k] = ((c3 * tau + c2) * tau + c1) * tau;
    d1[k] = (3 * c3 * tau + 2 * c2) * tau + c1;
    d2[k] = 6 * c3 * tau + 2 * c2;
  }
  rateFromRotvecDot(th[0]!, th[1]!, th[2]!, d1[0]!, d1[1]!, d1[2]!, scratch, 0);
  rateFromRotvecDot(th[0]!, th[1]!, th[2]!, d2[0]!, d2[1]!, d2[2]!, scratch, 3);
  nonlinearTerm(th[0]!, th[1]!, th[2]!, d1[0]!, d1[1]!, d1[2]!, scratch, 6);
  for (let k = 0; k < 3; k++) scratch[3 + k] = scratch[3 + k]! + scratch[6 + k]!;
  rotationSplineAt(s, i, tau, scratch, 8);
  rotateInto(scratch, 8, scratch, 0, w, o);
  rotateInto(scratch, 8, scratch, 3, a, o);
}

/** out[o..o+2] = R(q) v for the unit q = f[qo..qo+3] and v = v[vo..vo+2] (report prop. 21: q [0, v] q*). */
function rotateInto(f: Float64Array, qo: number, v: Float64Array, vo: number, out: Float64Array, o: number): void {
  const qw = f[qo]!, qx = f[qo + 1]!, qy = f[qo + 2]!, qz = f[qo + 3]!;
  const vx = v[vo]!, vy = v[vo + 1]!, vz = v[vo + 2]!;
  // v + 2w (u × v) + 2 u × (u × v), u = (qx, qy, qz).
  const cx = qy * vz - qz * vy, cy = qz * vx - qx * vz, cz = qx * vy - qy * vx;
  out[o] = vx + 2 * (qw * cx + qy * cz - qz * cy);
  out[o + 1] = vy + 2 * (qw * cy + qz * cx - qx * cz);
  out[o + 2] = vz + 2 * (qw * cz + qx * cy - qy * cx);
}
