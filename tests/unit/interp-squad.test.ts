/** Squad (report 6.2.1, eqs. 6.14–6.16, prop. 30) and the spherical quadrangle's end derivatives (second seed, 3.3). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  conj,
  log,
  mul,
  normalize,
  sampleCurve,
  slerp,
  squad,
  squadControlPoints,
  squadInnerPoint,
  type Quat,
} from '../../src/lib/index.ts';
import { centralDiff, curveRuns, diff, keySequence, pointRuns, rotDiff, unit } from './interp-helpers.ts';

const norm4 = (q: ArrayLike<number>) => Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
const scaleQ = (q: Quat, s: number): Quat => [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
const addQ = (a: Quat, b: Quat): Quat => [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]];

/** Left and right derivatives dq/dh of a piecewise curve at key i, each from its own segment by central differences. */
function squadSides(keys: readonly Quat[], s: readonly Quat[], i: number): { left: Quat; right: Quat } {
  const left = centralDiff((h) => squad(keys[i - 1]!, keys[i]!, s[i - 1]!, s[i]!, h), 1);
  const right = centralDiff((h) => squad(keys[i]!, keys[i + 1]!, s[i]!, s[i + 1]!, h), 0);
  return { left, right };
}

describe('squadControlPoints (eq. 6.15)', () => {
  it('clamp ends are s_0 = q_0 and s_n = q_n; interior points are unit to 1e-15', () => {
    fc.assert(
      fc.property(keySequence(), (keys) => {
        const s = squadControlPoints(keys);
        expect(s[0]).toEqual(keys[0]);
        expect(s[s.length - 1]).toEqual(keys[keys.length - 1]);
        for (const c of s) expect(Math.abs(norm4(c) - 1)).toBeLessThan(1e-15);
      }),
      curveRuns,
    );
  });

  it('s_i satisfies the derivation of prop. 30: 4 log(q_i* s_i) = log(q_{i−1}* q_i) − log(q_i* q_{i+1}) to 1e-14', () => {
    fc.assert(
      fc.property(keySequence(3, 3), ([a, b, c]) => {
        const s = squadInnerPoint(a!, b!, c!);
        const lhs = scaleQ(log(mul(conj(b!), s)), 4);
        const rhs = addQ(log(mul(conj(a!), b!)), scaleQ(log(mul(conj(b!), c!)), -1));
        expect(diff(lhs.slice(1), rhs.slice(1))).toBeLessThan(1e-14);
      }),
      pointRuns,
    );
  });

  it('phantom ends give the parabola start velocity q_0 (2 L_1 − L_2 / 2), L_k = log(q_0* q_k), to 1e-7', () => {
    fc.assert(
      fc.property(keySequence(3, 5, 0.8), (keys) => {
        const s = squadControlPoints(keys, 'phantom');
        const l1 = log(mul(conj(keys[0]!), keys[1]!));
        const l2 = log(mul(conj(keys[0]!), keys[2]!));
        const want = mul(keys[0]!, [0, 2 * l1[1] - l2[1] / 2, 2 * l1[2] - l2[2] / 2, 2 * l1[3] - l2[3] / 2]);
        const got = centralDiff((h) => squad(keys[0]!, keys[1]!, s[0]!, s[1]!, h), 0);
        expect(diff(got, want)).toBeLessThan(1e-7);
      }),
      curveRuns,
    );
  });
});

