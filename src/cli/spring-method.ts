/** The `spring` method of `quatlab interpolate`: its command-line options, parsed into the library's SpringOptions. */
import { computeCurve, InputError, SPRING_SOLVER_NAMES, type Quat, type SampleOptions, type ScheduleStage, type SpringOptions } from '../lib/index.ts';
import type { Options, OptionSpec } from './args.ts';
import type { InterpolationResult, Interpolator } from './interpolate.ts';

/** Spring's options (DESIGN.md: `--solver paper|fast`, `--ck`, `--iterations`, `--tolerance`, ...). */
const SPRING_OPTIONS: OptionSpec = {
  solver: 'value',
  ck: 'value',
  cg: 'value',
  cw: 'value',
  l: 'value',
  initial: 'value',
  iterations: 'value',
  schedule: 'value',
  tolerance: 'value',
  step: 'value',
  normalized: 'flag',
  project: 'value',
  'stop-energy': 'value',
  'break-symmetry': 'value',
  seed: 'value',
};

function number(opts: Options, name: string): number | undefined {
  const s = opts[name];
  if (s === undefined) return undefined;
  const v = typeof s === 'string' && s.trim() !== '' ? Number(s) : NaN;
  if (!Number.isFinite(v)) throw new InputError(`interpolate: --${name} ${String(s)}: expected a finite number`);
  return v;
}

function wholeList(opts: Options, name: string): number[] | undefined {
  const s = opts[name];
  if (s === undefined) return undefined;
  const parts = String(s).split(',').map((t) => t.trim());
  return parts.map((t, i) => {
    if (!/^\d+$/.test(t)) throw new InputError(`interpolate: --${name} ${String(s)}: entry ${i} ("${t}") is not a whole number`);
    return Number(t);
  });
}

function oneOf<T extends string>(opts: Options, name: string, allowed: readonly T[]): T | undefined {
  const s = opts[name];
  if (s === undefined) return undefined;
  if (!(allowed as readonly string[]).includes(String(s))) throw new InputError(`interpolate: --${name} ${String(s)}: expected one of ${allowed.join(', ')}`);
  return s as T;
}

/**
 * The paper schedule from `--schedule F1,F2,...` (the last entry `--frames` itself, appended if missing)
 * and `--iterations I1,I2,...` (one per stage, or one number for every stage; default the report's
 * 200/150/100 for three stages, else 100 each). Without `--schedule`, `--iterations` replaces the last stage's count.
 */
function paperSchedule(opts: Options, frames: number): { schedule?: ScheduleStage[]; maxIterations?: number } {
  const stagesFrames = wholeList(opts, 'schedule');
  const iters = wholeList(opts, 'iterations');
  if (!stagesFrames) {
    if (iters && iters.length !== 1) throw new InputError('interpolate: --iterations takes one number unless --schedule is given');
    return { maxIterations: iters?.[0] };
  }
  const f = stagesFrames[stagesFrames.length - 1] === frames ? stagesFrames : [...stagesFrames, frames];
  let counts: number[];
  if (!iters) counts = f.length === 3 ? [200, 150, 100] : f.map(() => 100);
  else if (iters.length === 1) counts = f.map(() => iters[0]);
  else if (iters.length === f.length) counts = iters;
  else throw new InputError(`interpolate: --iterations has ${iters.length} entries for ${f.length} schedule stages`);
  return { schedule: f.map((fr, k) => ({ frames: fr, iterations: counts[k] })) };
}

/** The library options of a `spring` run from the parsed command line. */
export function springOptionsFrom(opts: Options, frames: number, common: SampleOptions): SpringOptions {
  const solver = oneOf(opts, 'solver', SPRING_SOLVER_NAMES) ?? 'fast';
  const seed = number(opts, 'seed');
  const base: SpringOptions = {
    solver,
    distribute: common.distribute,
    align: common.align,
    ck: number(opts, 'ck'),
    cg: number(opts, 'cg'),
    cw: number(opts, 'cw'),
    l: oneOf(opts, 'l', ['one', 'average'] as const),
    initial: oneOf(opts, 'initial', ['slerp', 'squad'] as const),
    tolerance: number(opts, 'tolerance'),
    breakSymmetry: number(opts, 'break-symmetry'),
    seed: seed === undefined ? undefined : Math.trunc(seed),
  };
  if (solver === 'fast') {
    for (const name of ['schedule', 'step', 'normalized', 'project', 'stop-energy']) {
      if (opts[name] !== undefined) throw new InputError(`interpolate: --${name} applies to --solver paper only`);
    }
    const iters = wholeList(opts, 'iterations');
    if (iters && iters.length !== 1) throw new InputError('interpolate: --iterations takes one number with --solver fast');
    return { ...base, maxIterations: iters?.[0] };
  }
  return {
    ...base,
    ...paperSchedule(opts, frames),
    step: number(opts, 'step'),
    normalized: opts.normalized === true ? true : undefined,
    project: oneOf(opts, 'project', ['each', 'end', 'none'] as const),
    stopEnergy: number(opts, 'stop-energy'),
  };
}

/** The `spring` entry of the interpolate command's method map. */
export const springInterpolator: Interpolator = {
  options: SPRING_OPTIONS,
  run(keys: readonly Quat[], frames: number, common: SampleOptions, opts: Options): InterpolationResult {
    // Key times, per-key omega and --at (an error for Spring) come from the key file (issue 15).
    const r = computeCurve('spring', keys, frames, { ...springOptionsFrom(opts, frames, common), times: common.times, omega: common.omega, at: common.at });
    return { curve: r.curve, energy: r.energy ?? undefined, iterations: r.iterations, times: r.times };
  },
};
