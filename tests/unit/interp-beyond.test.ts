/**
 * Issue 15's rotation splines against their reference packages (tests/fixtures/beyond.json, made offline by
 * tests/fixtures/make-beyond-fixtures.py with splines 0.3.3 and scipy 1.17): `catmull-rom` and
 * `kochanek-bartels` as splines.quaternion.CatmullRom / KochanekBartels, `rotation-spline` as scipy's
 * RotationSpline with its angular rate and acceleration in the space frame; and key times through
 * computeCurve and createCurve.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { computeCurve, createCurve, InputError, METHODS, prepareKeys, type Quat, type Vec3 } from '../../src/lib/index.ts';
import { alignHemispheres, CUBIC_RANGE_WORK, cubicSlerpRange, deCasteljauFlat, kbControlPoints, randomRotations } from '../../src/lib/internals.ts';

interface SplineCase {
  keys: Quat[];
  times: number[];
  at: number[];
  catmullRom: Quat[];
  kochanekBartels: Quat[];
  tcb: ([number, number, number] | null)[];
  alpha: Record<string, { at: number[]; frames: Quat[] }>;
}
interface RotationSplineCase { keys: Quat[]; times: number[]; at: number[]; frames: Quat[]; angularVelocity: Vec3[]; angularAcceleration: Vec3[] }
const fixture = JSON.parse(readFileSync(new URL('../fixtures/beyond.json', import.meta.url), 'utf8')) as {
  splines: SplineCase[];
  rotationSpline: RotationSplineCase[];
};

/** Largest component difference between the rotations of two quaternion lists (each pair up to sign). */
function worstRotationDiff(got: Float64Array, want: readonly Quat[]): number {
  let worst = 0;
  want.forEach((q, j) => {
    const o = 4 * j;
    const s = got[o]! * q[0] + got[o + 1]! * q[1] + got[o + 2]! * q[2] + got[o + 3]! * q[3] < 0 ? -1 : 1;
    for (let c = 0; c < 4; c++) worst = Math.max(worst, Math.abs(s * got[o + c]! - q[c]!));
  });
  return worst;
}

function worstVecDiff(got: Float64Array, want: readonly Vec3[]): number {
  let worst = 0;
  want.forEach((v, j) => {
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[3 * j + c]! - v[c]!) / Math.max(1, Math.abs(v[c]!)));
  });
  return worst;
}

describe('the new methods are methods of the library', () => {
  it('METHODS lists catmull-rom, kochanek-bartels and rotation-spline before spring', () => {
    expect(METHODS.slice(-4)).toEqual(['catmull-rom', 'kochanek-bartels', 'rotation-spline', 'spring']);
  });
});

describe('catmull-rom and kochanek-bartels match splines.quaternion to 1e-9', () => {
  fixture.splines.forEach((c, n) => {
    it(`case ${n} (${c.keys.length} keys) with key times: CatmullRom and KochanekBartels with per-key TCB`, () => {
      const cr = createCurve('catmull-rom', c.keys, { times: c.times }).evaluateMany(c.at);
      expect(worstRotationDiff(cr, c.catmullRom)).toBeLessThan(1e-9);
      const kb = createCurve('kochanek-bartels', c.keys, { times: c.times, tcb: c.tcb }).evaluateMany(c.at);
      expect(worstRotationDiff(kb, c.kochanekBartels)).toBeLessThan(1e-9);
      // TCB moves the curve (the check above would pass for Catmull–Rom only if TCB were ignored).
      if (c.keys.length > 2) expect(worstRotationDiff(kb, c.catmullRom)).toBeGreaterThan(1e-3);
    });
    for (const [alpha, ref] of Object.entries(c.alpha)) {
      it(`case ${n} without times, alpha ${alpha}`, () => {
        const got = createCurve('catmull-rom', c.keys, { alpha: Number(alpha) }).evaluateMany(ref.at);
        expect(worstRotationDiff(got, ref.frames)).toBeLessThan(1e-9);
      });
    }
  });

  it('dense sampling (the batch kernel, h stepped from the first sample of each interval) is the De Casteljau curve of evaluate to 1e-12', () => {
    for (const c of fixture.splines) {
      for (const m of ['catmull-rom', 'kochanek-bartels'] as const) {
        const r = computeCurve(m, c.keys, 3001, { times: c.times, tcb: c.tcb });
        const e = createCurve(m, c.keys, { times: c.times, tcb: c.tcb }).evaluateMany(r.times!);
        let worst = 0;
        for (let i = 0; i < e.length; i++) worst = Math.max(worst, Math.abs(e[i]! - r.curve.frames[i]!));
        expect(worst).toBeLessThan(1e-12);
      }
    }
  });

  it('kochanek-bartels with TCB 0,0,0 on every key is catmull-rom bit for bit', () => {
    const c = fixture.splines[4]!;
    const a = computeCurve('catmull-rom', c.keys, 300).curve.frames;
    const b = computeCurve('kochanek-bartels', c.keys, 300, { tcb: c.keys.map(() => [0, 0, 0] as const) }).curve.frames;
    expect(Array.from(b)).toEqual(Array.from(a));
  });
});

