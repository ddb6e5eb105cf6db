/** Slerp (report 6.1.5): the five forms of prop. 27 and eq. 6.13, props. 28 and 29, and the inputs that break other libraries. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  SLERP_FORMS,
  alignHemispheres,
  angularSpeed,
  dot,
  normalize,
  sampleCurve,
  slerp,
  slerpArc,
  slerpArcAt,
  slerpFlat,
  type Quat,
} from '../../src/lib/internals.ts';
import { curveRuns, diff, keySequence, onCircle, pointRuns, unit } from './interp-helpers.ts';

const norm4 = (q: ArrayLike<number>) => Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
const h01 = fc.double({ min: 0, max: 1, noNaN: true });

/** A pair p, q at angle θ ∈ [1e-3, π − 1e-3] on S³, with the unit u ⊥ p toward q. */
const pair = fc
  .tuple(unit, unit, fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true }))
  .filter(([p, v]) => Math.abs(dot(p, v)) < 0.99)
  .map(([p, v, theta]) => {
    const d = dot(p, v);
    const u = normalize([v[0] - d * p[0], v[1] - d * p[1], v[2] - d * p[2], v[3] - d * p[3]]);
    return { p, u, theta, q: onCircle(p, u, theta) };
  });

describe('the five Slerp forms (prop. 27, eqs. 6.4–6.7, 6.13)', () => {
  it('agree to 1e-12 for h in [0, 1] on pairs up to π − 1e-3 apart', () => {
    fc.assert(
      fc.property(pair, h01, ({ p, q }, h) => {
        const ref = SLERP_FORMS['sine (6.13)'](p, q, h);
        for (const f of Object.values(SLERP_FORMS)) expect(diff(f(p, q, h), ref)).toBeLessThan(1e-12);
      }),
      pointRuns,
    );
  });

  it('each equals the great-circle point cos(hθ) p + sin(hθ) u to 1e-12, for h in [−1, 2] too', () => {
    fc.assert(
      fc.property(pair, fc.double({ min: -1, max: 2, noNaN: true }), ({ p, u, theta, q }, h) => {
        const want = onCircle(p, u, h * theta);
        for (const f of Object.values(SLERP_FORMS)) expect(diff(f(p, q, h), want)).toBeLessThan(1e-12);
      }),
      pointRuns,
    );
  });

  it('each satisfies Slerp(p, q, h) = Slerp(q, p, 1 − h) to 1e-12', () => {
    fc.assert(
      fc.property(pair, h01, ({ p, q }, h) => {
        for (const f of Object.values(SLERP_FORMS)) expect(diff(f(p, q, h), f(q, p, 1 - h))).toBeLessThan(1e-12);
      }),
      pointRuns,
    );
  });
});

