/**
 * The `paper` Spring solver, the report's gradient descent (6.3.7): the multi-step schedule, resampling
 * between steps, plain and normalized steps, projection, the stopping rules and the divergence safeguard.
 */
import { describe, expect, it } from 'vitest';
import { prepareKeys, sampleCurve } from '../../src/lib/interp/index.ts';
import { spring } from '../../src/lib/methods.ts';
import { getPreset } from '../../src/lib/presets/index.ts';
import { fromAxisAngle, mul, normalize, type Quat } from '../../src/lib/quat/index.ts';
import { mulberry32 } from '../../src/lib/spring/solver.ts';
import { createPaperSolver, createSpringProblem, reportSchedule, resampleCurve, solveFast, springEnergy } from '../../src/lib/spring/index.ts';

const table51 = getPreset('table51');

function normError(f: Float64Array): number {
  let m = 0;
  for (let i = 0; i < f.length; i += 4) m = Math.max(m, Math.abs(Math.hypot(f[i], f[i + 1], f[i + 2], f[i + 3]) - 1));
  return m;
}

describe('reportSchedule', () => {
  it('is the report\u2019s 22 → 110 → 550 frames with 200/150/100 iterations at 550 frames (figs. 6.16, 6.17)', () => {
    expect(reportSchedule(550, 6)).toEqual([{ frames: 22, iterations: 200 }, { frames: 110, iterations: 150 }, { frames: 550, iterations: 100 }]);
  });

  it('drops stages that cannot hold the keys', () => {
    expect(reportSchedule(200, 10)).toEqual([{ frames: 40, iterations: 150 }, { frames: 200, iterations: 100 }]);
    expect(reportSchedule(30, 10)).toEqual([{ frames: 30, iterations: 100 }]);
  });
});

describe('resampleCurve', () => {
  it('turns a coarse Slerp curve into the fine Slerp curve (same fraction of each key interval), keys bit for bit', () => {
    const keys = prepareKeys(table51.keys);
    const coarse = sampleCurve('slerp', keys, 22);
    const fine = sampleCurve('slerp', keys, 110);
    const out = resampleCurve(coarse.frames, coarse.keyIndices, fine.keyIndices, new Float64Array(4 * 110));
    for (let i = 0; i < out.length; i++) expect(Math.abs(out[i] - fine.frames[i])).toBeLessThan(1e-12);
    keys.forEach((q, k) => expect(Array.from(out.subarray(4 * fine.keyIndices[k], 4 * fine.keyIndices[k] + 4))).toEqual([...q]));
  });
});

