/**
 * scipy's own test cases for `scipy.spatial.transform.Rotation` and `Slerp`
 * (scipy/spatial/transform/tests/test_rotation.py), ported to quatlab with scipy's tolerances: quaternion
 * normalisation and canonical form, matrices, rotation vectors, Euler angles, composition stability,
 * mean, align_vectors and Slerp. The reference numbers come from scipy 1.17 itself through
 * tests/fixtures/make-scipy-rotation.py (tests/fixtures/scipy-rotation.json, quaternions as [w, x, y, z]).
 * `close` is scipy's `xp_assert_close`: |actual − desired| ≤ atol + rtol·|desired| with rtol = 4√ε.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  alignVectors, angleBetween, approxEqualRotation, canonical, compose, eulerToMatrix, eulerToQuat, fromRotationVector, matrixToEuler,
  matrixToQuat, meanRotation, normalize, quatToEuler, quatToMatrix, rotate, sameRotation, slerp, toAxisAngle, toRotationVector,
  type EulerOrder, type EulerSequence, type Mat3, type Quat, type Vec3,
} from '../../src/lib/index.ts';

const F = JSON.parse(readFileSync(new URL('../fixtures/scipy-rotation.json', import.meta.url), 'utf8'));
const RTOL = 4 * Math.sqrt(Number.EPSILON);
const DEG = Math.PI / 180;

/** scipy's xp_assert_close: every entry within atol + rtol·|desired|. */
function close(actual: unknown, desired: unknown, { rtol = RTOL, atol = 0 } = {}, where = ''): void {
  const a = (actual as unknown[]).flat(3) as number[];
  const d = (desired as unknown[]).flat(3) as number[];
  expect(a.length, where).toBe(d.length);
  a.forEach((v, i) => {
    const tol = atol + rtol * Math.abs(d[i]!);
    if (!(Math.abs(v - d[i]!) <= tol)) expect.fail(`${where} entry ${i}: ${v} vs scipy ${d[i]} (tolerance ${tol})`);
  });
}

/** ±q chosen to match the reference's sign (scipy compares quaternions after fixing the sign too). */
function sameSign(q: Quat, ref: Quat): Quat {
  return q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}

const flatMat = (m: Mat3): number[] => m.flat();
const weightsOf = (w: (number | 'inf')[] | null): number[] | undefined => w?.map((x) => (x === 'inf' ? Infinity : x));

describe('quaternion normalisation and the canonical form (test_from_quat_*, test_quat_canonical)', () => {
  it('normalize gives scipy from_quat(q).as_quat() for non-unit quaternions, and canonical its canonical=True', () => {
    F.normalize.input.forEach((q: Quat, i: number) => {
      close(sameSign(normalize(q), F.normalize.unit[i]), F.normalize.unit[i], {}, `normalize ${i}`);
      close(canonical(normalize(q)), F.normalize.canonical[i], {}, `canonical ${i}`);
    });
  });
  it('canonical makes the first non-zero of w, x, y, z positive, as scipy does in every case of test_quat_canonical', () => {
    for (const c of F.canonical_cases) close(canonical(c.input), c.canonical, {}, JSON.stringify(c.input));
  });
});

