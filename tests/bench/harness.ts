/**
 * Benchmark harness: every suite measures its subject and its baseline in the same run, several times,
 * and reports medians, so the ratios survive a noisy shared machine.
 */
import { mulberry32 } from '../../src/lib/spring/solver.ts';

/** One line of `npm run bench -- --json`. Extra numeric or string fields are allowed. */
export interface BenchResult {
  name: string;
  ms: number;
  [field: string]: number | string | boolean | null;
}

/** A suite module (`tests/bench/*.bench.ts`) exports `run`. */
export type Suite = (opts: { quick: boolean }) => Promise<BenchResult[]> | BenchResult[];

/** Median of a list of numbers. */
export function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * Runs `fn` once to warm up, then `runs` times, and returns the median wall time in ms.
 * `fn` should return something derived from its work so the JIT cannot drop it; it is kept in a sink.
 */
export function timeMedian(fn: () => unknown, runs = 7): number {
  sink = fn();
  const times: number[] = [];
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    sink = fn();
    times.push(performance.now() - t0);
  }
  return median(times);
}

/**
 * Times several competitors interleaved (a, b, c, a, b, c, ...) so that a slow spell of the machine hits
 * all of them alike; returns each one's median in ms. `clock` (ms) defaults to wall time; pass
 * {@link cpuClock} to count only this process's CPU time, which a crowded machine disturbs far less.
 * `fair` (off by default, so existing suites measure as before): run r starts at competitor r mod k (b, c,
 * a, … in the next run), so none always follows the same one, and the cost of collecting one competitor's
 * garbage (a tuple API's) falls on each of the others in turn instead of always on the next one, where the
 * median sees it only in a minority of runs. (A forced full collection after the allocating competitor was
 * tried instead: in that trial gl-matrix's mul, run next, took 8× longer, most likely from the sweeping V8
 * then does on background threads, whose CPU time lands in the next timed region.)
 */
export function timeInterleaved(
  fns: Record<string, () => unknown>, runs = 7, clock: () => number = () => performance.now(), fair = false,
): Record<string, number> {
  const names = Object.keys(fns);
  const times: Record<string, number[]> = Object.fromEntries(names.map((n) => [n, []]));
  for (const n of names) sink = fns[n]();
  for (let r = 0; r < runs; r++) {
    for (let j = 0; j < names.length; j++) {
      const n = names[fair ? (j + r) % names.length : j];
      const t0 = clock();
      sink = fns[n]();
      times[n].push(clock() - t0);
    }
  }
  return Object.fromEntries(names.map((n) => [n, median(times[n])]));
}

/** CPU time (user + system) this process has used, in ms: immune to time slices given to other processes. */
export function cpuClock(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

/** Keeps benchmark results alive. */
export let sink: unknown = null;

/** Seeded PRNG (the library's mulberry32) so every run benchmarks the same inputs. */
export const rng: (seed: number) => () => number = mulberry32;
