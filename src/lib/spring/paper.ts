/**
 * The `paper` Spring solver: the report's gradient descent as written (report 6.3.7, "The algorithm" and
 * "Multi-step minimization"), as a step function.
 *
 * Each iteration is q ← q − e∇F (or q ← q − e∇F/‖∇F‖, "greater numerical stability") with ∇F of
 * eqs. 6.29–6.39 / 6.45, zero at key frames, F with the penalty c_g of eq. 6.28 and optionally c_w
 * (6.41); optional projection onto the unit sphere after every iteration or after the last (report,
 * "Projection"). The multi-step schedule solves on few frames first and resamples each step's result to
 * the next frame count as its initial guess (see `resampleCurve`). One safeguard the report does not
 * have: an iteration that would raise F or make it non-finite is retried with half the step length, so
 * the iteration cannot diverge (the halved e is kept for the rest of the stage and shown in `stepLength`;
 * each stage starts again from the given e, since a step fit for few frames says nothing about many).
 */
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';
import { distributeFrames } from '../interp/distribute.ts';
import { springGradient } from './energy.ts';
import { createSpringProblem, type SpringProblem } from './problem.ts';
import { enforceConstraints, springConstraints, type SpringConstraints } from './constraints.ts';
import { resampleCurve } from './resample.ts';
import {
  breakSymmetry,
  initialCurve,
  maxAbs,
  positiveNumber,
  type SolverState,
  type SpringSolver,
  type SpringSolverOptions,
} from './solver.ts';

/** One step of the multi-step schedule: solve on `frames` frames for `iterations` iterations. */
export interface ScheduleStage {
  readonly frames: number;
  readonly iterations: number;
}

/** Options of the paper solver. */
export interface PaperOptions extends SpringSolverOptions {
  // `cg` (the penalty c of eq. 6.28) defaults to 1 for this solver: its frames leave the sphere.
  /** Step length e (default 0.05 for plain steps, which ends the report's schedule on table51 about 7% above the minimum; 0.002 for normalized ones). */
  readonly step?: number;
  /** Normalized gradient steps q ← q − e∇F/‖∇F‖ (report's alternative); default false. */
  readonly normalized?: boolean;
  /** Projection onto the unit sphere: after `each` iteration, at the `end` (default) or `none`. */
  readonly project?: 'each' | 'end' | 'none';
  /**
   * The multi-step schedule; the last stage's frame count must be the solver's n. Default: the report's
   * (figs. 6.16–6.17) scaled to n: n/25, n/5 and n frames (22, 110, 550 for n = 550) with 200, 150 and
   * 100 iterations; stages with fewer frames than keys, or not more than the previous stage, are dropped.
   * `maxIterations`, if given, replaces the last stage's iteration count.
   */
  readonly schedule?: readonly ScheduleStage[];
  /** Stop when F ≤ stopEnergy (report: "the total energy"); default off. */
  readonly stopEnergy?: number;
  /**
   * Stop when the largest component of ∇F is ≤ tolerance (report: "the size of the gradient"); default off.
   * ∇F is the Euclidean gradient, whose part normal to the sphere does not vanish at the constrained
   * minimum: with `project: 'each'` it levels off above zero, so use this with `end` or `none`.
   */
  readonly tolerance?: number;
}

/** The report's schedule (figs. 6.16, 6.17) scaled from 550 frames to n. */
export function reportSchedule(n: number, keyCount: number): ScheduleStage[] {
  const stages: ScheduleStage[] = [];
  for (const [frames, iterations] of [[Math.round(n / 25), 200], [Math.round(n / 5), 150], [n, 100]] as const) {
    if (frames < keyCount) continue;
    if (stages.length > 0 && frames <= stages[stages.length - 1].frames) continue;
    stages.push({ frames, iterations });
  }
  return stages;
}

/** The paper solver's state: SolverState plus the current step length. */
export interface PaperState extends SolverState {
  /** Current step length e (halved whenever an iteration would have raised F; back to the given e at each stage). */
  stepLength: number;
}

