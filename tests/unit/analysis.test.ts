/** The analysis layer: velocity (eq. 5.1), angular speed, curvature κ̃ (eqs. 6.25, 6.26), energy (eqs. 6.23, 6.24, 6.43), unit norm, C¹ jumps, arc length. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  InputError,
  angularSpeed,
  arcLength,
  maxRotationBetween,
  curvature,
  curveFromQuats,
  energy,
  getPreset,
  keyDerivativeJumps,
  maxUnitNormDeviation,
  sampleCurve,
  unitNormDeviation,
  velocity,
  type Quat,
} from '../../src/lib/index.ts';
import { curveRuns, keySequence, onCircle } from './interp-helpers.ts';

const flat = (qs: readonly Quat[]) => {
  const f = new Float64Array(4 * qs.length);
  qs.forEach((q, i) => f.set(q, 4 * i));
  return f;
};

/** N points on a circle of radius r in the w-x plane, α radians apart: a curve of known curvature. */
function circle(n: number, r: number, alpha: number): Float64Array {
  const qs: Quat[] = [];
  for (let i = 0; i < n; i++) qs.push([r * Math.cos(i * alpha), r * Math.sin(i * alpha), 0, 0]);
  return flat(qs);
}

describe('velocity (eq. 5.1)', () => {
  it('omits the first and last frame and averages the two neighbour distances: entry j is frame j + 1', () => {
    const f = flat([[1, 0, 0, 0], [1, 1, 0, 0], [1, 1, 3, 0], [1, 1, 3, 4]]);
    expect(Array.from(velocity(f))).toEqual([(1 + 3) / 2, (3 + 4) / 2]);
  });

  it('on Slerp between two keys is the constant chord 2 sin(α/2) of the step angle α', () => {
    const c = sampleCurve('slerp', [[1, 0, 0, 0], [Math.cos(1), 0, Math.sin(1), 0]], 101);
    for (const v of velocity(c.frames)) expect(Math.abs(v - 2 * Math.sin(0.005))).toBeLessThan(1e-15);
  });
});

describe('angularSpeed', () => {
  it('is the rotation angle 2|log(q_i* q_{i+1})| per step, sign-insensitive, accurate for 1e-9 steps', () => {
    const p: Quat = [1, 0, 0, 0];
    const u: Quat = [0, 0, 0, 1];
    const f = flat([p, onCircle(p, u, 1e-9), onCircle(p, u, 0.3), [-Math.cos(0.5), 0, 0, -Math.sin(0.5)]]);
    const s = angularSpeed(f);
    expect(Math.abs(s[0]! - 2e-9)).toBeLessThan(1e-24);
    expect(Math.abs(s[1]! - 2 * (0.3 - 1e-9))).toBeLessThan(1e-15);
    // The last frame is −(rotation by 1 rad about z): the step is 2·0.2 either sign.
    expect(Math.abs(s[2]! - 0.4)).toBeLessThan(1e-15);
  });
});

describe('curvature (eqs. 6.25, 6.26)', () => {
  it('with l = average is 0 on great circles of any radius (q″ is radial and eq. 6.25 removes it) and the geodesic curvature w/ρ = 0.75 on the small circle w = 0.6', () => {
    for (const r of [0.5, 1, 2]) {
      // Rounding of the second difference (≈1e-16) divided by l² ≈ 1e-4 r²: a few 1e-12.
      for (const k of curvature(circle(50, r, 0.01), 'average')) expect(k).toBeLessThan(1e-11 / r);
    }
    for (const alpha of [0.01, 0.1, 0.5]) {
      const qs: Quat[] = [];
      for (let i = 0; i < 20; i++) qs.push([0.6, 0.8 * Math.cos(alpha * i), 0.8 * Math.sin(alpha * i), 0]);
      // l is the chord 2ρ sin(α/2), so q″ = −e_r/ρ exactly and κ̃ = q″ + q = [0.6, (0.8 − 1/ρ) e_r], of length 0.75.
      for (const k of curvature(flat(qs), 'average')) expect(Math.abs(k - 0.75)).toBeLessThan(1e-10);
    }
  });

  it('with l = 1 is per frame step: on the unit circle it is 0 (q″ is radial, removed by eq. 6.25) and off a great circle it is not', () => {
    for (const k of curvature(circle(20, 1, 0.1), 'one')) expect(k).toBeLessThan(1e-15);
    // A small circle of S³ (constant w = 0.6): q″ has a tangential part.
    const qs: Quat[] = [];
    for (let i = 0; i < 20; i++) qs.push([0.6, 0.8 * Math.cos(0.1 * i), 0.8 * Math.sin(0.1 * i), 0]);
    const tangential = 0.8 * (2 - 2 * Math.cos(0.1)) * 0.6; // |q″| · sin of the angle between q″ and q
    for (const k of curvature(flat(qs), 'one')) expect(Math.abs(k - tangential)).toBeLessThan(1e-14);
  });

  it('keeps the denominator q·q of eq. 6.25 for non-unit frames: scaling the curve by s scales κ̃ (l = 1) by s', () => {
    const qs: Quat[] = [];
    for (let i = 0; i < 10; i++) qs.push([0.6, 0.8 * Math.cos(0.1 * i), 0.8 * Math.sin(0.1 * i), 0]);
    const a = curvature(flat(qs));
    const b = curvature(flat(qs.map((q) => [3 * q[0], 3 * q[1], 3 * q[2], 3 * q[3]] as Quat)));
    a.forEach((k, i) => expect(Math.abs(b[i]! - 3 * k)).toBeLessThan(1e-14));
  });
});

