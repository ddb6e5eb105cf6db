/** sinCos and arcTan2 (src/lib/quat/trig.ts) against Math.sin, Math.cos and Math.atan2: within 2^-52, zeros exact, large and non-finite arguments handed over. */
import { describe, expect, it } from 'vitest';
import { arcTan2, sinCos } from '../../src/lib/quat/trig.ts';
import { mulberry32 } from '../../src/lib/quat/random.ts';

const out = new Float64Array(2);
const worstAgainstMath = (xs: Iterable<number>) => {
  let worst = 0;
  for (const x of xs) {
    sinCos(out, 0, x);
    worst = Math.max(worst, Math.abs(out[0]! - Math.sin(x)), Math.abs(out[1]! - Math.cos(x)));
  }
  return worst;
};

function* uniform(n: number, lo: number, hi: number, seed: number) {
  const r = mulberry32(seed);
  for (let i = 0; i < n; i++) yield lo + (hi - lo) * r();
}

describe('sinCos', () => {
  it('is within 2^-52 of Math.sin / Math.cos on [−π, π], [−100, 100] and [−2^19, 2^19]', () => {
    expect(worstAgainstMath(uniform(200_000, -Math.PI, Math.PI, 1))).toBeLessThanOrEqual(2 ** -52);
    expect(worstAgainstMath(uniform(100_000, -100, 100, 2))).toBeLessThanOrEqual(2 ** -52);
    expect(worstAgainstMath(uniform(100_000, -(2 ** 19), 2 ** 19, 3))).toBeLessThanOrEqual(2 ** -52);
  });

  it('keeps relative accuracy for tiny arguments and next to multiples of π/2', () => {
    for (const x of [1e-300, 5e-324, 1e-8, 0.1, Math.PI / 4, Math.PI / 2, Math.PI, (3 * Math.PI) / 2, 2 * Math.PI, 100 * Math.PI]) {
      for (const y of [x, -x, x * (1 + 2 ** -52), x * (1 - 2 ** -52)]) {
        sinCos(out, 0, y);
        const s = Math.sin(y), c = Math.cos(y);
        // A bound relative to the value itself, not to 1: near a zero of sin or cos the small one must be accurate too.
        const ulp = (v: number) => Math.max(Math.abs(v) * 2 ** -52, 5e-324);
        expect(Math.abs(out[0]! - s), `sin ${y}`).toBeLessThanOrEqual(2 * ulp(s));
        expect(Math.abs(out[1]! - c), `cos ${y}`).toBeLessThanOrEqual(2 * ulp(c));
      }
    }
  });

  it('sin 0 = 0 and cos 0 = 1 exactly, for +0 and −0', () => {
    for (const z of [0, -0]) {
      sinCos(out, 0, z);
      expect(out[0]).toBe(0);
      expect(out[1]).toBe(1);
    }
  });

  it('hands large, infinite and NaN arguments to Math.sin / Math.cos', () => {
    for (const x of [2 ** 19 + 0.5, 1e10, -1e300, Infinity, -Infinity, Number.NaN]) {
      sinCos(out, 0, x);
      expect(Object.is(out[0], Math.sin(x))).toBe(true);
      expect(Object.is(out[1], Math.cos(x))).toBe(true);
    }
  });

  it('writes at the offset it is given and nowhere else', () => {
    const a = new Float64Array(5).fill(7);
    sinCos(a, 2, 1);
    expect([a[0], a[1], a[4]]).toEqual([7, 7, 7]);
    expect(Math.abs(a[2]! - Math.sin(1))).toBeLessThanOrEqual(2 ** -52);
    expect(Math.abs(a[3]! - Math.cos(1))).toBeLessThanOrEqual(2 ** -52);
  });
});

describe('arcTan2', () => {
  const ulp = (v: number) => Math.max(Math.abs(v) * 2 ** -52, 5e-324);
  it('is within 2^-52 of Math.atan2 over the four quadrants and every breakpoint of the reduction', () => {
    const r = mulberry32(4);
    let worst = 0;
    for (let i = 0; i < 200_000; i++) {
      const y = (r() - 0.5) * 10 ** (6 * r() - 3), x = (r() - 0.5) * 10 ** (6 * r() - 3);
      worst = Math.max(worst, Math.abs(arcTan2(y, x) - Math.atan2(y, x)));
    }
    for (const t of [0.4375, 0.6875, 1.1875, 2.4375, 2 ** 66]) {
      for (const f of [1 - 2 ** -52, 1, 1 + 2 ** -52]) {
        for (const [sy, sx] of [[1, 1], [1, -1], [-1, 1], [-1, -1]]) worst = Math.max(worst, Math.abs(arcTan2(sy! * t * f, sx!) - Math.atan2(sy! * t * f, sx!)));
      }
    }
    expect(worst).toBeLessThanOrEqual(2 ** -52);
  });

  it('keeps relative accuracy for tiny and huge ratios (angles near 0, ±π/2 and ±π)', () => {
    for (const [y, x] of [[1e-300, 1], [1e-20, 3], [1, 1e-300], [3, 1e-20], [1e-20, -1], [-1e-300, -1], [1e300, 1e-300], [5e-324, 1]]) {
      const got = arcTan2(y!, x!), want = Math.atan2(y!, x!);
      expect(Math.abs(got - want), `atan2(${y}, ${x})`).toBeLessThanOrEqual(ulp(want));
    }
  });

  it('hands zero, infinite and NaN arguments to Math.atan2 (signed zeros and infinities as IEEE says)', () => {
    for (const y of [0, -0, Infinity, -Infinity, Number.NaN, 1]) {
      for (const x of [0, -0, Infinity, -Infinity, Number.NaN, -1]) expect(Object.is(arcTan2(y, x), Math.atan2(y, x)), `atan2(${y}, ${x})`).toBe(true);
    }
  });
});
