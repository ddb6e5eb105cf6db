/**
 * Every qualitative claim the chapter pages make about a curve, computed with the same keys and options
 * as the widget beside it (presetResult: the preset's keys and frames, frames spread by angle, the preset's
 * c_k, the fast Spring solver — what `<quat-explorer preset=…>` computes). Each test name quotes the page
 * and the claim, so a change in the library that makes a sentence false fails here.
 */
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildSite } from '../../src/content/site.ts';
import {
  angularSpeed,
  computeCurve,
  conj,
  curvature,
  eulerToMatrix,
  fromAxisAngle,
  getPreset,
  log,
  mul,
  negate,
  normalize,
  PRESETS,
  pow,
  rotate,
  sameRotation,
  slerp,
  squadControlPoints,
  velocity,
  type Quat,
  type Vec3,
} from '../../src/lib/index.ts';
import { keysToEuler } from '../../src/lib/internals.ts';
import { frameSteps } from '../../src/lib/analysis/velocity.ts';
import { maxRotationBetween } from '../../src/lib/analysis/speed.ts';
import { wattBezier, bez, type P } from '../../src/lib/analysis/plane.ts';
import { maxCurvature, minSpeedRatio, presetResult, stepsRun, TWO_KEYS, WORKED_KEYS } from '../../src/content/values.ts';

const minOver = (a: ArrayLike<number>): number => Math.min(...Array.from(a));
const maxOver = (a: ArrayLike<number>): number => Math.max(...Array.from(a));
/** Relative jump of the per-frame step ‖q_{i+1} − q_i‖ across each inner key. */
function keyJumps(frames: Float64Array, keyIndices: Int32Array): number[] {
  const s = frameSteps(frames);
  const out: number[] = [];
  for (let k = 1; k + 1 < keyIndices.length; k++) {
    const i = keyIndices[k]!;
    out.push(Math.abs(s[i]! - s[i - 1]!) / Math.max(s[i]!, s[i - 1]!));
  }
  return out;
}
/**
 * Jump of the per-frame step across each inner key over the largest change between neighbouring frames on
 * either side: ≤ 1 means the graph is as continuous at the key as it is between frames; ≫ 1 is a jump.
 */
function keyJumpOverLocal(frames: Float64Array, keyIndices: Int32Array): number[] {
  const s = frameSteps(frames);
  const out: number[] = [];
  for (let k = 1; k + 1 < keyIndices.length; k++) {
    const i = keyIndices[k]!;
    const local = Math.max(Math.abs(s[i - 1]! - s[i - 2]!), Math.abs(s[i + 1]! - s[i]!));
    out.push(Math.abs(s[i]! - s[i - 1]!) / local);
  }
  return out;
}
const energy = (preset: string, method: 'squad' | 'spring' | 'slerp'): number => presetResult(preset, method).energy!;
const ratio = (preset: string): number => energy(preset, 'spring') / energy(preset, 'squad');
const frames = (preset: string, method: 'squad' | 'spring' | 'slerp') => presetResult(preset, method).curve;