describe('slerp (eq. 6.13, sine form)', () => {
  it('meets its end points bit for bit: slerp(p, q, 0) = p and slerp(p, q, 1) = q', () => {
    fc.assert(
      fc.property(unit, unit, (p, q) => {
        expect(slerp(p, q, 0)).toEqual([...p]);
        expect(slerp(p, q, 1)).toEqual([...q]);
      }),
      pointRuns,
    );
  });

  it('stays on the unit sphere to 2e-16·(1 + |h|)·4 for h in [−3, 4] (prop. 28, eq. 6.10)', () => {
    fc.assert(
      fc.property(unit, unit, fc.double({ min: -3, max: 4, noNaN: true }), (p, q, h) => {
        expect(Math.abs(norm4(slerp(p, q, h)) - 1)).toBeLessThan(8e-16 * (1 + Math.abs(h)));
      }),
      pointRuns,
    );
  });

  it('has constant angular speed along the arc (prop. 28): 2|log| per step equal to 1e-12 over 200 steps', () => {
    fc.assert(
      fc.property(pair, ({ p, q }) => {
        const c = sampleCurve('slerp', [p, q], 201, { align: false });
        const s = angularSpeed(c.frames);
        const mean = s.reduce((a, b) => a + b, 0) / s.length;
        expect(Math.max(...s.map((v) => Math.abs(v - mean)))).toBeLessThan(1e-12);
      }),
      curveRuns,
    );
  });

  it('takes the shorter great arc between p and q (prop. 29): p·slerp(p, q, ½) = cos(θ/2) ≥ 0 even when p·q < 0', () => {
    fc.assert(
      fc.property(pair, ({ p, q, theta }) => {
        const mid = slerp(p, q, 0.5);
        expect(dot(p, mid)).toBeGreaterThanOrEqual(0);
        expect(Math.abs(dot(p, mid) - Math.cos(theta / 2))).toBeLessThan(1e-12);
      }),
      pointRuns,
    );
  });

  it('takes the shorter arc between the rotations when dot(p, q) < 0 and alignment is on', () => {
    const p: Quat = [1, 0, 0, 0];
    const q: Quat = normalize([-0.9, 0.1, 0.2, 0]);
    const [, q2] = alignHemispheres([p, q]);
    expect(dot(p, q2!)).toBeGreaterThan(0);
    const c = sampleCurve('slerp', [p, q], 101);
    const total = angularSpeed(c.frames).reduce((a, b) => a + b, 0);
    // The rotation angle between p and q is 2·acos(|p·q|); the long way would be 2π minus that.
    expect(Math.abs(total - 2 * Math.acos(Math.abs(dot(p, q))))).toBeLessThan(1e-12);
  });

  it('slerpArc + slerpArcAt (the samplers\' per-interval form) equal slerpFlat to 1e-16, also for equal, antipodal and nearly antipodal keys', () => {
    const arc = new Float64Array(9);
    const out = new Float64Array(4);
    const check = (p: Quat, q: Quat, h: number) => {
      const a = Float64Array.from(p);
      const b = Float64Array.from(q);
      slerpArc(arc, 0, a, 0, b, 0);
      slerpArcAt(out, 0, arc, 0, h);
      expect(diff(Array.from(out), slerp(p, q, h))).toBeLessThan(1e-16 * (2 + Math.abs(h)));
    };
    fc.assert(fc.property(unit, unit, fc.double({ min: -2, max: 3, noNaN: true }), check), pointRuns);
    const p = normalize([0.3, -0.5, 0.7, 0.4]);
    const perp = normalize([-p[1], p[0], p[3], -p[2]]);
    for (const h of [0.1, 0.5, 0.9, 1.7]) {
      for (const q of [p, [-p[0], -p[1], -p[2], -p[3]] as Quat, onCircle(p, perp, Math.PI - 1e-8), onCircle(p, perp, 1e-8)]) check(p, q, h);
    }
  });

  it('the flat kernel writes the same numbers as the tuple version at any offsets', () => {
    fc.assert(
      fc.property(unit, unit, h01, (p, q, h) => {
        const a = new Float64Array(9);
        const b = new Float64Array(7);
        a.set(p, 5);
        b.set(q, 2);
        const out = new Float64Array(6);
        slerpFlat(out, 1, a, 5, b, 2, h);
        expect(Array.from(out.subarray(1, 5))).toEqual([...slerp(p, q, h)]);
      }),
      pointRuns,
    );
  });
});

