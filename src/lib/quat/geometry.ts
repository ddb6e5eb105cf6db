/**
 * Rotations as three.js, gl-matrix and scipy users look for them: between two vectors, the angle between
 * two rotations, turning towards a target, turns about the body axes, approximate equality by angle, the
 * weighted mean and the best rotation between two sets of vectors (Wahba's problem).
 */
import { canonical } from './canonical.ts';
import { checkList, checkNumber, checkRotationQuat, checkVec3, describeValue } from './check.ts';
import { InputError } from './errors.ts';
import { rotationPower } from './explog.ts';
import { nearestRotationQuat, topEigenvector } from './matrix.ts';
import { compose, fromAxisAngle, rotate } from './rotation.ts';
import type { Mat3, Quat, Vec3 } from './types.ts';

/**
 * Half the rotation angle between unit p and q, θ ∈ [0, π/2] with cos θ = |p·q| (report 6.2, the sign
 * ignored since p and −p rotate alike), as 2·atan2(‖p − s q‖, ‖p + s q‖) with s the sign of p·q: accurate
 * near 0, where acos(|p·q|) loses half the digits. No checks (the kernel of `intervalAngle` and
 * {@link angleBetween}).
 */
export function halfAngleUnit(p: Quat, q: Quat): number {
  const s = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0 ? -1 : 1;
  const a = Math.hypot(p[0] - s * q[0], p[1] - s * q[1], p[2] - s * q[2], p[3] - s * q[3]);
  const b = Math.hypot(p[0] + s * q[0], p[1] + s * q[1], p[2] + s * q[2], p[3] + s * q[3]);
  return 2 * Math.atan2(a, b);
}

function unit(q: Quat, fn: string, name: string): Quat {
  const c = checkRotationQuat(q, fn, name);
  const n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
  if (n2 === 1) return c;
  const n = Math.sqrt(n2);
  return [c[0] / n, c[1] / n, c[2] / n, c[3] / n];
}

/**
 * The full angle in [0, π] of the rotation that takes rotation p to rotation q: the angle of p* q
 * (report cor. 4), twice the half angle `intervalAngle` returns. Sign-insensitive (q ≡ −q, prop. 18);
 * non-unit p and q are read as the rotations of their directions. three.js's `Quaternion.angleTo`,
 * gl-matrix's `quat.getAngle`, scipy's `(p.inv() * q).magnitude()`.
 */
export function angleBetween(p: Quat, q: Quat): number {
  return 2 * halfAngleUnit(unit(p, 'angleBetween', 'p'), unit(q, 'angleBetween', 'q'));
}

/** The same as {@link angleBetween}, under three.js's name. */
export const angleTo = angleBetween;

/**
 * True when rotations p and q differ by an angle of at most `angle` radians (the full rotation angle of
 * {@link angleBetween}); q and −q are equal (scipy's `approx_equal(atol=angle)`). For component-wise
 * equality of quaternions use `approxEqual`.
 */
export function approxEqualRotation(p: Quat, q: Quat, angle = 1e-12): boolean {
  checkNumber(angle, 'approxEqualRotation', 'angle');
  return angleBetween(p, q) <= angle;
}

function vecUnit(v: Vec3, fn: string, name: string): Vec3 {
  checkVec3(v, fn, name);
  const n = Math.hypot(v[0], v[1], v[2]);
  if (n === 0) throw new InputError(`${fn}: ${name} is the zero vector, which has no direction`);
  if (!Number.isFinite(n)) throw new InputError(`${fn}: ${name} is too long (length ${n})`);
  return [v[0] / n, v[1] / n, v[2] / n];
}

/**
 * The shortest rotation that turns the direction of `from` onto the direction of `to` (three.js's
 * `setFromUnitVectors`, gl-matrix's `rotationTo`): the turn by θ = atan2(|f × t|, f·t) about f × t
 * (report cor. 4), accurate for tiny and near-π angles. The vectors need not be unit length. For
 * opposite vectors every axis perpendicular to them is shortest; the one scipy's `align_vectors` picks is
 * used (zero in the component where `to` is smallest). Returns a unit quaternion with w ≥ 0.
 */
