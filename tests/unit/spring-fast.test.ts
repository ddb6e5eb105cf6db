/**
 * The `fast` Spring solver: it reaches the independent optimizer's minima (tests/fixtures/spring-minima.json,
 * made offline by tests/fixtures/make-spring-minima.py), keeps frames unit and keys bit for bit, beats
 * Squad and Slerp on every preset, warm-starts after a key moves, and terminates sensibly on hard input.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { energy } from '../../src/lib/analysis/index.ts';
import { prepareKeys, sampleCurve } from '../../src/lib/interp/index.ts';
import { computeCurve, spring } from '../../src/lib/methods.ts';
import { getPreset, PRESET_NAMES } from '../../src/lib/presets/index.ts';
import { fromAxisAngle, mul, normalize, type Quat } from '../../src/lib/quat/index.ts';
import { createFastSolver, createSpringProblem, solveFast, springEnergy } from '../../src/lib/spring/index.ts';
import { mulberry32 } from '../../src/lib/spring/solver.ts';

interface Minimum { preset: string; frames: number; ck: number; energyMin: number; gradientMax: number; hessianMinEigenvalue: number }
const fixture = JSON.parse(readFileSync(new URL('../fixtures/spring-minima.json', import.meta.url), 'utf8')) as { minima: Minimum[] };

/** Largest |‖q‖ − 1| over the frames. */
function normError(f: Float64Array): number {
  let m = 0;
  for (let i = 0; i < f.length; i += 4) m = Math.max(m, Math.abs(Math.hypot(f[i], f[i + 1], f[i + 2], f[i + 3]) - 1));
  return m;
}

/** Key frames equal the (aligned) keys bit for bit: the quaternions, not merely the rotations. */
function expectKeysExact(f: Float64Array, keyIndices: Int32Array, keys: readonly Quat[]): void {
  keys.forEach((q, k) => {
    const o = 4 * keyIndices[k];
    for (let c = 0; c < 4; c++) expect(Object.is(f[o + c], q[c]), `key ${k} component ${c}`).toBe(true);
  });
}

describe('solveFast against the independent optimizer', () => {
  it('has a fixture entry for every preset at 200 and 550 frames, each a certified strict local minimum', () => {
    for (const name of PRESET_NAMES) for (const n of [200, 550]) {
      expect(fixture.minima.some((m) => m.preset === name && m.frames === n), `${name} ${n}`).toBe(true);
    }
    for (const m of fixture.minima) {
      // The optimizer's last Newton point: gradient zero to rounding, Hessian positive definite.
      expect(m.gradientMax, `${m.preset} ${m.frames}`).toBeLessThan(1e-12);
      expect(m.hessianMinEigenvalue, `${m.preset} ${m.frames}`).toBeGreaterThan(0);
    }
  });

  for (const m of fixture.minima) {
    it(`reaches within 0.1% of the true minimum on ${m.preset} at ${m.frames} frames, unit to 1e-12, keys unchanged`, () => {
      const preset = getPreset(m.preset);
      expect(preset.ck).toBe(m.ck);
      const s = solveFast(preset.keys, m.frames, { ck: m.ck });
      expect(s.status).toBe('converged');
      expect(s.energy).toBeLessThanOrEqual(m.energyMin * 1.001);
      // Not below it either, by more than the fixture's own convergence: the same discrete problem.
      expect(s.energy).toBeGreaterThanOrEqual(m.energyMin * 0.999);
      // The goal is 0.1%; both being converged, they agree far closer (about 1e-12 when measured).
      expect(Math.abs(s.energy / m.energyMin - 1)).toBeLessThan(1e-8);
      expect(normError(s.frames)).toBeLessThanOrEqual(1e-12);
      expectKeysExact(s.frames, s.keyIndices, prepareKeys(preset.keys));
      const problem = createSpringProblem(m.frames, s.keyIndices, { ck: m.ck });
      expect(springEnergy(problem, s.frames)).toBeCloseTo(s.energy, 18);
    });
  }
});