describe('rotational-modalities.md: the four experiments', () => {
  const n: Vec3 = [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)];
  const theta = 0.4;
  const q: Quat = [Math.cos(theta), Math.sin(theta) * n[0], Math.sin(theta) * n[1], Math.sin(theta) * n[2]];
  const r: Vec3 = [0.3, -1.2, 0.8];
  const p: Quat = [0, ...r];
  it('"qp … a real part −sin θ (n·r) appears": the plain product leaves the vectors', () => {
    const qp = mul(q, p);
    const nr = n[0] * r[0] + n[1] * r[1] + n[2] * r[2];
    expect(qp[0]).toBeCloseTo(-Math.sin(theta) * nr, 14);
    expect(Math.abs(qp[0])).toBeGreaterThan(0.01);
  });
  it('"qpq* … the real part cancels": the sandwich is a vector of the same length, r turned through 2θ (not θ)', () => {
    const s = mul(mul(q, p), conj(q));
    expect(Math.abs(s[0])).toBeLessThan(1e-15);
    expect(Math.hypot(s[1], s[2], s[3])).toBeCloseTo(Math.hypot(...r), 14);
    const viaAxisAngle = rotate(fromAxisAngle(n, 2 * theta), r);
    for (let c = 0; c < 3; c++) expect(s[c + 1]).toBeCloseTo(viaAxisAngle[c]!, 14);
    const half = rotate(fromAxisAngle(n, theta), r);
    expect(Math.abs(s[1] - half[0]!) + Math.abs(s[2] - half[1]!) + Math.abs(s[3] - half[2]!)).toBeGreaterThan(0.05);
  });
  it('"−q rotates exactly like q": the two signs cancel in the sandwich', () => {
    const a = mul(mul(q, p), conj(q));
    const b = mul(mul(negate(q), p), conj(negate(q)));
    for (let c = 0; c < 4; c++) expect(b[c]).toBeCloseTo(a[c]!, 15);
  });
  it('"q = [cos 45°, sin 45° (0, 0, 1)] turns the x axis into the y axis"', () => {
    const v = rotate([Math.SQRT1_2, 0, 0, Math.SQRT1_2], [1, 0, 0]);
    expect(v[0]).toBeCloseTo(0, 15);
    expect(v[1]).toBeCloseTo(1, 15);
  });
  it('"angular velocity … q′ = ½[0, ω]q … for p^t, ω = 2 log p": finite difference of p^t', () => {
    const pq = normalize([0.6, 0.3, -0.5, 0.2]);
    const t = 0.37, d = 1e-6;
    const qd = pow(pq, t + d).map((c, i) => (c - pow(pq, t - d)[i]!) / (2 * d)) as unknown as Quat;
    const w = mul(qd, conj(pow(pq, t))); // ½[0, ω]
    const l = log(pq);
    expect(Math.abs(w[0])).toBeLessThan(1e-8);
    for (let c = 1; c < 4; c++) expect(2 * w[c]!).toBeCloseTo(2 * l[c]!, 8);
  });
});

