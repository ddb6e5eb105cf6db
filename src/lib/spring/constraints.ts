/**
 * Angular-velocity constraints at any key for Spring (issue 15; the report's section 8.2 future work, after
 * Barr et al.'s constraints at the first and last key, "an obvious generalization … at an arbitrary key
 * frame"). A key k at frame i with a prescribed spatial angular velocity ω (radians per unit time, Δt the
 * time of one frame) constrains its neighbours in the discrete form
 *   interior key:  vec(log(q_{i+1} q_{i−1}⁻¹)) = ω·Δt   (central difference), i.e. q_{i+1} = exp(ω·Δt) q_{i−1};
 *   first key:     q_1 = exp(ω·Δt/2) q_0;
 *   last key:      q_n = exp(ω·Δt/2) q_{n−1}, i.e. q_{n−1} = exp(−ω·Δt/2) q_n,
 * with exp of the pure quaternion [0, v] (report def. 15). Every constraint is q_b = L·q_a for a fixed unit L,
 * so frames fall into groups q_j = T_j·q_r around one root frame r: a group holding a key frame is fixed
 * outright, and any other group moves as one frame. In the solvers' tangent coordinates q ← normalize(q(1 + δ))
 * (tangent.ts) a whole group shares one δ, since T·normalize(q_r(1 + δ)) = normalize(q_j(1 + δ)); and the
 * constraint holds exactly after every step. Spring then minimizes the report's energy over the free
 * groups: the constrained optimum, not a penalty.
 */
import { conj, mul } from '../quat/algebra.ts';
import { InputError } from '../quat/errors.ts';
import { exp } from '../quat/explog.ts';
import type { Quat, Vec3 } from '../quat/types.ts';
import { validateOmega } from '../interp/sample.ts';

/** The constraint structure of a Spring problem (see the module comment). */
export interface SpringConstraints {
  /** Per frame: the frame whose tangent coordinates move it (itself for a free frame, its root for a dependent one), or −1 when fixed. */
  readonly vars: Int32Array;
  /** Per frame, 4 numbers: T_j with q_j = T_j·q_{vars[j]} (identity for free frames; the fixed value for fixed frames). */
  readonly left: Float64Array;
  /** Frames that are fixed without being key frames (pinned by an end constraint or through a key). */
  readonly pinned: Int32Array;
  /** Frames that follow another (q_j = T_j q_r). */
  readonly dependent: Int32Array;
  /** Half-bandwidth of the tangent Hessian in the variables' coordinates (8 without dependent frames). */
  readonly bandwidth: number;
}

/** Largest |ω|·Δt a constraint may ask for: a frame turning by π or more has no principal logarithm. */
const MAX_TURN = Math.PI;

/** Checks per-key omega entries (null or three finite numbers) and Δt; InputError naming the key and field. */
function checkOmega(omega: readonly (Vec3 | null | undefined)[], keyCount: number, dt: number): (Vec3 | null)[] {
  if (typeof dt !== 'number' || !Number.isFinite(dt) || !(dt > 0)) throw new InputError(`Spring frameTime must be a finite number > 0, got ${String(dt)}`);
  return validateOmega(omega, keyCount).map((w, k) => {
    if (w === null) return null;
    const turn = Math.hypot(w[0], w[1], w[2]) * dt;
    if (!(turn < MAX_TURN)) {
      throw new InputError(`key ${k}.omega: |ω|·Δt = ${turn.toPrecision(4)} rad per frame is not below π, too large for a frame (use more frames)`);
    }
    return [w[0], w[1], w[2]];
  });
}

/**
 * Builds the constraints of `omega` (one entry per key, null for none) on n frames with the keys (unit,
 * aligned) at keyIndices and Δt = `frameTime`. Returns null when no key has an ω. InputErrors: an entry
 * that is not three finite numbers, |ω|·Δt ≥ π, or constraints that contradict the keys or each other
 * (e.g. an interior key whose two neighbours are key frames, or two constraints fixing one frame to two
 * values), naming the key.
 */