describe('Spring against Squad and Slerp (report chapter 7)', () => {
  for (const name of PRESET_NAMES) {
    it(`spring has a lower eq. 6.23 energy than squad and slerp on ${name} at the same frames and key indices`, () => {
      const p = getPreset(name);
      for (const n of [200, 550]) {
        const sp = computeCurve('spring', p.keys, n, { ck: p.ck });
        const sq = computeCurve('squad', p.keys, n);
        const sl = computeCurve('slerp', p.keys, n);
        expect(Array.from(sp.curve.keyIndices)).toEqual(Array.from(sq.curve.keyIndices));
        expect(sp.energy!).toBeLessThan(sq.energy!);
        expect(sp.energy!).toBeLessThan(sl.energy!);
        // And in the energy Spring minimizes (c_k-weighted) as well.
        const problem = createSpringProblem(n, sp.curve.keyIndices, { ck: p.ck });
        expect(springEnergy(problem, sp.curve.frames)).toBeLessThan(springEnergy(problem, sq.curve.frames));
      }
    });
  }
});

describe('createFastSolver', () => {
  it('warm-starts after one key moves 5°: the same minimum as a cold start, in at most 3 Newton steps', () => {
    const p = getPreset('table51');
    const cold = solveFast(p.keys, 550, {});
    const keys = [...p.keys];
    keys[2] = normalize(mul(fromAxisAngle([0, 0, 1], (5 * Math.PI) / 180), keys[2]));
    const warm = solveFast(keys, 550, { warm: { frames: cold.frames, keyIndices: cold.keyIndices } });
    const again = solveFast(keys, 550, { warm: { frames: cold.frames, keyIndices: cold.keyIndices }, maxIterations: 50 });
    expect(warm.status).toBe('converged');
    expect(warm.iteration).toBeLessThanOrEqual(3);
    expect(Array.from(warm.keyIndices)).toEqual(Array.from(cold.keyIndices));
    const moved = solveFast(keys, 550, {});
    if (Array.from(moved.keyIndices).join() === Array.from(warm.keyIndices).join()) {
      expect(Math.abs(warm.energy - moved.energy)).toBeLessThan(1e-8 * moved.energy);
    }
    expect(again.energy).toBe(warm.energy);
    expectKeysExact(warm.frames, warm.keyIndices, prepareKeys(keys));
  });

  it('re-solves warm through spring() from a previous result (its kept Hessian factor) to the cold minimum of the moved keys, at 550 and 2000 frames', () => {
    const p = getPreset('table51');
    for (const n of [550, 2000]) {
      const base = spring(p.keys, n, {});
      const keys = [...p.keys];
      keys[2] = normalize(mul(fromAxisAngle([0, 0, 1], (5 * Math.PI) / 180), keys[2]));
      // A copy of the last converged solve's frames (as the worker's reply comes back) finds its factor too:
      // the very same steps as from the array itself.
      const copy = spring(keys, n, { warm: { frames: Float64Array.from(base.curve.frames), keyIndices: base.curve.keyIndices } });
      const warm = spring(keys, n, { warm: base.curve });
      expect(Array.from(copy.curve.frames)).toEqual(Array.from(warm.curve.frames));
      // The same frames moved by 1e-9 in a new array: no kept factor, Newton from the warm guess.
      const plain = spring(keys, n, { warm: { frames: base.curve.frames.map((v) => v + 1e-9), keyIndices: base.curve.keyIndices } });
      expect(Array.from(plain.curve.frames)).not.toEqual(Array.from(warm.curve.frames));
      const solverEnergy = (f: Float64Array) => springEnergy(createSpringProblem(n, warm.curve.keyIndices, {}), f);
      expect(warm.status).toBe('converged');
      expect(warm.iterations).toBeLessThanOrEqual(3);
      expect(Math.abs(solverEnergy(warm.curve.frames) / solverEnergy(plain.curve.frames) - 1), `${n} frames`).toBeLessThan(1e-9);
      const cold = spring(keys, n, { keyIndices: warm.curve.keyIndices });
      expect(Math.abs(warm.energy! / cold.energy! - 1), `${n} frames vs cold`).toBeLessThan(1e-9);
      expect(normError(warm.curve.frames)).toBeLessThan(1e-15);
      expectKeysExact(warm.curve.frames, warm.curve.keyIndices, prepareKeys(keys));
    }
  });

  it('follows a drag of 12 warm re-solves, each from the last result, at the cold minimum of every step (1e-9)', () => {
    const p = getPreset('global');
    const n = 550;
    let last = spring(p.keys, n, { ck: p.ck });
    const keys = [...p.keys];
    for (let s = 1; s <= 12; s++) {
      keys[1] = normalize(mul(fromAxisAngle([0.3, 1, 0], (2 * Math.PI) / 180), keys[1]));
      const warm = spring(keys, n, { ck: p.ck, warm: last.curve });
      const cold = spring(keys, n, { ck: p.ck, keyIndices: warm.curve.keyIndices });
      // F as the solver minimizes it (the preset's c_k), not the comparison energy (c_k = 1).
      const F = (f: Float64Array) => springEnergy(createSpringProblem(n, warm.curve.keyIndices, { ck: p.ck }), f);
      expect(warm.status, `step ${s}`).toBe('converged');
      expect(Math.abs(F(warm.curve.frames) / F(cold.curve.frames) - 1), `step ${s}`).toBeLessThan(1e-9);
      expectKeysExact(warm.curve.frames, warm.curve.keyIndices, prepareKeys(keys));
      last = warm;
    }
  });

  it('does not reuse a kept factor for other energy options: a warm start with another c_k reaches that c_k\'s minimum', () => {
    const p = getPreset('table51');
    const base = spring(p.keys, 550, { ck: 1 });
    const warm = spring(p.keys, 550, { ck: 3, warm: base.curve });
    const cold = spring(p.keys, 550, { ck: 3 });
    const F = (f: Float64Array) => springEnergy(createSpringProblem(550, cold.curve.keyIndices, { ck: 3 }), f);
    expect(warm.status).toBe('converged');
    expect(Math.abs(F(warm.curve.frames) / F(cold.curve.frames) - 1)).toBeLessThan(1e-9);
  });

  it('never raises the energy from one Newton step to the next', () => {
    const p = getPreset('global');
    const s = createFastSolver(p.keys, 550, { ck: p.ck });
    let last = s.state.energy;
    while (!s.state.done) {
      s.step(1);
      expect(s.state.energy).toBeLessThanOrEqual(last);
      last = s.state.energy;
    }
  });

  it('returns the Slerp curve itself for two keys (its κ̃ vanishes: already the minimum)', () => {
    const a = fromAxisAngle([1, 2, 0], 0.3), b = fromAxisAngle([0, 1, 1], 2.1);
    const s = solveFast([a, b], 100, {});
    const sl = sampleCurve('slerp', [a, b], 100);
    let diff = 0;
    for (let i = 0; i < s.frames.length; i++) diff = Math.max(diff, Math.abs(s.frames[i] - sl.frames[i]));
    expect(diff).toBeLessThan(1e-12);
    // Rounding only: the ‖d‖² of these frames are about 2e-7, and K = ‖d‖² − (d·q)² cancels to ~1e-16 of that.
    expect(s.energy).toBeLessThan(1e-20);
  });

  it('handles a repeated key and an antipodal key (the same rotation): finite, unit, keys kept', () => {
    const a = fromAxisAngle([1, 0, 0], 0.5), b = fromAxisAngle([0, 1, 0], 1.2), c = fromAxisAngle([0, 0, 1], 0.7);
    for (const keys of [[a, b, b, c], [a, b, [-b[0], -b[1], -b[2], -b[3]] as Quat, c]]) {
      const s = solveFast(keys, 120, {});
      expect(['converged', 'stationary']).toContain(s.status);
      expect(Number.isFinite(s.energy)).toBe(true);
      expect(normError(s.frames)).toBeLessThan(1e-12);
      expectKeysExact(s.frames, s.keyIndices, prepareKeys(keys));
    }
  });

  it('handles keys 179.9° apart', () => {
    const a: Quat = [1, 0, 0, 0], b = fromAxisAngle([0, 0, 1], (179.9 * Math.PI) / 180), c = fromAxisAngle([1, 0, 0], 1);
    const s = solveFast([a, b, c], 200, {});
    expect(s.status).toBe('converged');
    expect(normError(s.frames)).toBeLessThan(1e-12);
    expect(s.energy).toBeLessThan(energy(sampleCurve('slerp', [a, b, c], 200).frames));
  });

  it('terminates on 1,000 keys (a seeded random walk) with a curve below Squad\u2019s energy', () => {
    const rand = mulberry32(42);
    const keys: Quat[] = [[1, 0, 0, 0]];
    for (let k = 1; k < 1000; k++) keys.push(normalize(mul(fromAxisAngle([rand() - 0.5, rand() - 0.5, rand() - 0.5], 0.3), keys[k - 1])));
    const r = spring(keys, 3000, {});
    expect(r.status).toBe('converged');
    expect(r.energy!).toBeLessThan(computeCurve('squad', keys, 3000).energy!);
    expect(normError(r.curve.frames)).toBeLessThan(1e-12);
    expectKeysExact(r.curve.frames, r.curve.keyIndices, prepareKeys(keys));
  });

  it('treats the symmetric pendulum (A, B, A) as documented: with l = 1 the arc is a minimum the symmetry break relaxes back to', () => {
    const p = getPreset('pendulum');
    const plain = solveFast(p.keys, 200, { ck: p.ck });
    const broken = solveFast(p.keys, 200, { ck: p.ck, breakSymmetry: 0.3, seed: 7 });
    expect(plain.status).toBe('converged');
    let off = 0;
    for (let i = 0; i < 200; i++) off = Math.max(off, Math.abs(plain.frames[4 * i + 2]), Math.abs(plain.frames[4 * i + 3]));
    expect(off).toBe(0); // every frame stays in the plane of the keys
    expect(Math.abs(broken.energy - plain.energy)).toBeLessThan(1e-9 * plain.energy);
  });

  it('leaves the symmetric pendulum with l = average only when the symmetry is broken, to a much lower energy', () => {
    const p = getPreset('pendulum');
    const plain = solveFast(p.keys, 200, { ck: p.ck, l: 'average', maxIterations: 30 });
    const broken = solveFast(p.keys, 200, { ck: p.ck, l: 'average', breakSymmetry: 0.01 });
    expect(broken.status).toBe('converged');
    expect(broken.energy).toBeLessThan(0.2 * plain.energy);
  });

  it('makes the same symmetry break for the same seed, and a different one for another', () => {
    const p = getPreset('pendulum');
    const a = createFastSolver(p.keys, 50, { breakSymmetry: 0.1, seed: 3 }).state.frames;
    const b = createFastSolver(p.keys, 50, { breakSymmetry: 0.1, seed: 3 }).state.frames;
    const c = createFastSolver(p.keys, 50, { breakSymmetry: 0.1, seed: 4 }).state.frames;
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(Array.from(a)).not.toEqual(Array.from(c));
  });

  it('rejects bad input with an InputError naming it', () => {
    const p = getPreset('table51');
    expect(() => createFastSolver(p.keys, 4, {})).toThrow(/fewer than the 6 key frames/);
    expect(() => createFastSolver([[1, 0, 0, 0], [Number.NaN, 0, 0, 0]], 10, {})).toThrow(/keys\[1\]/);
    expect(() => createFastSolver(p.keys, 50, { maxIterations: 0 })).toThrow(/maxIterations/);
    expect(() => createFastSolver(p.keys, 50, { breakSymmetry: -1 })).toThrow(/breakSymmetry/);
    expect(() => createFastSolver(p.keys, 50, { warm: { frames: new Float64Array(8), keyIndices: new Int32Array(2) } })).toThrow(/warm start/);
  });
});