describe('interpolation.md', () => {
  it('"LinEuler … ‖ω‖² = ė_x² + ė_y² + ė_z² − 2 ė_x ė_z sin e_y … drifts": the per-frame angle of figure 6.1 follows the formula', () => {
    const c = computeCurve('lineuler', TWO_KEYS, 302).curve;
    const [e0, e1] = keysToEuler(TWO_KEYS, 'xyz');
    const steps = angularSpeed(c.frames);
    const nSteps = steps.length;
    const rate = e1!.map((x, i) => (x - e0![i]!) / nSteps); // radians per frame of each Euler angle
    for (const i of [0, 75, 150, 225, nSteps - 1]) {
      const beta = e0![1]! + (i + 0.5) * rate[1]!;
      const w = Math.sqrt(rate[0]! ** 2 + rate[1]! ** 2 + rate[2]! ** 2 - 2 * rate[0]! * rate[2]! * Math.sin(beta));
      expect(steps[i]!).toBeCloseTo(w, 7);
    }
    expect(Math.abs(steps[nSteps - 1]! / steps[0]! - 1)).toBeGreaterThan(0.02);
  });

  it('"Boehm\'s quadrangle … velocity (P2 − P1) + 2(B1 − P1) at P1 … not the classical Bézier tangent 3(B1 − P1)"', () => {
    const P1: P = [0, 0], P2: P = [3, 1], B1: P = [0.5, 1.2], A2: P = [2.2, 1.8];
    const lin = (a: P, b: P, h: number): P => [a[0] * (1 - h) + b[0] * h, a[1] * (1 - h) + b[1] * h];
    const quad = (h: number): P => lin(lin(P1, P2, h), lin(B1, A2, h), 2 * h * (1 - h));
    const d = 1e-6;
    const v0 = [(quad(d)[0] - quad(-d)[0]) / (2 * d), (quad(d)[1] - quad(-d)[1]) / (2 * d)];
    expect(v0[0]).toBeCloseTo(P2[0] - P1[0] + 2 * (B1[0] - P1[0]), 6);
    expect(v0[1]).toBeCloseTo(P2[1] - P1[1] + 2 * (B1[1] - P1[1]), 6);
    expect(Math.hypot(v0[0] - 3 * B1[0], v0[1] - 3 * B1[1])).toBeGreaterThan(0.5);
    // The figure's dashed curve (wattBezier) is this formula, exactly.
    const cubic = wattBezier(P1, P2, B1, A2);
    for (const h of [0.2, 0.5, 0.9]) {
      expect(bez(cubic, h)[0]).toBeCloseTo(quad(h)[0], 12);
      expect(bez(cubic, h)[1]).toBeCloseTo(quad(h)[1], 12);
    }
  });

  it('"Slerp … the long way round": a 20° turn becomes 340° when the later key is flipped and alignment is off', () => {
    const p = fromAxisAngle([0, 0, 1], 0.3);
    const q = mul(fromAxisAngle([0, 0, 1], (20 * Math.PI) / 180), p);
    const total = (keys: Quat[], align: boolean) => angularSpeed(computeCurve('slerp', keys, 200, { align }).curve.frames).reduce((s, x) => s + x, 0) * (180 / Math.PI);
    expect(total([p, q], true)).toBeCloseTo(20, 6);
    expect(total([p, negate(q)], false)).toBeCloseTo(340, 6);
    expect(total([p, negate(q)], true)).toBeCloseTo(20, 6);
  });

  it('"Three keys, each a turn of 20° … flip the middle key … 340° … Squad … spins as well" (the long-way-round figure)', () => {
    const step = (20 * Math.PI) / 180;
    const keys = [0, 1, 2].map((i) => fromAxisAngle([0.3, 1, 0.2], i * step));
    const flipped = keys.map((k, i) => (i === 1 ? negate(k) : k));
    const turn = (m: 'slerp' | 'squad', ks: Quat[], align: boolean) => {
      const c = computeCurve(m, ks, 201, { align }).curve;
      const s = angularSpeed(c.frames);
      const first = Array.from(s.subarray(0, c.keyIndices[1]!)).reduce((a, b) => a + b, 0);
      return (first * 180) / Math.PI;
    };
    expect(turn('slerp', keys, false)).toBeCloseTo(20, 6);
    expect(turn('slerp', flipped, false)).toBeCloseTo(340, 6);
    expect(turn('squad', flipped, false)).toBeGreaterThan(300);
    expect(turn('slerp', flipped, true)).toBeCloseTo(20, 6);
    expect(turn('squad', flipped, true)).toBeLessThan(25);
  });

  it('"A worked example … s_1 and s_2 … leave the plane of the arc from q_1 to q_2"', () => {
    const [q0, q1, q2, q3] = WORKED_KEYS.map((k) => k);
    // q_1 and q_2 span the (w, x) plane of R⁴; s_1 and s_2 have a y component.
    expect(Math.abs(q1![2]) + Math.abs(q1![3]) + Math.abs(q2![2]) + Math.abs(q2![3])).toBeLessThan(1e-15);
    const s = squadControlPoints([q0!, q1!, q2!, q3!]);
    expect(Math.abs(s[1]![2])).toBeGreaterThan(0.05);
    expect(Math.abs(s[2]![2])).toBeGreaterThan(0.05);
  });

  it('"for q = −p … one full turn about its own x axis … with alignment on, Slerp stands still"', () => {
    const p = normalize([0.8, 0.1, 0.4, -0.2]);
    const mid = slerp(p, negate(p), 0.5);
    // Half-way: p times a half turn (rotation angle π) about the body x axis.
    expect(sameRotation(mid, mul(p, [0, 1, 0, 0]), 1e-12)).toBe(true);
    const c = computeCurve('slerp', [p, negate(p)], 50).curve;
    expect(maxOver(angularSpeed(c.frames))).toBeLessThan(1e-12);
  });

  it('"Squad … aligns its keys before it computes its control points": flipping a key\'s sign does not change the motion', () => {
    const keys = getPreset('table51').keys.slice();
    const flipped = keys.map((k, i) => (i === 2 ? negate(k) : k));
    const a = computeCurve('squad', keys, 550).curve.frames;
    const b = computeCurve('squad', flipped, 550).curve.frames;
    for (let i = 0; i < a.length; i += 4) {
      expect(sameRotation([a[i]!, a[i + 1]!, a[i + 2]!, a[i + 3]!], [b[i]!, b[i + 1]!, b[i + 2]!, b[i + 3]!], 1e-12)).toBe(true);
    }
  });

  it('"frames distributed by angle … Slerp … nearly flat" (figure 6.8) and "staircase" with the uniform distribution (figure 6.7)', () => {
    const angle = frames('table51', 'slerp');
    expect(maxOver(keyJumps(angle.frames, angle.keyIndices))).toBeLessThan(0.01);
    const uniform = presetResult('table51', 'slerp', { distribute: 'uniform' }).curve;
    expect(maxOver(keyJumps(uniform.frames, uniform.keyIndices))).toBeGreaterThan(0.15);
  });

  it('"Squad … spread by angle, its per-frame speed jumps at the keys" (figure 6.11) and is continuous with the uniform distribution', () => {
    const angle = frames('table51', 'squad');
    expect(keyJumps(angle.frames, angle.keyIndices)[3]).toBeGreaterThan(0.15); // the fifth key: a 22% drop
    expect(keyJumpOverLocal(angle.frames, angle.keyIndices)[3]).toBeGreaterThan(5);
    const uniform = presetResult('table51', 'squad', { distribute: 'uniform' }).curve;
    expect(maxOver(keyJumpOverLocal(uniform.frames, uniform.keyIndices))).toBeLessThan(1.2);
    expect(keyJumps(uniform.frames, uniform.keyIndices)[3]).toBeLessThan(0.01);
  });

  it('"Proposition 31 (corrected)": a great circle at constant speed fails the report\'s condition 3 but satisfies the tangential one', () => {
    const p = normalize([0.9, 0.2, -0.3, 0.1]);
    const q = normalize([0.1, 0.8, 0.4, -0.3]);
    const g = (t: number) => slerp(p, q, t);
    const h = 1e-2, t = 0.5;
    const d = (k: number) => (k === 1
      ? g(t + h).map((c, i) => (c - g(t - h)[i]!) / (2 * h))
      : k === 2
        ? g(t + h).map((c, i) => (c - 2 * g(t)[i]! + g(t - h)[i]!) / (h * h))
        : g(t + 2 * h).map((c, i) => (c - 4 * g(t + h)[i]! + 6 * g(t)[i]! - 4 * g(t - h)[i]! + g(t - 2 * h)[i]!) / h ** 4));
    const g0 = g(t), g1 = d(1), g2 = d(2), g4 = d(4);
    const sigma = g1.reduce((s, c) => s + c * c, 0); // σ = γ′·γ′, constant on Slerp, so σ′ = σ″ = 0
    const report = g4.map((c, i) => c + 2 * sigma * g2[i]!); // γ'''' + (σ″)γ + 2σ′γ′ + 2σγ″
    const omega4 = sigma * sigma;
    expect(Math.hypot(...report) / omega4).toBeCloseTo(1, 3); // ‖−ω⁴γ‖ = ω⁴: the report's condition fails
    const along = report.reduce((s, c, i) => s + c * g0[i]!, 0);
    const tangential = report.map((c, i) => c - along * g0[i]!);
    expect(Math.hypot(...tangential) / omega4).toBeLessThan(1e-3);
  });

  it('"Multi-step … ends … times lower than one step", both below the Slerp start, with 450 iterations against 500 (figures 6.15–6.17)', () => {
    const one = stepsRun('one');
    const multi = stepsRun('multi');
    expect(multi.iterations).toBe(450);
    expect(one.iterations).toBe(500);
    expect(one.energy).toBeLessThan(energy('table51', 'slerp'));
    expect(multi.energy * 4).toBeLessThan(one.energy);
  }, 30000);
});