describe('squad (eq. 6.14)', () => {
  it('meets its end points bit for bit: squad(…, 0) = q_i and squad(…, 1) = q_{i+1}', () => {
    fc.assert(
      fc.property(unit, unit, unit, unit, (a, b, s0, s1) => {
        expect(squad(a, b, s0, s1, 0)).toEqual([...a]);
        expect(squad(a, b, s0, s1, 1)).toEqual([...b]);
      }),
      pointRuns,
    );
  });

  it("one-sided derivatives agree at every interior key (prop. 30) to 1e-7 on random key sequences, and Slerp's do not", () => {
    fc.assert(
      fc.property(keySequence(3, 7), (keys) => {
        const s = squadControlPoints(keys);
        for (let i = 1; i + 1 < keys.length; i++) {
          const { left, right } = squadSides(keys, s, i);
          expect(diff(left, right)).toBeLessThan(1e-7);
          const sl = centralDiff((h) => slerp(keys[i - 1]!, keys[i]!, h), 1);
          const sr = centralDiff((h) => slerp(keys[i]!, keys[i + 1]!, h), 0);
          // Slerp's velocities q_i log(q_{i−1}* q_i) and q_i log(q_i* q_{i+1}) differ unless the keys lie on one arc
          // with equal steps; random steps of 0.05…1.2 rad never do to within 1e-4.
          expect(diff(sl, sr)).toBeGreaterThan(1e-4);
        }
      }),
      curveRuns,
    );
  });

  it('its end derivatives are those of the spherical quadrangle (seed 3.3): q′(0) = 2 log(s_i q_i⁻¹) q_i + log(q_{i+1} q_i⁻¹) q_i, q′(1) = −2 log(s_{i+1} q_{i+1}⁻¹) q_{i+1} + log(q_{i+1} q_i⁻¹) q_{i+1}, to 1e-8', () => {
    fc.assert(
      fc.property(keySequence(2, 2, 1.2), unit, unit, ([a, b], u0, u1) => {
        // Inner points near the keys (within ≈0.5 rad), as a quadrangle has them.
        const s0 = slerp(a!, u0, 0.15);
        const s1 = slerp(b!, u1, 0.15);
        const L = (x: Quat, y: Quat) => log(mul(x, conj(y)));
        const lq = L(b!, a!);
        const want0 = addQ(scaleQ(mul(L(s0, a!), a!), 2), mul(lq, a!));
        const want1 = addQ(scaleQ(mul(L(s1, b!), b!), -2), mul(lq, b!));
        expect(diff(centralDiff((h) => squad(a!, b!, s0, s1, h), 0), want0)).toBeLessThan(1e-8);
        expect(diff(centralDiff((h) => squad(a!, b!, s0, s1, h), 1), want1)).toBeLessThan(1e-8);
      }),
      pointRuns,
    );
  });
});

describe('squad on the inputs that break other libraries', () => {
  const finiteUnit = (frames: Float64Array) => {
    let worst = 0;
    for (let i = 0; i < frames.length; i += 4) {
      const d = Math.abs(norm4(frames.subarray(i, i + 4)) - 1);
      worst = Number.isNaN(d) ? Infinity : Math.max(worst, d);
    }
    expect(worst).toBeLessThan(1e-14);
  };

  it('sign-flipped key sequences give the same rotations as the unflipped ones when aligned, and finite unit frames when not', () => {
    fc.assert(
      fc.property(keySequence(3, 6), fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }), (keys, flips) => {
        const flipped = keys.map((q, i) => (flips[i] ? scaleQ(q, -1) : q));
        const a = sampleCurve('squad', keys, 120);
        const b = sampleCurve('squad', flipped, 120);
        expect(Array.from(b.keyIndices)).toEqual(Array.from(a.keyIndices));
        let worst = 0;
        for (let i = 0; i < 120; i++) {
          const qa = Array.from(a.frames.subarray(4 * i, 4 * i + 4)) as unknown as Quat;
          const qb = Array.from(b.frames.subarray(4 * i, 4 * i + 4)) as unknown as Quat;
          worst = Math.max(worst, rotDiff(qa, qb));
        }
        expect(worst).toBeLessThan(1e-13);
        finiteUnit(sampleCurve('squad', flipped, 120, { align: false }).frames);
      }),
      curveRuns,
    );
  });

  it('repeated consecutive keys (log of the identity) give finite unit frames and the repeated key over its interval', () => {
    const q = normalize([0.2, 0.4, -0.1, 0.8]);
    const r = normalize([0.9, -0.1, 0.3, 0.1]);
    for (const keys of [[q, q, r], [q, r, r, q], [q, q, q], [q, q]]) {
      for (const ends of ['clamp', 'phantom'] as const) {
        const c = sampleCurve('squad', keys, 40, { squadEnds: ends });
        finiteUnit(c.frames);
      }
    }
    const c = sampleCurve('squad', [q, q, q], 21);
    for (let i = 0; i < 21; i++) expect(diff(c.frames.subarray(4 * i, 4 * i + 4) as unknown as number[], q)).toBeLessThan(1e-15);
  });

  it('exactly antipodal and π − 1e-8 apart keys with alignment off give finite unit frames', () => {
    const q = normalize([0.2, 0.4, -0.1, 0.8]);
    const anti = scaleQ(q, -1);
    const near = normalize(addQ(anti, [0, 1e-8, 0, 0]));
    for (const keys of [[q, anti, q], [q, near, q, anti]]) finiteUnit(sampleCurve('squad', keys, 60, { align: false }).frames);
  });
});