export function fromUnitVectors(from: Vec3, to: Vec3): Quat {
  const f = vecUnit(from, 'fromUnitVectors', 'from');
  const t = vecUnit(to, 'fromUnitVectors', 'to');
  let cx = f[1] * t[2] - f[2] * t[1];
  let cy = f[2] * t[0] - f[0] * t[2];
  let cz = f[0] * t[1] - f[1] * t[0];
  const c = Math.hypot(cx, cy, cz);
  const d = f[0] * t[0] + f[1] * t[1] + f[2] * t[2];
  const theta = Math.atan2(c, d);
  if (c === 0) {
    if (d > 0) return [1, 0, 0, 0];
    // Antiparallel: an axis perpendicular to t, as scipy's align_vectors takes it.
    const i = Math.abs(t[0]) <= Math.abs(t[1]) && Math.abs(t[0]) <= Math.abs(t[2]) ? 0 : Math.abs(t[1]) <= Math.abs(t[2]) ? 1 : 2;
    const r = [0, 0, 0];
    r[(i + 2) % 3] = t[(i + 1) % 3]!;
    r[(i + 1) % 3] = -t[(i + 2) % 3]!;
    const rn = Math.hypot(r[0]!, r[1]!, r[2]!);
    return [0, r[0]! / rn, r[1]! / rn, r[2]! / rn];
  }
  const s = Math.sin(theta / 2) / c;
  cx *= s;
  cy *= s;
  cz *= s;
  return [Math.cos(theta / 2), cx, cy, cz];
}

/** The same as {@link fromUnitVectors}, under gl-matrix's name (`quat.rotationTo(out, from, to)`). */
export const rotationTo = fromUnitVectors;

/**
 * Turns rotation q towards rotation `target` by at most `step` radians of rotation angle, the short way
 * (three.js's `Quaternion.rotateTowards`): q itself (normalized) for step 0, `target`'s rotation once the
 * angle between them is at most `step`, and on the geodesic between them in between. Returns a unit
 * quaternion in q's hemisphere (so consecutive calls stay continuous). A negative step turns away.
 */
export function rotateTowards(q: Quat, target: Quat, step: number): Quat {
  const p = unit(q, 'rotateTowards', 'q');
  const t = unit(target, 'rotateTowards', 'target');
  checkNumber(step, 'rotateTowards', 'step');
  const angle = 2 * halfAngleUnit(p, t);
  if (angle === 0) return p;
  const h = Math.min(1, step / angle);
  // p · (p* t)^h with the rotation power, which goes the short way (w ≥ 0 representative of p* t).
  const d: Quat = [
    p[0] * t[0] + p[1] * t[1] + p[2] * t[2] + p[3] * t[3],
    p[0] * t[1] - p[1] * t[0] - p[2] * t[3] + p[3] * t[2],
    p[0] * t[2] + p[1] * t[3] - p[2] * t[0] - p[3] * t[1],
    p[0] * t[3] - p[1] * t[2] + p[2] * t[1] - p[3] * t[0],
  ];
  return compose(rotationPower(d, h), p);
}

function elementary(axis: 0 | 1 | 2, angle: number): Quat {
  const q: [number, number, number, number] = [Math.cos(angle / 2), 0, 0, 0];
  q[axis + 1] = Math.sin(angle / 2);
  return q;
}

function rotateAbout(axis: 0 | 1 | 2, q: Quat, angle: number, fn: string): Quat {
  checkRotationQuat(q, fn);
  checkNumber(angle, fn, 'angle');
  return compose(elementary(axis, angle), q);
}

/**
 * q followed by a turn of `angle` radians about q's own (body) x axis: q·Rx(angle), unit (gl-matrix's
 * `quat.rotateX`; three.js's `Object3D.rotateX`). For a turn about the fixed (space) x axis use
 * `compose(q, fromAxisAngle([1, 0, 0], angle))`.
 */
export function rotateX(q: Quat, angle: number): Quat {
  return rotateAbout(0, q, angle, 'rotateX');
}

/** q·Ry(angle): a turn about q's own (body) y axis, unit (gl-matrix's `quat.rotateY`). See {@link rotateX}. */
export function rotateY(q: Quat, angle: number): Quat {
  return rotateAbout(1, q, angle, 'rotateY');
}

/** q·Rz(angle): a turn about q's own (body) z axis, unit (gl-matrix's `quat.rotateZ`). See {@link rotateX}. */
export function rotateZ(q: Quat, angle: number): Quat {
  return rotateAbout(2, q, angle, 'rotateZ');
}

function checkWeights(weights: readonly number[] | undefined, n: number, fn: string, allowInfinity: boolean): number[] {
  if (weights === undefined) return new Array<number>(n).fill(1);
  if (!(Array.isArray(weights) || ArrayBuffer.isView(weights)) || weights.length !== n) {
    throw new InputError(`${fn}: weights must be an array of ${n} numbers, one per entry, got ${describeValue(weights)}`);
  }
  const w = Array.from(weights as ArrayLike<unknown>, (v, i) => {
    if (typeof v !== 'number' || Number.isNaN(v) || v < 0 || (!allowInfinity && !Number.isFinite(v))) {
      throw new InputError(`${fn}: weights[${i}] is ${describeValue(v)}, not a ${allowInfinity ? '' : 'finite '}non-negative number`);
    }
    return v;
  });
  if (!w.some((v) => v > 0)) throw new InputError(`${fn}: every weight is zero`);
  return w;
}