describe('createPaperSolver', () => {
  it('runs the three-step schedule on table51 (450 iterations) and ends within 10% of the minimum, far below Slerp', () => {
    const s = createPaperSolver(table51.keys, 550, {});
    const stages: number[] = [];
    while (!s.state.done) {
      s.step(25);
      stages.push(s.state.frames.length / 4);
    }
    expect(new Set(stages)).toEqual(new Set([22, 110, 550]));
    expect(s.state.iteration).toBe(450);
    expect(s.state.status).toBe('max-iterations');
    const problem = createSpringProblem(550, s.state.keyIndices, {});
    const E = springEnergy(problem, s.state.frames);
    const min = solveFast(table51.keys, 550, {}).energy;
    expect(E).toBeGreaterThan(min);
    expect(E).toBeLessThan(1.1 * min);
    expect(E).toBeLessThan(0.05 * springEnergy(problem, sampleCurve('slerp', table51.keys, 550).frames));
    expect(normError(s.state.frames)).toBeLessThan(1e-15 + 1e-12);
  });

  it('never raises F within a stage and keeps key frames bit for bit', () => {
    const s = createPaperSolver(table51.keys, 110, { schedule: [{ frames: 110, iterations: 300 }], project: 'none' });
    let last = s.state.energy;
    while (!s.state.done) {
      s.step(1);
      if (s.state.status === 'running') expect(s.state.energy).toBeLessThanOrEqual(last);
      last = s.state.energy;
    }
    const keys = prepareKeys(table51.keys);
    keys.forEach((q, k) => {
      const o = 4 * s.state.keyIndices[k];
      for (let c = 0; c < 4; c++) expect(Object.is(s.state.frames[o + c], q[c])).toBe(true);
    });
  });

  it('halves a step length that would make F rise, so a far too long step cannot diverge', () => {
    const s = createPaperSolver(table51.keys, 110, { step: 50, schedule: [{ frames: 110, iterations: 50 }] });
    const E0 = s.state.energy;
    s.step();
    expect(s.state.stepLength).toBeLessThan(50);
    expect(Number.isFinite(s.state.energy)).toBe(true);
    expect(s.state.energy).toBeLessThan(E0);
    for (const v of s.state.frames) expect(Number.isFinite(v)).toBe(true);
  });

  it('starts every stage from the given step: a step halved on 8 frames does not stall the 40- and 200-frame stages', () => {
    const p = getPreset('semicircle');
    const s = createPaperSolver(p.keys, 200, { ck: p.ck });
    const smallest = [Infinity, Infinity, Infinity];
    while (!s.state.done) {
      s.step(1);
      smallest[s.state.stage] = Math.min(smallest[s.state.stage], s.state.stepLength);
    }
    // On 8 frames (two per key interval) the stage-0 minimum is reached and e is halved to nothing there.
    expect(smallest[0]).toBeLessThan(1e-6);
    expect(smallest[1]).toBe(0.05);
    expect(smallest[2]).toBe(0.05);
    // Carrying the halved e on left the curve 19× above the minimum; restarting at e ends within 20%.
    const problem = createSpringProblem(200, s.state.keyIndices, { ck: p.ck });
    expect(springEnergy(problem, s.state.frames)).toBeLessThan(1.2 * solveFast(p.keys, 200, { ck: p.ck }).energy);
  });

  it('takes normalized steps q − e∇F/‖∇F‖ and lowers F', () => {
    const s = createPaperSolver(table51.keys, 110, { normalized: true, step: 0.002, schedule: [{ frames: 110, iterations: 200 }] });
    const E0 = s.state.energy;
    s.step();
    expect(s.state.energy).toBeLessThan(0.5 * E0);
  });

  it('stops on the energy criterion and on the gradient-size criterion before the schedule ends', () => {
    const min = solveFast(table51.keys, 110, {}).energy;
    const byEnergy = createPaperSolver(table51.keys, 110, { schedule: [{ frames: 110, iterations: 100000 }], stopEnergy: 2 * min });
    byEnergy.step();
    expect(byEnergy.state.status).toBe('converged');
    expect(byEnergy.state.iteration).toBeLessThan(100000);
    expect(byEnergy.state.energy).toBeLessThanOrEqual(2 * min * (1 + 1e-9));
    const byGradient = createPaperSolver(table51.keys, 110, { schedule: [{ frames: 110, iterations: 100000 }], tolerance: 1e-4, project: 'none' });
    byGradient.step();
    expect(byGradient.state.status).toBe('converged');
    expect(byGradient.state.gradientNorm).toBeLessThanOrEqual(1e-4);
  });

  it('projects after each iteration when asked, and spring() returns unit frames whatever the projection', () => {
    const each = createPaperSolver(table51.keys, 110, { project: 'each', cg: 0 });
    each.step(30);
    expect(normError(each.state.frames)).toBeLessThan(1e-15 + 1e-12);
    const none = spring(table51.keys, 110, { solver: 'paper', project: 'none', cg: 0.1 });
    expect(normError(none.curve.frames)).toBeLessThan(1e-15 + 1e-12);
  });

  it('starts from Squad when asked, lower than from Slerp after the same iterations', () => {
    const run = (initial: 'slerp' | 'squad') => {
      const s = createPaperSolver(table51.keys, 550, { initial, schedule: [{ frames: 550, iterations: 100 }] });
      s.step();
      return s.state.energy;
    };
    expect(run('squad')).toBeLessThan(run('slerp'));
  });

  it('terminates with a finite unit curve on repeated, antipodal, two, 179.9° apart and 1,000 keys', () => {
    const a = fromAxisAngle([1, 0, 0], 0.5), b = fromAxisAngle([0, 1, 0], 1.2), c = fromAxisAngle([0, 0, 1], 0.7);
    const rand = mulberry32(5);
    const many: Quat[] = [[1, 0, 0, 0]];
    for (let k = 1; k < 1000; k++) many.push(normalize(mul(fromAxisAngle([rand() - 0.5, rand() - 0.5, rand() - 0.5], 0.3), many[k - 1])));
    const cases: [string, Quat[], number][] = [
      ['repeated', [a, b, b, c], 120],
      ['antipodal', [a, b, [-b[0], -b[1], -b[2], -b[3]], c], 120],
      ['two', [a, c], 60],
      ['179.9°', [[1, 0, 0, 0], fromAxisAngle([0, 0, 1], (179.9 * Math.PI) / 180), c], 150],
      ['1,000 keys', many, 2000],
    ];
    for (const [label, keys, n] of cases) {
      const s = createPaperSolver(keys, n, {});
      s.step();
      expect(s.state.done, label).toBe(true);
      expect(Number.isFinite(s.state.energy), label).toBe(true);
      expect(normError(s.state.frames), label).toBeLessThan(1e-12);
      prepareKeys(keys).forEach((q, k) => {
        expect(Array.from(s.state.frames.subarray(4 * s.state.keyIndices[k], 4 * s.state.keyIndices[k] + 4)), `${label} key ${k}`).toEqual([...q]);
      });
    }
  });

  it('stays on the arc of the symmetric pendulum (A, B, A) exactly, and leaves it only after a symmetry break', () => {
    const p = getPreset('pendulum');
    // Largest |y|, |z| over the frames: the keys lie in the (w, x) plane.
    const off = (f: Float64Array): number => {
      let o = 0;
      for (let i = 0; i < f.length; i += 4) o = Math.max(o, Math.abs(f[i + 2]), Math.abs(f[i + 3]));
      return o;
    };
    const plain = createPaperSolver(p.keys, 200, { ck: p.ck }).step();
    expect(off(plain.frames)).toBe(0);
    // l = 1: the arc is a local minimum, so a break of 0.3 rad decays (by three orders in 450 iterations).
    const broken = createPaperSolver(p.keys, 200, { ck: p.ck, breakSymmetry: 0.3, seed: 7 }).step();
    expect(off(broken.frames)).toBeGreaterThan(0);
    expect(off(broken.frames)).toBeLessThan(1e-3);
    // l of eq. 6.24: the arc is a saddle; the broken start leaves it for a much lower energy.
    const avgPlain = createPaperSolver(p.keys, 200, { ck: p.ck, l: 'average' }).step();
    const avgBroken = createPaperSolver(p.keys, 200, { ck: p.ck, l: 'average', breakSymmetry: 0.3, seed: 7 }).step();
    expect(off(avgPlain.frames)).toBe(0);
    expect(off(avgBroken.frames)).toBeGreaterThan(0.1);
    const problem = createSpringProblem(200, avgPlain.keyIndices, { ck: p.ck, l: 'average' });
    expect(springEnergy(problem, avgBroken.frames)).toBeLessThan(0.2 * springEnergy(problem, avgPlain.frames));
  });

  it('rejects a bad schedule or step with an InputError naming it', () => {
    expect(() => createPaperSolver(table51.keys, 100, { schedule: [{ frames: 50, iterations: 10 }] })).toThrow(/end at 100/);
    expect(() => createPaperSolver(table51.keys, 100, { schedule: [{ frames: 60, iterations: 1 }, { frames: 40, iterations: 1 }, { frames: 100, iterations: 1 }] })).toThrow(/increase/);
    expect(() => createPaperSolver(table51.keys, 100, { schedule: [{ frames: 3, iterations: 1 }, { frames: 100, iterations: 1 }] })).toThrow(/6 keys/);
    expect(() => createPaperSolver(table51.keys, 100, { step: 0 })).toThrow(/step/);
    expect(() => createPaperSolver(table51.keys, 100, { project: 'sometimes' as 'each' })).toThrow(/project/);
  });
});