describe('matrices (test_from_matrix_calculation, _pipeline, _normalize, _ortho_output, half turns)', () => {
  it('matrixToQuat of scipy\'s reference matrix is [1, 1, 6, 1]/√39 (xyzw) within atol 1e-8', () => {
    const m = F.matrix.calculation.matrix as Mat3;
    close(matrixToQuat(m, { tol: 1e-6 }), F.matrix.calculation.quat, { atol: 1e-8 });
    close(F.matrix.calculation.quat, [1, 1, 1, 6].map((v) => v / Math.sqrt(39)), { atol: 1e-8 });
  });
  it('ten special_ortho_group matrices go to scipy\'s quaternions and back to the same matrices', () => {
    (F.matrix.pipeline.matrices as Mat3[]).forEach((m, i) => {
      const q = matrixToQuat(m);
      close(sameSign(q, F.matrix.pipeline.quats[i]), F.matrix.pipeline.quats[i], { atol: 1e-15 }, `quat ${i}`);
      close(flatMat(quatToMatrix(q)), flatMat(m), { atol: 1e-15 }, `matrix ${i}`);
    });
  });
  it('a non-orthogonal matrix becomes scipy\'s nearest rotation within atol 1e-6 (orthonormalize)', () => {
    for (const c of F.matrix.normalize) close(flatMat(quatToMatrix(matrixToQuat(c.matrix, { orthonormalize: true }))), flatMat(c.nearest), { atol: 1e-6 });
  });
  it('half turns come out as scipy\'s canonical quaternion from matrixToQuat, and toAxisAngle gives the same axis', () => {
    for (const c of F.matrix.half_turns) {
      const q = matrixToQuat(c.matrix);
      close(q, c.canonical, { atol: 1e-15 });
      const { axis, angle } = toAxisAngle(q);
      expect(angle).toBeCloseTo(Math.PI, 14);
      close([0, ...axis], q, { atol: 1e-15 });
    }
  });
  it('quatToMatrix agrees with scipy as_matrix for random (non-unit) quaternions', () => {
    F.matrix.from_quat.quats.forEach((q: Quat, i: number) => close(flatMat(quatToMatrix(q)), flatMat(F.matrix.from_quat.matrices[i]), { atol: 1e-15 }, `${i}`));
  });
});

describe('rotation vectors (test_from_generic_rotvec, _small_angle, test_as_generic_rotvec, _calc_pipeline)', () => {
  it('fromRotationVector gives scipy\'s quaternions, small angles included (atol 1e-7 as scipy, and to rounding)', () => {
    (F.rotvec.rotvecs as Vec3[]).forEach((r, i) => {
      const q = fromRotationVector(r);
      close(sameSign(q, F.rotvec.quats[i]), F.rotvec.quats[i], { atol: 1e-7 }, `${i}`);
      close(sameSign(q, F.rotvec.quats[i]), F.rotvec.quats[i], { atol: 1e-16 }, `${i}`);
    });
  });
  it('toRotationVector gives scipy\'s as_rotvec, and the pipeline returns the rotation vector', () => {
    (F.rotvec.as_rotvec.quats as Quat[]).forEach((q, i) => close(toRotationVector(q), F.rotvec.as_rotvec.rotvecs[i], {}, `${i}`));
    for (const r of F.rotvec.rotvecs as Vec3[]) if (Math.hypot(...r) < Math.PI) close(toRotationVector(fromRotationVector(r)), r, { atol: 1e-15 });
  });
});