describe('interpolation.md, figures 6.14 and 6.20', () => {
  it('"As in the report, the key weight changes little on these keys" (Table 5.1, c_k = 1.3 against 1: under a degree, energy within 1%)', () => {
    const a = presetResult('table51', 'spring', { ck: 1 });
    const b = presetResult('table51', 'spring', { ck: 1.3 });
    expect((maxRotationBetween(a.curve.frames, b.curve.frames) * 180) / Math.PI).toBeLessThan(1);
    expect(Math.abs(b.energy! / a.energy! - 1)).toBeLessThan(0.01);
  });

  it('"[Squad\'s tangential curvature] is small between the keys and peaks at the keys" (soft-curve keys)', () => {
    const c = frames('softcurve', 'squad');
    const k = curvature(c.frames);
    const at = k.indexOf(maxOver(k)) + 1;
    expect(Math.min(...Array.from(c.keyIndices).map((x) => Math.abs(x - at)))).toBeLessThanOrEqual(2);
    const sorted = Array.from(k).sort((a, b) => a - b);
    expect(maxOver(k)).toBeGreaterThan(20 * sorted[sorted.length >> 1]!);
  });
});

describe('visualizing-curves.md', () => {
  it('"Squad … its velocity graph dips near each key" (Table 5.1): V near every inner key is below V in the middle of both intervals', () => {
    const c = frames('table51', 'squad');
    const v = velocity(c.frames); // entry j is frame j + 1
    const k = Array.from(c.keyIndices);
    for (let j = 1; j + 1 < k.length; j++) {
      const near = minOver(v.subarray(k[j]! - 6, k[j]! + 5));
      const mids = [Math.round((k[j - 1]! + k[j]!) / 2), Math.round((k[j]! + k[j + 1]!) / 2)].map((f) => v[f - 1]!);
      expect(near, `key ${j}`).toBeLessThan(0.8 * Math.min(...mids));
    }
  });

  it('"LinEuler dips beneath the surface — its frames leave the drawn slice"; Slerp and Squad stay in it', () => {
    const keys = getPreset('table51').keys;
    const maxZ = (m: 'lineuler' | 'slerp' | 'squad') => {
      const f = computeCurve(m, keys, 550).curve.frames;
      let z = 0;
      for (let i = 3; i < f.length; i += 4) z = Math.max(z, Math.abs(f[i]!));
      return z;
    };
    expect(maxZ('lineuler')).toBeGreaterThan(0.05);
    expect(maxZ('slerp')).toBeLessThan(1e-12);
    expect(maxZ('squad')).toBeLessThan(1e-12);
  });
});

