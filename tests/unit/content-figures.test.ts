/**
 * The pure math behind the chapter figures (src/widgets/figures): the Euler chain the gimbal and the
 * converter draw, and the planar curves of report 6.2 (the three-lerp Bézier form, the natural spline).
 */
import { describe, expect, it } from 'vitest';
import { eulerToQuat, EULER_ORDERS } from '../../src/lib/quat/euler.ts';
import { sameRotation } from '../../src/lib/quat/algebra.ts';
import type { Vec3 } from '../../src/lib/quat/types.ts';
import { chain, stages } from '../../src/widgets/figures/euler-chain.ts';
import { bending, bez, catmullRom, curvatureAt, naturalSpline, wattBezier, type P } from '../../src/lib/analysis/plane.ts';

const TOL = 1e-12;

describe('gimbal chain', () => {
  it('the product of the three rings, outermost first, is eulerToQuat for all 24 orders', () => {
    const angles: Vec3 = [0.3, -0.7, 1.1];
    for (const order of EULER_ORDERS) {
      const q = stages(chain(angles, order))[2];
      expect(sameRotation(q, eulerToQuat(angles, order), TOL), order).toBe(true);
    }
  });

  it('puts the first angle innermost for fixed axes and outermost for moving axes', () => {
    expect(chain([1, 2, 3], 'xyz').map((l) => `${l.axis}${l.angle}`)).toEqual(['z3', 'y2', 'x1']);
    expect(chain([1, 2, 3], 'XYZ').map((l) => `${l.axis}${l.angle}`)).toEqual(['x1', 'y2', 'z3']);
  });
});

describe('planar curves of report 6.2', () => {
  const P1: P = [0, 0];
  const P2: P = [10, 0];
  const B1: P = [2, 5];
  const A2: P = [7, 4];
  const lin = (a: P, b: P, h: number): P => [a[0] * (1 - h) + b[0] * h, a[1] * (1 - h) + b[1] * h];

  it('wattBezier is the three-lerp formula lin(lin(P1, P2, h), lin(B1, A2, h), 2h(1-h)) at every h', () => {
    const c = wattBezier(P1, P2, B1, A2);
    for (let k = 0; k <= 20; k++) {
      const h = k / 20;
      const want = lin(lin(P1, P2, h), lin(B1, A2, h), 2 * h * (1 - h));
      const got = bez(c, h);
      expect(Math.abs(got[0] - want[0]) + Math.abs(got[1] - want[1])).toBeLessThan(1e-12);
    }
  });

  it('the three-lerp form leaves P1 with velocity (P2 - P1) + 2(B1 - P1), not along B1 - P1', () => {
    const c = wattBezier(P1, P2, B1, A2);
    const v: P = [3 * (c[1][0] - c[0][0]), 3 * (c[1][1] - c[0][1])];
    expect(v[0]).toBeCloseTo(10 + 2 * 2, 12);
    expect(v[1]).toBeCloseTo(2 * 5, 12);
  });

  it('the natural spline passes through its points with continuous first and second derivatives and zero end curvature', () => {
    const pts: P[] = [[0, 0], [3, 4], [6, -1], [10, 2], [13, 0]];
    const s = naturalSpline(pts);
    expect(s).toHaveLength(4);
    for (let i = 0; i < s.length; i++) {
      expect(s[i][0]).toEqual(pts[i]);
      expect(s[i][3]).toEqual(pts[i + 1]);
    }
    for (let i = 0; i + 1 < s.length; i++) {
      const a = s[i];
      const b = s[i + 1];
      // First derivative: 3(c3 - c2) = 3(c1' - c0'); second: 6(c3 - 2c2 + c1) = 6(c2' - 2c1' + c0').
      for (const k of [0, 1]) {
        expect(a[3][k] - a[2][k]).toBeCloseTo(b[1][k] - b[0][k], 10);
        expect(a[3][k] - 2 * a[2][k] + a[1][k]).toBeCloseTo(b[2][k] - 2 * b[1][k] + b[0][k], 10);
      }
    }
    expect(Math.abs(curvatureAt(s[0], 0))).toBeLessThan(1e-12);
    expect(Math.abs(curvatureAt(s[3], 1))).toBeLessThan(1e-12);
  });

  it('the spline bends less than the Catmull-Rom pieces through the same points', () => {
    const pts: P[] = [[0, 0], [3, 4], [6, -1], [10, 2], [13, 0]];
    expect(bending(naturalSpline(pts))).toBeLessThan(bending(catmullRom(pts)));
  });
});