function projectAll(f: Float64Array, problem: SpringProblem): void {
  for (let i = 0; i < problem.n; i++) {
    if (problem.isKey[i]) continue;
    const o = 4 * i;
    const r = Math.hypot(f[o], f[o + 1], f[o + 2], f[o + 3]);
    if (r > 0) { f[o] /= r; f[o + 1] /= r; f[o + 2] /= r; f[o + 3] /= r; }
  }
  if (problem.constraints) enforceConstraints(problem.constraints, f);
}

/**
 * Creates the paper solver for the keys over n frames. Each `step()` iteration is one gradient step of
 * the current stage; the solver moves to the next stage when a stage's iterations are used up, and is
 * done after the last stage, or when the energy or gradient criterion is met (checked in every stage).
 */
export function createPaperSolver(keys: readonly Quat[], n: number, opts: PaperOptions = {}): SpringSolver & { readonly state: PaperState } {
  const normalized = opts.normalized ?? false;
  const e0 = positiveNumber('step', opts.step, normalized ? 0.002 : 0.05);
  let e = e0;
  const project = opts.project ?? 'end';
  if (project !== 'each' && project !== 'end' && project !== 'none') {
    throw new InputError(`Spring option project must be 'each', 'end' or 'none', got ${String(project)}`);
  }
  const stopEnergy = opts.stopEnergy ?? -Infinity;
  const gradTol = opts.tolerance ?? 0;
  if (Number.isNaN(stopEnergy)) throw new InputError('Spring option stopEnergy must be a number');
  if (!(gradTol >= 0)) throw new InputError(`Spring option tolerance must be ≥ 0, got ${String(opts.tolerance)}`);
  const energyOpts = { l: opts.l, ck: opts.ck, cg: opts.cg ?? 1, cw: opts.cw };

  const init = initialCurve(keys, n, opts);
  const keyCount = init.keys.length;
  /**
   * The key indices of a stage of m frames: the frame distribution, or with given key indices (keys with
   * times, issue 15) the same fractions of the curve rounded to m frames; null when two keys would share a frame.
   */
  const stageKeys = (m: number): Int32Array | null => {
    if (!opts.keyIndices) return distributeFrames(init.keys, m, opts.distribute ?? 'angle');
    if (m === n) return init.curve.keyIndices;
    const ki = Int32Array.from(init.curve.keyIndices, (k) => Math.round((k * (m - 1)) / (n - 1)));
    return ki.every((k, i) => i === 0 || k > ki[i - 1]) ? ki : null;
  };
  let schedule = opts.schedule ? [...opts.schedule] : reportSchedule(n, keyCount).filter((s) => stageKeys(s.frames) !== null);
  if (schedule.length === 0) throw new InputError('Spring schedule has no stages');
  schedule.forEach((s, k) => {
    if (!Number.isInteger(s.frames) || s.frames < keyCount) throw new InputError(`Spring schedule stage ${k}: ${s.frames} frames cannot hold ${keyCount} keys`);
    if (!Number.isInteger(s.iterations) || s.iterations < 0) throw new InputError(`Spring schedule stage ${k}: iterations must be a whole number ≥ 0, got ${s.iterations}`);
    if (k > 0 && s.frames <= schedule[k - 1].frames) throw new InputError(`Spring schedule stage ${k}: frame counts must increase`);
  });
  if (schedule[schedule.length - 1].frames !== n) throw new InputError(`Spring schedule must end at ${n} frames, ends at ${schedule[schedule.length - 1].frames}`);
  if (opts.maxIterations !== undefined) {
    if (!Number.isInteger(opts.maxIterations) || opts.maxIterations < 0) throw new InputError(`Spring option maxIterations must be a whole number ≥ 0, got ${opts.maxIterations}`);
    schedule = schedule.map((s, k) => (k === schedule.length - 1 ? { ...s, iterations: opts.maxIterations! } : s));
  }

  let stage = 0;
  let problem!: SpringProblem;
  let cur!: Float64Array, next!: Float64Array, grad!: Float64Array, gradNext!: Float64Array;
  let E = 0;
  let stageIter = 0;
  const state = {} as PaperState;

  /**
   * The angular-velocity constraints of a stage of m frames: one frame lasts frameTime·(n − 1)/(m − 1) there.
   * A coarse stage where they cannot hold (a frame would turn by π, or neighbours are keys) goes without
   * them; the last stage, n frames, always has them (or the InputError).
   */
  function stageConstraints(m: number, keyIndices: Int32Array): SpringConstraints | null {
    const dt = ((opts.frameTime ?? 1) * (n - 1)) / (m - 1);
    if (m === n) return springConstraints(init.keys, keyIndices, m, opts.omega, dt);
    try {
      return springConstraints(init.keys, keyIndices, m, opts.omega, dt);
    } catch (err) {
      if (err instanceof InputError) return null;
      throw err;
    }
  }

  function enterStage(frames: Float64Array, keyIndices: Int32Array): void {
    const m = frames.length >> 2;
    const constraints = stageConstraints(m, keyIndices);
    problem = createSpringProblem(m, keyIndices, energyOpts, constraints);
    if (constraints) enforceConstraints(constraints, frames);
    cur = frames;
    next = new Float64Array(4 * m);
    grad = new Float64Array(4 * m);
    gradNext = new Float64Array(4 * m);
    E = springGradient(problem, cur, grad);
    if (!Number.isFinite(E)) throw new InputError('Spring: the initial guess has a non-finite energy');
    stageIter = 0;
    e = e0;
    state.stepLength = e;
    state.frames = cur;
    state.keyIndices = keyIndices;
    state.energy = E;
    state.gradientNorm = maxAbs(grad);
    state.stage = stage;
  }

  // Stage 0 starts from the initial guess at its own frame count.
  const first = schedule[0].frames === n ? init.curve : initialCurve(keys, schedule[0].frames, { ...opts, keyIndices: stageKeys(schedule[0].frames) ?? undefined }).curve;
  breakSymmetry(first.frames, first.keyIndices, opts.breakSymmetry ?? 0, opts.seed ?? 1);
  Object.assign(state, { iteration: 0, stages: schedule.length, done: false, status: 'running', stepLength: e });
  enterStage(first.frames, first.keyIndices);

  function finish(status: PaperState['status']): void {
    if (project !== 'none') {
      projectAll(cur, problem);
      E = springGradient(problem, cur, grad);
      state.energy = E;
      state.gradientNorm = maxAbs(grad);
    }
    state.status = status;
    state.done = true;
  }

  /** One gradient step; halves e (up to 60 times) while the step would raise F or make it non-finite. */
  function iterate(): void {
    let gscale = e;
    if (normalized) {
      let s = 0;
      for (let i = 0; i < grad.length; i++) s += grad[i] * grad[i];
      gscale = s > 0 ? e / Math.sqrt(s) : 0;
    }
    for (let tries = 0; tries < 60; tries++) {
      for (let i = 0; i < cur.length; i++) next[i] = cur[i] - gscale * grad[i];
      if (project === 'each') projectAll(next, problem);
      if (problem.constraints) enforceConstraints(problem.constraints, next);
      const En = springGradient(problem, next, gradNext);
      if (Number.isFinite(En) && En <= E) {
        [cur, next] = [next, cur];
        [grad, gradNext] = [gradNext, grad];
        E = En;
        state.frames = cur;
        state.energy = E;
        state.gradientNorm = maxAbs(grad);
        return;
      }
      e /= 2;
      gscale /= 2;
      state.stepLength = e;
    }
    // 60 halvings without descent: the gradient is zero to rounding.
    finish('stalled');
  }

  return {
    state,
    step(iterations = Infinity): PaperState {
      for (let k = 0; k < iterations && !state.done; k++) {
        if (state.energy <= stopEnergy || (gradTol > 0 && state.gradientNorm <= gradTol)) {
          finish('converged');
          break;
        }
        if (stageIter >= schedule[stage].iterations) {
          if (stage === schedule.length - 1) {
            finish('max-iterations');
            break;
          }
          // Multi-step: this stage's result, resampled, is the next stage's initial guess.
          const nf = schedule[stage + 1].frames;
          const fineKeys = stageKeys(nf);
          if (!fineKeys) throw new InputError(`Spring schedule stage ${stage + 1}: ${nf} frames cannot give every key its own frame at its time`);
          const fine = resampleCurve(cur, state.keyIndices, fineKeys, new Float64Array(4 * nf));
          stage++;
          enterStage(fine, fineKeys);
          k--;
          continue;
        }
        iterate();
        stageIter++;
        state.iteration++;
      }
      return state;
    },
  };
}