describe('energy (eq. 6.23)', () => {
  const smallCircle = (n: number): Float64Array => {
    const qs: Quat[] = [];
    for (let i = 0; i < n; i++) qs.push([0.6, 0.8 * Math.cos(0.1 * i), 0.8 * Math.sin(0.1 * i), 0]);
    return flat(qs);
  };

  it('with l = 1 (eq. 6.43) is the sum of ‖κ̃‖² over the interior frames i = 1 … N − 2', () => {
    const f = smallCircle(12);
    const k = curvature(f, 'one');
    expect(Math.abs(energy(f) - k.reduce((a, b) => a + b * b, 0))).toBeLessThan(1e-16);
    expect(k.length).toBe(10);
  });

  it('with l = average (eq. 6.24) weights each term by the centred width and uses it in q″', () => {
    const f = smallCircle(12);
    const k = curvature(f, 'average');
    const l = 2 * 0.8 * Math.sin(0.05);
    expect(Math.abs(energy(f, { l: 'average' }) - l * k.reduce((a, b) => a + b * b, 0))).toBeLessThan(1e-14);
  });

  it('weights the terms of interior key frames by c_k and ignores the end keys, which have no term', () => {
    const f = smallCircle(12);
    const k = curvature(f, 'one');
    const e = energy(f, { ck: 1.2, keyIndices: [0, 4, 11] });
    const want = k.reduce((a, b, j) => a + (j + 1 === 4 ? 1.2 : 1) * b * b, 0);
    expect(Math.abs(e - want)).toBeLessThan(1e-16);
  });

  it('is 0 for Slerp between two keys, and Squad\'s is far below Slerp\'s on Table 5.1 (figures 5.1, 5.2)', () => {
    const two = sampleCurve('slerp', [[1, 0, 0, 0], [0.6, 0.8, 0, 0]], 50);
    expect(energy(two.frames)).toBeLessThan(1e-28);
    const keys = getPreset('table51').keys;
    expect(energy(sampleCurve('squad', keys, 550).frames)).toBeLessThan(energy(sampleCurve('slerp', keys, 550).frames) / 10);
  });

  it('rejects an unknown width, ck without keyIndices, fewer than three frames and zero frames', () => {
    const f = smallCircle(5);
    expect(() => energy(f, { l: 'chord' as never })).toThrow(/unknown parameter width "chord"/);
    expect(() => energy(f, { ck: 1.2 })).toThrow(/needs keyIndices/);
    expect(() => energy(f.subarray(0, 8))).toThrow(/at least 3 frames/);
    expect(() => energy(flat([[1, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0]]))).toThrow(/frame 1 is the zero quaternion/);
    expect(() => energy(new Float64Array([1, 0, 0]))).toThrow(InputError);
    expect(() => velocity(new Float64Array([1, 0, 0, 0, NaN, 0, 0, 0, 1, 0, 0, 0]))).toThrow(/frame 1 has a non-finite/);
  });
});

describe('unitNormDeviation', () => {
  it('is ‖q‖ − 1 per frame: 0 for Slerp, negative for raw Lerp between keys', () => {
    expect(Array.from(unitNormDeviation(flat([[2, 0, 0, 0], [0, 0.6, 0, 0]])))).toEqual([1, -0.4]);
    const keys = getPreset('table51').keys;
    expect(maxUnitNormDeviation(sampleCurve('slerp', keys, 300).frames)).toBeLessThan(1e-15);
    expect(Math.min(...unitNormDeviation(sampleCurve('lerp', keys, 300).frames))).toBeLessThan(-0.05);
  });
});

