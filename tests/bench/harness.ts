/**
 * Benchmark harness: every suite measures its subject and its baseline in the same run, several times,
 * and reports medians, so the ratios survive a noisy shared machine.
 */
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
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
 * a, … in the next run), so none always follows the same one; and after each timed call of a competitor
 * named in `fair.collectAfter` (those that allocate, e.g. tuple APIs) a full garbage collection
 * ({@link fullGc}) runs outside the timed regions, so that its garbage is not collected, and counted, in
 * whichever competitor runs after it. (A full collection before every call would be fairer still, but with
 * millions of live tuples each one takes a good fraction of a second.)
 */
export function timeInterleaved(
  fns: Record<string, () => unknown>, runs = 7, clock: () => number = () => performance.now(),
  fair?: { collectAfter: readonly string[] },
): Record<string, number> {
  const names = Object.keys(fns);
  const times: Record<string, number[]> = Object.fromEntries(names.map((n) => [n, []]));
  const gc = fair ? fullGc() : () => {};
  for (const n of names) sink = fns[n]();
  gc();
  for (let r = 0; r < runs; r++) {
    for (let j = 0; j < names.length; j++) {
      const n = names[fair ? (j + r) % names.length : j];
      const t0 = clock();
      sink = fns[n]();
      times[n].push(clock() - t0);
      if (fair?.collectAfter.includes(n)) gc();
    }
  }
  return Object.fromEntries(names.map((n) => [n, median(times[n])]));
}

/**
 * V8's full garbage collection as a function, without starting node with --expose-gc: the flag is set at
 * run time and `gc` taken from a fresh context, which only then has it.
 */
export function fullGc(): () => void {
  setFlagsFromString('--expose-gc');
  return runInNewContext('gc') as () => void;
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
