/**
 * Spring's two solvers in one run (issue 4 goals): both on table51 and the chapter-7 presets at 200 and
 * 550 frames, the fast solver's warm re-solve after a 5° key move, and the time each solver needs to come
 * within 1% of the minimum on table51 at 550 frames (paper: the report's schedule, its last step continued
 * up to 100,000 iterations).
 *
 * Every `spring.fast.<preset>.<frames>` entry also carries what the goals are checked against, measured in
 * the same run: `energy_ck` (the F the solver minimizes: l = 1, the preset's c_k, on the returned unit
 * frames), `min` (the independent optimizer's minimum of that F, tests/fixtures/spring-minima.json) and
 * `gap` = energy_ck / min − 1, the largest |‖q‖ − 1| (`unit_err`), whether the key frames are the
 * prepared keys bit for bit (`keys_exact`), and Squad's and Slerp's eq. 6.23 energies on the same frame
 * count and key indices (`squad_energy`, `slerp_energy`, `same_key_indices`).
 *
 * `spring.api.cold.<frames>` and `spring.api.warm.<frames>` (issue 16; 550, 2000 and 5000 frames) time the public
 * `spring()`, what the worker and a library user call (set-up, solve, unit frames, comparison energy): cold from
 * the Slerp guess on table51, and warm after key 2 turns by 5° from the cold result (`warm: result.curve`), the
 * two interleaved on wall time and on this process's CPU time, with the 1-minute load average at start and end.
 */
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import {
  CHAPTER7_PRESETS,
  computeCurve,
  createFastSolver,
  createPaperSolver,
  createSpringProblem,
  fromAxisAngle,
  getPreset,
  log,
  mul,
  normalize,
  prepareKeys,
  solveFast,
  spring,
  springEnergy,
  type SpringOptions,
} from '../../src/lib/internals.ts';
import { cpuClock, timeInterleaved, timeMedian, type BenchResult } from './harness.ts';

const PAPER_CAP = 100_000;

interface Minimum { preset: string; frames: number; ck: number; energyMin: number }
const fixture = JSON.parse(readFileSync(new URL('../fixtures/spring-minima.json', import.meta.url), 'utf8')) as { minima: Minimum[] };

function fixtureMin(preset: string, frames: number): number {
  const m = fixture.minima.find((x) => x.preset === preset && x.frames === frames);
  if (!m) throw new Error(`bench: tests/fixtures/spring-minima.json has no entry for ${preset} at ${frames} frames`);
  return m.energyMin;
}

/** F of the problem (c_k-weighted, l = 1) on the normalized copy of `frames`. */
function unitEnergy(frames: Float64Array, keyIndices: Int32Array, ck: number): number {
  const f = Float64Array.from(frames);
  for (let i = 0; i < f.length; i += 4) {
    const r = Math.hypot(f[i], f[i + 1], f[i + 2], f[i + 3]);
    for (let c = 0; c < 4; c++) f[i + c] /= r;
  }
  return springEnergy(createSpringProblem(f.length >> 2, keyIndices, { ck }), f);
}

/** Largest |‖q‖ − 1| over the frames. */
function normError(f: Float64Array): number {
  let m = 0;
  for (let i = 0; i < f.length; i += 4) m = Math.max(m, Math.abs(Math.hypot(f[i], f[i + 1], f[i + 2], f[i + 3]) - 1));
  return m;
}

/** True when the key frames are the prepared keys, every component identical (Object.is). */
function keysExact(f: Float64Array, keyIndices: Int32Array, keys: readonly (readonly number[])[]): boolean {
  return keys.every((q, k) => q.every((v, c) => Object.is(f[4 * keyIndices[k] + c], v)));
}