/**
 * The weighted mean rotation of `rotations` (scipy's `Rotation.mean`, Markley et al. 2007): the unit q
 * that maximizes Σ w_i (q·q_i)², i.e. the eigenvector of the largest eigenvalue of Σ w_i q_i q_iᵀ with
 * q_i normalized. It minimizes the weighted sum of squared chordal distances ‖R(q) − R(q_i)‖²_F, and it
 * does not depend on the signs of the q_i (prop. 18). Weights default to 1; they must be finite,
 * non-negative and not all zero. Returns the canonical (w ≥ 0) quaternion.
 */
export function meanRotation(rotations: readonly Quat[], weights?: readonly number[]): Quat {
  const n = checkList(rotations, 'meanRotation', 'rotations', 1);
  const w = checkWeights(weights, n, 'meanRotation', false);
  const k = new Float64Array(16);
  for (let i = 0; i < n; i++) {
    const q = unit(rotations[i]!, 'meanRotation', `rotations[${i}]`);
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) k[4 * r + c] += w[i]! * q[r]! * q[c]!;
  }
  return topEigenvector(k);
}

/** What {@link alignVectors} returns. */
export interface AlignResult {
  /** The rotation R (unit, w ≥ 0) that best turns each b_i onto a_i: a_i ≈ R b_i. */
  readonly rotation: Quat;
  /** √(Σ w_i ‖a_i − R b_i‖²), leaving out the pair of infinite weight (scipy's `rssd`). */
  readonly rssd: number;
  /**
   * scipy's sensitivity matrix (`return_sensitivity=True`): mean(w)/ζ (κ I + B Bᵀ) with the signed singular
   * values s_i of B, ζ = Π(s_i + s_j), κ = Σ s_i s_j; scaled by the noise variance of the vectors it is the
   * covariance of the rotation-vector error.
   * null for one pair or a primary vector, where scipy refuses it.
   */
  readonly sensitivity: Mat3 | null;
}

/**
 * Eigenvalues of the symmetric 3×3 matrix a (rows), largest first, in closed form (Smith 1961: the
 * characteristic cubic solved by the trigonometric formula).
 */
function symmetricEigenvalues3(a: Mat3): [number, number, number] {
  const p1 = a[0][1] ** 2 + a[0][2] ** 2 + a[1][2] ** 2;
  const q = (a[0][0] + a[1][1] + a[2][2]) / 3;
  const p2 = (a[0][0] - q) ** 2 + (a[1][1] - q) ** 2 + (a[2][2] - q) ** 2 + 2 * p1;
  if (p2 === 0) return [q, q, q];
  const p = Math.sqrt(p2 / 6);
  const b = a.map((row, i) => row.map((v, j) => (v - (i === j ? q : 0)) / p));
  const det = b[0]![0]! * (b[1]![1]! * b[2]![2]! - b[1]![2]! * b[2]![1]!) - b[0]![1]! * (b[1]![0]! * b[2]![2]! - b[1]![2]! * b[2]![0]!) + b[0]![2]! * (b[1]![0]! * b[2]![1]! - b[1]![1]! * b[2]![0]!);
  const phi = Math.acos(Math.min(1, Math.max(-1, det / 2))) / 3;
  const e1 = q + 2 * p * Math.cos(phi);
  const e3 = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
  return [e1, 3 * q - e1 - e3, e3];
}

/** scipy's sensitivity matrix of the Wahba solution for B = Σ w a bᵀ (see {@link AlignResult}). */
function alignSensitivity(m: Mat3, meanWeight: number): Mat3 | null {
  const bbt: Mat3 = [0, 1, 2].map((i) => [0, 1, 2].map((j) => m[i]![0]! * m[j]![0]! + m[i]![1]! * m[j]![1]! + m[i]![2]! * m[j]![2]!)) as unknown as Mat3;
  // The two largest singular values from B Bᵀ's eigenvalues; the smallest, signed as scipy corrects it for
  // det B < 0, as det B / (s0 s1): the square root of a tiny eigenvalue would keep only half its digits.
  const [e0, e1] = symmetricEigenvalues3(bbt);
  const s0 = Math.sqrt(Math.max(0, e0));
  const s1 = Math.sqrt(Math.max(0, e1));
  const det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const s2 = det / (s0 * s1);
  const zeta = (s0 + s1) * (s1 + s2) * (s2 + s0);
  const kappa = s0 * s1 + s1 * s2 + s2 * s0;
  const out = bbt.map((row, i) => row.map((v, j) => (meanWeight / zeta) * ((i === j ? kappa : 0) + v)));
  // B of rank below 2 (all pairs parallel) leaves the rotation about them free: no finite sensitivity.
  return out.every((row) => row.every(Number.isFinite)) ? (out as unknown as Mat3) : null;
}

