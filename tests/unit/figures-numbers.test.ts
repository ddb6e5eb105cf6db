/**
 * The numbers the issue-11 figures print (src/widgets/figures/numbers.ts), in Node: what the complex
 * plane, the sandwich, the long way round and the worked example claim is what the library computes.
 */
import { describe, expect, it } from 'vitest';
import { mul, negate } from '../../src/lib/quat/algebra.ts';
import { log } from '../../src/lib/quat/explog.ts';
import { slerp } from '../../src/lib/interp/slerp.ts';
import {
  angleAbout,
  complex,
  longWayNumbers,
  sandwichNumbers,
  turnedBy,
  unitComplex,
  workedNumbers,
  WORKED_KEYS,
} from '../../src/widgets/figures/numbers.ts';
import { workedSpringSolver } from '../../src/widgets/figures/worked-spring.ts';

const DEG = Math.PI / 180;

describe('complex plane', () => {
  it('multiplying by e^{iφ} turns by φ and keeps the length; two turns are one product', () => {
    const p = complex(0.8, 0.9);
    for (const phi of [0.3, -1.2, 2.9]) {
      const zp = mul(unitComplex(phi), p);
      expect(zp[2]).toBe(0);
      expect(zp[3]).toBe(0);
      expect(Math.hypot(zp[0], zp[1])).toBeCloseTo(Math.hypot(0.8, 0.9), 14);
      expect(turnedBy(p, zp)).toBeCloseTo(phi, 14);
    }
    const wz = mul(unitComplex(0.9), unitComplex(0.6));
    expect(wz[0]).toBeCloseTo(Math.cos(1.5), 15);
    expect(wz[1]).toBeCloseTo(Math.sin(1.5), 15);
  });
});

describe('sandwich', () => {
  it('q p has scalar part −sin θ (n·p) and turns p⊥ by θ; q p q* is a vector of the same length turned by 2θ', () => {
    const n: [number, number, number] = [0, 0.6, 0.8];
    const p: [number, number, number] = [1, -0.5, 0.7];
    const np = n[1] * p[1] + n[2] * p[2];
    for (const theta of [0.4, 1.1, -0.7]) {
      const r = sandwichNumbers(n, theta, p);
      expect(r.qp[0]).toBeCloseTo(-Math.sin(theta) * np, 14);
      expect(Math.abs(r.qpq[0])).toBeLessThan(1e-15);
      expect(Math.hypot(r.qpq[1], r.qpq[2], r.qpq[3])).toBeCloseTo(Math.hypot(...p), 14);
      expect(Math.hypot(r.qp[1], r.qp[2], r.qp[3])).toBeLessThan(Math.hypot(...p));
      expect(r.turnPlain).toBeCloseTo(theta, 12);
      expect(r.turnSandwich).toBeCloseTo(2 * theta, 12);
      expect(r.rotationAngle).toBeCloseTo(2 * Math.abs(theta), 12);
    }
    expect(angleAbout([0, 0, 1], [1, 0, 5], [0, 1, -3])).toBeCloseTo(Math.PI / 2, 15);
  });
});

describe('long way round', () => {
  it('with the middle key negated and no alignment Slerp turns 360° − 20° per interval and Squad turns more than 180°', () => {
    const r = longWayNumbers(20 * DEG, true, false);
    expect(r.dots[0]).toBeCloseTo(-Math.cos(10 * DEG), 14);
    expect(r.dots[1]).toBeCloseTo(-Math.cos(10 * DEG), 14);
    expect(r.curves.slerp.turnedFirst).toBeCloseTo(340 * DEG, 10);
    expect(r.curves.slerp.turnedSecond).toBeCloseTo(340 * DEG, 10);
    expect(r.curves.squad.turnedFirst).toBeGreaterThan(Math.PI);
    // On S³ the arc from q0 to −q1 is 170°: half the object's turn.
    expect(r.curves.slerp.arc).toBeCloseTo(2 * 170 * DEG, 10);
  });

  it('the library’s alignment undoes the negation: 20° per interval, as with the keys unflipped', () => {
    const aligned = longWayNumbers(20 * DEG, true, true);
    const plain = longWayNumbers(20 * DEG, false, false);
    expect(aligned.used[1]).toEqual(negate(aligned.keys[1]!));
    expect(aligned.curves.slerp.turnedFirst).toBeCloseTo(20 * DEG, 12);
    expect(aligned.curves.squad.turned).toBeCloseTo(plain.curves.squad.turned, 12);
    expect(plain.curves.slerp.turned).toBeCloseTo(40 * DEG, 12);
  });
});

describe('worked example', () => {
  it('log/exp round trip, Slerp two ways, and Squad’s tangent vectors of eq. 6.15', () => {
    const r = workedNumbers(WORKED_KEYS, 0.3);
    for (let k = 0; k < 4; k++) expect(r.back[k]).toBeCloseTo(r.rel[k]!, 15);
    expect(r.angle).toBeCloseTo(Math.atan2(Math.hypot(r.rel[1], r.rel[2], r.rel[3]), r.rel[0]), 15);
    expect(r.slerpDiff).toBeLessThan(1e-15);
    expect(r.sineForm).toEqual(slerp(r.keys[1]!, r.keys[2]!, 0.3));
    for (const t of r.tangent) {
      const direct = log(mul([t.s[0], -t.s[1], -t.s[2], -t.s[3]], t.s));
      expect(Math.hypot(direct[1], direct[2], direct[3])).toBeLessThan(1e-15);
      for (let k = 0; k < 3; k++) expect(t.toS[k]).toBeCloseTo(-(t.toNext[k]! + t.toPrev[k]!) / 4, 13);
    }
  });

  it('the Spring run lowers F at every iteration from the Slerp start', () => {
    const s = workedSpringSolver(WORKED_KEYS);
    let prev = s.state.energy;
    for (let i = 0; i < 20; i++) {
      const e = s.step(1).energy;
      expect(e).toBeLessThan(prev);
      prev = e;
    }
    expect(s.state.iteration).toBe(20);
  });
});