describe('squad-and-spring.md', () => {
  it('"Spring\'s energy is the lower one on every example"', () => {
    for (const p of PRESETS) if (p.name !== 'table51') expect(ratio(p.name), p.name).toBeLessThan(1);
  });
  it('7.1 semicircle: "neither slows down much at the keys" (slowest frame above half the mean speed)', () => {
    expect(minSpeedRatio(frames('semicircle', 'squad').frames)).toBeGreaterThan(0.5);
    expect(minSpeedRatio(frames('semicircle', 'spring').frames)).toBeGreaterThan(0.5);
  });
  it('7.2 soft curve: "Spring\'s velocity graph is flatter … Spring\'s largest local curvature is … of Squad\'s … the first large difference in the numbers"', () => {
    const kSquad = maxCurvature(frames('softcurve', 'squad').frames);
    const kSpring = maxCurvature(frames('softcurve', 'spring').frames);
    expect(kSpring).toBeLessThan(kSquad / 5);
    expect(minSpeedRatio(frames('softcurve', 'spring').frames)).toBeGreaterThan(minSpeedRatio(frames('softcurve', 'squad').frames));
    expect(ratio('softcurve')).toBeLessThan(0.25);
  });
  it('7.3 cusp: "both methods slow down at that key, to a similar fraction of their mean speed … neither curve stops"', () => {
    for (const m of ['squad', 'spring'] as const) {
      const c = frames('cusp', m);
      const v = velocity(c.frames);
      const slowest = v.indexOf(minOver(v)) + 1;
      expect(Math.abs(slowest - c.keyIndices[2]!), m).toBeLessThanOrEqual(3);
      expect(minSpeedRatio(c.frames), m).toBeGreaterThan(0.1);
    }
    expect(Math.abs(minSpeedRatio(frames('cusp', 'squad').frames) - minSpeedRatio(frames('cusp', 'spring').frames))).toBeLessThan(0.1);
  });
  it('7.4 pendulum: "it swings back along the arc, exactly as Squad does, and stops at the turning key"', () => {
    for (const m of ['squad', 'spring'] as const) {
      const c = frames('pendulum', m);
      expect(minSpeedRatio(c.frames), m).toBeLessThan(0.05);
      let off = 0; // the arc is y = 0 in the preset's chart
      for (let i = 2; i < c.frames.length; i += 4) off = Math.max(off, Math.abs(c.frames[i]!));
      expect(off, m).toBeLessThan(1e-9);
    }
  });
  it('7.5 perturbed pendulum: "the same to within the change the nudge itself makes … breaking the symmetry … ends at the same energy"', () => {
    const pend = energy('pendulum', 'spring');
    const pert = energy('perturbed-pendulum', 'spring');
    const squadChange = Math.abs(energy('perturbed-pendulum', 'squad') / energy('pendulum', 'squad') - 1);
    expect(Math.abs(pert / pend - 1)).toBeLessThan(Math.max(2 * squadChange, 2e-3));
    const p = getPreset('pendulum');
    const broken = computeCurve('spring', p.keys, p.frames, { ck: p.ck, solver: 'fast', breakSymmetry: 0.01 }).energy!;
    expect(Math.abs(broken / pend - 1)).toBeLessThan(1e-3);
    expect(minSpeedRatio(frames('perturbed-pendulum', 'spring').frames)).toBeLessThan(0.1);
  });
  it('7.6 global: "the widest gap of the six examples … Squad\'s curvature is concentrated in a few frames near the keys"', () => {
    const others = PRESETS.filter((p) => p.name !== 'table51' && p.name !== 'global').map((p) => ratio(p.name));
    expect(ratio('global')).toBeLessThan(Math.min(...others));
    const k = curvature(frames('global', 'squad').frames);
    const kSpring = curvature(frames('global', 'spring').frames);
    expect(maxOver(k)).toBeGreaterThan(10 * maxOver(kSpring));
    const keys = frames('global', 'squad').keyIndices;
    const at = k.indexOf(maxOver(k)) + 1;
    expect(Math.min(...Array.from(keys).map((x) => Math.abs(x - at)))).toBeLessThanOrEqual(2);
  });
  it('"Spring uses quatlab\'s fast solver, which converges in a few iterations"', () => {
    for (const p of PRESETS) expect(presetResult(p.name, 'spring').iterations, p.name).toBeLessThanOrEqual(10);
  });
});