/**
 * The rotation R that best turns the vectors b_i onto the vectors a_i, minimizing Σ w_i ‖a_i − R b_i‖²
 * (Wahba's problem; scipy's `Rotation.align_vectors(a, b, weights)`, argument order included).
 * Davenport's q-method: with B = Σ w_i a_i b_iᵀ, the loss is constant − 2 tr(Rᵀ B), and the maximizing
 * unit q is the top eigenvector of the 4×4 matrix K(B) of `nearestRotationQuat` (the Kabsch solution,
 * reflections excluded). One pair, or a pair of weight Infinity (the primary vector), is aligned exactly
 * as scipy does it: the shortest turn of b onto a ({@link fromUnitVectors}), then the turn about a that
 * best aligns the other (secondary) pairs. Weights default to 1, must be non-negative, at most one
 * Infinity; a primary vector must not be zero. Also returns scipy's sensitivity matrix (null where scipy
 * has none, and where fewer than two independent pairs leave the rotation undetermined).
 */
export function alignVectors(a: readonly Vec3[], b: readonly Vec3[], weights?: readonly number[]): AlignResult {
  const n = checkList(a, 'alignVectors', 'a', 1);
  if (checkList(b, 'alignVectors', 'b', 1) !== n) throw new InputError(`alignVectors: a has ${n} vectors and b has ${b.length}; they must pair up`);
  a.forEach((v, i) => checkVec3(v, 'alignVectors', `a[${i}]`));
  b.forEach((v, i) => checkVec3(v, 'alignVectors', `b[${i}]`));
  const w = checkWeights(weights, n, 'alignVectors', true);
  const inf = w.flatMap((v, i) => (v === Infinity ? [i] : []));
  if (inf.length > 1) throw new InputError(`alignVectors: only one weight may be Infinity (the primary vector), got ${inf.length}`);
  const primary = n === 1 ? 0 : inf[0];
  let rotation: Quat;
  let sensitivity: Mat3 | null = null;
  if (primary !== undefined) {
    const ap = vecUnit(a[primary]!, 'alignVectors', `a[${primary}] (the primary vector)`);
    const qp = fromUnitVectors(b[primary]!, ap);
    let sinSum = 0;
    let cosSum = 0;
    for (let i = 0; i < n; i++) {
      if (i === primary) continue;
      // Turn about ap that best aligns the secondary c = R_p b_i with a_i in the plane normal to ap.
      const c = rotate(qp, b[i]!);
      const ai = a[i]!;
      const cross: Vec3 = [c[1] * ai[2] - c[2] * ai[1], c[2] * ai[0] - c[0] * ai[2], c[0] * ai[1] - c[1] * ai[0]];
      sinSum += w[i]! * (cross[0] * ap[0] + cross[1] * ap[1] + cross[2] * ap[2]);
      cosSum += w[i]! * (c[0] * ai[0] + c[1] * ai[1] + c[2] * ai[2] - (c[0] * ap[0] + c[1] * ap[1] + c[2] * ap[2]) * (ai[0] * ap[0] + ai[1] * ap[1] + ai[2] * ap[2]));
    }
    rotation = n === 1 ? qp : compose(qp, fromAxisAngle(ap, Math.atan2(sinSum, cosSum)));
  } else {
    const m = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (let i = 0; i < n; i++) for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[r]![c]! += w[i]! * a[i]![r]! * b[i]![c]!;
    for (const row of m) for (const v of row) if (!Number.isFinite(v)) throw new InputError('alignVectors: the weighted sums overflow; scale the vectors or weights down');
    rotation = nearestRotationQuat(m as unknown as Mat3);
    sensitivity = alignSensitivity(m as unknown as Mat3, w.reduce((x, y) => x + y, 0) / n);
  }
  rotation = canonical(rotation);
  let sum = 0;
  for (let i = 0; i < n; i++) {
    if (w[i] === Infinity) continue;
    const r = rotate(rotation, b[i]!);
    sum += w[i]! * ((a[i]![0] - r[0]) ** 2 + (a[i]![1] - r[1]) ** 2 + (a[i]![2] - r[2]) ** 2);
  }
  return { rotation, rssd: Math.sqrt(sum), sensitivity };
}
