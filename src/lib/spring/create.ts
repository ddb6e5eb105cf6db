/** One entry point for both Spring solvers, chosen by name: what the worker, the CLI and `computeCurve` call. */
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';
import { createFastSolver, type FastOptions } from './fast.ts';
import { createPaperSolver, type PaperOptions } from './paper.ts';
import { springFrameTimes, type SpringSolver } from './solver.ts';

/** The two solvers: the report's gradient descent (`paper`) and quatlab's Newton solver (`fast`). */
export type SpringSolverName = 'paper' | 'fast';

/** Every solver name, for option parsing. */
export const SPRING_SOLVER_NAMES: readonly SpringSolverName[] = ['fast', 'paper'];

/** Options of either solver plus the choice of solver (default `fast`). */
export interface SpringOptions extends FastOptions, PaperOptions {
  readonly solver?: SpringSolverName;
}

/** Creates the named Spring solver for the keys over n frames. Throws InputError for bad input. */
export function createSpringSolver(keys: readonly Quat[], n: number, opts: SpringOptions = {}): SpringSolver {
  const solver = opts.solver ?? 'fast';
  if (opts.times !== undefined) {
    const ft = springFrameTimes(opts.times, n);
    opts = { ...opts, times: undefined, keyIndices: ft.keyIndices, frameTime: ft.frameTime };
  }
  if (solver === 'fast') return createFastSolver(keys, n, opts);
  if (solver === 'paper') return createPaperSolver(keys, n, opts);
  throw new InputError(`Spring solver must be one of ${SPRING_SOLVER_NAMES.join(', ')}, got ${String(solver)}`);
}