describe('comparison.md', () => {
  it('"gimbal lock … only the difference α − γ is left … increasing α does what decreasing γ does"', () => {
    const a = eulerToMatrix([0.7, Math.PI / 2, 0.2], 'xyz');
    const b = eulerToMatrix([0.9, Math.PI / 2, 0.4], 'xyz');
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) expect(b[i]![j]).toBeCloseTo(a[i]![j]!, 14);
  });
  it('"a quarter turn about y takes the x axis to −z"', () => {
    const m = eulerToMatrix([0, Math.PI / 2, 0], 'xyz');
    expect([m[0]![0], m[1]![0], m[2]![0]].map((x) => Math.round(x * 1e12) / 1e12)).toEqual([0, 0, -1]);
  });
  it('"several triples of angles give the same matrix (always two, with β and π − β)"', () => {
    const [al, be, ga] = [0.3, 0.5, -0.8];
    const a = eulerToMatrix([al, be, ga], 'xyz');
    const b = eulerToMatrix([al + Math.PI, Math.PI - be, ga + Math.PI], 'xyz');
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) expect(b[i]![j]).toBeCloseTo(a[i]![j]!, 14);
  });
});

describe('chapters 2–7 show, then tell', () => {
  const site = buildSite(resolve(__dirname, '../../content'));
  const SHOW_THEN_TELL = ['geometric-transformations', 'rotational-modalities', 'comparison', 'visualizing-curves', 'interpolation', 'squad-and-spring'];
  /** The article body: from the h1 on, so the navigation and the page's head do not count. */
  const article = (slug: string): string => {
    const html = site.get(`chapters/${slug}.html`)!.html;
    return html.slice(html.indexOf('<h1'));
  };
  it.each(SHOW_THEN_TELL)('%s opens with a widget before its first formula', (slug) => {
    const html = article(slug);
    const widget = html.search(/<figure class="widget[ "]/);
    const math = html.indexOf('class="katex');
    expect(widget).toBeGreaterThan(0);
    expect(widget).toBeLessThan(math);
  });
  it.each(SHOW_THEN_TELL)('%s asks at least one predict question', (slug) => {
    expect(article(slug)).toMatch(/data-predict="/);
  });
  it.each(SHOW_THEN_TELL)('%s puts every proof in a collapsed <details> whose summary starts with "Proof"', (slug) => {
    const html = article(slug);
    const visible = html.replace(/<details class="proof"[\s\S]*?<\/details>/g, '');
    expect(visible).not.toMatch(/<em>Proof[.:,]/);
    for (const m of html.matchAll(/<details class="proof"[^>]*>\s*<summary[^>]*>([^<]*)/g)) expect(m[1]).toMatch(/^Proof/);
  });
  it('chapter 3 explains what a quaternion rotation is within its first 800 words', () => {
    const html = article('rotational-modalities');
    const end = html.indexOf('That is the whole idea.');
    const text = html.slice(0, end)
      .replace(/<annotation[\s\S]*?<\/annotation>/g, '')
      .replace(/<span class="katex-mathml">[\s\S]*?<\/math><\/span>/g, '')
      .replace(/<[^>]+>/g, ' ');
    expect(end).toBeGreaterThan(0);
    expect(text.split(/\s+/).filter((w) => /[A-Za-z]/.test(w)).length).toBeLessThanOrEqual(800);
  });
});

