/** The linear methods of report 6.1.1–6.1.3: LinEuler, LinMat (raw and its rotational part), Lerp raw and normalized. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  TABLE51_ANGLE_AXIS,
  angularSpeed,
  eulerToQuat,
  fromAxisAngle,
  getPreset,
  keysToEuler,
  lerp,
  linEuler,
  linEulerQuat,
  linMatQuat,
  linMatRaw,
  nlerp,
  quatToEuler,
  quatToMatrix,
  sampleCurve,
  sampleLinMat,
  unitNormDeviation,
  type Quat,
} from '../../src/lib/internals.ts';
import { diff, pointRuns, rotDiff, unit } from './interp-helpers.ts';

describe('LinEuler (eq. 6.1)', () => {
  it('is linear in the angles: LinEuler(v0, v1, h) = v0 (1 − h) + v1 h, exact at h = 0 and 1', () => {
    const v0 = [0.1, -0.4, 2] as const;
    const v1 = [1.3, 0.2, -1] as const;
    expect(linEuler(v0, v1, 0)).toEqual([...v0]);
    expect(linEuler(v0, v1, 1)).toEqual([...v1]);
    expect(diff(linEuler(v0, v1, 0.25), [0.4, -0.25, 1.25])).toBeLessThan(1e-15);
  });

  it('on the report\'s Table 5.1 keys (all in the z = 0 hyperplane) leaves that hyperplane between keys, as figure 5.3 describes, while Slerp stays in it', () => {
    const keys = TABLE51_ANGLE_AXIS.map(({ angle, axis }) => fromAxisAngle(axis, angle));
    for (const k of keys) expect(k[3] === 0).toBe(true);
    const c = sampleCurve('lineuler', keys, 550);
    let worst = 0;
    for (let i = 0; i < 550; i++) worst = Math.max(worst, Math.abs(c.frames[4 * i + 3]!));
    expect(worst).toBeGreaterThan(0.05);
    for (const k of c.keyIndices) expect(c.frames[4 * k + 3] === 0).toBe(true);
    // Its frames are unit quaternions (the quaternions of Euler angles): it leaves the hyperplane, not S³.
    for (const d of unitNormDeviation(c.frames)) expect(Math.abs(d)).toBeLessThan(1e-15);
    const s = sampleCurve('slerp', keys, 550);
    for (let i = 0; i < 550; i++) expect(Math.abs(s.frames[4 * i + 3]!)).toBeLessThan(1e-16);
  });

  it('keysToEuler uses quatToEuler\'s principal branch for the first key and unwraps the rest to within π of the previous angles', () => {
    const keys = [eulerToQuat([3.0, 0.1, -3.0]), eulerToQuat([-3.0, 0.2, 3.0])];
    const e = keysToEuler(keys);
    expect(diff(e[0]!, quatToEuler(keys[0]!))).toBe(0);
    expect(diff(e[1]!, [-3.0 + 2 * Math.PI, 0.2, 3.0 - 2 * Math.PI])).toBeLessThan(1e-12);
    // So the first angle goes from 3.0 up through π to 2π − 3, not down through 0: halfway it is π.
    const mid = linEulerQuat(e[0]!, e[1]!, keys[0]!, keys[1]!, 0.5);
    expect(rotDiff(mid, eulerToQuat([Math.PI, 0.15, -Math.PI]))).toBeLessThan(1e-12);
  });

  it('meets its end keys as rotations to 5e-14 in proper-Euler and Tait–Bryan, extrinsic and intrinsic orders', () => {
    fc.assert(
      fc.property(unit, unit, fc.constantFrom(...(['xyz', 'zyx', 'xyx', 'ZXZ', 'YXZ', 'zxz'] as const)), (a, b, order) => {
        const e = keysToEuler([a, b], order);
        expect(rotDiff(linEulerQuat(e[0]!, e[1]!, a, b, 0, order), a)).toBeLessThan(5e-14);
        expect(rotDiff(linEulerQuat(e[0]!, e[1]!, a, b, 1, order), b)).toBeLessThan(5e-14);
      }),
      pointRuns,
    );
  });
});

describe('LinMat (eq. 6.2)', () => {
  it('keeps the raw matrix: halfway between the identity and a half turn about z it is diag(0, 0, 1), determinant 0', () => {
    const m = linMatRaw(quatToMatrix([1, 0, 0, 0]), quatToMatrix([0, 0, 0, 1]), 0.5);
    expect(diff(m.flat(), [0, 0, 0, 0, 0, 0, 0, 0, 1])).toBeLessThan(1e-16);
  });

  it('sampleLinMat reports det = 1 and orthonormality 0 at the keys and det < 1 between them (the chapter\'s defect)', () => {
    const keys = getPreset('table51').keys;
    const r = sampleLinMat(keys, 200);
    for (const k of r.curve.keyIndices) {
      expect(Math.abs(r.determinant[k]! - 1)).toBeLessThan(1e-14);
      expect(r.orthonormality[k]!).toBeLessThan(1e-14);
    }
    const worst = Math.min(...r.determinant);
    expect(worst).toBeLessThan(0.9);
    expect(Math.max(...r.orthonormality)).toBeGreaterThan(0.1);
  });

  it('about one axis, det LinMat(I, R_z(φ), ½) = cos²(φ/2) and its rotational part is R_z(φ/2)', () => {
    for (const phi of [0.3, 1, 2, 3]) {
      const q1: Quat = [Math.cos(phi / 2), 0, 0, Math.sin(phi / 2)];
      const m = linMatRaw(quatToMatrix([1, 0, 0, 0]), quatToMatrix(q1), 0.5);
      // The 2×2 block is ½(I + R(φ)) = cos(φ/2) R(φ/2), determinant cos²(φ/2); the z entry is 1.
      const det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      expect(Math.abs(det - Math.cos(phi / 2) ** 2)).toBeLessThan(1e-15);
      const rot = linMatQuat(quatToMatrix([1, 0, 0, 0]), quatToMatrix(q1), [1, 0, 0, 0], q1, 0.5);
      expect(rotDiff(rot, [Math.cos(phi / 4), 0, 0, Math.sin(phi / 4)])).toBeLessThan(1e-14);
    }
  });

  it('its rotational part is a unit quaternion on the side of the chord, meeting the keys to 1e-14', () => {
    fc.assert(
      fc.property(unit, unit, fc.double({ min: 0, max: 1, noNaN: true }), (a, b0, h) => {
        const b: Quat = a[0] * b0[0] + a[1] * b0[1] + a[2] * b0[2] + a[3] * b0[3] < 0 ? [-b0[0], -b0[1], -b0[2], -b0[3]] : b0;
        const [ma, mb] = [quatToMatrix(a), quatToMatrix(b)];
        const q = linMatQuat(ma, mb, a, b, h);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
        expect(diff(linMatQuat(ma, mb, a, b, 0), a)).toBeLessThan(1e-14);
        expect(diff(linMatQuat(ma, mb, a, b, 1), b)).toBeLessThan(1e-14);
      }),
      pointRuns,
    );
  });
});

describe('Lerp (eq. 6.3)', () => {
  it('raw Lerp is the chord: exact at the ends, norm cos(θ/2) at h = ½ for keys θ apart on S³', () => {
    fc.assert(
      fc.property(unit, unit, (a, b) => {
        expect(diff(lerp(a, b, 0), a)).toBe(0);
        expect(diff(lerp(a, b, 1), b)).toBe(0);
        // √((1 + d)/2) is ill-conditioned as d → −1, so the value check keeps d > −0.99.
        const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        if (d > -0.99) expect(Math.abs(Math.hypot(...lerp(a, b, 0.5)) - Math.sqrt((1 + d) / 2))).toBeLessThan(1e-14);
      }),
      pointRuns,
    );
  });

  it('raw Lerp sampled over keys dips below the unit sphere between them and is returned as computed', () => {
    const c = sampleCurve('lerp', getPreset('table51').keys, 300);
    const dev = unitNormDeviation(c.frames);
    expect(Math.min(...dev)).toBeLessThan(-0.05);
    for (const k of c.keyIndices) expect(Math.abs(dev[k]!)).toBeLessThan(1e-15);
  });

  it("normalized Lerp's angular speed peaks mid-interval, as figure 6.3 shows: rising to the middle step, falling after", () => {
    const a: Quat = [1, 0, 0, 0];
    const b: Quat = [Math.cos(1), Math.sin(1), 0, 0];
    const c = sampleCurve('nlerp', [a, b], 301);
    const s = angularSpeed(c.frames);
    const mid = s.length / 2;
    for (let i = 1; i < mid; i++) expect(s[i]!).toBeGreaterThan(s[i - 1]!);
    for (let i = mid + 1; i < s.length; i++) expect(s[i]!).toBeLessThan(s[i - 1]!);
    // Each step turns by twice the change of the chord point's angle φ(h) = atan2(h sin θ, 1 − h + h cos θ)
    // on S³ (θ = 1 rad): the speed is ∝ 1/‖lerp‖², 1/cos²(θ/2) ≈ 1.30 times faster in the middle.
    const phi = (h: number) => Math.atan2(h * Math.sin(1), 1 - h + h * Math.cos(1));
    for (const i of [0, 75, mid, 299]) expect(Math.abs(s[i]! - 2 * (phi((i + 1) / 300) - phi(i / 300)))).toBeLessThan(1e-14);
    expect(s[mid]! / s[0]!).toBeGreaterThan(1.29);
  });

  it('nlerp of antipodal keys at h = ½ is a RangeError, not NaN', () => {
    expect(() => nlerp([1, 0, 0, 0], [-1, 0, 0, 0], 0.5)).toThrow(RangeError);
  });
});