describe('cubicSlerpRange, the dense-sampling kernel', () => {
  // Its recurrences accumulate rounding between exact resyncs (every 128 samples), most where samples are
  // densest; the kernel measures 5e-15 here (worst component and norm error), a variant that rounded
  // cos δθ to an ulp of 1 at every sample drifted to 1.2e-14.
  const TOL = 1e-14;
  it(`stays within ${TOL} of deCasteljauFlat and of unit norm at 2000 and at 100 samples per segment (40 random segments)`, () => {
    const keys = alignHemispheres(randomRotations(41, 16));
    const b = kbControlPoints(keys, Float64Array.from(keys, (_, i) => i));
    const work = new Float64Array(CUBIC_RANGE_WORK), scratch = new Float64Array(16), ref = new Float64Array(4);
    for (const per of [2000, 100]) {
      const out = new Float64Array(4 * per);
      let worst = 0, norm = 0;
      for (let i = 0; i + 1 < keys.length; i++) {
        cubicSlerpRange(out, 0, b, 16 * i, 0, 1 / per, per, work);
        for (let j = 0; j < per; j++) {
          deCasteljauFlat(ref, 0, b, 16 * i, 4, j / per, scratch);
          for (let c = 0; c < 4; c++) worst = Math.max(worst, Math.abs(out[4 * j + c]! - ref[c]!));
          norm = Math.max(norm, Math.abs(Math.hypot(out[4 * j]!, out[4 * j + 1]!, out[4 * j + 2]!, out[4 * j + 3]!) - 1));
        }
      }
      expect(worst).toBeLessThan(TOL);
      expect(norm).toBeLessThan(TOL);
    }
  });
});

describe('rotation-spline matches scipy RotationSpline to 1e-9', () => {
  fixture.rotationSpline.forEach((c, n) => {
    it(`case ${n} (${c.keys.length} keys): rotations, space-frame angular velocity and acceleration`, () => {
      const r = computeCurve('rotation-spline', c.keys, 0, { times: c.times, at: c.at, derivatives: true });
      expect(worstRotationDiff(r.curve.frames, c.frames)).toBeLessThan(1e-9);
      expect(worstVecDiff(r.angularVelocity!, c.angularVelocity)).toBeLessThan(1e-9);
      expect(worstVecDiff(r.angularAcceleration!, c.angularAcceleration)).toBeLessThan(1e-9);
      const curve = createCurve('rotation-spline', c.keys, { times: c.times });
      const j = 7;
      const w = curve.angularVelocity!(c.at[j]!);
      for (let k = 0; k < 3; k++) expect(w[k]).toBeCloseTo(c.angularVelocity[j]![k]!, 9);
    });
  });
});