describe('Euler angles (test_as_euler_asymmetric_axes, _symmetric_axes, _degenerate_*, rotation_312, elementary)', () => {
  const orders = Object.keys(F.euler.orders) as EulerOrder[];
  it('covers all 24 orders', () => expect(orders.length).toBe(24));
  for (const order of orders) {
    it(`${order}: eulerToQuat equals scipy from_euler, and quatToEuler gives the angles back within rtol 1e-12 (scipy's)`, () => {
      const proper = order[0]!.toLowerCase() === order[2]!.toLowerCase();
      const angles = (proper ? F.euler.proper_angles : F.euler.tait_bryan_angles) as Vec3[];
      angles.forEach((a, i) => {
        const q = eulerToQuat(a, order);
        close(sameSign(q, F.euler.orders[order].quats[i]), F.euler.orders[order].quats[i], { atol: 1e-15 }, `quat ${i}`);
        close(quatToEuler(q, order), a, { rtol: proper ? 1.1e-13 : 1e-12, atol: 1e-15 }, `angles ${i}`);
        close(quatToEuler(q, order), F.euler.orders[order].angles[i], { rtol: 1e-12, atol: 1e-15 }, `scipy angles ${i}`);
      });
    });
    it(`${order}: at gimbal lock the angles read back build the same matrix, atol 1e-12 (scipy's)`, () => {
      const c = F.euler.degenerate[order];
      (c.angles_deg as Vec3[]).forEach((a, i) => {
        const m = eulerToMatrix(a.map((v) => v * DEG), order);
        close(flatMat(m), flatMat(c.matrices[i]), { atol: 1e-12 }, `matrix ${i}`);
        close(flatMat(eulerToMatrix(matrixToEuler(m, order), order)), flatMat(c.matrices[i]), { atol: 1e-12 }, `round trip ${i}`);
      });
    });
  }
  it('intrinsic ZXY (3-1-2) matrices match scipy\'s within atol 1e-7; the reverse extrinsic order gives the same rotation', () => {
    (F.euler.intrinsic_312.angles_deg as Vec3[]).forEach((a, i) => {
      const r: Vec3 = [a[0] * DEG, a[1] * DEG, a[2] * DEG];
      close(flatMat(eulerToMatrix(r, 'ZXY')), flatMat(F.euler.intrinsic_312.matrices[i]), { atol: 1e-7 });
      expect(sameRotation(eulerToQuat(r, 'ZXY'), eulerToQuat([r[2], r[1], r[0]], 'yxz'), 1e-15)).toBe(true);
    });
  });
  it("one- and two-axis sequences as scipy's from_euler: 'z' 90° and 'zx' (90°, 90°)", () => {
    close(eulerToQuat([90 * DEG], 'z' as EulerSequence), F.euler.z.quat, { atol: 1e-16 });
    close(flatMat(eulerToMatrix([90 * DEG, 90 * DEG], 'zx')), flatMat(F.euler.zx.matrix), { atol: 1e-12 });
    expect(() => eulerToQuat([0, 90 * DEG], 'X')).toThrow(/"X" needs 1 angle, got/);
    expect(() => eulerToQuat([90 * DEG], 'XYZ')).toThrow(/"XYZ" needs 3 angles/);
  });
});

describe('composition stability (test_multiplication_stability)', () => {
  it('50 rounds of rs ← rs·r·rs over 1000 random rotations stay unit within scipy\'s rtol with compose; mul alone drifts', () => {
    const qs = F.stability.qs as Quat[];
    let rs = F.stability.rs as Quat[];
    let raw = F.stability.rs as Quat[];
    const mulRaw = (p: Quat, q: Quat): Quat => [
      p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
      p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
      p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
      p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0],
    ];
    let rawWorst = 0;
    for (const r of qs) {
      // scipy's rs * r * rs: apply rs, then r, then rs (the product rs·r·rs).
      rs = rs.map((x) => compose(compose(x, r), x));
      close(rs.map((x) => Math.hypot(...x)), rs.map(() => 1), {}, 'norms');
      raw = raw.map((x) => mulRaw(mulRaw(x, r), x));
      rawWorst = Math.max(rawWorst, ...raw.map((x) => Math.abs(Math.hypot(...x) - 1)));
    }
    expect(rawWorst).toBeGreaterThan(1e-3);
    expect(F.stability.final_norm_max_dev).toBeLessThan(1e-15);
  });
});

describe('mean (test_mean, test_weighted_mean, scipy\'s mean of random sets)', () => {
  it('the mean of ± turns by θ about ±x, ±y, ±z is the identity, atol 1e-10 (test_mean)', () => {
    const axes: Vec3[] = [[-1, 0, 0], [0, -1, 0], [0, 0, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1]];
    for (let k = 0; k < 100; k++) {
      const t = (k / 99) * (Math.PI / 2);
      const m = meanRotation(axes.map((a) => fromRotationVector([a[0] * t, a[1] * t, a[2] * t])));
      expect(angleBetween(m, [1, 0, 0, 0])).toBeLessThanOrEqual(1e-10);
    }
  });
  it('doubling a weight is including a rotation twice, atol 1e-6 (test_weighted_mean)', () => {
    for (let k = 0; k < 100; k++) {
      const t = (k / 99) * (Math.PI / 2);
      const r0 = fromRotationVector([0, 0, 0]);
      const r1 = fromRotationVector([t, 0, 0]);
      expect(angleBetween(meanRotation([r0, r1, r1]), meanRotation([r0, r1], [1, 2]))).toBeLessThanOrEqual(1e-6);
    }
  });
  it('meanRotation equals scipy\'s mean and weighted mean of random sets (canonical), atol 1e-12', () => {
    for (const s of F.mean.sets) {
      close(meanRotation(s.quats), s.mean, { atol: 1e-12 });
      close(meanRotation(s.quats, s.weights), s.weighted, { atol: 1e-12 });
    }
    expect(() => meanRotation([[1, 0, 0, 0]], [-1])).toThrow(/non-negative/);
    expect(() => meanRotation([[1, 0, 0, 0], [0, 1, 0, 0]], [1])).toThrow(/weights must be an array of 2 numbers/);
  });
});