describe('keyDerivativeJumps (a numerical C¹ check)', () => {
  it("Squad's jump shrinks like the step squared (prop. 30: C¹) while Slerp's stays (figure 5.1's breaks)", () => {
    fc.assert(
      fc.property(keySequence(3, 6, 1.0), (keys) => {
        const coarse = keyDerivativeJumps(sampleCurve('squad', keys, 60 * keys.length, { distribute: 'uniform' }));
        const fine = keyDerivativeJumps(sampleCurve('squad', keys, 240 * keys.length, { distribute: 'uniform' }));
        const slerp = keyDerivativeJumps(sampleCurve('slerp', keys, 240 * keys.length, { distribute: 'uniform' }));
        coarse.forEach((j, i) => {
          // Four times the frames: second-order one-sided differences shrink the error ≈16×; allow 8×.
          expect(fine[i]!.jump).toBeLessThan(Math.max(j.jump / 8, 1e-9));
          expect(fine[i]!.jump).toBeLessThan(2e-3);
          expect(slerp[i]!.relative).toBeGreaterThan(1e-2);
        });
      }),
      { ...curveRuns, numRuns: 20 },
    );
  });

  it('reports per unit h the exact derivative of a Slerp segment, q log(p* q), from each side', () => {
    const a: Quat = [1, 0, 0, 0];
    const b: Quat = [Math.cos(0.4), Math.sin(0.4), 0, 0];
    const c: Quat = [Math.cos(0.4), 0, Math.sin(0.4), 0];
    const [j] = keyDerivativeJumps(sampleCurve('slerp', [b, a, c], 201, { distribute: 'uniform' }));
    // Left: arriving at a from b along x, velocity a·log(b* a) = [0, −0.4, 0, 0]; right: leaving toward c, [0, 0, 0.4, 0].
    expect(Math.max(...j!.left.map((v, k) => Math.abs(v - [0, -0.4, 0, 0][k]!)))).toBeLessThan(1e-5);
    expect(Math.max(...j!.right.map((v, k) => Math.abs(v - [0, 0, 0.4, 0][k]!)))).toBeLessThan(1e-5);
    expect(Math.abs(j!.jump - 0.4 * Math.SQRT2)).toBeLessThan(1e-5);
  });

  it('works with one step per interval (first-order differences: the jump is ‖q_0 − 2q_1 + q_2‖) and rejects broken keyIndices', () => {
    const qs: Quat[] = [[1, 0, 0, 0], [Math.cos(0.1), Math.sin(0.1), 0, 0], [Math.cos(0.2), Math.sin(0.2), 0, 0]];
    const c = curveFromQuats(qs, [0, 1, 2]);
    const [j] = keyDerivativeJumps(c);
    const second = qs[0]!.map((v, k) => v - 2 * qs[1]![k]! + qs[2]![k]!);
    expect(Math.abs(j!.jump - Math.hypot(...second))).toBeLessThan(1e-16);
    expect(() => keyDerivativeJumps({ frames: c.frames, keyIndices: Int32Array.from([0, 2, 1]) })).toThrow(InputError);
  });
});

describe('arcLength', () => {
  it('is the sum of the great-arc angles between consecutive (normalized) frames', () => {
    const c = sampleCurve('slerp', [[1, 0, 0, 0], [Math.cos(1.2), 0, 0, Math.sin(1.2)]], 77);
    expect(Math.abs(arcLength(c.frames) - 1.2)).toBeLessThan(1e-14);
    const l = sampleCurve('lerp', [[1, 0, 0, 0], [Math.cos(1.2), 0, 0, Math.sin(1.2)]], 77);
    expect(Math.abs(arcLength(l.frames) - 1.2)).toBeLessThan(1e-14);
    expect(() => arcLength(flat([[1, 0, 0, 0], [0, 0, 0, 0]]))).toThrow(/frame 1 is zero/);
  });
});

describe('maxRotationBetween', () => {
  it('is the largest rotation angle between corresponding frames, sign-insensitive', () => {
    const a = sampleCurve('slerp', [[1, 0, 0, 0], [Math.cos(0.6), 0, 0, Math.sin(0.6)]], 7).frames;
    const b = sampleCurve('slerp', [[1, 0, 0, 0], [Math.cos(0.3), 0, 0, Math.sin(0.3)]], 7).frames;
    // Frame i of a turns 1.2·i/6 rad about z, of b 0.6·i/6: the last frames are 0.6 rad apart.
    expect(Math.abs(maxRotationBetween(a, b) - 0.6)).toBeLessThan(1e-15);
    expect(Math.abs(maxRotationBetween(a, b.map((v) => -v)) - 0.6)).toBeLessThan(1e-15);
    expect(maxRotationBetween(a, a)).toBe(0);
    expect(() => maxRotationBetween(a, b.subarray(0, 24))).toThrow(/7 and 6 frames/);
  });
});