describe('key times', () => {
  const c = fixture.splines[3]!;
  it('frames N samples N equally spaced times from the first to the last key time; keyIndices null (−1) off the samples', () => {
    const r = computeCurve('slerp', c.keys, 9, { times: c.times });
    const t0 = c.times[0]!, t1 = c.times[c.times.length - 1]!;
    expect(r.times!.length).toBe(9);
    r.times!.forEach((t, j) => expect(t).toBeCloseTo(t0 + ((t1 - t0) * j) / 8, 12));
    expect(r.times![0]).toBe(t0);
    expect(r.times![8]).toBe(t1);
    expect(r.curve.keyIndices[0]).toBe(0);
    expect(r.curve.keyIndices[c.keys.length - 1]).toBe(8);
    for (let k = 1; k < c.keys.length - 1; k++) expect(r.curve.keyIndices[k]).toBe(-1);
  });

  it('a sample that falls on a key time is the key exactly, and evaluate(t_k) returns key k', () => {
    const times = [0, 0.5, 2, 3];
    const keys = c.keys.slice(0, 4);
    const r = computeCurve('catmull-rom', keys, 7, { times });
    expect(Array.from(r.curve.keyIndices)).toEqual([0, 1, 4, 6]);
    const curve = createCurve('squad', keys, { times });
    expect(curve.evaluate(2)).toEqual(prepareKeys(keys)[2]);
    expect(Array.from(r.curve.frames.subarray(16, 20))).toEqual(prepareKeys(keys)[2]);
  });

  it('evaluate is the sampled curve at the same times; outside the key times or NaN is an InputError', () => {
    for (const m of ['lineuler', 'slerp', 'squad', 'hermite', 'catmull-rom', 'rotation-spline'] as const) {
      const curve = createCurve(m, c.keys, { times: c.times });
      const r = computeCurve(m, c.keys, 0, { times: c.times, at: c.at });
      expect(worstRotationDiff(curve.evaluateMany(c.at), Array.from({ length: c.at.length }, (_, j) => Array.from(r.curve.frames.subarray(4 * j, 4 * j + 4)) as unknown as Quat))).toBeLessThan(1e-15);
      expect(() => curve.evaluate(c.times[0]! - 1e-3)).toThrow(InputError);
      expect(() => curve.evaluate(NaN)).toThrow(/not a finite time/);
    }
  });

  it('times on a method whose segment is in h: Slerp at t is Slerp of its interval at (t − t_i)/(t_{i+1} − t_i)', () => {
    const times = [1, 4];
    const keys = c.keys.slice(0, 2);
    const a = createCurve('slerp', keys, { times }).evaluate(2);
    const b = createCurve('slerp', keys).evaluate(1 / 3);
    for (let i = 0; i < 4; i++) expect(a[i]).toBeCloseTo(b[i]!, 15);
  });

  it('bad times and sample times are InputErrors naming the key and field', () => {
    expect(() => computeCurve('slerp', c.keys, 10, { times: c.times.map((t, i) => (i === 2 ? c.times[1]! : t)) })).toThrow(/key 2\.t .*increase strictly/);
    expect(() => computeCurve('slerp', c.keys, 10, { times: c.times.map((t, i) => (i === 1 ? Infinity : t)) })).toThrow(/key 1\.t is Infinity/);
    expect(() => computeCurve('slerp', c.keys, 10, { times: c.times, at: [c.times[0]! - 1] })).toThrow(/at\[0\].*outside the key times/);
    expect(() => computeCurve('catmull-rom', c.keys, 10, { times: c.times, alpha: 0.5 })).toThrow(/alpha/);
    expect(() => computeCurve('kochanek-bartels', c.keys, 10, { tcb: c.keys.map((_, i) => (i === 2 ? [0, NaN, 0] : null)) as never })).toThrow(/key 2\.tcb/);
    expect(() => computeCurve('slerp', c.keys, 0, { at: [0.5] })).toThrow(/needs key times/);
  });
});