export function run({ quick }: { quick: boolean }): BenchResult[] {
  const out: BenchResult[] = [];
  const runs = quick ? 1 : 7;
  // Let the JIT compile both solvers before the first timed preset.
  for (let i = 0; i < (quick ? 2 : 10); i++) {
    for (const name of ['table51', 'global']) {
      const p = getPreset(name);
      spring(p.keys, 550, { solver: 'fast', ck: p.ck });
      spring(p.keys, 200, { solver: 'paper', ck: p.ck });
    }
  }

  for (const name of ['table51', ...CHAPTER7_PRESETS]) {
    const p = getPreset(name);
    const keys = prepareKeys(p.keys);
    for (const n of [200, 550]) {
      const opts = (solver: 'fast' | 'paper'): SpringOptions => ({ solver, ck: p.ck });
      const t = timeInterleaved({ fast: () => spring(p.keys, n, opts('fast')), paper: () => spring(p.keys, n, opts('paper')) }, runs);
      const min = fixtureMin(name, n);
      const squad = computeCurve('squad', p.keys, n);
      const slerp = computeCurve('slerp', p.keys, n);
      for (const solver of ['fast', 'paper'] as const) {
        const r = spring(p.keys, n, opts(solver));
        const energyCk = unitEnergy(r.curve.frames, r.curve.keyIndices, p.ck);
        const entry: BenchResult = { name: `spring.${solver}.${name}.${n}`, ms: t[solver], energy: r.energy ?? NaN, iterations: r.iterations, status: r.status ?? '', energy_ck: energyCk, min, gap: energyCk / min - 1 };
        if (solver === 'fast') {
          const same = Array.from(squad.curve.keyIndices).join() === Array.from(r.curve.keyIndices).join()
            && Array.from(slerp.curve.keyIndices).join() === Array.from(r.curve.keyIndices).join();
          Object.assign(entry, {
            unit_err: normError(r.curve.frames),
            keys_exact: keysExact(r.curve.frames, r.curve.keyIndices, keys),
            squad_energy: squad.energy ?? NaN,
            slerp_energy: slerp.energy ?? NaN,
            same_key_indices: same,
          });
        }
        out.push(entry);
      }
    }
  }

  // Warm re-solve on table51 at 550 frames after key 2 turns by 5° about z.
  const t51 = getPreset('table51');
  const cold = solveFast(t51.keys, 550, {});
  const moved = [...t51.keys];
  moved[2] = normalize(mul(fromAxisAngle([0, 0, 1], (5 * Math.PI) / 180), moved[2]));
  const warmOpts = { warm: { frames: cold.frames, keyIndices: cold.keyIndices } };
  // A dragged key re-solves many times in a row: let the JIT compile the warm path first.
  for (let i = 0; i < 20; i++) solveFast(moved, 550, warmOpts);
  // Warm and cold interleaved, on wall time and on this process's CPU time (which other processes on a
  // crowded machine disturb far less; the goals are read off the wall times).
  const reps = quick ? 3 : 15;
  const pair = { warm: () => solveFast(moved, 550, warmOpts), cold: () => solveFast(t51.keys, 550, {}) };
  const wall = timeInterleaved(pair, reps);
  const cpu = timeInterleaved(pair, reps, cpuClock);
  const warm = solveFast(moved, 550, warmOpts);
  const movedCold = solveFast(moved, 550, {});
  out.push({
    name: 'spring.fast.warm.table51.550',
    ms: wall.warm,
    cpu_ms: cpu.warm,
    energy: warm.energy,
    iterations: warm.iteration,
    status: warm.status,
    // A cold solve of the moved keys: the warm re-solve must reach the same minimum.
    energy_cold_moved: movedCold.energy,
    cold_ms: wall.cold,
    cold_cpu_ms: cpu.cold,
    cold_iterations: cold.iteration,
  });

  // Time to 1% of the minimum (F with l = 1, c_k of the preset, on unit frames): the lower of the fast
  // solver's and the independent optimizer's.
  const minimum = Math.min(cold.energy, fixtureMin('table51', 550));
  const target = 1.01 * minimum;
  // Fast: Newton steps from the Slerp start (set-up included) until F is within 1%.
  const toTarget = (): number => {
    const s = createFastSolver(t51.keys, 550, {});
    while (!s.state.done && s.state.energy > target) s.step(1);
    if (s.state.energy > target) throw new Error('bench: the fast solver did not reach 1% of the minimum');
    return s.state.iteration;
  };
  const fastMs = timeMedian(toTarget, reps);
  const fastCpuMs = timeInterleaved({ toTarget }, reps, cpuClock).toTarget;
  const fastIterations = toTarget();
  // Paper: the report's 22/110/550 schedule, the last step continued; stepping time only is counted.
  const paper = createPaperSolver(t51.keys, 550, {
    schedule: [{ frames: 22, iterations: 200 }, { frames: 110, iterations: 150 }, { frames: 550, iterations: PAPER_CAP }],
  });
  let paperMs = 0;
  let paperCpuMs = 0;
  let reached = false;
  let paperIter = 0;
  let paperE = Infinity;
  while (!paper.state.done) {
    const t0 = performance.now(), c0 = cpuClock();
    paper.step(10);
    paperMs += performance.now() - t0;
    paperCpuMs += cpuClock() - c0;
    if (paper.state.frames.length !== 4 * 550) continue;
    paperE = unitEnergy(paper.state.frames, paper.state.keyIndices, t51.ck);
    if (paperE <= target) {
      reached = true;
      paperIter = paper.state.iteration;
      break;
    }
  }
  out.push({
    name: 'spring.time_to_1pct.table51.550',
    ms: fastMs,
    fast_ms: fastMs,
    paper_ms: paperMs,
    ratio: paperMs / fastMs,
    fast_iterations: fastIterations,
    fast_cpu_ms: fastCpuMs,
    paper_cpu_ms: paperCpuMs,
    cpu_ratio: paperCpuMs / fastCpuMs,
    // If the paper solver never got within 1%, paper_ms is its time for the whole capped run and ratio a lower bound.
    paper_reached: reached,
    ratio_is_lower_bound: !reached,
    paper_iterations: reached ? paperIter : paper.state.iteration,
    paper_cap: PAPER_CAP + 350,
    paper_energy_over_min: paperE / minimum,
    min: minimum,
  });

  // Issue 15: Spring with angular-velocity constraints (ω = 0 at the first and last key, at rest, and at key 2
  // one and a half times the rate of the unconstrained solution there), cold from Slerp, table51 at 550 frames.
  {
    const free = solveFast(t51.keys, 550, {});
    const k2 = free.keyIndices[2];
    const f = free.frames;
    const rel = mul([f[4 * k2 + 4], f[4 * k2 + 5], f[4 * k2 + 6], f[4 * k2 + 7]], [f[4 * k2 - 4], -f[4 * k2 - 3], -f[4 * k2 - 2], -f[4 * k2 - 1]]);
    const l = log(rel);
    const omega = t51.keys.map((_, k) => (k === 0 || k === t51.keys.length - 1 ? [0, 0, 0] : k === 2 ? [1.5 * l[1], 1.5 * l[2], 1.5 * l[3]] : null)) as SpringOptions['omega'];
    const opts: SpringOptions = { omega };
    for (let i = 0; i < 5; i++) solveFast(t51.keys, 550, opts);
    // Interleaved with the unconstrained cold solve, on wall and CPU time (the goal reads the wall time).
    const both = { constrained: () => solveFast(t51.keys, 550, opts), free: () => solveFast(t51.keys, 550, {}) };
    const wallT = timeInterleaved(both, quick ? 3 : 15);
    const cpuT = timeInterleaved(both, quick ? 3 : 15, cpuClock);
    const ms = wallT.constrained;
    const r = solveFast(t51.keys, 550, opts);
    const g = r.frames, n = 550;
    const q = (j: number) => [g[4 * j], g[4 * j + 1], g[4 * j + 2], g[4 * j + 3]] as const;
    const inv = (a: readonly number[]) => [a[0], -a[1], -a[2], -a[3]] as const;
    const lf = log(mul(q(1), inv(q(0)))), ll = log(mul(q(n - 1), inv(q(n - 2)))), lk = log(mul(q(k2 + 1), inv(q(k2 - 1))));
    const constraintErr = Math.max(...[1, 2, 3].map((c) => Math.max(Math.abs(2 * lf[c]), Math.abs(2 * ll[c]), Math.abs(lk[c] - omega![2]![c - 1]))));
    out.push({
      name: 'spring.fast.omega.table51.550',
      ms,
      iterations: r.iteration,
      status: r.status,
      energy: r.energy,
      energy_unconstrained: free.energy,
      cpu_ms: cpuT.constrained,
      unconstrained_ms: wallT.free,
      unconstrained_cpu_ms: cpuT.free,
      constraint_err: constraintErr,
      goal_under_10ms: ms < 10,
    });
  }

  // Issue 16: the public spring() cold and warm at 550, 2000 and 5000 frames (table51; key 2 turned by 5°).
  {
    const goals: Record<number, { warm?: number; cold?: number }> = { 550: { warm: 1 }, 2000: { cold: 10 }, 5000: { warm: 16 } };
    for (const n of [550, 2000, 5000]) {
      const load0 = loadavg()[0];
      const base = spring(t51.keys, n, {});
      const warmApi = { warm: base.curve };
      for (let i = 0; i < (quick ? 2 : 10); i++) {
        spring(t51.keys, n, {});
        spring(moved, n, warmApi);
      }
      const r = quick ? 3 : n > 2000 ? 9 : 15;
      const fns = { cold: () => spring(t51.keys, n, {}), warm: () => spring(moved, n, warmApi) };
      const wallApi = timeInterleaved(fns, r);
      const cpuApi = timeInterleaved(fns, r, cpuClock);
      const load1 = loadavg()[0];
      const c = spring(t51.keys, n, {});
      const w = spring(moved, n, warmApi);
      const wc = spring(moved, n, {});
      const sameKeys = Array.from(wc.curve.keyIndices).join() === Array.from(w.curve.keyIndices).join();
      const g = goals[n] ?? {};
      const load = [Math.round(load0 * 100) / 100, Math.round(load1 * 100) / 100].join('/');
      /** The fields both entries share: timing, solver outcome, unit norm and key frames, load, goal. */
      const entry = (kind: 'cold' | 'warm', res: ReturnType<typeof spring>, keys: typeof t51.keys): BenchResult => ({
        name: `spring.api.${kind}.${n}`,
        ms: wallApi[kind],
        cpu_ms: cpuApi[kind],
        iterations: res.iterations,
        status: res.status ?? '',
        energy: res.energy ?? NaN,
        unit_err: normError(res.curve.frames),
        keys_exact: keysExact(res.curve.frames, res.curve.keyIndices, prepareKeys(keys)),
        loadavg_1min: load,
        ...(g[kind] !== undefined ? { goal_ms: g[kind]!, goal_met: wallApi[kind] < g[kind]! } : {}),
      });
      out.push(entry('cold', c, t51.keys));
      out.push({
        ...entry('warm', w, moved),
        // A cold solve of the moved keys: with the same key indices the warm re-solve must reach its minimum.
        energy_cold_moved: wc.energy ?? NaN,
        same_key_indices: sameKeys,
        rel_gap_vs_cold_moved: sameKeys ? (w.energy ?? NaN) / (wc.energy ?? NaN) - 1 : null,
        cold_ms: wallApi.cold,
        ratio_cold_over_warm: wallApi.cold / wallApi.warm,
      });
    }
  }

  // The goals of issue 4, each read off the entries above (true = met in this run).
  const fast = out.filter((r) => /^spring\.fast\.[^.]+\.(200|550)$/.test(r.name) && !r.name.startsWith('spring.fast.warm'));
  const num = (r: BenchResult, k: string): number => r[k] as number;
  const t51Fast = out.find((r) => r.name === 'spring.fast.table51.550')!;
  const warmEntry = out.find((r) => r.name === 'spring.fast.warm.table51.550')!;
  const ttp = out.find((r) => r.name === 'spring.time_to_1pct.table51.550')!;
  out.push({
    name: 'spring.goals',
    ms: 0,
    max_gap: Math.max(...fast.map((r) => num(r, 'gap'))),
    min_gap: Math.min(...fast.map((r) => num(r, 'gap'))),
    within_0_1pct: fast.every((r) => Math.abs(num(r, 'gap')) <= 1e-3),
    max_unit_err: Math.max(...fast.map((r) => num(r, 'unit_err'))),
    keys_exact: fast.every((r) => r.keys_exact === true),
    all_converged: fast.every((r) => r.status === 'converged'),
    cold_ms: t51Fast.ms,
    cold_under_10ms: t51Fast.ms < 10 && num(warmEntry, 'cold_ms') < 10,
    warm_ms: warmEntry.ms,
    warm_under_2ms: warmEntry.ms < 2,
    warm_same_minimum: Math.abs(num(warmEntry, 'energy') / num(warmEntry, 'energy_cold_moved') - 1) < 1e-8,
    ratio: num(ttp, 'ratio'),
    ratio_at_least_100: num(ttp, 'ratio') >= 100,
    below_squad_and_slerp: fast.every((r) => r.same_key_indices === true && num(r, 'energy') < num(r, 'squad_energy') && num(r, 'energy') < num(r, 'slerp_energy')),
    fast_entries: fast.length,
  });
  return out;
}