describe('slerp on the inputs that break other libraries', () => {
  const p = normalize([0.3, -0.5, 0.7, 0.4]);
  const u = normalize([0.5, 0.3, 0, 0]);
  const perp = normalize([u[0] - dot(p, u) * p[0], u[1] - dot(p, u) * p[1], u[2] - dot(p, u) * p[2], u[3] - dot(p, u) * p[3]]);
  const hs = [-2, -0.5, 0, 0.1, 0.25, 0.5, 0.75, 0.9, 1, 1.5, 3];

  it('identical keys give p for every h, to one rounding per unit of |h| (3e-16·(1 + |h|))', () => {
    for (const h of [...hs, 1e3]) expect(diff(slerp(p, p, h), p)).toBeLessThan(3e-16 * (1 + Math.abs(h)));
  });

  it('keys 1e-8 rad apart give the great-circle point to 1e-15, with no 0/0', () => {
    const q = onCircle(p, perp, 1e-8);
    for (const h of hs) {
      const got = slerp(p, q, h);
      expect(diff(got, onCircle(p, perp, h * 1e-8))).toBeLessThan(1e-15);
      expect(Math.abs(norm4(got) - 1)).toBeLessThan(1e-15);
    }
  });

  it('a dot product that rounds above 1 gives finite unit quaternions', () => {
    // Find a unit quaternion whose dot product with itself rounds above 1 (seeded search over a fixed list).
    let q: Quat | undefined;
    for (let k = 1; k < 2000 && q === undefined; k++) {
      const c = normalize([Math.sin(k), Math.cos(3 * k), Math.sin(7 * k), Math.cos(k / 3)]);
      if (dot(c, c) > 1) q = c;
    }
    expect(q).toBeDefined();
    const r = q!;
    const near: Quat = [r[0], r[1], r[2], r[3] + 1e-17];
    for (const h of hs) {
      for (const got of [slerp(r, r, h), slerp(r, near, h), slerp(near, r, h)]) {
        expect(got.every(Number.isFinite)).toBe(true);
        expect(Math.abs(norm4(got) - 1)).toBeLessThan(1e-15);
      }
    }
  });

  it('keys π − 1e-8 apart (nearly antipodal, not aligned) give unit points on a great circle through both', () => {
    const q = onCircle(p, perp, Math.PI - 1e-8);
    for (const h of hs) {
      const got = slerp(p, q, h);
      expect(Math.abs(norm4(got) - 1)).toBeLessThan(1e-15);
      // The angle from p grows linearly in h: p·slerp = cos(h(π − 1e-8)).
      expect(Math.abs(dot(p, got) - Math.cos(h * (Math.PI - 1e-8)))).toBeLessThan(1e-12);
    }
    expect(diff(slerp(p, q, 1), q)).toBe(0);
  });

  it('exactly antipodal keys take the documented arc through p·i, and the power form 6.4 agrees', () => {
    const q: Quat = [-p[0], -p[1], -p[2], -p[3]];
    const pi: Quat = [-p[1], p[0], p[3], -p[2]];
    for (const h of hs) {
      const got = slerp(p, q, h);
      expect(diff(got, onCircle(p, pi, h * Math.PI))).toBeLessThan(1e-15);
      expect(diff(got, SLERP_FORMS['p(p*q)^h (6.4)'](p, q, h))).toBeLessThan(1e-12);
    }
  });

  it('h outside [0, 1] follows the great circle with no switch to lerp: keys 1e-6 apart extrapolated to h = 1e6 turn 1 rad', () => {
    const q = onCircle(p, perp, 1e-6);
    for (const h of [-1e6, -1e3, 1e3, 1e6]) {
      const got = slerp(p, q, h);
      expect(Math.abs(norm4(got) - 1)).toBeLessThan(1e-14);
      expect(diff(got, onCircle(p, perp, h * 1e-6))).toBeLessThan(1e-9);
    }
  });

  /** For random pairs Ω = theta apart and h in [−2, 3]: unit norm, and the frame on the great circle at hΩ. */
  function onTheCircle(theta: number, runs: { numRuns: number; seed: number }): void {
    fc.assert(
      fc.property(pair, fc.double({ min: -2, max: 3, noNaN: true }), ({ p, u }, h) => {
        const got = slerp(p, onCircle(p, u, theta), h);
        expect(Math.abs(norm4(got) - 1)).toBeLessThan(8e-16 * (1 + Math.abs(h)));
        expect(diff(got, onCircle(p, u, h * theta))).toBeLessThan(2e-15 * (1 + Math.abs(h)));
      }),
      runs,
    );
  }

  it('one Gram–Schmidt pass where ‖r‖ ≥ 1/2, two below: unit norm and the great circle hold on both sides of 30° and 150°', () => {
    // ‖r‖ = sin Ω crosses 1/2 at Ω = 30° and 150°; just above it slerpFlat skips the second pass.
    for (const deg of [29.9, 30, 30.1, 90, 149.9, 150, 150.1]) onTheCircle((deg * Math.PI) / 180, { numRuns: 300, seed: 16 });
  });

  it('the arc angle by asin or acos: on both sides of the switches at 45.6° and 134.4° (cos Ω = ±0.7) and of the inline sin/cos range (hΩ = 45°, 135°) the frame is on the great circle at hΩ', () => {
    const switches = [Math.acos(0.7), Math.acos(-0.7), Math.PI / 4, (3 * Math.PI) / 4];
    const angles = switches.flatMap((a) => [a - 1e-9, a, a + 1e-9, a * (1 - 1e-3), a * (1 + 1e-3)]);
    for (const theta of [...angles, 1e-7, 0.3, 1, 2, 3, Math.PI - 1e-7]) onTheCircle(theta, { numRuns: 100, seed: 46 });
    // Where hΩ itself lands on a switch of the inline sin/cos (h·Ω = π/4 and 3π/4 exactly, for Ω = 2.7).
    const p: Quat = [1, 0, 0, 0], u: Quat = [0, 0, 0, 1];
    for (const x of [Math.PI / 4, (3 * Math.PI) / 4]) {
      for (const e of [-1e-12, 0, 1e-12]) expect(diff(slerp(p, onCircle(p, u, 2.7), (x + e) / 2.7), onCircle(p, u, x + e))).toBeLessThan(4e-16);
    }
  });

  it('sampled over random aligned key sequences it gives finite unit frames', () => {
    fc.assert(
      fc.property(keySequence(), (keys) => {
        const c = sampleCurve('slerp', keys, 300);
        let worst = 0;
        for (let i = 0; i < 300; i++) worst = Math.max(worst, Math.abs(norm4(c.frames.subarray(4 * i, 4 * i + 4)) - 1));
        expect(worst).toBeLessThan(1e-15);
      }),
      curveRuns,
    );
  });
});
