/**
 * Curves in the plane, for report section 6.2's discussion of splines before it moves to the sphere
 * (figures 6.9–6.13): cubic Bézier pieces, their curvature, Catmull–Rom and the natural cubic spline
 * through points, and the bending energy Σ∫κ² ds that Spring's energy (eq. 6.23) carries over to S³.
 *
 * Not re-exported by the analysis index: its `add`, `sub` and `mul` of plane points would clash with
 * the quaternion ones in the library's export. Import it by path.
 */
export type P = [number, number];
export type Cubic = [P, P, P, P];

export const add = (a: P, b: P): P => [a[0] + b[0], a[1] + b[1]];
export const sub = (a: P, b: P): P => [a[0] - b[0], a[1] - b[1]];
export const mul = (a: P, s: number): P => [a[0] * s, a[1] * s];

/** The point at t ∈ [0, 1] of a cubic Bézier piece (Bernstein form). */
export function bez(c: Cubic, t: number): P {
  const u = 1 - t;
  const a = u * u * u;
  const b = 3 * u * u * t;
  const d = 3 * u * t * t;
  const e = t * t * t;
  return [a * c[0][0] + b * c[1][0] + d * c[2][0] + e * c[3][0], a * c[0][1] + b * c[1][1] + d * c[2][1] + e * c[3][1]];
}

/** Signed curvature of a cubic Bézier at t: (x′y″ − y′x″)/|γ′|³, sign for y growing downwards (SVG and screen coordinates). */
export function curvatureAt(c: Cubic, t: number): number {
  const u = 1 - t;
  const d1 = add(add(mul(sub(c[1], c[0]), 3 * u * u), mul(sub(c[2], c[1]), 6 * u * t)), mul(sub(c[3], c[2]), 3 * t * t));
  const d2 = add(mul(add(sub(c[2], mul(c[1], 2)), c[0]), 6 * u), mul(add(sub(c[3], mul(c[2], 2)), c[1]), 6 * t));
  const sp = Math.hypot(d1[0], d1[1]);
  return sp < 1e-9 ? 0 : -(d1[0] * d2[1] - d1[1] * d2[0]) / sp ** 3;
}

/**
 * The report's Bézier form after Watt & Watt, lin(lin(P1, P2, h), lin(B1, A2, h), 2h(1−h)), as the cubic
 * Bézier it equals: its end velocities are (P2 − P1) + 2(B1 − P1) and (P2 − P1) − 2(A2 − P2).
 */
export function wattBezier(p1: P, p2: P, b1: P, a2: P): Cubic {
  const chord = sub(p2, p1);
  const d0 = add(chord, mul(sub(b1, p1), 2));
  const d1 = sub(chord, mul(sub(a2, p2), 2));
  return [p1, add(p1, mul(d0, 1 / 3)), sub(p2, mul(d1, 1 / 3)), p2];
}

/** Catmull–Rom pieces through the points (tangent (P_{i+1} − P_{i−1})/2), as cubic Béziers. */
export function catmullRom(pts: readonly P[]): Cubic[] {
  const out: Cubic[] = [];
  for (let i = 0; i < pts.length - 1; i++) {
    const p0 = pts[Math.max(0, i - 1)];
    const p1 = pts[i];
    const p2 = pts[i + 1];
    const p3 = pts[Math.min(pts.length - 1, i + 2)];
    out.push([p1, add(p1, mul(sub(p2, p0), 1 / 6)), sub(p2, mul(sub(p3, p1), 1 / 6)), p2]);
  }
  return out;
}

/** The natural cubic spline (zero second derivative at the ends, uniform parameter) through the points. */
export function naturalSpline(pts: readonly P[]): Cubic[] {
  const n = pts.length;
  // M_{i−1} + 4M_i + M_{i+1} = 6(P_{i−1} − 2P_i + P_{i+1}), M_0 = M_{n−1} = 0: tridiagonal (Thomas algorithm).
  const M: P[] = pts.map(() => [0, 0]);
  if (n > 2) {
    const c: number[] = new Array(n).fill(0);
    const d: P[] = pts.map(() => [0, 0]);
    for (let i = 1; i < n - 1; i++) {
      const rhs = mul(add(sub(pts[i - 1], mul(pts[i], 2)), pts[i + 1]), 6);
      const m = 4 - (i > 1 ? c[i - 1] : 0);
      c[i] = 1 / m;
      d[i] = mul(sub(rhs, i > 1 ? d[i - 1] : [0, 0]), 1 / m);
    }
    for (let i = n - 2; i >= 1; i--) M[i] = sub(d[i], i < n - 2 ? mul(M[i + 1], c[i]) : [0, 0]);
  }
  const out: Cubic[] = [];
  for (let i = 0; i < n - 1; i++) {
    const chord = sub(pts[i + 1], pts[i]);
    const d0 = sub(chord, mul(add(mul(M[i], 2), M[i + 1]), 1 / 6));
    const d1 = add(chord, mul(add(M[i], mul(M[i + 1], 2)), 1 / 6));
    out.push([pts[i], add(pts[i], mul(d0, 1 / 3)), sub(pts[i + 1], mul(d1, 1 / 3)), pts[i + 1]]);
  }
  return out;
}

/** The bending energy Σ∫κ² ds of the pieces, by the midpoint rule. */
export function bending(cubics: readonly Cubic[]): number {
  let e = 0;
  for (const c of cubics) {
    const steps = 60;
    for (let k = 0; k < steps; k++) {
      const t = (k + 0.5) / steps;
      const a = bez(c, t - 0.5 / steps);
      const b = bez(c, t + 0.5 / steps);
      e += curvatureAt(c, t) ** 2 * Math.hypot(b[0] - a[0], b[1] - a[1]);
    }
  }
  return e;
}