describe('rotational-modalities.md, experiment 4 (review 36)', () => {
  it('"why the half angle": for r ⟂ n, q p is r turned by θ and (q p) q* turns it by θ again; for r ∥ n, q p q* = p', () => {
    const n: Vec3 = [2 / 3, -1 / 3, 2 / 3];
    const theta = 0.7;
    const q: Quat = [Math.cos(theta), Math.sin(theta) * n[0], Math.sin(theta) * n[1], Math.sin(theta) * n[2]];
    const perp: Vec3 = [1 / Math.sqrt(5), 2 / Math.sqrt(5), 0]; // n·perp = 0
    const qp = mul(q, [0, ...perp]);
    expect(Math.abs(qp[0])).toBeLessThan(1e-15);
    const turnedOnce = rotate(fromAxisAngle(n, theta), perp);
    for (let c = 0; c < 3; c++) expect(qp[c + 1]).toBeCloseTo(turnedOnce[c]!, 14);
    const qpq = mul(qp, conj(q));
    const turnedTwice = rotate(fromAxisAngle(n, theta), turnedOnce);
    for (let c = 0; c < 3; c++) expect(qpq[c + 1]).toBeCloseTo(turnedTwice[c]!, 14);
    const along: Quat = [0, 1.5 * n[0], 1.5 * n[1], 1.5 * n[2]];
    const qa = mul(q, along);
    expect(Math.abs(qa[0])).toBeGreaterThan(0.5); // the real part q creates …
    const back = mul(qa, conj(q));
    for (let c = 0; c < 4; c++) expect(back[c]).toBeCloseTo(along[c]!, 14); // … and q* cancels it
  });
});