export function springConstraints(
  keys: readonly Quat[],
  keyIndices: Int32Array,
  n: number,
  omega: readonly (Vec3 | null | undefined)[] | undefined,
  frameTime = 1,
): SpringConstraints | null {
  if (omega === undefined) return null;
  const om = checkOmega(omega, keys.length, frameTime);
  if (om.every((w) => w === null)) return null;
  const W = n; // a virtual frame fixed at the identity: fixed frames are q_j = T_j·1
  const parent = new Int32Array(n + 1);
  for (let j = 0; j <= n; j++) parent[j] = j;
  const T = new Float64Array(4 * (n + 1));
  for (let j = 0; j <= n; j++) T[4 * j] = 1;
  const getT = (j: number): Quat => [T[4 * j]!, T[4 * j + 1]!, T[4 * j + 2]!, T[4 * j + 3]!];
  /** Root of j and the product T with q_j = T·q_root (path compression keeps T_j relative to the root). */
  const find = (j: number): { r: number; t: Quat } => {
    if (parent[j] === j) return { r: j, t: [1, 0, 0, 0] };
    const p = find(parent[j]!);
    const t = mul(getT(j), p.t);
    parent[j] = p.r;
    T.set(t, 4 * j);
    return { r: p.r, t };
  };
  /** Adds q_b = L·q_a; throws naming `what` when it contradicts what is already known. */
  const link = (a: number, b: number, L: Quat, what: string): void => {
    const A = find(a), B = find(b);
    // q_b = L T_a q_ra and q_b = T_b q_rb.
    const lta = mul(L, A.t);
    if (A.r === B.r) {
      let d = 0;
      for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(lta[c]! - B.t[c]!));
      if (d > 1e-12) {
        throw new InputError(`${what}: its constraint contradicts the keys or another key's omega (frame ${b} would need two values; ${d.toPrecision(3)} apart)`);
      }
      return;
    }
    // Attach the root that is not W, and otherwise the later frame, below the other: q_ra = Ta⁻¹ L⁻¹ T_b q_rb.
    const aUnder = B.r === W || (A.r !== W && A.r > B.r);
    if (aUnder) {
      parent[A.r] = B.r;
      T.set(mul(conj(lta), B.t), 4 * A.r); // q_ra = (L T_a)⁻¹ q_b = (L T_a)⁻¹ T_b q_rb
    } else {
      parent[B.r] = A.r;
      T.set(mul(conj(B.t), lta), 4 * B.r); // q_rb = T_b⁻¹ L T_a q_ra
    }
  };
  const K = keys.length;
  for (let k = 0; k < K; k++) link(W, keyIndices[k]!, keys[k]!, `key ${k}`);
  const half = (w: Vec3, s: number): Quat => exp([0, w[0] * s, w[1] * s, w[2] * s]);
  om.forEach((w, k) => {
    if (!w) return;
    const i = keyIndices[k]!;
    const what = `key ${k}.omega`;
    if (k === 0) link(0, 1, half(w, frameTime / 2), what);
    else if (k === K - 1) link(n - 2, n - 1, half(w, frameTime / 2), what);
    else link(i - 1, i + 1, half(w, frameTime), what);
  });
  const vars = new Int32Array(n);
  const left = new Float64Array(4 * n);
  const pinned: number[] = [];
  const dependent: number[] = [];
  const isKey = new Uint8Array(n);
  for (let k = 0; k < K; k++) isKey[keyIndices[k]!] = 1;
  for (let j = 0; j < n; j++) {
    const { r, t } = find(j);
    if (r === W) {
      vars[j] = -1;
      if (isKey[j]) left.set(keys[keyIndices.indexOf(j)]!, 4 * j);
      else {
        const m = Math.hypot(t[0], t[1], t[2], t[3]);
        left.set([t[0] / m, t[1] / m, t[2] / m, t[3] / m], 4 * j);
        pinned.push(j);
      }
    } else {
      vars[j] = r;
      left.set(r === j ? [1, 0, 0, 0] : t, 4 * j);
      if (r !== j) dependent.push(j);
    }
  }
  // Each energy term couples frames i − 1, i, i + 1; the band must reach every pair of their variables.
  let reach = 2;
  for (let i = 1; i < n - 1; i++) {
    for (let a = i - 1; a <= i + 1; a++) {
      for (let b = i - 1; b <= i + 1; b++) {
        if (vars[a]! >= 0 && vars[b]! >= 0) reach = Math.max(reach, Math.abs(vars[a]! - vars[b]!));
      }
    }
  }
  return { vars, left, pinned: Int32Array.from(pinned), dependent: Int32Array.from(dependent), bandwidth: 3 * reach + 2 };
}

/**
 * Makes frames satisfy the constraints: fixed frames get their values, dependent frames q_j = T_j·q_{r}.
 * Key frames are written bit for bit as the constraint holds them (the keys themselves).
 */
export function enforceConstraints(c: SpringConstraints, f: Float64Array): void {
  const { left, vars } = c;
  for (const j of c.pinned) f.set(left.subarray(4 * j, 4 * j + 4), 4 * j);
  for (const j of c.dependent) {
    const r = vars[j]!;
    const o = 4 * j, ro = 4 * r;
    const tw = left[o]!, tx = left[o + 1]!, ty = left[o + 2]!, tz = left[o + 3]!;
    const qw = f[ro]!, qx = f[ro + 1]!, qy = f[ro + 2]!, qz = f[ro + 3]!;
    f[o] = tw * qw - tx * qx - ty * qy - tz * qz;
    f[o + 1] = tw * qx + tx * qw + ty * qz - tz * qy;
    f[o + 2] = tw * qy - tx * qz + ty * qw + tz * qx;
    f[o + 3] = tw * qz + tx * qy - ty * qx + tz * qw;
  }
}

/**
 * Folds the ambient gradient (4N) of dependent frames into their roots and zeroes it there: with
 * q_j = T_j q_r linear in q_r, ∂F/∂q_r gains T_j⁻¹·∂F/∂q_j (left multiplication by a unit T is orthogonal).
 */
export function gatherGradient(c: SpringConstraints, g: Float64Array): void {
  const { left, vars } = c;
  for (const j of c.dependent) {
    const r = vars[j]!;
    const o = 4 * j, ro = 4 * r;
    // conj(T)·g_j
    const tw = left[o]!, tx = -left[o + 1]!, ty = -left[o + 2]!, tz = -left[o + 3]!;
    const gw = g[o]!, gx = g[o + 1]!, gy = g[o + 2]!, gz = g[o + 3]!;
    g[ro] += tw * gw - tx * gx - ty * gy - tz * gz;
    g[ro + 1] += tw * gx + tx * gw + ty * gz - tz * gy;
    g[ro + 2] += tw * gy - tx * gz + ty * gw + tz * gx;
    g[ro + 3] += tw * gz + tx * gy - ty * gx + tz * gw;
    g[o] = 0; g[o + 1] = 0; g[o + 2] = 0; g[o + 3] = 0;
  }
}