describe('align_vectors (test_align_vectors_*)', () => {
  const A = F.align;
  const check = (c: { a: Vec3[]; b: Vec3[]; weights: (number | 'inf')[] | null; quat: Quat; rssd: number; sensitivity: Mat3 | null }, atol: number): Quat => {
    const r = alignVectors(c.a, c.b, weightsOf(c.weights));
    // scipy's return_sensitivity=True matrix (none for a primary vector or one pair), to rtol and atol 1e-6.
    if (c.sensitivity === null) expect(r.sensitivity).toBeNull();
    else close(flatMat(r.sensitivity!), flatMat(c.sensitivity), { rtol: 1e-6, atol: 1e-6 }, 'sensitivity');
    // The sign as scipy's (half turns have w = ±0 up to rounding, so canonical may pick either).
    close(sameSign(r.rotation, c.quat), c.quat, { atol }, 'rotation');
    // scipy's rssd is √(Σw(|a|² + |b|²) − 2Σs), which cancels to about 1e-8 near 0; quatlab sums ‖a − Rb‖² directly.
    expect(Math.abs(r.rssd - c.rssd)).toBeLessThanOrEqual(1e-7);
    return r.rotation;
  };
  it('identical sets give the identity, atol 1e-12, rssd 0 within 1e-6 (no_rotation)', () => {
    close(flatMat(quatToMatrix(check(A.no_rotation, 1e-12))), [1, 0, 0, 0, 1, 0, 0, 0, 1], { atol: 1e-12 });
  });
  it('noise-free vectors give the true rotation at scipy\'s rtol and rssd within 1e-7 (no_noise)', () => {
    close(check(A.no_noise, 1e-12), A.no_noise.truth);
  });
  it('noisy vectors (1° angular noise, 100 vectors) give scipy\'s estimate, within 1.5σ of the truth (noise)', () => {
    const q = check(A.noise, 1e-12);
    expect(angleBetween(q, A.noise.truth)).toBeLessThan(1.5 * DEG);
    // The error bounds of the sensitivity (covariance per unit variance), scaled by σ = 1°, stay within 1.5σ.
    const cov = alignVectors(A.noise.a, A.noise.b).sensitivity!;
    for (let i = 0; i < 3; i++) expect(Math.abs(cov[i]![i]! * DEG)).toBeLessThan(1.5 * DEG);
  });
  it('the improper-rotation case (scipy issue #10444) is a proper rotation that maps b onto a within 1e-6', () => {
    const q = check(A.improper, 1e-12);
    A.improper.b.forEach((b: Vec3, i: number) => close(rotate(q, b), A.improper.a[i], { atol: 1e-6 }));
  });
  it('rssd 0.141421356237308 and the sensitivity matrix [[0.2, 0, 0], [0, 1.5, 1], [0, 1, 1]] (rssd_sensitivity), weighted sets match scipy (scaled_weights)', () => {
    check(A.rssd, 1e-12);
    const r = alignVectors(A.rssd.a, A.rssd.b);
    expect(Math.abs(r.rssd - 0.141421356237308)).toBeLessThan(1e-6);
    close(flatMat(r.sensitivity!), [0.2, 0, 0, 0, 1.5, 1, 0, 1, 1], { atol: 1e-6 });
    check(A.weighted, 1e-12);
    const w1 = alignVectors(A.weighted.a, A.weighted.b, A.weighted.a.map(() => 1));
    const w2 = alignVectors(A.weighted.a, A.weighted.b, A.weighted.a.map(() => 2));
    close(w2.rotation, w1.rotation, { atol: 1e-15 });
    close(flatMat(w2.sensitivity!), flatMat(w1.sensitivity!), {}, 'scaled weights leave the sensitivity alone');
    expect(Math.abs(Math.SQRT2 * w1.rssd - w2.rssd)).toBeLessThan(1e-6);
  });
  it('an infinite weight aligns the primary vector exactly and turns about it for the others (align_constrain), atol 1e-12', () => {
    const m = [0, 0, 1, 1, 0, 0, 0, 1, 0];
    close(flatMat(quatToMatrix(check(A.constrain_exact, 1e-12))), m, { atol: 1e-12 });
    const q = check(A.constrain_inexact, 1e-12);
    close(flatMat(quatToMatrix(q)), m, { atol: 1e-12 });
    close(rotate(q, A.constrain_inexact.b[1]), [0, 1, 2], { atol: 1e-12 });
    const r = check(A.constrain_random, 1e-12);
    const a0 = A.constrain_random.a[0] as Vec3;
    const unitA0 = a0.map((v) => v / Math.hypot(...a0));
    const rb0 = rotate(r, A.constrain_random.b[0]);
    close(rb0.map((v) => v / Math.hypot(...rb0)), unitA0, { atol: 1e-12 });
    expect(Math.abs(A.constrain_random.rssd - 1.3101595297515016)).toBeLessThan(1e-12);
  });
  it('parallel, antiparallel and primary-only pairs match scipy (atol 1e-12), the antiparallel ones are half turns', () => {
    check(A.parallel, 1e-12);
    for (const c of A.antiparallel) {
      const q = check(c, 1e-12);
      expect(Math.abs(angleBetween(q, [1, 0, 0, 0]) - Math.PI)).toBeLessThan(1e-12);
      close(rotate(q, c.b[0]), c.a[0], { atol: 1e-12 });
    }
    for (const c of A.primary_only) {
      const q = alignVectors([c.a], [c.b]).rotation;
      close(rotate(q, c.b), c.a, { atol: 1e-12 });
      expect(approxEqualRotation(q, c.quat, 1e-12)).toBe(true);
    }
  });
  it('bad input is refused as scipy refuses it: two infinite weights, mismatched lengths, negative weights', () => {
    expect(() => alignVectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0]], [Infinity, Infinity])).toThrow(/only one weight may be Infinity/);
    expect(() => alignVectors([[1, 0, 0]], [[1, 0, 0], [0, 1, 0]])).toThrow(/must pair up/);
    expect(() => alignVectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0]], [1, -1])).toThrow(/non-negative/);
  });
});

describe('Slerp (test_slerp)', () => {
  it('matches scipy\'s Slerp at the key times and between them, with constant angular velocity and the double-angle identity', () => {
    const keys = F.slerp.keys as Quat[];
    const out = (F.slerp.times as number[]).map((t) => {
      const i = Math.min(Math.floor(t), keys.length - 2);
      // scipy's Slerp takes the short way between consecutive keys (it interpolates the relative rotation).
      const p = keys[i]!;
      const q = keys[i + 1]!;
      const qq = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0 ? ([-q[0], -q[1], -q[2], -q[3]] as Quat) : q;
      return slerp(p, qq, t - i);
    });
    out.forEach((q, i) => close(sameSign(q, F.slerp.quats[i]), F.slerp.quats[i], {}, `time ${F.slerp.times[i]}`));
    const d = (a: Quat, b: Quat): number => Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    close([d(out[0]!, out[2]!)], [d(out[2]!, out[1]!)]);
    close([d(out[3]!, out[4]!)], [d(out[4]!, out[5]!)]);
    close([d(out[1]!, out[3]!)], [2 * d(out[0]!, out[2]!) ** 2 - 1]);
  });
});