describe('interpolation.md, figure 6.3 (review 36)', () => {
  it('"normalized (nlerp) … the velocity graph bulges in the middle": fastest mid-interval, Slerp flat on the same keys', () => {
    const nl = angularSpeed(computeCurve('nlerp', TWO_KEYS, 302).curve.frames);
    const mid = nl[Math.floor(nl.length / 2)]!;
    expect(mid / nl[0]!).toBeGreaterThan(1.2);
    expect(mid / nl[nl.length - 1]!).toBeGreaterThan(1.2);
    const sl = angularSpeed(computeCurve('slerp', TWO_KEYS, 302).curve.frames);
    expect(Math.max(...sl) / Math.min(...sl) - 1).toBeLessThan(1e-9);
  });
});

describe('squad-and-spring.md: what the frame distribution does to Squad\'s energy', () => {
  const uniform = (preset: string) => presetResult(preset, 'squad', { distribute: 'uniform' });
  it('7.2: "Squad\'s two highest peaks are at the second and fourth keys, where its per-frame step jumps … Spread Squad\'s frames uniformly and its energy is practically Spring\'s, and its largest curvature close to Spring\'s"', () => {
    const c = frames('softcurve', 'squad');
    const k = curvature(c.frames);
    const top2 = Array.from(k.keys()).sort((a, b) => k[b]! - k[a]!).slice(0, 2).map((j) => j + 1).sort((a, b) => a - b); // curvature[j] belongs to frame j + 1
    expect(Math.abs(top2[0]! - c.keyIndices[1]!)).toBeLessThanOrEqual(2);
    expect(Math.abs(top2[1]! - c.keyIndices[3]!)).toBeLessThanOrEqual(2);
    const s = frameSteps(c.frames);
    expect(s[c.keyIndices[1]!]! / s[c.keyIndices[1]! - 1]!).toBeGreaterThan(1.5); // "much farther apart just after the second key"
    expect(s[c.keyIndices[3]!]! / s[c.keyIndices[3]! - 1]!).toBeLessThan(1 / 1.5); // "much closer together just after the fourth"
    const r = energy('softcurve', 'spring') / uniform('softcurve').energy!;
    expect(r).toBeGreaterThan(0.95);
    expect(r).toBeLessThan(1);
    expect(maxCurvature(frames('softcurve', 'spring').frames) / maxCurvature(uniform('softcurve').curve.frames)).toBeGreaterThan(0.8);
  });
  it('7.6: "Squad\'s peaks are at the second and fourth keys … against Squad with frames spread uniformly the gap is smaller but still the widest … turning concentrated at the middle key"', () => {
    const c = frames('global', 'squad');
    const k = curvature(c.frames);
    const top2 = Array.from(k.keys()).sort((a, b) => k[b]! - k[a]!).slice(0, 2).map((j) => j + 1).sort((a, b) => a - b);
    expect(Math.abs(top2[0]! - c.keyIndices[1]!)).toBeLessThanOrEqual(2);
    expect(Math.abs(top2[1]! - c.keyIndices[3]!)).toBeLessThanOrEqual(2);
    const rU = (p: string) => energy(p, 'spring') / uniform(p).energy!;
    expect(rU('global')).toBeGreaterThan(ratio('global'));
    for (const p of PRESETS) if (p.name !== 'table51' && p.name !== 'global') expect(rU('global'), p.name).toBeLessThan(rU(p.name));
    expect(rU('global')).toBeLessThan(0.6); // "a real gain"
    const u = uniform('global').curve;
    const ku = curvature(u.frames);
    expect(Math.abs(ku.indexOf(maxOver(ku)) + 1 - u.keyIndices[2]!)).toBeLessThanOrEqual(3);
    expect(maxCurvature(frames('global', 'spring').frames)).toBeLessThan(0.8 * maxOver(ku));
  });
  it('conclusion: "much of it is Squad\'s frame distribution" on the soft curve and the global bend; the tight group changes little', () => {
    for (const p of ['softcurve', 'global']) expect(energy(p, 'squad') / uniform(p).energy!, p).toBeGreaterThan(5);
    for (const p of ['semicircle', 'cusp', 'pendulum', 'perturbed-pendulum']) expect(Math.abs(energy(p, 'squad') / uniform(p).energy! - 1), p).toBeLessThan(0.05);
  });
});
