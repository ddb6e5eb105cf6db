/**
 * Spring's two solvers in one run (issue 4 goals): both on table51 and the chapter-7 presets at 200 and
 * 550 frames, the fast solver's warm re-solve after a 5° key move, and the time each solver needs to come
 * within 1% of the minimum on table51 at 550 frames (paper: the report's schedule, its last step continued
 * up to 100,000 iterations).
 */
import {
  CHAPTER7_PRESETS,
  createFastSolver,
  createPaperSolver,
  createSpringProblem,
  fromAxisAngle,
  getPreset,
  mul,
  normalize,
  solveFast,
  spring,
  springEnergy,
  type SpringOptions,
} from '../../src/lib/index.ts';
import { timeInterleaved, timeMedian, type BenchResult } from './harness.ts';

const PAPER_CAP = 100_000;


/** F of the problem (c_k-weighted, l = 1) on the normalized copy of `frames`. */
function unitEnergy(frames: Float64Array, keyIndices: Int32Array, ck: number): number {
  const f = Float64Array.from(frames);
  for (let i = 0; i < f.length; i += 4) {
    const r = Math.hypot(f[i], f[i + 1], f[i + 2], f[i + 3]);
    for (let c = 0; c < 4; c++) f[i + c] /= r;
  }
  return springEnergy(createSpringProblem(f.length >> 2, keyIndices, { ck }), f);
}

export function run({ quick }: { quick: boolean }): BenchResult[] {
  const out: BenchResult[] = [];
  const runs = quick ? 1 : 5;

  for (const name of ['table51', ...CHAPTER7_PRESETS]) {
    const p = getPreset(name);
    for (const n of [200, 550]) {
      const opts = (solver: 'fast' | 'paper'): SpringOptions => ({ solver, ck: p.ck });
      const t = timeInterleaved({ fast: () => spring(p.keys, n, opts('fast')), paper: () => spring(p.keys, n, opts('paper')) }, runs);
      for (const solver of ['fast', 'paper'] as const) {
        const r = spring(p.keys, n, opts(solver));
        out.push({ name: `spring.${solver}.${name}.${n}`, ms: t[solver], energy: r.energy ?? NaN, iterations: r.iterations });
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
  const warmMs = timeMedian(() => solveFast(moved, 550, warmOpts), quick ? 3 : 15);
  const warm = solveFast(moved, 550, warmOpts);
  const coldMs = timeMedian(() => solveFast(t51.keys, 550, {}), quick ? 3 : 15);
  out.push({ name: 'spring.fast.warm.table51.550', ms: warmMs, energy: warm.energy, iterations: warm.iteration, cold_ms: coldMs });

  // Time to 1% of the minimum (F with l = 1, c_k of the preset, on unit frames).
  const target = 1.01 * cold.energy;
  // Fast: Newton steps from the Slerp start (set-up included) until F is within 1%.
  const fastMs = timeMedian(() => {
    const s = createFastSolver(t51.keys, 550, {});
    while (!s.state.done && s.state.energy > target) s.step(1);
    if (s.state.energy > target) throw new Error('bench: the fast solver did not reach 1% of the minimum');
    return s.state.energy;
  }, quick ? 3 : 15);
  // Paper: the report's 22/110/550 schedule, the last step continued; stepping time only is counted.
  const paper = createPaperSolver(t51.keys, 550, {
    schedule: [{ frames: 22, iterations: 200 }, { frames: 110, iterations: 150 }, { frames: 550, iterations: PAPER_CAP }],
  });
  let paperMs = 0;
  let reached = false;
  let paperIter = 0;
  let paperE = Infinity;
  while (!paper.state.done) {
    const t0 = performance.now();
    paper.step(10);
    paperMs += performance.now() - t0;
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
    // If the paper solver never got within 1%, paper_ms is its time for the whole capped run and ratio a lower bound.
    paper_reached: reached,
    ratio_is_lower_bound: !reached,
    paper_iterations: reached ? paperIter : paper.state.iteration,
    paper_cap: PAPER_CAP + 350,
    paper_energy_over_min: paperE / cold.energy,
  });
  return out;
}
